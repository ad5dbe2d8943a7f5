// Fuzzes the GL lighting setters and vertex lighting (pixlit/lighting/gl_lighting.h): a
// sequence of setter calls with random arguments (NaN, Inf, out of range, light indices in
// and out of [0, kMaxLights)), then prepare_eye and light_vertex at random points. Properties:
//   - a setter that returns non-ok leaves the whole LightingState byte-for-byte unchanged
//   - any NaN/Inf argument, out-of-range light index or GL-range violation is rejected
//   - after every accepted call validate(state) is ok (setters and validate agree)
//   - prepare_eye of a valid state is ok, and light_vertex at finite inputs of moderate size
//     gives finite colours in [0, 1]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <glm/glm.hpp>

#include "fuzz_input.h"
#include "pixlit/lighting/gl_lighting.h"

namespace {

using namespace pixlit;
using namespace pixlit::gl;
using pixlit::fuzz::fail;

bool finite(const glm::vec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::mat4& m) { return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]); }

glm::vec4 vec4_of(fuzz::Input& in, float scale) {
    glm::vec4 v;
    for (int k = 0; k < 4; ++k) v[k] = in.nasty_float(scale);
    return v;
}

glm::mat4 matrix_of(fuzz::Input& in) {
    glm::mat4 m(1.0f);
    if (in.u8() % 4u == 0)   // mostly the identity or a sane matrix; sometimes anything
        for (int c = 0; c < 4; ++c) m[c] = vec4_of(in, 3.0f);
    else if (in.flag())
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = static_cast<float>(in.range(-4, 4)) * 0.5f;
    return m;
}

int light_index(fuzz::Input& in) {
    const std::uint8_t b = in.u8();
    return b < 0xE0u ? static_cast<int>(b % kMaxLights) : static_cast<int>(in.i32() % 64);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Input in(data, size);
    LightingState s = default_state();
    if (validate(s) != Status::ok) fail("default_state() does not validate");

    // Set once an accepted value is huge (|x| > 1e4, e.g. a 1e30 colour that the GL accepts):
    // products may then overflow to Inf and Inf * 0 to NaN, so the [0, 1] check is skipped
    // (reported in docs/fuzzing.md as an open question, not a crash).
    bool huge_state = false;
    const int ops = in.range(0, 40);
    for (int op = 0; op < ops; ++op) {
        LightingState before;
        std::memcpy(&before, &s, sizeof s);
        bool invalid = false;   // the harness knows the call must fail
        Status r = Status::ok;
        const std::uint8_t which = in.u8();
        const int light = light_index(in);
        const bool bad_light = light < 0 || light >= kMaxLights;
        switch (which % 11u) {
            case 0: {
                const glm::vec4 c = vec4_of(in, 4.0f);
                const Face f = static_cast<Face>(in.u8() % 3u);
                r = set_material_color(s, f, static_cast<MaterialColor>(in.u8() % 4u), c);
                invalid = !finite(c);
                break;
            }
            case 1: {
                const float x = in.nasty_float(200.0f);
                r = set_shininess(s, static_cast<Face>(in.u8() % 3u), x);
                invalid = !(x >= 0.0f && x <= kMaxShininess);
                break;
            }
            case 2: r = set_light_enabled(s, light, in.flag()); invalid = bad_light; break;
            case 3: {
                const glm::vec4 c = vec4_of(in, 4.0f);
                r = set_light_color(s, light, static_cast<LightColor>(in.u8() % 3u), c);
                invalid = bad_light || !finite(c);
                break;
            }
            case 4: {
                glm::vec4 p = vec4_of(in, 10.0f);
                if (in.flag()) p.w = 0.0f;
                const glm::mat4 m = matrix_of(in);
                r = set_light_position(s, light, p, m);
                invalid = bad_light || !finite(p) || !finite(m);
                break;
            }
            case 5: {
                const glm::vec4 d4 = vec4_of(in, 2.0f);
                const glm::vec3 d(d4);
                const glm::mat4 m = matrix_of(in);
                r = set_spot_direction(s, light, d, m);
                // Only the upper 3x3 of modelview transforms a direction.
                const glm::mat3 m3(m);
                invalid = bad_light || !finite(d) || !finite(m3[0]) || !finite(m3[1]) || !finite(m3[2]);
                break;
            }
            case 6: {
                const float e = in.nasty_float(200.0f);
                r = set_spot_exponent(s, light, e);
                invalid = bad_light || !(e >= 0.0f && e <= kMaxSpotExponent);
                break;
            }
            case 7: {
                const float c = in.flag() ? kNoSpotCutoff : in.nasty_float(200.0f);
                r = set_spot_cutoff(s, light, c);
                invalid = bad_light || !((c >= 0.0f && c <= kMaxSpotCutoff) || c == kNoSpotCutoff);
                break;
            }
            case 8: {
                const float k0 = in.nasty_float(2.0f), k1 = in.nasty_float(2.0f),
                            k2 = in.nasty_float(2.0f);
                r = set_attenuation(s, light, k0, k1, k2);
                invalid = bad_light || !(k0 >= 0.0f && k1 >= 0.0f && k2 >= 0.0f) ||
                          !(std::isfinite(k0) && std::isfinite(k1) && std::isfinite(k2)) ||
                          (k0 == 0.0f && k1 == 0.0f && k2 == 0.0f);
                break;
            }
            case 9: {
                const glm::vec4 c = vec4_of(in, 4.0f);
                r = set_light_model_ambient(s, c);
                invalid = !finite(c);
                break;
            }
            default: {
                set_local_viewer(s, in.flag());
                set_two_side(s, in.flag());
                set_color_control(s, static_cast<ColorControl>(in.u8() % 2u));
                set_color_material(s, in.flag(), static_cast<Face>(in.u8() % 3u),
                                   static_cast<ColorMaterialMode>(in.u8() % 5u));
                break;
            }
        }
        if (r != Status::ok) {
            if (std::memcmp(&before, &s, sizeof s) != 0)
                fail("a rejected setter changed the state", status_name(r));
            if (r != Status::non_finite && r != Status::invalid_value &&
                r != Status::too_many_lights)
                fail("a setter failed with an undocumented status", status_name(r));
        } else {
            if (invalid) {
                char what[32];
                std::snprintf(what, sizeof what, "(setter %u)", static_cast<unsigned>(which % 11u));
                fail("a setter accepted an invalid argument", what);
            }
            const float* f = reinterpret_cast<const float*>(&s);   // every member is float or small
            for (std::size_t k = 0; k < sizeof s / sizeof(float); ++k) {
                float x;
                std::memcpy(&x, reinterpret_cast<const std::uint8_t*>(f) + 4u * k, 4);
                if (std::fabs(x) > 1e4f && std::isfinite(x)) huge_state = true;
            }
            const Status v = validate(s);
            if (v != Status::ok) fail("a setter produced a state that validate() rejects", status_name(v));
        }
    }

    PreparedLighting<float> prep;
    const Status ps = prepare_eye(s, &prep);
    if (ps != Status::ok) fail("prepare_eye failed on a validated state", status_name(ps));
    const int points = in.range(0, 8);
    for (int i = 0; i < points; ++i) {
        glm::vec3 v, n;
        for (int k = 0; k < 3; ++k) v[k] = in.nasty_float(100.0f);
        for (int k = 0; k < 3; ++k) n[k] = in.nasty_float(1.0f);
        const glm::vec4 vc = vec4_of(in, 1.0f);
        const bool back = in.flag();
        const LitColor<float> c = light_vertex(prep, v, n, back, &vc);
        const bool moderate = finite(v) && finite(n) && finite(vc) &&
                              glm::all(glm::lessThanEqual(glm::abs(v), glm::vec3(100.0f))) &&
                              glm::all(glm::lessThanEqual(glm::abs(n), glm::vec3(100.0f))) &&
                              glm::all(glm::lessThanEqual(glm::abs(vc), glm::vec4(1.0f)));
        if (!moderate || huge_state) continue;
        for (int k = 0; k < 4; ++k) {
            if (!(c.primary[k] >= 0.0f && c.primary[k] <= 1.0f)) {
                char what[160];
                std::snprintf(what, sizeof what, "primary[%d] = %g; v = (%g %g %g) n = (%g %g %g) lights %d",
                              k, static_cast<double>(c.primary[k]), static_cast<double>(v.x),
                              static_cast<double>(v.y), static_cast<double>(v.z),
                              static_cast<double>(n.x), static_cast<double>(n.y),
                              static_cast<double>(n.z), prep.count);
                fail("light_vertex primary colour not finite in [0, 1]", what);
            }
            if (!(c.secondary[k] >= 0.0f && c.secondary[k] <= 1.0f))
                fail("light_vertex secondary colour not finite in [0, 1]");
        }
    }
    return 0;
}
