// Shared helpers of the raster tests: scene building, a brute-force reference rasterizer
// with exact 64-bit edge functions, and draws through every compiled ISA kernel.
#ifndef PIXLIT_TESTS_RASTER_TEST_UTIL_H
#define PIXLIT_TESTS_RASTER_TEST_UTIL_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "pixlit/core/view.h"
#include "pixlit/platform/cpu.h"
#include "pixlit/raster/raster.h"
#include "pixlit/raster/shaders.h"

namespace pixlit::test::raster {

namespace pr = ::pixlit::raster;

// Clip-space vertices and their float varyings, tightly packed.
struct Mesh {
    std::vector<float> pos;        // x y z w per vertex
    std::vector<float> var;        // nvar per vertex
    std::vector<std::int32_t> fix; // nfix per vertex
    std::vector<std::uint32_t> idx;
    int nvar = 0;
    int nfix = 0;

    std::uint32_t add(float x, float y, float z, float w, const float* v = nullptr,
                      const std::int32_t* f = nullptr) {
        pos.insert(pos.end(), {x, y, z, w});
        for (int k = 0; k < nvar; ++k) var.push_back(v != nullptr ? v[k] : 0.0f);
        for (int k = 0; k < nfix; ++k) fix.push_back(f != nullptr ? f[k] : 0);
        return static_cast<std::uint32_t>(pos.size() / 4 - 1);
    }
    void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { idx.insert(idx.end(), {a, b, c}); }
    std::int32_t vertex_count() const { return static_cast<std::int32_t>(pos.size() / 4); }
};

// Clip x, y (w = 1) of a frame position for a viewport: the inverse of the raster's
// viewport transform, exact when the viewport half sizes are powers of two.
inline float ndc_x(double fx, const Rect& vp) { return static_cast<float>((fx - vp.x) / (0.5 * vp.width) - 1.0); }
inline float ndc_y(double fy, const Rect& vp) { return static_cast<float>(1.0 - (fy - vp.y) / (0.5 * vp.height)); }

inline pr::DrawCall make_call(const Mesh& m, const ColorView& color, const DepthView* depth,
                              const pr::RasterState& st) {
    pr::DrawCall c;
    c.state = st;
    c.vertices.positions = m.pos.data();
    c.vertices.position_stride_bytes = 16;
    c.vertices.vertex_count = m.vertex_count();
    if (m.nvar > 0) {
        c.vertices.varyings = m.var.data();
        c.vertices.varying_stride_bytes = 4 * m.nvar;
        c.vertices.varying_count = m.nvar;
    }
    if (m.nfix > 0) {
        c.vertices.fixed_varyings = m.fix.data();
        c.vertices.fixed_stride_bytes = 4 * m.nfix;
        c.vertices.fixed_count = m.nfix;
    }
    c.indices.indices = m.idx.data();
    c.indices.type = pr::IndexType::u32;
    c.indices.count = static_cast<std::int32_t>(m.idx.size());
    c.color = color;
    c.depth = depth;
    return c;
}

// A Rasterizer with its own arena (test code may allocate).
struct TestRasterizer {
    std::vector<std::uint8_t> arena;
    pr::Rasterizer r;
    explicit TestRasterizer(std::size_t bytes = std::size_t{4} << 20) : arena(bytes), r(arena.data(), arena.size()) {}
};

// A simple tight buffer with views.
struct Image {
    std::int32_t w, h;
    std::vector<std::uint32_t> rgba;
    std::vector<float> depth;
    Image(std::int32_t width, std::int32_t height) : w(width), h(height),
        rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0u),
        depth(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 1.0f) {}
    ColorView color() { return make_color_view(rgba.data(), w, h, w * 4, PixelFormat::rgba8888); }
    DepthView depth_view() { return make_depth_view(depth.data(), w, h, w * 4, DepthFormat::f32); }
    std::uint32_t& at(std::int32_t x, std::int32_t y) { return rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]; }
    float& z(std::int32_t x, std::int32_t y) { return depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]; }
};

// ---- reference rasterizer ------------------------------------------------------------------

// Snapping as documented: round-to-nearest of the frame position * 256 (double), from
// clip x/w computed as x * (1/w) in double.
inline std::int32_t ref_snap(double frame) { return static_cast<std::int32_t>(std::nearbyint(frame * 256.0)); }

struct SnappedTri {
    std::int64_t X[3], Y[3];
};

// True iff the pixel centre (px + 0.5, py + 0.5) is covered under the top-left rule
// (y down): evaluated from scratch with exact 64-bit products.
inline bool ref_covers(const SnappedTri& t, std::int32_t px, std::int32_t py) {
    const std::int64_t cx = std::int64_t{px} * 256 + 128, cy = std::int64_t{py} * 256 + 128;
    const std::int64_t area = (t.X[1] - t.X[0]) * (t.Y[2] - t.Y[0]) - (t.X[2] - t.X[0]) * (t.Y[1] - t.Y[0]);
    if (area == 0) return false;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        std::int64_t dx = t.X[j] - t.X[i], dy = t.Y[j] - t.Y[i];
        if (area < 0) {   // walk the edge the other way so that the inside is positive
            dx = -dx;
            dy = -dy;
        }
        // Edge function relative to the edge's start (for area < 0 the reversed edge starts
        // at vertex j).
        const std::int64_t sx = area < 0 ? t.X[j] : t.X[i], sy = area < 0 ? t.Y[j] : t.Y[i];
        const std::int64_t e = dx * (cy - sy) - dy * (cx - sx);
        if (e > 0) continue;
        if (e < 0) return false;
        // On the edge: top (horizontal, interior below: going +x) or left (going -y) edges own it.
        const bool top_left = dy < 0 || (dy == 0 && dx > 0);
        if (!top_left) return false;
    }
    return true;
}

// Draws with the built-in shaders through one ISA.
inline Status draw_flat(pr::Rasterizer& r, const pr::DrawCall& c, std::uint32_t rgba, Isa isa = Isa::scalar) {
    pr::FlatUniforms u;
    for (int k = 0; k < 4; ++k) u.rgba[k] = static_cast<float>((rgba >> (8 * k)) & 0xFFu) / 255.0f;
    return pr::draw_flat(r, c, u, isa);
}

inline std::vector<Isa> supported_isas() {
    std::vector<Isa> v;
    for (Isa i : {Isa::scalar, Isa::sse2, Isa::avx2, Isa::avx512, Isa::neon})
        if (isa_supported(i)) v.push_back(i);
    return v;
}

}  // namespace pixlit::test::raster

#endif

namespace pixlit::test::raster {

// Draws every triangle of m on its own (flat colour) into img and adds 1 to counts for each
// pixel it covered, so that counts ends up holding how many triangles covered each pixel.
// Rotates through the supported ISAs. Returns the number of draws that failed.
inline int accumulate_coverage(TestRasterizer& tr, const Mesh& m, const pr::RasterState& st, Image& img,
                               std::vector<std::int32_t>& counts) {
    const std::vector<Isa> isas = supported_isas();
    int failures = 0;
    std::vector<std::int32_t> fan(6 * pr::kMaxClipVertices);
    for (std::size_t t = 0; t < m.idx.size() / 3; ++t) {
        pr::DrawCall c = make_call(m, img.color(), nullptr, st);
        c.indices.indices = m.idx.data() + 3 * t;
        c.indices.count = 3;
        std::int32_t n = 0;
        if (tr.r.snapped_triangles(c, fan.data(), pr::kMaxClipVertices, &n) != Status::ok) ++failures;
        if (draw_flat(tr.r, c, 0xFFFFFFFFu, isas[t % isas.size()]) != Status::ok) ++failures;
        std::int64_t x0 = img.w, y0 = img.h, x1 = -1, y1 = -1;
        for (std::int32_t k = 0; k < 3 * n; ++k) {
            const std::int64_t X = fan[static_cast<std::size_t>(2 * k)] / 256, Y = fan[static_cast<std::size_t>(2 * k + 1)] / 256;
            x0 = std::min<std::int64_t>(x0, X - 1);
            x1 = std::max<std::int64_t>(x1, X + 1);
            y0 = std::min<std::int64_t>(y0, Y - 1);
            y1 = std::max<std::int64_t>(y1, Y + 1);
        }
        x0 = std::max<std::int64_t>(x0, 0);
        y0 = std::max<std::int64_t>(y0, 0);
        x1 = std::min<std::int64_t>(x1, img.w - 1);
        y1 = std::min<std::int64_t>(y1, img.h - 1);
        for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0; x <= x1; ++x) {
                std::uint32_t& p = img.at(static_cast<std::int32_t>(x), static_cast<std::int32_t>(y));
                if (p != 0u) {
                    ++counts[static_cast<std::size_t>(y * img.w + x)];
                    p = 0u;
                }
            }
    }
    // Anything left outside the boxes is a stray write.
    for (std::uint32_t p : img.rgba)
        if (p != 0u) ++failures;
    return failures;
}

}  // namespace pixlit::test::raster
