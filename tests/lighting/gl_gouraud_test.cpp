#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_reference.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/gouraud.h"
#include "pixlit/lighting/spaces.h"
#include "pixlit/lighting/vertex_stage.h"

using namespace pixlit;
using namespace pixlit::gl;
using pixlit::test::reference_light;

namespace {

constexpr int kW = 64, kH = 64;

struct Scene {
    std::vector<float> positions, normals, tangents;
    std::vector<std::uint16_t> indices;
    Mesh mesh;
    Transforms t;
    LightingState s;
};

void make_sphere(Scene* sc, int slices, int stacks) {
    const MeshSpec spec = sphere_spec(1.0f, slices, stacks);
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    sc->positions.resize(3u * nv);
    sc->normals.resize(3u * nv);
    sc->tangents.resize(4u * nv);
    sc->indices.resize(ni);
    MeshBuffers b;
    b.positions = sc->positions.data();
    b.normals = sc->normals.data();
    b.tangents = sc->tangents.data();
    b.indices = sc->indices.data();
    b.index_type = IndexType::u16;
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    REQUIRE(generate_mesh(spec, b, &sc->mesh) == Status::ok);
}

void make_scene(Scene* sc) {
    make_sphere(sc, 16, 12);
    sc->t.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, -0.05f, -3.0f));
    sc->t.modelview = glm::rotate(sc->t.modelview, 0.6f, glm::normalize(glm::vec3(1.0f, 1.0f, 0.2f)));
    sc->t.projection = glm::perspective(0.8f, 1.0f, 1.0f, 10.0f);
    sc->t.viewport = {0, 0, kW, kH, 0.0f, 1.0f};
    LightingState& s = sc->s;
    s = default_state();
    s.light[0].enabled = true;
    s.light[0].position_eye = glm::vec4(0.5f, 0.8f, 1.0f, 0.0f);
    s.light[1].enabled = true;
    s.light[1].position_eye = glm::vec4(-2.0f, 0.0f, 0.0f, 1.0f);
    s.light[1].diffuse = glm::vec4(0.3f, 0.4f, 0.9f, 1.0f);
    s.light[1].specular = glm::vec4(0.5f);
    s.light[1].linear_attenuation = 0.2f;
    s.front.specular = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
    s.front.shininess = 12.0f;
    s.front.diffuse = glm::vec4(0.7f, 0.5f, 0.3f, 1.0f);
}

struct Image {
    std::vector<std::uint8_t> color;
    std::vector<std::uint16_t> depth;
};

Status render(const Scene& sc, const VertexStageOptions& o, Image* img, std::vector<float>* clip_out = nullptr,
              std::vector<float>* var_out = nullptr, Isa isa = best_isa(), std::uint32_t capacity = 0) {
    img->color.assign(static_cast<std::size_t>(kW * kH * 4), 0x5A);
    img->depth.assign(static_cast<std::size_t>(kW * kH), 0xFFFF);
    std::vector<float> clip(4u * sc.mesh.vertex_count), var(14u * sc.mesh.vertex_count);
    VertexStageOutput out;
    out.clip = clip.data();
    out.varyings = var.data();
    out.capacity = capacity > 0 ? capacity : sc.mesh.vertex_count;
    std::vector<std::uint8_t> arena(raster::Rasterizer::arena_bytes_for(kW, kH, 256, 14));
    raster::Rasterizer r(arena.data(), arena.size());
    raster::RasterState st;
    st.viewport = {0, 0, kW, kH};
    st.depth_func = raster::DepthFunc::less;
    const ColorView cv = make_color_view(img->color.data(), kW, kH, kW * 4, PixelFormat::rgba8888);
    const DepthView dv = make_depth_view(img->depth.data(), kW, kH, kW * 2, DepthFormat::d16);
    const Status s = render_gouraud(r, sc.mesh, sc.t, sc.s, o, &out, st, cv, &dv, isa);
    if (clip_out) *clip_out = clip;
    if (var_out) *var_out = var;
    return s;
}

// Compare pixels at the centroids of front-facing triangles with the perspective-correct
// interpolation of the double-precision per-vertex GL colours.
double check_centroids(const Scene& sc, const Image& img, int* checked) {
    const glm::dmat4 mv(sc.t.modelview), pr(sc.t.projection);
    const glm::dmat3 nm = normal_matrix(mv);
    const double f = rescale_factor(mv);
    std::vector<glm::dvec4> win(sc.mesh.vertex_count);
    std::vector<glm::dvec3> pri(sc.mesh.vertex_count), sec(sc.mesh.vertex_count);
    for (std::uint32_t i = 0; i < sc.mesh.vertex_count; ++i) {
        const glm::dvec4 pe = mv * glm::dvec4(glm::dvec3(sc.mesh.position(i)), 1.0);
        const glm::dvec4 c = pr * pe;
        win[i] = glm::dvec4((c.x / c.w + 1.0) * 0.5 * kW, (1.0 - c.y / c.w) * 0.5 * kH, c.z / c.w, c.w);
        const glm::dvec3 n = transform_normal(nm, f, sc.t.normals, glm::dvec3(sc.mesh.normal(i)));
        const auto ref = reference_light(sc.s, pe, n);
        pri[i] = glm::dvec3(ref.pri);
        sec[i] = glm::dvec3(ref.sec);
    }
    double worst = 0.0;
    *checked = 0;
    for (std::uint32_t t = 0; t < sc.mesh.triangle_count(); ++t) {
        const std::uint32_t ia = sc.mesh.index(3 * t), ib = sc.mesh.index(3 * t + 1), ic = sc.mesh.index(3 * t + 2);
        const glm::dvec2 a(win[ia]), b(win[ib]), c(win[ic]);
        const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (area > -20.0) continue;  // y down: front faces (ccw in GL) have negative area here
        const glm::dvec2 g = (a + b + c) / 3.0;
        const int px = static_cast<int>(g.x), py = static_cast<int>(g.y);
        if (px < 0 || py < 0 || px >= kW || py >= kH) continue;
        const glm::dvec2 p(px + 0.5, py + 0.5);
        const double l0 = ((b.x - p.x) * (c.y - p.y) - (c.x - p.x) * (b.y - p.y)) / area;
        const double l1 = ((c.x - p.x) * (a.y - p.y) - (a.x - p.x) * (c.y - p.y)) / area;
        const double l2 = 1.0 - l0 - l1;
        if (l0 < 0.1 || l1 < 0.1 || l2 < 0.1) continue;
        // Perspective-correct weights.
        const double w0 = l0 / win[ia].w, w1 = l1 / win[ib].w, w2 = l2 / win[ic].w;
        // GL's colour sum: both colours interpolated, then added and clamped per fragment.
        const glm::dvec3 ip = (w0 * pri[ia] + w1 * pri[ib] + w2 * pri[ic]) / (w0 + w1 + w2);
        const glm::dvec3 is = (w0 * sec[ia] + w1 * sec[ib] + w2 * sec[ic]) / (w0 + w1 + w2);
        const glm::dvec3 expect = glm::clamp(ip + is, 0.0, 1.0);
        const std::uint8_t* px8 = img.color.data() + 4 * (py * kW + px);
        for (int k = 0; k < 3; ++k) worst = std::fmax(worst, std::fabs(px8[k] - 255.0 * expect[k]));
        ++*checked;
    }
    return worst;
}

}  // namespace

TEST_CASE("gouraud: a lit, depth-tested sphere matches the double per-vertex GL colours") {
    Scene sc;
    make_scene(&sc);
    const LightingSpace spaces[] = {LightingSpace::eye, LightingSpace::object, LightingSpace::surface_local};
    for (LightingSpace space : spaces) {
        for (int sep = 0; sep < 2; ++sep) {
            sc.s.model.color_control = sep ? ColorControl::separate_specular_color : ColorControl::single_color;
            VertexStageOptions o;
            o.space = space;
            Image img;
            REQUIRE(render(sc, o, &img) == Status::ok);
            int checked = 0;
            const double worst = check_centroids(sc, img, &checked);
            MESSAGE("space " << int(space) << " separate " << sep << ": max " << worst << " LSB over " << checked
                             << " centroids");
            CHECK(checked > 40);
            // 0.5 (8-bit rounding) + float interpolation of the varyings (~1e-5 relative).
            CHECK(worst <= 0.6);
            // The corners are background: nothing written there.
            CHECK(img.color[0] == 0x5A);
            CHECK(img.depth[0] == 0xFFFF);
        }
    }
    SUBCASE("fixed-point vertex colours") {
        VertexStageOptions o;
        o.space = LightingSpace::object;
        o.precision = Precision::fixed;
        sc.s.model.color_control = ColorControl::separate_specular_color;
        Image img;
        REQUIRE(render(sc, o, &img) == Status::ok);
        int checked = 0;
        const double worst = check_centroids(sc, img, &checked);
        MESSAGE("fixed: max " << worst << " LSB");
        CHECK(checked > 40);
        // Vertex colours quantised to 8 bits (0.5 + 0.1), interpolated, rounded again (0.5).
        CHECK(worst <= 1.2);
    }
}

TEST_CASE("gouraud: two-sided lighting colours back faces with the back material") {
    Scene sc;
    make_scene(&sc);
    sc.s.model.two_side = true;
    sc.s.back.diffuse = glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
    sc.s.back.ambient = glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
    // The camera inside the sphere sees back faces only.
    sc.t.modelview = glm::scale(glm::mat4(1.0f), glm::vec3(3.0f));
    sc.t.normals.rescale = true;
    Image img;
    VertexStageOptions o;
    REQUIRE(render(sc, o, &img) == Status::ok);
    const std::uint8_t* c = img.color.data() + 4 * (kH / 2 * kW + kW / 2);
    CHECK(c[0] == 0);
    CHECK(c[1] > 40);
    CHECK(c[2] == 0);
}

TEST_CASE("vertex stage: errors") {
    Scene sc;
    make_scene(&sc);
    std::vector<float> clip(4u * sc.mesh.vertex_count), var(14u * sc.mesh.vertex_count);
    VertexStageOutput out;
    out.clip = clip.data();
    out.varyings = var.data();
    out.capacity = sc.mesh.vertex_count - 1;
    VertexStageOptions o;
    CHECK(run_vertex_stage(sc.mesh, sc.t, sc.s, o, &out) == Status::buffer_too_small);
    out.capacity = sc.mesh.vertex_count;
    CHECK(run_vertex_stage(sc.mesh, sc.t, sc.s, o, nullptr) == Status::null_pointer);
    Mesh m = sc.mesh;
    m.normals = nullptr;
    CHECK(run_vertex_stage(m, sc.t, sc.s, o, &out) == Status::null_pointer);
    m = sc.mesh;
    m.tangents = nullptr;
    o.space = LightingSpace::surface_local;
    CHECK(run_vertex_stage(m, sc.t, sc.s, o, &out) == Status::null_pointer);
    o.precision = Precision::fixed;
    CHECK(run_vertex_stage(sc.mesh, sc.t, sc.s, o, &out) == Status::variant_not_compiled);
    o = VertexStageOptions{};
    LightingState bad = sc.s;
    bad.front.shininess = 300.0f;
    CHECK(run_vertex_stage(sc.mesh, sc.t, bad, o, &out) == Status::invalid_value);
    Transforms t = sc.t;
    t.projection[0][0] = std::nanf("");
    CHECK(run_vertex_stage(sc.mesh, t, sc.s, o, &out) == Status::non_finite);
    CHECK(run_vertex_stage(sc.mesh, sc.t, sc.s, o, &out) == Status::ok);
    CHECK(out.varying_count == kGouraudVaryings);
}

TEST_CASE("gouraud: a scratch smaller than the mesh draws in chunks with the same bytes") {
    Scene sc;
    make_scene(&sc);
    const std::uint32_t nv = sc.mesh.vertex_count;
    for (int variant = 0; variant < 4; ++variant) {
        CAPTURE(variant);
        Scene v = sc;
        VertexStageOptions o;
        if (variant == 1) v.s.model.color_control = ColorControl::separate_specular_color;
        if (variant == 2) {
            v.s.model.two_side = true;
            v.s.back.diffuse = glm::vec4(0.1f, 0.8f, 0.2f, 1.0f);
        }
        if (variant == 3) o.precision = Precision::fixed;
        Image whole;
        REQUIRE(render(v, o, &whole) == Status::ok);
        std::size_t lit = 0;
        for (std::size_t i = 0; i < whole.depth.size(); ++i) lit += whole.depth[i] != 0xFFFF;
        REQUIRE(lit > 500);   // the sphere covers part of the view
        // 3: one triangle per chunk; 7, 40: chunks end on a full scratch; 96 and more: on the
        // chunk's triangle limit; nv - 1: the largest scratch that still chunks.
        const std::uint32_t caps[] = {3u, 7u, 40u, 96u, 150u, nv - 1u};
        for (const std::uint32_t cap : caps) {
            CAPTURE(cap);
            Image part;
            REQUIRE(render(v, o, &part, nullptr, nullptr, best_isa(), cap) == Status::ok);
            CHECK(part.color == whole.color);
            CHECK(part.depth == whole.depth);
        }
    }
    Image img;
    CHECK(render(sc, VertexStageOptions{}, &img, nullptr, nullptr, best_isa(), 2) == Status::buffer_too_small);
}

TEST_CASE("gouraud: the same bytes on every ISA kernel of the build") {
    Scene sc;
    make_scene(&sc);
    sc.s.model.color_control = ColorControl::separate_specular_color;
    sc.s.model.two_side = true;
    VertexStageOptions o;
    Image ref;
    REQUIRE(render(sc, o, &ref, nullptr, nullptr, Isa::scalar) == Status::ok);
    const Isa isas[] = {Isa::sse2, Isa::avx2, Isa::avx512, Isa::neon};
    int compared = 0;
    for (Isa isa : isas) {
        Image img;
        const Status st = render(sc, o, &img, nullptr, nullptr, isa);
        if (!isa_supported(isa)) {
            CHECK(st == Status::not_available);
            continue;
        }
        REQUIRE(st == Status::ok);
        CHECK(img.color == ref.color);
        CHECK(img.depth == ref.depth);
        ++compared;
    }
    MESSAGE(compared << " SIMD kernels compared with scalar");
}
