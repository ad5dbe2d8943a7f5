// pixlit's per-vertex GL lighting (Gouraud) against Mesa's fixed-function GL_LIGHTING through
// OSMesa, on the same meshes, transforms, lights and materials. Interior pixels only: both
// images must cover the pixel and its 5x5 neighbourhood, and pixlit's depth must be smooth
// there, so silhouettes and self-occlusion edges (where two rasterizers may legitimately pick
// different triangles) are left out. docs/lighting.md justifies the asserted bounds.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_reference.h"
#include "osmesa_scene.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/gouraud.h"
#include "pixlit/lighting/spaces.h"

using namespace pixlit;
using namespace pixlit::gl;

namespace {

constexpr int kW = 96, kH = 96;
// Both sides evaluate the same equation per vertex in float (vertex colours agree to ~1e-6)
// and interpolate perspective-correct at pixel centres (agreement ~1e-5): an 8-bit result can
// differ only where the exact value lies within that distance of a rounding boundary, by one
// step. docs/lighting.md has the measured figures.
constexpr int kMaxLsb = 1;
constexpr double kMaxMean = 0.05;
constexpr double kMinShare1 = 1.0;

struct OwnedMesh {
    std::vector<float> positions, normals, tangents;
    std::vector<std::uint16_t> indices;
    Mesh mesh;
};

void generate(const MeshSpec& spec, OwnedMesh* m) {
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    m->positions.resize(3u * nv);
    m->normals.resize(3u * nv);
    m->tangents.resize(4u * nv);
    m->indices.resize(ni);
    MeshBuffers b;
    b.positions = m->positions.data();
    b.normals = m->normals.data();
    b.tangents = m->tangents.data();
    b.indices = m->indices.data();
    b.index_type = IndexType::u16;
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    REQUIRE(generate_mesh(spec, b, &m->mesh) == Status::ok);
}

struct Stats {
    long long pixels = 0, within1 = 0, within2 = 0;
    double sum = 0.0;
    int max = 0;
    void add(const Stats& o) {
        pixels += o.pixels;
        within1 += o.within1;
        within2 += o.within2;
        sum += o.sum;
        if (o.max > max) max = o.max;
    }
    double mean() const { return pixels ? sum / static_cast<double>(pixels) : 0.0; }
    double share1() const { return pixels ? static_cast<double>(within1) / static_cast<double>(pixels) : 0.0; }
    double share2() const { return pixels ? static_cast<double>(within2) / static_cast<double>(pixels) : 0.0; }
};

Status render_pixlit(const Mesh& mesh, const Transforms& t, const LightingState& s, LightingSpace space,
                     std::vector<std::uint8_t>* rgba, std::vector<std::uint16_t>* depth) {
    rgba->assign(static_cast<std::size_t>(kW * kH * 4), 0);
    depth->assign(static_cast<std::size_t>(kW * kH), 0xFFFF);
    std::vector<float> clip(4u * mesh.vertex_count), var(14u * mesh.vertex_count);
    VertexStageOutput out;
    out.clip = clip.data();
    out.varyings = var.data();
    out.capacity = mesh.vertex_count;
    std::vector<std::uint8_t> arena(raster::Rasterizer::arena_bytes_for(kW, kH, 512, 14));
    raster::Rasterizer r(arena.data(), arena.size());
    raster::RasterState st;
    st.viewport = {0, 0, kW, kH};
    const ColorView cv = make_color_view(rgba->data(), kW, kH, kW * 4, PixelFormat::rgba8888);
    const DepthView dv = make_depth_view(depth->data(), kW, kH, kW * 2, DepthFormat::d16);
    VertexStageOptions o;
    o.space = space;
    return render_gouraud(r, mesh, t, s, o, &out, st, cv, &dv);
}

Stats compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
              const std::vector<std::uint16_t>& depth) {
    Stats st;
    const auto covered = [&](int x, int y) {
        const std::size_t i = static_cast<std::size_t>(y * kW + x) * 4u + 3u;
        return a[i] == 255 && b[i] == 255;
    };
    for (int y = 2; y < kH - 2; ++y) {
        for (int x = 2; x < kW - 2; ++x) {
            bool interior = true;
            int dmin = 65535, dmax = 0;
            for (int dy = -2; dy <= 2 && interior; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    if (!covered(x + dx, y + dy)) {
                        interior = false;
                        break;
                    }
                    const int d = depth[static_cast<std::size_t>((y + dy) * kW + x + dx)];
                    if (d < dmin) dmin = d;
                    if (d > dmax) dmax = d;
                }
            // A depth range above 1% of the buffer inside 5x5 pixels: a self-occlusion edge.
            if (!interior || dmax - dmin > 655) continue;
            int diff = 0;
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = static_cast<std::size_t>(y * kW + x) * 4u + static_cast<std::size_t>(c);
                const int d = std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
                if (d > diff) diff = d;
            }
            ++st.pixels;
            st.sum += diff;
            if (diff <= 1) ++st.within1;
            if (diff <= 2) ++st.within2;
            if (diff > st.max) st.max = diff;
        }
    }
    return st;
}

LightingState lights_1() {
    LightingState s = default_state();
    s.light[0].enabled = true;
    s.light[0].position_eye = glm::vec4(0.3f, 0.5f, 1.0f, 0.0f);
    s.light[0].ambient = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
    return s;
}

// Eight lights: two directional, two positional (one attenuated), three positional spots
// (one attenuated, one with exponent 0), one at the eye with quadratic attenuation (a spot on
// a directional light is checked by the last test).
LightingState lights_8() {
    LightingState s = default_state();
    const auto set = [&](int i, glm::vec4 pos, glm::vec3 col) {
        Light& l = s.light[i];
        l.enabled = true;
        l.position_eye = pos;
        l.diffuse = glm::vec4(col, 1.0f);
        l.specular = glm::vec4(col, 1.0f);
        l.ambient = glm::vec4(col * 0.1f, 1.0f);
    };
    set(0, glm::vec4(0.5f, 0.5f, 1.0f, 0.0f), glm::vec3(0.35f));
    set(1, glm::vec4(-1.0f, 0.2f, 0.3f, 0.0f), glm::vec3(0.1f, 0.15f, 0.4f));
    set(2, glm::vec4(2.0f, 2.0f, -2.0f, 1.0f), glm::vec3(0.4f, 0.3f, 0.2f));
    s.light[2].constant_attenuation = 1.0f;
    s.light[2].linear_attenuation = 0.1f;
    s.light[2].quadratic_attenuation = 0.02f;
    set(3, glm::vec4(-2.0f, -1.0f, -1.0f, 1.0f), glm::vec3(0.3f, 0.05f, 0.05f));
    set(4, glm::vec4(0.0f, 3.0f, -4.0f, 1.0f), glm::vec3(0.3f, 0.3f, 0.1f));
    s.light[4].spot_direction_eye = glm::vec3(0.0f, -1.0f, 0.0f);
    s.light[4].spot_cutoff = 40.0f;
    s.light[4].spot_exponent = 8.0f;
    set(5, glm::vec4(2.0f, 0.0f, -1.0f, 1.0f), glm::vec3(0.05f, 0.3f, 0.1f));
    s.light[5].spot_direction_eye = glm::normalize(glm::vec3(-2.0f, 0.0f, -3.0f));
    s.light[5].spot_cutoff = 25.0f;
    s.light[5].spot_exponent = 2.0f;
    s.light[5].linear_attenuation = 0.15f;
    set(6, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.2f));
    s.light[6].quadratic_attenuation = 0.05f;
    set(7, glm::vec4(-1.5f, 1.5f, 0.0f, 1.0f), glm::vec3(0.15f, 0.1f, 0.3f));
    s.light[7].spot_direction_eye = glm::normalize(glm::vec3(1.5f, -1.5f, -4.0f));
    s.light[7].spot_cutoff = 60.0f;
    return s;
}

}  // namespace

TEST_CASE("conformance: pixlit Gouraud lighting matches Mesa GL_LIGHTING on interior pixels") {
    OwnedMesh sphere, torus;
    generate(sphere_spec(1.0f, 24, 16), &sphere);
    generate(torus_spec(0.85f, 0.4f, 32, 16), &torus);
    const Mesh* meshes[2] = {&sphere.mesh, &torus.mesh};
    const char* mesh_names[2] = {"sphere", "torus"};
    const glm::vec3 scales[3] = {glm::vec3(1.0f), glm::vec3(1.3f), glm::vec3(1.35f, 0.75f, 1.0f)};
    const char* scale_names[3] = {"rotation", "uniform", "non-uniform"};
    const float shininess[4] = {0.0f, 1.0f, 10.0f, 128.0f};
    const NormalOptions normal_modes[3] = {{true, false}, {false, true}, {false, false}};
    const char* normal_names[3] = {"normalize", "rescale", "neither"};

    std::string renderer;
    Stats total, by_scale[3], by_lights[2], by_shine[4], by_normal[3], mesa_shininess0;
    int scenes = 0, worst_scene_max = 0;
    std::string worst_scene;
    for (int mi = 0; mi < 2; ++mi)
        for (int si = 0; si < 3; ++si)
            for (int li = 0; li < 2; ++li)
                for (int lv = 0; lv < 2; ++lv)
                    for (int sep = 0; sep < 2; ++sep)
                        for (int ni = 0; ni < 3; ++ni)
                            for (int sh = 0; sh < 4; ++sh) {
                                test::MesaScene sc;
                                sc.mesh = meshes[mi];
                                sc.width = kW;
                                sc.height = kH;
                                const float angle = 0.4f + 0.7f * static_cast<float>(scenes % 7);
                                glm::mat4 mv = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -4.0f));
                                mv = glm::rotate(mv, angle, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
                                mv = glm::scale(mv, scales[si]);
                                sc.transforms.modelview = mv;
                                sc.transforms.projection = glm::perspective(0.9f, 1.0f, 1.0f, 10.0f);
                                sc.transforms.viewport = {0, 0, kW, kH, 0.0f, 1.0f};
                                sc.transforms.normals = normal_modes[ni];
                                LightingState s = li == 0 ? lights_1() : lights_8();
                                s.front.emission = glm::vec4(0.02f, 0.02f, 0.03f, 1.0f);
                                s.front.diffuse = glm::vec4(0.6f, 0.5f, 0.4f, 1.0f);
                                s.front.specular = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
                                s.front.shininess = shininess[sh];
                                s.back = s.front;
                                s.model.local_viewer = lv == 1;
                                s.model.color_control = sep ? ColorControl::separate_specular_color
                                                            : ColorControl::single_color;
                                sc.lighting = s;
                                std::vector<std::uint8_t> mesa, ours;
                                std::vector<std::uint16_t> depth;
                                REQUIRE(test::render_mesa(sc, &mesa, &renderer));
                                for (int sp = 0; sp < 2; ++sp) {
                                    const LightingSpace space = sp ? LightingSpace::object : LightingSpace::eye;
                                    REQUIRE(render_pixlit(*sc.mesh, sc.transforms, s, space, &ours, &depth) == Status::ok);
                                    const Stats st = compare(mesa, ours, depth);
                                    if (sh == 0 && li == 1) {
                                        // Spec vs Mesa: at shininess 0 Mesa 22 (llvmpipe)
                                        // weakens the specular term of attenuated and spot
                                        // lights; pixlit keeps GL's 0^0 = 1 (next test).
                                        mesa_shininess0.add(st);
                                        continue;
                                    }
                                    total.add(st);
                                    by_scale[si].add(st);
                                    by_lights[li].add(st);
                                    by_shine[sh].add(st);
                                    by_normal[ni].add(st);
                                    if (st.max > worst_scene_max) {
                                        worst_scene_max = st.max;
                                        char buf[200];
                                        std::snprintf(buf, sizeof buf, "%s %s %d lights lv=%d sep=%d %s s=%g %s",
                                                      mesh_names[mi], scale_names[si], li ? 8 : 1, lv, sep,
                                                      normal_names[ni], static_cast<double>(shininess[sh]),
                                                      sp ? "object" : "eye");
                                        worst_scene = buf;
                                    }
                                }
                                ++scenes;
                            }
    const auto line = [](const char* name, const Stats& s) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%-12s pixels %8lld  max %3d  mean %.4f  <=1 LSB %.4f%%  <=2 LSB %.4f%%", name,
                      s.pixels, s.max, s.mean(), 100.0 * s.share1(), 100.0 * s.share2());
        return std::string(buf);
    };
    MESSAGE("Mesa renderer: " << renderer << ", " << scenes << " scenes x 2 pixlit spaces");
    MESSAGE(line("all", total));
    for (int i = 0; i < 3; ++i) MESSAGE(line(scale_names[i], by_scale[i]));
    MESSAGE(line("1 light", by_lights[0]));
    MESSAGE(line("8 lights", by_lights[1]));
    for (int i = 0; i < 4; ++i) {
        char n[32];
        std::snprintf(n, sizeof n, "shininess %g", static_cast<double>(shininess[i]));
        MESSAGE(line(n, by_shine[i]));
    }
    for (int i = 0; i < 3; ++i) MESSAGE(line(normal_names[i], by_normal[i]));
    MESSAGE("worst scene: " << worst_scene << " (max " << worst_scene_max << ")");
    MESSAGE(line("s=0, 8 lights (not asserted: Mesa differs from the spec)", mesa_shininess0));
    CHECK(total.pixels > 100000);
    CHECK(total.max <= kMaxLsb);
    CHECK(total.mean() <= kMaxMean);
    CHECK(total.share1() >= kMinShare1);
}

// Where the specification and Mesa disagree pixlit follows the specification. These checks
// hold pixlit to the spec and report Mesa's figure where it differs (not asserted: it is Mesa's
// to change).
TEST_CASE("conformance: spec vs Mesa cases") {
    OwnedMesh sphere;
    generate(sphere_spec(1.0f, 24, 16), &sphere);
    test::MesaScene sc;
    sc.mesh = &sphere.mesh;
    sc.width = kW;
    sc.height = kH;
    glm::mat4 mv = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -4.0f));
    sc.transforms.modelview = glm::rotate(mv, 0.4f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
    sc.transforms.projection = glm::perspective(0.9f, 1.0f, 1.0f, 10.0f);
    sc.transforms.viewport = {0, 0, kW, kH, 0.0f, 1.0f};
    sc.transforms.normals = {true, false};
    std::vector<std::uint8_t> mesa, ours, ours_near;
    std::vector<std::uint16_t> depth;
    SUBCASE("shininess 0 with attenuated and spot lights: (n.h)^0 = 1, continuous in s") {
        LightingState s = lights_8();
        s.front.diffuse = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        s.front.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        s.model.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        s.front.specular = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
        s.front.shininess = 0.0f;
        sc.lighting = s;
        REQUIRE(test::render_mesa(sc, &mesa, nullptr));
        REQUIRE(render_pixlit(sphere.mesh, sc.transforms, s, LightingSpace::eye, &ours, &depth) == Status::ok);
        const Stats at0 = compare(mesa, ours, depth);
        s.front.shininess = 1e-3f;  // x^0.001 is within 0.5% of 1 for x > 0.007
        sc.lighting = s;
        REQUIRE(test::render_mesa(sc, &mesa, nullptr));
        REQUIRE(render_pixlit(sphere.mesh, sc.transforms, s, LightingSpace::eye, &ours_near, &depth) == Status::ok);
        const Stats near0 = compare(mesa, ours_near, depth);
        const Stats self = compare(ours, ours_near, depth);
        MESSAGE("s = 0: Mesa vs pixlit max " << at0.max << " mean " << at0.mean() << "; s = 0.001: max "
                                             << near0.max << "; pixlit s = 0 vs s = 0.001 max " << self.max);
        CHECK(self.pixels > 300);
        CHECK(self.max <= 2);   // pixlit is continuous at s = 0, as the spec's 0^0 = 1 makes it
        CHECK(near0.max <= 1);  // and agrees with Mesa as soon as s > 0
    }
    SUBCASE("spot cone on a directional light: the spec applies it (and so does Mesa 22)") {
        LightingState s = lights_1();
        s.light[0].spot_cutoff = 10.0f;  // the light travels along -(0.3,0.5,1): off the cone axis
        s.light[0].spot_direction_eye = glm::vec3(0.0f, 0.0f, -1.0f);
        sc.lighting = s;
        REQUIRE(test::render_mesa(sc, &mesa, nullptr));
        REQUIRE(render_pixlit(sphere.mesh, sc.transforms, s, LightingSpace::eye, &ours, &depth) == Status::ok);
        const Stats st = compare(mesa, ours, depth);
        MESSAGE("directional spot: Mesa vs pixlit max " << st.max << " mean " << st.mean());
        CHECK(st.pixels > 300);
        CHECK(st.max <= kMaxLsb);
        // pixlit: the light is outside its own cone (angle 29 deg > 10), so only the global
        // ambient a_cs * a_cm and emission remain: 0.2 * 0.2 -> 10 of 255 everywhere.
        const std::size_t c = static_cast<std::size_t>((kH / 2) * kW + kW / 2) * 4u;
        CHECK(ours[c + 3] == 255);
        CHECK(std::abs(static_cast<int>(ours[c]) - 10) <= 1);
    }
}
