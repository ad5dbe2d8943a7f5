// Raster goldens: coverage and depth of a fixed, seeded triangle set, CRC-32 of the exact bytes,
// for every depth format and every colour format with the two shipped shaders. The CRCs were
// made on the host (x86-64, scalar, 1 thread); every target and every ISA / thread count must
// give the same bytes (raster.h: coverage and depth are exact functions of the snapped
// vertices, and the shaders are pure per lane).
#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "golden.h"
#include "golden_util.h"
#include "guarded_buffer.h"
#include "pixlit/core/color.h"
#include "pixlit/raster/raster.h"
#include "pixlit/raster/shaders.h"
#include "rng.h"

using namespace pixlit;
using namespace pixlit::golden;
using pixlit::test::check_golden;
using pixlit::test::Golden;
using pixlit::test::GoldenTable;
using pixlit::test::GuardedBuffer;

namespace {

// Regenerate on the host: PIXLIT_REGENERATE_GOLDENS=1 build-x/tests/golden/pixlit-tests-golden
// and paste the printed lines (docs/ontarget.md).
const Golden kRasterGoldens[] = {
    {"raster.flat.rgba8888.d16", 0x5242BCA4u},
    {"raster.flat.rgba8888.d16.z", 0x3C09CA37u},
    {"raster.flat.rgb565.d16", 0xF8EE34B7u},
    {"raster.flat.rgb565.d16.z", 0x3C09CA37u},
    {"raster.flat.l8.d16", 0x2C3A95C6u},
    {"raster.flat.l8.d16.z", 0x3C09CA37u},
    {"raster.varying.rgba8888.d16", 0x9E259EF6u},
    {"raster.varying.rgba8888.d16.z", 0x3C09CA37u},
    {"raster.varying.bgra8888.d16", 0x03EBC119u},
    {"raster.varying.bgra8888.d16.z", 0x3C09CA37u},
    {"raster.varying.rgb565.d16", 0xCB35AAA6u},
    {"raster.varying.rgb565.d16.z", 0x3C09CA37u},
    {"raster.varying.l8.d16", 0xA4CC4A4Au},
    {"raster.varying.l8.d16.z", 0x3C09CA37u},
    {"raster.varying.rgba_f32.d16", 0x4B43D684u},
    {"raster.varying.rgba_f32.d16.z", 0x3C09CA37u},
    {"raster.show_depth.rgba8888.d16", 0x07934B75u},
    {"raster.show_depth.rgba8888.d16.z", 0x3C09CA37u},
    {"raster.flat.rgba8888.d32", 0x5242BCA4u},
    {"raster.flat.rgba8888.d32.z", 0x249BBC20u},
    {"raster.flat.rgb565.d32", 0xF8EE34B7u},
    {"raster.flat.rgb565.d32.z", 0x249BBC20u},
    {"raster.flat.l8.d32", 0x2C3A95C6u},
    {"raster.flat.l8.d32.z", 0x249BBC20u},
    {"raster.varying.rgba8888.d32", 0x9E259EF6u},
    {"raster.varying.rgba8888.d32.z", 0x249BBC20u},
    {"raster.varying.bgra8888.d32", 0x03EBC119u},
    {"raster.varying.bgra8888.d32.z", 0x249BBC20u},
    {"raster.varying.rgb565.d32", 0xCB35AAA6u},
    {"raster.varying.rgb565.d32.z", 0x249BBC20u},
    {"raster.varying.l8.d32", 0xA4CC4A4Au},
    {"raster.varying.l8.d32.z", 0x249BBC20u},
    {"raster.varying.rgba_f32.d32", 0x4B43D684u},
    {"raster.varying.rgba_f32.d32.z", 0x249BBC20u},
    {"raster.show_depth.rgba8888.d32", 0x07934B75u},
    {"raster.show_depth.rgba8888.d32.z", 0x249BBC20u},
    {"raster.flat.rgba8888.f32", 0x5242BCA4u},
    {"raster.flat.rgba8888.f32.z", 0x85AC412Fu},
    {"raster.flat.rgb565.f32", 0xF8EE34B7u},
    {"raster.flat.rgb565.f32.z", 0x85AC412Fu},
    {"raster.flat.l8.f32", 0x2C3A95C6u},
    {"raster.flat.l8.f32.z", 0x85AC412Fu},
    {"raster.varying.rgba8888.f32", 0x9E259EF6u},
    {"raster.varying.rgba8888.f32.z", 0x85AC412Fu},
    {"raster.varying.bgra8888.f32", 0x03EBC119u},
    {"raster.varying.bgra8888.f32.z", 0x85AC412Fu},
    {"raster.varying.rgb565.f32", 0xCB35AAA6u},
    {"raster.varying.rgb565.f32.z", 0x85AC412Fu},
    {"raster.varying.l8.f32", 0xA4CC4A4Au},
    {"raster.varying.l8.f32.z", 0x85AC412Fu},
    {"raster.varying.rgba_f32.f32", 0x4B43D684u},
    {"raster.varying.rgba_f32.f32.z", 0x85AC412Fu},
    {"raster.show_depth.rgba8888.f32", 0x07934B75u},
    {"raster.show_depth.rgba8888.f32.z", 0x85AC412Fu},
    {"raster.varying.rgba8888.d32.greater_cull", 0x4B47582Cu},
    {"raster.varying.rgba8888.d32.greater_cull.z", 0x6CA974C6u},
    {"raster.flat.rgb565.d16.greater_cull", 0x14803286u},
    {"raster.flat.rgb565.d16.greater_cull.z", 0x1277DB46u},
};
const GoldenTable kRasterTable(kRasterGoldens);

// 93 x 61: two 64-pixel tiles across and down, and rows that end in a partial lane block.
constexpr std::int32_t kW = 93, kH = 61;
constexpr int kVaryings = 4;

struct TriangleSet {
    std::vector<float> pos;    // x y z w per vertex (clip space)
    std::vector<float> var;    // kVaryings per vertex
    std::vector<std::uint32_t> idx;
    std::vector<float> flat;   // one RGBA per triangle (flat draws: one draw per triangle)
    std::int32_t vertex_count() const { return static_cast<std::int32_t>(pos.size() / 4); }
    std::int32_t triangle_count() const { return static_cast<std::int32_t>(idx.size() / 3); }
};

void add_vertex(TriangleSet& s, float x, float y, float z, float w, pixlit::test::Rng& rng) {
    s.pos.insert(s.pos.end(), {x * w, y * w, z * w, w});
    for (int k = 0; k < kVaryings; ++k) s.var.push_back(rng.uniformf(-0.1f, 1.1f));
}

// A jittered grid of shared vertices (every interior edge shared by two triangles, so the
// top-left rule decides each edge pixel), seeded random triangles that overlap it in depth, a
// few that cross the near or far plane or pass behind the eye (clipped in homogeneous space),
// and one far outside the guard band.
TriangleSet make_triangles() {
    pixlit::test::Rng rng(0x601DE17u);
    TriangleSet s;
    constexpr int kGx = 6, kGy = 4;
    for (int j = 0; j <= kGy; ++j)
        for (int i = 0; i <= kGx; ++i) {
            const float x = -0.9f + 1.8f * static_cast<float>(i) / kGx + rng.uniformf(-0.08f, 0.08f);
            const float y = -0.85f + 1.7f * static_cast<float>(j) / kGy + rng.uniformf(-0.08f, 0.08f);
            // One random draw per statement: the order in which function arguments are evaluated is
            // unspecified (GCC for x86-64 and for Arm differ), and a golden scene must not
            // depend on it.
            const float z = rng.uniformf(-0.2f, 0.6f);
            const float w = rng.uniformf(1.0f, 3.0f);
            add_vertex(s, x, y, z, w, rng);
        }
    for (int j = 0; j < kGy; ++j)
        for (int i = 0; i < kGx; ++i) {
            const std::uint32_t a = static_cast<std::uint32_t>(j * (kGx + 1) + i), b = a + 1,
                                c = a + kGx + 1, d = c + 1;
            const bool flip = ((i + j) & 1) != 0;   // both diagonal directions
            if (flip) {
                s.idx.insert(s.idx.end(), {a, b, d, a, d, c});
            } else {
                s.idx.insert(s.idx.end(), {a, b, c, b, d, c});
            }
        }
    for (int t = 0; t < 28; ++t) {
        const std::uint32_t base = static_cast<std::uint32_t>(s.vertex_count());
        for (int k = 0; k < 3; ++k) {
            const float x = rng.uniformf(-1.4f, 1.4f);
            const float y = rng.uniformf(-1.4f, 1.4f);
            const float z = rng.uniformf(-0.9f, 0.9f);
            const float w = rng.uniformf(0.6f, 4.0f);
            add_vertex(s, x, y, z, w, rng);
        }
        s.idx.insert(s.idx.end(), {base, base + 1, base + 2});
    }
    struct Raw {
        float p[3][4];
    };
    const Raw special[] = {
        // crosses the near plane (z < -w at one vertex)
        {{{-0.8f, -0.6f, -2.5f, 1.0f}, {0.7f, -0.2f, 0.3f, 1.5f}, {0.1f, 0.9f, 0.2f, 2.0f}}},
        // crosses the far plane
        {{{-0.3f, -0.9f, 0.5f, 1.0f}, {0.9f, 0.4f, 3.0f, 2.0f}, {-0.9f, 0.5f, 0.4f, 1.2f}}},
        // one vertex behind the eye (w < 0)
        {{{-0.5f, 0.2f, 0.1f, 1.0f}, {0.4f, -0.7f, 0.2f, 1.3f}, {0.6f, 0.6f, -1.5f, -0.5f}}},
        // far beyond the guard band in x
        {{{-500.0f, -0.4f, 0.0f, 1.0f}, {0.8f, -0.8f, 0.1f, 1.0f}, {0.6f, 0.8f, 0.2f, 1.0f}}},
    };
    for (const Raw& r : special) {
        const std::uint32_t base = static_cast<std::uint32_t>(s.vertex_count());
        for (const auto& v : r.p) {
            s.pos.insert(s.pos.end(), {v[0], v[1], v[2], v[3]});
            for (int k = 0; k < kVaryings; ++k) s.var.push_back(rng.uniformf(0.0f, 1.0f));
        }
        s.idx.insert(s.idx.end(), {base, base + 1, base + 2});
    }
    for (std::int32_t t = 0; t < s.triangle_count(); ++t)
        for (int k = 0; k < 4; ++k) s.flat.push_back(k == 3 ? 1.0f : rng.uniformf(-0.05f, 1.05f));
    return s;
}

enum class Shader { flat, varying, depth };

struct RasterCase {
    Shader shader;
    PixelFormat color;
    DepthFormat depth;
    bool alt_state;   // cull back faces, depth func greater, depth range [0.25, 0.75]
};

std::string case_name(const RasterCase& c) {
    const char* sh = c.shader == Shader::flat ? "flat" : c.shader == Shader::varying ? "varying" : "show_depth";
    return std::string("raster.") + sh + "." + format_name(c.color) + "." + format_name(c.depth) +
           (c.alt_state ? ".greater_cull" : "");
}

raster::RasterState state_for(const RasterCase& c) {
    raster::RasterState st;
    st.viewport = {0, 0, kW, kH};
    if (c.alt_state) {
        st.cull = raster::CullMode::back;
        st.depth_func = raster::DepthFunc::greater;
        st.depth_near = 0.25f;
        st.depth_far = 0.75f;
    }
    return st;
}

// Draws the set into color/depth (already cleared). Flat: one draw per triangle, each with its
// own colour, so coverage at every shared edge shows which triangle owns the pixel.
Status draw_set(raster::Rasterizer& r, const TriangleSet& s, const RasterCase& c, const ColorView& color,
                const DepthView& depth, Isa isa) {
    raster::DrawCall call;
    call.state = state_for(c);
    call.vertices.positions = s.pos.data();
    call.vertices.vertex_count = s.vertex_count();
    call.vertices.varyings = s.var.data();
    call.vertices.varying_count = kVaryings;
    call.vertices.varying_stride_bytes = 4 * kVaryings;
    call.indices.indices = s.idx.data();
    call.indices.type = raster::IndexType::u32;
    call.indices.count = static_cast<std::int32_t>(s.idx.size());
    call.color = color;
    call.depth = &depth;
    if (c.shader == Shader::flat) {
        for (std::int32_t t = 0; t < s.triangle_count(); ++t) {
            call.indices.indices = s.idx.data() + 3 * t;
            call.indices.count = 3;
            raster::FlatUniforms u;
            for (int k = 0; k < 4; ++k) u.rgba[k] = s.flat[static_cast<std::size_t>(4 * t + k)];
            const Status st = raster::draw_flat(r, call, u, isa);
            if (st != Status::ok) return st;
        }
        return Status::ok;
    }
    raster::VaryingColorUniforms u;
    u.show_depth = c.shader == Shader::depth;
    return raster::draw_varying_color(r, call, u, isa);
}

struct Target {
    GuardedBuffer color;
    GuardedBuffer depth;
    ColorView cv;
    DepthView dv;
    Target(PixelFormat cf, DepthFormat df, bool alt)
        : color(GuardedBuffer::for_color(cf, kW, kH, 16)), depth(GuardedBuffer::for_depth(df, kW, kH, 8)) {
        cv = color.color_view(cf);
        dv = depth.depth_view(df);
        REQUIRE(clear(cv, Rgba8{20, 40, 60, 255}) == Status::ok);
        REQUIRE(clear(dv, alt ? 0.0f : 1.0f) == Status::ok);
    }
};

std::vector<RasterCase> all_cases() {
    std::vector<RasterCase> cases;
    const DepthFormat depths[] = {DepthFormat::d16, DepthFormat::d32, DepthFormat::f32};
    const PixelFormat flat_colors[] = {PixelFormat::rgba8888, PixelFormat::rgb565, PixelFormat::l8};
    const PixelFormat varying_colors[] = {PixelFormat::rgba8888, PixelFormat::bgra8888, PixelFormat::rgb565,
                                          PixelFormat::l8, PixelFormat::rgba_f32};
    for (DepthFormat d : depths) {
        for (PixelFormat f : flat_colors) cases.push_back({Shader::flat, f, d, false});
        for (PixelFormat f : varying_colors) cases.push_back({Shader::varying, f, d, false});
        cases.push_back({Shader::depth, PixelFormat::rgba8888, d, false});
    }
    cases.push_back({Shader::varying, PixelFormat::rgba8888, DepthFormat::d32, true});
    cases.push_back({Shader::flat, PixelFormat::rgb565, DepthFormat::d16, true});
    return cases;
}

}  // namespace

TEST_CASE("golden raster: coverage and depth of a seeded triangle set, every format, ISA and thread count") {
    const TriangleSet s = make_triangles();
    const std::vector<RunConfig> configs = run_configs();
    std::vector<std::uint8_t> arena(raster::Rasterizer::arena_bytes_for(kW, kH, 64, kVaryings));
    for (const RasterCase& c : all_cases()) {
        const std::string name = case_name(c);
        const std::string depth_golden = name + ".z";
        for (const RunConfig& rc : configs) {
            CAPTURE(name);
            const std::string cfg = config_name(rc);
            CAPTURE(cfg);
            raster::Rasterizer r(arena.data(), arena.size());
            REQUIRE(r.set_threads(rc.threads) == Status::ok);
            Target t(c.color, c.depth, c.alt_state);
            REQUIRE(draw_set(r, s, c, t.cv, t.dv, rc.isa) == Status::ok);
            CHECK(check_golden(name.c_str(), t.cv));
            CHECK(check_golden(depth_golden.c_str(), t.dv));
            CHECK(t.color.check_guards().ok());
            CHECK(t.depth.check_guards().ok());
        }
    }
}

TEST_CASE("golden raster: the frame drawn as 16-row strips gives the whole-frame golden") {
    const TriangleSet s = make_triangles();
    const RasterCase c{Shader::varying, PixelFormat::rgb565, DepthFormat::d16, false};
    std::vector<std::uint8_t> arena(raster::Rasterizer::arena_bytes_for(kW, 16, 64, kVaryings));
    raster::Rasterizer r(arena.data(), arena.size());
    Target t(c.color, c.depth, false);
    for (std::int32_t y0 = 0; y0 < kH; y0 += 16) {
        const Rect rows{0, y0, kW, y0 + 16 <= kH ? 16 : kH - y0};
        ColorView cs;
        DepthView ds;
        REQUIRE(sub_view(t.cv, rows, &cs) == Status::ok);
        REQUIRE(sub_view(t.dv, rows, &ds) == Status::ok);
        REQUIRE(draw_set(r, s, c, cs, ds, best_isa()) == Status::ok);
    }
    const std::string name = case_name(c);
    CHECK(check_golden(name.c_str(), t.cv));
    CHECK(check_golden((name + ".z").c_str(), t.dv));
    CHECK(t.color.check_guards().ok());
}

TEST_CASE("golden raster: the scene is not trivial (several triangles visible, some pixels untouched)") {
    // Guards against a golden of an empty or fully covered frame, which would hide coverage bugs.
    const TriangleSet s = make_triangles();
    const RasterCase c{Shader::flat, PixelFormat::rgba8888, DepthFormat::d32, false};
    std::vector<std::uint8_t> arena(raster::Rasterizer::arena_bytes_for(kW, kH, 64, kVaryings));
    raster::Rasterizer r(arena.data(), arena.size());
    Target t(c.color, c.depth, false);
    REQUIRE(draw_set(r, s, c, t.cv, t.dv, Isa::scalar) == Status::ok);
    std::vector<std::uint32_t> seen;
    int background = 0;
    for (std::int32_t y = 0; y < kH; ++y)
        for (std::int32_t x = 0; x < kW; ++x) {
            const std::uint8_t* p = t.cv.row(y) + 4 * x;
            const std::uint32_t v = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                                    static_cast<std::uint32_t>(p[2]) << 16;
            if (v == (20u | 40u << 8 | 60u << 16)) ++background;
            bool known = false;
            for (std::uint32_t k : seen) known = known || k == v;
            if (!known && seen.size() < 64) seen.push_back(v);
        }
    CHECK(seen.size() >= 20);
    CHECK(background > 0);
    CHECK(background < kW * kH / 2);
}
