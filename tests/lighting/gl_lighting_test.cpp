#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "gl_reference.h"
#include "pixlit/config.h"
#include "pixlit/lighting/gl_lighting.h"

using namespace pixlit;
using namespace pixlit::gl;
using pixlit::test::reference_light;
using pixlit::test::Rng;

namespace {

#if PIXLIT_BARE_METAL
constexpr int kRandomStates = 40;
#else
constexpr int kRandomStates = 400;
#endif
constexpr int kVerticesPerState = 16;

double max_abs_diff(const glm::dvec4& a, const glm::dvec4& b) {
    const glm::dvec4 d = glm::abs(a - b);
    return std::fmax(std::fmax(d.x, d.y), std::fmax(d.z, d.w));
}

template <class T>
LitColor<T> eval(const LightingState& s, const glm::dvec3& v, const glm::dvec3& n, bool back = false,
                 const glm::dvec4* color = nullptr) {
    PreparedLighting<T> p;
    REQUIRE(prepare_eye(s, &p) == Status::ok);
    const Vec4<T> c = color ? Vec4<T>(*color) : Vec4<T>(T(1));
    return light_vertex(p, Vec3<T>(v), Vec3<T>(n), back, color ? &c : nullptr);
}

LightingState one_light(const glm::vec4& position_eye) {
    LightingState s = default_state();
    s.light[0].enabled = true;
    s.light[0].position_eye = position_eye;
    s.model.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    s.front.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    return s;
}

}  // namespace

TEST_CASE("gl state: initial values are GL's") {
    const LightingState s = default_state();
    CHECK(s.front.ambient == glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    CHECK(s.front.diffuse == glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
    CHECK(s.front.specular == glm::vec4(0, 0, 0, 1));
    CHECK(s.front.emission == glm::vec4(0, 0, 0, 1));
    CHECK(s.front.shininess == 0.0f);
    CHECK(s.light[0].diffuse == glm::vec4(1.0f));
    CHECK(s.light[1].diffuse == glm::vec4(0, 0, 0, 1));
    CHECK(s.light[0].position_eye == glm::vec4(0, 0, 1, 0));
    CHECK(s.light[0].spot_direction_eye == glm::vec3(0, 0, -1));
    CHECK(s.light[0].spot_cutoff == 180.0f);
    CHECK(s.model.ambient == glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    CHECK(!s.model.local_viewer);
    CHECK(s.model.color_control == ColorControl::single_color);
    for (const Light& l : s.light) CHECK(!l.enabled);
}

TEST_CASE("gl state: invalid arguments return a status and keep the previous state") {
    LightingState s = default_state();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    REQUIRE(set_shininess(s, Face::front_and_back, 10.0f) == Status::ok);
    CHECK(set_shininess(s, Face::front, -1.0f) == Status::invalid_value);
    CHECK(set_shininess(s, Face::front, 128.5f) == Status::invalid_value);
    CHECK(set_shininess(s, Face::front, nan) == Status::non_finite);
    CHECK(s.front.shininess == 10.0f);
    CHECK(set_shininess(s, Face::back, 128.0f) == Status::ok);
    CHECK(s.back.shininess == 128.0f);
    CHECK(s.front.shininess == 10.0f);

    REQUIRE(set_spot_cutoff(s, 2, 45.0f) == Status::ok);
    CHECK(set_spot_cutoff(s, 2, 120.0f) == Status::invalid_value);
    CHECK(set_spot_cutoff(s, 2, -0.5f) == Status::invalid_value);
    CHECK(set_spot_cutoff(s, 2, 179.9f) == Status::invalid_value);
    CHECK(set_spot_cutoff(s, 2, inf) == Status::non_finite);
    CHECK(s.light[2].spot_cutoff == 45.0f);
    CHECK(set_spot_cutoff(s, 2, 180.0f) == Status::ok);
    CHECK(set_spot_cutoff(s, 2, 90.0f) == Status::ok);
    CHECK(set_spot_cutoff(s, 8, 45.0f) == Status::too_many_lights);
    CHECK(set_spot_cutoff(s, -1, 45.0f) == Status::too_many_lights);

    REQUIRE(set_spot_exponent(s, 1, 3.0f) == Status::ok);
    CHECK(set_spot_exponent(s, 1, 129.0f) == Status::invalid_value);
    CHECK(set_spot_exponent(s, 1, -0.1f) == Status::invalid_value);
    CHECK(s.light[1].spot_exponent == 3.0f);

    REQUIRE(set_attenuation(s, 3, 1.0f, 0.5f, 0.25f) == Status::ok);
    CHECK(set_attenuation(s, 3, -1.0f, 0.0f, 0.0f) == Status::invalid_value);
    CHECK(set_attenuation(s, 3, 0.0f, 0.0f, 0.0f) == Status::invalid_value);
    CHECK(set_attenuation(s, 3, 1.0f, nan, 0.0f) == Status::non_finite);
    CHECK(s.light[3].linear_attenuation == 0.5f);

    const glm::vec4 red(1, 0, 0, 1);
    REQUIRE(set_material_color(s, Face::front, MaterialColor::diffuse, red) == Status::ok);
    CHECK(set_material_color(s, Face::front, MaterialColor::diffuse, glm::vec4(nan, 0, 0, 1)) == Status::non_finite);
    CHECK(s.front.diffuse == red);
    CHECK(set_light_color(s, 0, LightColor::specular, glm::vec4(0, inf, 0, 1)) == Status::non_finite);
    CHECK(s.light[0].specular == glm::vec4(1.0f));
    CHECK(set_light_model_ambient(s, glm::vec4(0, 0, nan, 1)) == Status::non_finite);
    CHECK(s.model.ambient == glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    // GL does not clamp lighting colours: negative and > 1 values are valid.
    CHECK(set_light_color(s, 0, LightColor::ambient, glm::vec4(-0.5f, 2.0f, 0, 1)) == Status::ok);
    CHECK(set_light_enabled(s, kMaxLights, true) == Status::too_many_lights);

    // A state written directly is checked by prepare().
    LightingState bad = default_state();
    bad.light[0].enabled = true;
    bad.light[0].spot_cutoff = 120.0f;
    PreparedLighting<float> p;
    CHECK(prepare_eye(bad, &p) == Status::invalid_value);
    bad.light[0].spot_cutoff = 180.0f;
    bad.front.diffuse.g = nan;
    CHECK(prepare_eye(bad, &p) == Status::non_finite);
    CHECK(prepare_eye<float>(bad, nullptr) == Status::null_pointer);
    // A disabled light is not checked (the GL never evaluates it).
    bad = default_state();
    bad.light[5].spot_exponent = -3.0f;
    CHECK(prepare_eye(bad, &p) == Status::ok);
}

TEST_CASE("gl state: positions and spot directions are transformed like glLight") {
    LightingState s = default_state();
    const glm::mat4 mv(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0),
                       glm::vec4(1, 2, 3, 1));  // rotate 90 deg about z, then translate
    REQUIRE(set_light_position(s, 0, glm::vec4(1, 0, 0, 1), mv) == Status::ok);
    CHECK(s.light[0].position_eye == glm::vec4(1, 3, 3, 1));
    REQUIRE(set_light_position(s, 0, glm::vec4(1, 0, 0, 0), mv) == Status::ok);
    CHECK(s.light[0].position_eye == glm::vec4(0, 1, 0, 0));  // directions ignore translation
    REQUIRE(set_spot_direction(s, 0, glm::vec3(1, 0, 0), mv) == Status::ok);
    CHECK(s.light[0].spot_direction_eye == glm::vec3(0, 1, 0));
}

TEST_CASE_TEMPLATE("gl equation: prepared evaluation matches the double reference", T, float, double) {
    Rng rng(42);
    const double tol = sizeof(T) == 8 ? 1e-9 : 2e-5;  // float: 0.005 of an 8-bit step
    double worst = 0.0;
    int compared = 0;
    for (int k = 0; k < kRandomStates; ++k) {
        const LightingState s = test::random_state(rng, 1 + static_cast<int>(rng.next() % kMaxLights));
        PreparedLighting<T> p;
        REQUIRE(prepare_eye(s, &p) == Status::ok);
        for (int j = 0; j < kVerticesPerState; ++j) {
            const glm::dvec3 v = rng.unit() * rng.uniform(0.0, 1.5);
            const glm::dvec3 n = rng.unit();
            const auto ref = reference_light(s, glm::dvec4(v, 1.0), n);
            if (ref.margin < 1e-4) continue;  // a float input may fall on the other side of a threshold
            const LitColor<T> c = light_vertex(p, Vec3<T>(v), Vec3<T>(n), false, nullptr);
            const double e = std::fmax(max_abs_diff(glm::dvec4(c.primary), ref.pri),
                                       max_abs_diff(glm::dvec4(c.secondary), ref.sec));
            worst = std::fmax(worst, e);
            ++compared;
        }
    }
    MESSAGE("max |prepared - reference| = " << worst << " over " << compared << " vertices");
    CHECK(compared > kRandomStates * kVerticesPerState / 2);
    CHECK(worst <= tol);
}

TEST_CASE("gl equation: hand-picked cases from the specification") {
    const glm::dvec3 up(0, 0, 1);
    SUBCASE("diffuse is n.VP times d_cm d_cl; attenuation is ignored for directional lights") {
        LightingState s = one_light(glm::vec4(0, 0.6f, 0.8f, 0));
        s.light[0].constant_attenuation = 4.0f;
        const auto c = eval<double>(s, glm::dvec3(0), up);
        CHECK(c.primary.r == doctest::Approx(0.8 * 0.8).epsilon(1e-6));
        CHECK(c.primary.a == doctest::Approx(1.0));
    }
    SUBCASE("attenuation 1/(k0 + k1 d + k2 d^2) applies to positional lights") {
        LightingState s = one_light(glm::vec4(0, 0, 2, 1));
        s.light[0].constant_attenuation = 1.0f;
        s.light[0].linear_attenuation = 0.5f;
        s.light[0].quadratic_attenuation = 0.25f;
        const auto c = eval<double>(s, glm::dvec3(0), up);
        CHECK(c.primary.g == doctest::Approx(0.8 / (1.0 + 1.0 + 1.0)).epsilon(1e-6));
    }
    SUBCASE("shininess 0: (n.h)^0 = 1 even where n.h = 0, but f = 0 when n.VP <= 0") {
        LightingState s = one_light(glm::vec4(0, 0, 1, 0));
        s.front.diffuse = glm::vec4(0, 0, 0, 1);
        s.front.specular = glm::vec4(0.5f, 0.5f, 0.5f, 1);
        s.front.shininess = 0.0f;
        // VP = (0, 0.8, 0.6), h ~ (0, 0.447, 0.894): this n has n.VP > 0 and n.h < 0, so the
        // power is max(n.h, 0)^0 = 0^0 = 1.
        s.light[0].position_eye = glm::vec4(0, 0.8f, 0.6f, 0);
        const glm::dvec3 vp(0.0, 0.8, 0.6);
        const glm::dvec3 n = glm::normalize(glm::dvec3(0.0, 0.45, -0.3));
        const glm::dvec3 h = glm::normalize(vp + up);
        REQUIRE(glm::dot(n, vp) > 0.0);
        REQUIRE(glm::dot(n, h) < 0.0);
        const auto c = eval<double>(s, glm::dvec3(0), n);
        CHECK(c.primary.r == doctest::Approx(0.5).epsilon(1e-6));
        // -n: the light is behind the surface (f = 0) though n.h > 0: no specular at all.
        const auto d = eval<double>(s, glm::dvec3(0), -n);
        CHECK(d.primary.r == doctest::Approx(0.0));
    }
    SUBCASE("specular power and the infinite viewer's (0,0,1)") {
        LightingState s = one_light(glm::vec4(0, 0.6f, 0.8f, 0));
        s.front.diffuse = glm::vec4(0, 0, 0, 1);
        s.front.specular = glm::vec4(1, 1, 1, 1);
        s.front.shininess = 10.0f;
        const auto c = eval<double>(s, glm::dvec3(0.3, 0.2, -2.0), up);
        const glm::dvec3 h = glm::normalize(glm::dvec3(0, 0.6, 0.8) + up);
        CHECK(c.primary.r == doctest::Approx(std::pow(h.z, 10.0)).epsilon(1e-6));
    }
    SUBCASE("local viewer uses the direction to the eye at the origin") {
        LightingState s = one_light(glm::vec4(0, 0, 1, 0));
        s.front.diffuse = glm::vec4(0, 0, 0, 1);
        s.front.specular = glm::vec4(1, 1, 1, 1);
        s.front.shininess = 20.0f;
        s.model.local_viewer = true;
        const glm::dvec3 v(3.0, 0.0, -3.0);  // eye direction (-1, 0, 1)/sqrt2
        const auto c = eval<double>(s, v, up);
        const glm::dvec3 h = glm::normalize(up + glm::normalize(-v));
        CHECK(c.primary.r == doctest::Approx(std::pow(h.z, 20.0)).epsilon(1e-6));
        s.model.local_viewer = false;
        CHECK(eval<double>(s, v, up).primary.r == doctest::Approx(1.0));
    }
    SUBCASE("spot: cone, exponent, and directional lights") {
        LightingState s = one_light(glm::vec4(0, 0, 4, 1));
        s.light[0].spot_cutoff = 30.0f;
        s.light[0].spot_exponent = 2.0f;
        const auto inside = eval<double>(s, glm::dvec3(0.5, 0, 0), up);
        const glm::dvec3 to_v = glm::normalize(glm::dvec3(0.5, 0, -4));
        const double sd = -to_v.z;
        const double ndl = glm::dot(up, -to_v);
        CHECK(inside.primary.r == doctest::Approx(sd * sd * ndl * 0.8).epsilon(1e-5));
        const auto outside = eval<double>(s, glm::dvec3(3.0, 0, 0), up);  // 36.9 deg off axis
        CHECK(outside.primary.r == 0.0);
        // Directional light with a spot: the spec applies the cone with P_pli V = -VP.
        LightingState dir = one_light(glm::vec4(0, 0, 1, 0));
        dir.light[0].spot_cutoff = 10.0f;
        dir.light[0].spot_direction_eye = glm::vec3(0, 1, 0);  // light travels along +y, not -z
        CHECK(eval<double>(dir, glm::dvec3(0), up).primary.r == 0.0);
        dir.light[0].spot_direction_eye = glm::vec3(0, 0, -1);
        CHECK(eval<double>(dir, glm::dvec3(0), up).primary.r == doctest::Approx(0.8));
    }
    SUBCASE("single colour folds specular in; separate specular returns it apart") {
        LightingState s = one_light(glm::vec4(0, 0, 1, 0));
        s.front.specular = glm::vec4(0.5f, 0.25f, 0.0f, 1);
        s.front.diffuse = glm::vec4(0.25f, 0.25f, 0.25f, 0.5f);
        auto c = eval<double>(s, glm::dvec3(0), up);
        CHECK(c.primary.r == doctest::Approx(0.75));
        CHECK(c.primary.a == doctest::Approx(0.5));
        CHECK(c.secondary == glm::dvec4(0.0));
        s.model.color_control = ColorControl::separate_specular_color;
        c = eval<double>(s, glm::dvec3(0), up);
        CHECK(c.primary.r == doctest::Approx(0.25));
        CHECK(c.secondary.r == doctest::Approx(0.5));
        CHECK(c.secondary.g == doctest::Approx(0.25));
        CHECK(c.secondary.a == 0.0);
        // Clamping: each colour separately to [0, 1].
        s.light[0].specular = glm::vec4(4.0f);
        c = eval<double>(s, glm::dvec3(0), up);
        CHECK(c.secondary.r == 1.0);
        CHECK(c.secondary.b == 0.0);
    }
    SUBCASE("two-sided: back face uses the back material and -n") {
        LightingState s = one_light(glm::vec4(0, 0, 1, 0));
        s.model.two_side = true;
        s.back.diffuse = glm::vec4(0, 1, 0, 1);
        const auto back = eval<double>(s, glm::dvec3(0), -up, true);
        CHECK(back.primary.g == doctest::Approx(1.0));
        CHECK(back.primary.r == doctest::Approx(0.0));
        const auto ref = reference_light(s, glm::dvec4(0, 0, 0, 1), -up, true);
        CHECK(max_abs_diff(glm::dvec4(back.primary), ref.pri) < 1e-12);
    }
    SUBCASE("colour material: each mode against the reference") {
        Rng rng(7);
        const ColorMaterialMode modes[] = {ColorMaterialMode::emission, ColorMaterialMode::ambient,
                                           ColorMaterialMode::diffuse, ColorMaterialMode::specular,
                                           ColorMaterialMode::ambient_and_diffuse};
        const Face faces[] = {Face::front, Face::back, Face::front_and_back};
        for (ColorMaterialMode mode : modes) {
            for (Face face : faces) {
                LightingState s = test::random_state(rng, 3);
                s.model.two_side = true;
                set_color_material(s, true, face, mode);
                for (int j = 0; j < 8; ++j) {
                    const glm::dvec4 col(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
                    const glm::dvec3 n = rng.unit();
                    const glm::dvec3 v = rng.unit() * 0.5;
                    for (int b = 0; b < 2; ++b) {
                        const auto ref = reference_light(s, glm::dvec4(v, 1), n, b == 1, &col);
                        if (ref.margin < 1e-6) continue;
                        const auto c = eval<double>(s, v, n, b == 1, &col);
                        CHECK(max_abs_diff(glm::dvec4(c.primary), ref.pri) < 1e-9);
                        CHECK(max_abs_diff(glm::dvec4(c.secondary), ref.sec) < 1e-9);
                    }
                }
            }
        }
    }
}

TEST_CASE_TEMPLATE("gl equation: extreme but valid state still gives colours in [0, 1]", T, float, double) {
    // Found by the lighting fuzzer: a denormal constant attenuation makes 1/k0 overflow to Inf,
    // and Inf times a black ambient product is NaN; the final clamp must still give [0, 1].
    LightingState s = one_light(glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    REQUIRE(set_attenuation(s, 0, 1.4e-45f, 0.0f, 0.0f) == Status::ok);
    const LitColor<T> c = eval<T>(s, glm::dvec3(1e-45, 1e-45, 1e-45), glm::dvec3(1e-45, 1e-45, 1e-45));
    for (int k = 0; k < 4; ++k) {
        CHECK(c.primary[k] >= T(0));
        CHECK(c.primary[k] <= T(1));
        CHECK(c.secondary[k] >= T(0));
        CHECK(c.secondary[k] <= T(1));
    }
}
