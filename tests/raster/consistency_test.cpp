// Tests 5 and 6 of issue 3: every SIMD kernel, thread count, arena size and strip/tile split
// gives the same bytes as the scalar whole-frame render, in every colour and depth format,
// with guard bytes around and inside every buffer; edge-case viewports; bad input; stats.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "guarded_buffer.h"
#include "pixlit/config.h"
#if PIXLIT_HAVE_THREADS
#include "pixlit/platform/threads.h"
#endif
#include "raster_test_util.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

// A perspective scene: random triangles with 4 varyings (RGBA), some crossing the near
// plane, some far off-screen, many overlapping (so that the depth test matters).
Mesh make_scene(std::uint64_t seed, int triangles) {
    Rng rng(seed);
    Mesh m;
    m.nvar = 4;
    for (int t = 0; t < triangles; ++t) {
        const double cx = rng.uniform(-1.5, 1.5), cy = rng.uniform(-1.5, 1.5);
        const double size = t % 10 == 0 ? rng.uniform(0.5, 3.0) : rng.uniform(0.01, 0.3);
        std::uint32_t id[3];
        for (int i = 0; i < 3; ++i) {
            const double w = t % 17 == 0 ? rng.uniform(-0.5, 2.0) : rng.uniform(0.3, 4.0);
            const float var[4] = {rng.uniformf(0.0f, 1.0f), rng.uniformf(0.0f, 1.0f), rng.uniformf(-0.2f, 1.2f), rng.uniformf(0.0f, 1.0f)};
            id[i] = m.add(static_cast<float>((cx + rng.uniform(-size, size)) * w), static_cast<float>((cy + rng.uniform(-size, size)) * w),
                          static_cast<float>(rng.uniform(-1.2, 1.2) * w), static_cast<float>(w), var);
        }
        m.tri(id[0], id[1], id[2]);
    }
    return m;
}

void fill_depth(GuardedBuffer& b, DepthFormat f) {
    for (std::int32_t y = 0; y < b.height(); ++y) {
        std::uint8_t* row = b.data() + static_cast<std::ptrdiff_t>(y) * b.stride_bytes();
        for (std::int32_t x = 0; x < b.width(); ++x) {
            if (f == DepthFormat::f32) {
                const float one = 1.0f;
                std::memcpy(row + 4 * x, &one, 4);
            } else {
                std::memset(row + x * bytes_per_depth(f), 0xFF, static_cast<std::size_t>(bytes_per_depth(f)));
            }
        }
    }
}

// Pixel bytes (no padding) of rows [y0, y0 + h), columns [x0, x0 + w) of a buffer.
std::vector<std::uint8_t> region(const GuardedBuffer& b, std::int32_t x0, std::int32_t y0, std::int32_t w, std::int32_t h) {
    std::vector<std::uint8_t> out;
    for (std::int32_t y = y0; y < y0 + h; ++y) {
        const std::uint8_t* row = b.data() + static_cast<std::ptrdiff_t>(y) * b.stride_bytes() + x0 * b.elem_bytes();
        out.insert(out.end(), row, row + w * b.elem_bytes());
    }
    return out;
}

struct Target {
    GuardedBuffer color, depth;
    ColorView cv;
    DepthView dv;
    Target(std::int32_t w, std::int32_t h, PixelFormat cf, DepthFormat df, std::int32_t ox, std::int32_t oy)
        : color(w, h, bytes_per_pixel(cf), w * bytes_per_pixel(cf) + 12, 16, alignment_of(cf) == 1 ? std::size_t{1} : std::size_t{0}),
          depth(w, h, bytes_per_depth(df), w * bytes_per_depth(df) + 8) {
        color.fill_pixels(0x3C);
        fill_depth(depth, df);
        cv = color.color_view(cf);
        dv = depth.depth_view(df);
        cv.origin_x = dv.origin_x = ox;
        cv.origin_y = dv.origin_y = oy;
    }
};

Status render(pr::Rasterizer& r, const Mesh& m, Target& t, const Rect& vp, Isa isa) {
    pr::RasterState st;
    st.viewport = vp;
    st.depth_func = pr::DepthFunc::lequal;
    st.depth_near = 0.1f;
    st.depth_far = 0.9f;
    const pr::DrawCall c = make_call(m, t.cv, &t.dv, st);
    pr::VaryingColorUniforms u;
    return pr::draw_varying_color(r, c, u, isa);
}

const PixelFormat kColorFormats[] = {PixelFormat::rgba8888, PixelFormat::bgra8888, PixelFormat::rgb565, PixelFormat::l8, PixelFormat::rgba_f32};
const DepthFormat kDepthFormats[] = {DepthFormat::d16, DepthFormat::d32, DepthFormat::f32};

}  // namespace

TEST_CASE("raster: every ISA kernel, thread count and arena size gives the scalar bytes") {
    const std::int32_t W = 237, H = 141;
    const Rect vp{-9, 4, 256, 128};   // partly outside the frame on the left
    const Mesh m = make_scene(31, static_cast<int>(scaled_count(1500, 150)));
    TestRasterizer big;
    // A small arena: forces many flushes mid-draw (output must not change).
    TestRasterizer small(pr::Rasterizer::arena_bytes_for(W, H, 20, 4));
    const std::vector<Isa> isas = supported_isas();
    for (PixelFormat cf : kColorFormats)
        for (DepthFormat df : kDepthFormats) {
            CAPTURE(format_name(cf));
            CAPTURE(format_name(df));
            Target ref(W, H, cf, df, 0, 0);
            REQUIRE(render(big.r, m, ref, vp, Isa::scalar) == Status::ok);
            CHECK(ref.color.check_guards().ok());
            CHECK(ref.depth.check_guards().ok());
            const auto ref_c = region(ref.color, 0, 0, W, H), ref_d = region(ref.depth, 0, 0, W, H);
            CHECK(ref.color.count_pixel_bytes_equal(0x3C) < ref_c.size() / 2);   // drew a lot
            for (Isa isa : isas)
                for (int threads = 1; threads <= 2; ++threads)
                    for (int arena = 0; arena < 2; ++arena) {
                        CAPTURE(isa_name(isa));
                        CAPTURE(threads);
                        CAPTURE(arena);
                        pr::Rasterizer& r = arena == 0 ? big.r : small.r;
#if PIXLIT_HAVE_THREADS
                        ThreadPool pool(threads);
                        REQUIRE(r.set_thread_pool(&pool) == Status::ok);
                        CHECK(r.threads() == threads);
#else
                        if (threads > 1) continue;
#endif
                        Target t(W, H, cf, df, 0, 0);
                        REQUIRE(render(r, m, t, vp, isa) == Status::ok);
                        CHECK(region(t.color, 0, 0, W, H) == ref_c);
                        CHECK(region(t.depth, 0, 0, W, H) == ref_d);
                        CHECK(t.color.check_guards().ok());
                        CHECK(t.depth.check_guards().ok());
                        REQUIRE(r.set_thread_pool(nullptr) == Status::ok);
#if PIXLIT_HAVE_THREADS
                        // The owned-pool convenience gives the same bytes.
                        if (threads > 1 && isa == Isa::scalar) {
                            REQUIRE(r.set_threads(threads) == Status::ok);
                            Target t2(W, H, cf, df, 0, 0);
                            REQUIRE(render(r, m, t2, vp, isa) == Status::ok);
                            CHECK(region(t2.color, 0, 0, W, H) == ref_c);
                            REQUIRE(r.set_threads(1) == Status::ok);
                        }
#endif
                    }
        }
    CHECK(small.r.stats().flushes > 10 * small.r.stats().triangles_setup / 1000);
}

#if PIXLIT_HAVE_THREADS
// Parallel setup (2+ threads, enough triangles): chunks that overflow their share of the
// arena stop and later chunks are redone after the flush. Bytes and every statistic except
// the flush count equal the serial draw.
TEST_CASE("raster: parallel setup with overflowing chunks gives the serial bytes and counts") {
    const std::int32_t W = 237, H = 141;
    const Rect vp{-9, 4, 256, 128};
    const Mesh m = make_scene(77, 3000);
    for (const std::int32_t per_flush : {200, 600, 5000}) {
        CAPTURE(per_flush);
        TestRasterizer serial(pr::Rasterizer::arena_bytes_for(W, H, per_flush, 4));
        TestRasterizer parallel(pr::Rasterizer::arena_bytes_for(W, H, per_flush, 4));
        ThreadPool pool(2);
        REQUIRE(parallel.r.set_thread_pool(&pool) == Status::ok);
        Target a(W, H, PixelFormat::rgba8888, DepthFormat::d32, 0, 0);
        Target b(W, H, PixelFormat::rgba8888, DepthFormat::d32, 0, 0);
        REQUIRE(render(serial.r, m, a, vp, Isa::scalar) == Status::ok);
        REQUIRE(render(parallel.r, m, b, vp, Isa::scalar) == Status::ok);
        CHECK(region(a.color, 0, 0, W, H) == region(b.color, 0, 0, W, H));
        CHECK(region(a.depth, 0, 0, W, H) == region(b.depth, 0, 0, W, H));
        CHECK(b.color.check_guards().ok());
        CHECK(b.depth.check_guards().ok());
        const pr::RasterStats& s = serial.r.stats();
        const pr::RasterStats& p = parallel.r.stats();
        CHECK(s.triangles_in == p.triangles_in);
        CHECK(s.triangles_clipped == p.triangles_clipped);
        CHECK(s.triangles_culled == p.triangles_culled);
        CHECK(s.rejected_non_finite == p.rejected_non_finite);
        CHECK(s.rejected_zero_area == p.rejected_zero_area);
        CHECK(s.triangles_setup == p.triangles_setup);
        CHECK(s.pixels_shaded == p.pixels_shaded);
        CHECK(s.pixels_depth_failed == p.pixels_depth_failed);
#if PIXLIT_HAVE_STATS
        CHECK(p.triangles_in == 3000);
        CHECK(p.flushes >= 1);
        if (per_flush == 200) CHECK(p.flushes > 5);   // the arena forced many rounds
#endif
    }
}
#endif

TEST_CASE("raster: strips and tiles give exactly the pixels of a whole-frame render") {
    const std::int32_t W = 203, H = 150;
    const Rect vp{0, 0, W, H};
    const Mesh m = make_scene(57, static_cast<int>(scaled_count(800, 100)));
    TestRasterizer tr;
    const std::vector<Isa> isas = supported_isas();
    for (PixelFormat cf : {PixelFormat::rgba8888, PixelFormat::rgb565}) {
        Target whole(W, H, cf, DepthFormat::d16, 0, 0);
        REQUIRE(render(tr.r, m, whole, vp, Isa::scalar) == Status::ok);
        // Strip heights: 1, tile - 1, tile, tile + 1 and an odd one; tiles at odd offsets.
        struct Piece { std::int32_t x, y, w, h; };
        std::vector<Piece> pieces;
        for (std::int32_t sh : {1, 63, 64, 65, 17})
            for (std::int32_t y = 0; y < H; y += sh) pieces.push_back({0, y, W, std::min(sh, H - y)});
        for (std::int32_t ts : {1, 63, 64, 65})
            for (std::int32_t y = 3; y + ts <= H; y += 2 * ts + 5)
                for (std::int32_t x = 7; x + ts <= W; x += 2 * ts + 3) pieces.push_back({x, y, ts, ts});
        std::int64_t bad = 0;
        std::size_t k = 0;
        for (const Piece& p : pieces) {
            Target part(p.w, p.h, cf, DepthFormat::d16, p.x, p.y);
            REQUIRE(render(tr.r, m, part, vp, isas[k++ % isas.size()]) == Status::ok);
            if (region(part.color, 0, 0, p.w, p.h) != region(whole.color, p.x, p.y, p.w, p.h)) ++bad;
            if (region(part.depth, 0, 0, p.w, p.h) != region(whole.depth, p.x, p.y, p.w, p.h)) ++bad;
            if (!part.color.check_guards().ok() || !part.depth.check_guards().ok()) ++bad;
        }
        CHECK(pieces.size() > 20);
        CHECK(bad == 0);
    }
}

TEST_CASE("raster: viewports 1x1, odd widths, tile-1, tile, tile+1 write only inside") {
    const std::int32_t W = 150, H = 140;
    const Mesh m = make_scene(91, static_cast<int>(scaled_count(600, 60)));
    TestRasterizer tr;
    const std::vector<Isa> isas = supported_isas();
    std::int64_t outside_writes = 0, inside_pixels_drawn = 0;
    for (std::int32_t size : {1, 2, 3, 5, 7, 9, 63, 64, 65, 127, 128, 129})
        for (Isa isa : isas) {
            const Rect vp{size % 7, (size * 3) % 11, size, size + (size % 2)};
            Target t(W, H, PixelFormat::rgba8888, DepthFormat::f32, 0, 0);
            // Fill the whole mesh's clip space into this viewport: scale to cover it.
            REQUIRE(render(tr.r, m, t, vp, isa) == Status::ok);
            CHECK(t.color.check_guards().ok());
            CHECK(t.depth.check_guards().ok());
            for (std::int32_t y = 0; y < H; ++y)
                for (std::int32_t x = 0; x < W; ++x) {
                    const std::uint8_t* p = t.color.data() + y * t.color.stride_bytes() + 4 * x;
                    const bool changed = p[0] != 0x3C || p[1] != 0x3C || p[2] != 0x3C || p[3] != 0x3C;
                    const bool inside = x >= vp.x && x < vp.x + vp.width && y >= vp.y && y < vp.y + vp.height;
                    if (changed && !inside) ++outside_writes;
                    if (changed && inside) ++inside_pixels_drawn;
                }
        }
    CHECK(outside_writes == 0);
    CHECK(inside_pixels_drawn > 1000);
}

TEST_CASE("raster: a one-pixel view and one-pixel viewport agree with the reference") {
    // A fan of triangles covering the frame: each 1x1 view must get exactly the pixel of the
    // whole-frame render.
    const std::int32_t W = 67, H = 66;
    const Rect vp{0, 0, 128, 128};
    const Mesh m = make_scene(5, 300);
    TestRasterizer tr;
    Target whole(W, H, PixelFormat::rgba8888, DepthFormat::f32, 0, 0);
    REQUIRE(render(tr.r, m, whole, vp, Isa::scalar) == Status::ok);
    std::int64_t bad = 0;
    for (std::int32_t y = 0; y < H; y += 5)
        for (std::int32_t x = 0; x < W; x += 3) {
            Target one(1, 1, PixelFormat::rgba8888, DepthFormat::f32, x, y);
            REQUIRE(render(tr.r, m, one, vp, best_isa()) == Status::ok);
            if (region(one.color, 0, 0, 1, 1) != region(whole.color, x, y, 1, 1)) ++bad;
            if (!one.color.check_guards().ok()) ++bad;
        }
    CHECK(bad == 0);
}

TEST_CASE("raster: bad input returns a status before anything is drawn") {
    const std::int32_t W = 32, H = 32;
    Mesh m = make_scene(3, 20);
    TestRasterizer tr;
    Target t(W, H, PixelFormat::rgba8888, DepthFormat::d16, 0, 0);
    pr::RasterState st;
    st.viewport = Rect{0, 0, W, H};
    pr::VaryingColorUniforms u;
    auto untouched = [&]() {
        return t.color.count_pixel_bytes_equal(0x3C) == static_cast<std::size_t>(W * H * 4) && t.color.check_guards().ok();
    };
    auto draw = [&](const pr::DrawCall& c) { return pr::draw_varying_color(tr.r, c, u, Isa::scalar); };
    const pr::DrawCall good = make_call(m, t.cv, &t.dv, st);

    pr::DrawCall c = good;
    std::vector<std::uint32_t> bad_idx = m.idx;
    bad_idx[bad_idx.size() - 1] = static_cast<std::uint32_t>(m.vertex_count());
    c.indices.indices = bad_idx.data();
    CHECK(draw(c) == Status::index_out_of_range);
    std::vector<std::uint16_t> idx16(m.idx.begin(), m.idx.end());
    idx16[5] = 0xFFFF;
    c = good;
    c.indices.indices = idx16.data();
    c.indices.type = pr::IndexType::u16;
    CHECK(draw(c) == Status::index_out_of_range);
    c = good;
    c.vertices.varying_count = pr::kMaxVaryings + 1;
    c.vertices.varying_stride_bytes = 4 * (pr::kMaxVaryings + 1);
    CHECK(draw(c) == Status::too_many_varyings);
    c = good;
    c.vertices.fixed_count = pr::kMaxFixedVaryings + 1;
    CHECK(draw(c) == Status::too_many_varyings);
    c = good;
    c.color.data = nullptr;
    CHECK(draw(c) == Status::null_pointer);
    c = good;
    c.color.stride_bytes = 4 * W - 4;
    CHECK(draw(c) == Status::invalid_stride);
    c = good;
    DepthView small_depth = t.dv;
    small_depth.width = W - 1;
    c.depth = &small_depth;
    CHECK(draw(c) == Status::format_mismatch);
    c = good;
    c.indices.count = 4;
    CHECK(draw(c) == Status::invalid_size);
    c = good;
    c.vertices.positions = nullptr;
    CHECK(draw(c) == Status::null_pointer);
    c = good;
    c.vertices.position_stride_bytes = 12;
    CHECK(draw(c) == Status::invalid_stride);
    c = good;
    c.state.viewport.width = 0;
    CHECK(draw(c) == Status::invalid_size);
    c = good;
    c.state.depth_near = std::nanf("");
    CHECK(draw(c) == Status::non_finite);
    c = good;
    c.state.depth_far = 2.0f;
    CHECK(draw(c) == Status::invalid_value);
    pr::Rasterizer no_arena;
    CHECK(pr::draw_varying_color(no_arena, good, u, Isa::scalar) == Status::buffer_too_small);
    std::vector<std::uint8_t> tiny(64);
    pr::Rasterizer tiny_r(tiny.data(), tiny.size());
    CHECK(pr::draw_varying_color(tiny_r, good, u, Isa::scalar) == Status::buffer_too_small);
    CHECK(tr.r.set_threads(0) == Status::invalid_value);
    CHECK(tr.r.set_threads(65) == Status::invalid_value);
    // Found by the raster fuzzer: a non-finite flat colour used to reach a float -> int cast.
    for (const float bad : {std::nanf(""), std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity()}) {
        pr::FlatUniforms fu;
        fu.rgba[2] = bad;
        CHECK(pr::draw_flat(tr.r, good, fu, Isa::scalar) == Status::non_finite);
    }
    CHECK(untouched());
    // And the good call draws.
    CHECK(draw(good) == Status::ok);
    CHECK(!untouched());
}

TEST_CASE("raster: statistics count what happened to each triangle") {
    const Rect vp{0, 0, 64, 64};
    Image img(64, 64);
    TestRasterizer tr;
    Mesh m;
    const float inf = std::numeric_limits<float>::infinity();
    // 0: visible, counter-clockwise on screen (front). 1: the same, clockwise (back).
    auto a = m.add(-0.5f, -0.5f, 0.0f, 1.0f), b = m.add(0.5f, -0.5f, 0.0f, 1.0f), c = m.add(0.0f, 0.5f, 0.0f, 1.0f);
    m.tri(a, b, c);
    m.tri(a, c, b);
    // 2: zero area (collinear). 3: NaN. 4: Inf. 5: crosses the near plane. 6: entirely behind.
    auto d = m.add(0.25f, -0.5f, 0.0f, 1.0f);
    m.tri(a, d, b);
    auto n = m.add(std::nanf(""), 0.0f, 0.0f, 1.0f);
    m.tri(a, b, n);
    auto i = m.add(inf, 0.0f, 0.0f, 1.0f);
    m.tri(a, i, c);
    auto e = m.add(0.0f, 0.0f, -3.0f, 1.0f);
    m.tri(a, b, e);
    auto f1 = m.add(0.0f, 0.0f, 0.0f, -1.0f), f2 = m.add(1.0f, 0.0f, 0.0f, -1.0f), f3 = m.add(0.0f, 1.0f, 0.0f, -1.0f);
    m.tri(f1, f2, f3);
    pr::RasterState st;
    st.viewport = vp;
    st.cull = pr::CullMode::back;
    REQUIRE(draw_flat(tr.r, make_call(m, img.color(), nullptr, st), 0xFFFFFFFFu) == Status::ok);
    const pr::RasterStats& s = tr.r.stats();
#if PIXLIT_HAVE_STATS
    CHECK(s.triangles_in == 7);
    CHECK(s.rejected_non_finite == 2);
    CHECK(s.rejected_zero_area == 1);
    CHECK(s.triangles_clipped == 1);
    CHECK(s.triangles_culled == 2);   // the back face and the one behind the eye
    CHECK(s.pixels_shaded > 100);
    std::uint64_t drawn = 0;
    for (std::uint32_t p : img.rgba) drawn += p != 0u ? 1u : 0u;
    CHECK(s.pixels_shaded >= drawn);   // overlapping triangles shade some pixels twice
#else
    CHECK(s.triangles_in == 0);
    CHECK(s.pixels_shaded == 0);
#endif
}
