// The small-box path of the traversal (traverse.inl, small_rows: triangles whose box spans at
// most 16 pixels per row inside the job rectangle) must give the bytes and statistics of the
// general path (depth_rows with range masks and trivial accept/reject). The general-path
// reference is the traversal compiled here with PIXLIT_RASTER_SMALL_BOXES 0 (scalar lanes);
// the library's kernels (every ISA, 1 and 2 threads) take the small path.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "guarded_buffer.h"
#include "pixlit/config.h"
#include "pixlit/platform/simd_scalar.h"
#include "pixlit/raster/raster.h"
#include "pixlit/raster/shaders.h"
#include "frame_compare.h"
#include "raster_test_util.h"
#include "rng.h"
#include "test_scale.h"

#define PIXLIT_RASTER_SMALL_BOXES 0
namespace small_box_test_general {
namespace simd = ::pixlit::simd::scalar;
#include "pixlit/raster/traverse.inl"
#include "pixlit/raster/shaders.inl"

// As the library's draw_flat shader (raster/src/shaders_body.inl): painted during pass 1.
struct PaintShader : FlatShader {
    using FlatShader::FlatShader;
    static constexpr bool kUniformColor = true;
    std::uint32_t uniform_rgba8() const { return packed; }
};

::pixlit::Status draw_flat(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& c,
                           const ::pixlit::raster::FlatUniforms& u) {
    const PaintShader s(u);
    return r.draw(c, tile_kernel(s));
}
::pixlit::Status draw_varying(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& c,
                              const ::pixlit::raster::VaryingColorUniforms& u) {
    const VaryingColorShader s{&u};
    return r.draw(c, tile_kernel(s));
}
}  // namespace small_box_test_general

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

pr::FlatUniforms opaque_flat(float r, float g, float b) {
    pr::FlatUniforms u;
    u.rgba[0] = r;
    u.rgba[1] = g;
    u.rgba[2] = b;
    u.rgba[3] = 1.0f;
    return u;
}

// Small overlapping triangles (0.3 to 14 pixels across, many on tile and block borders),
// perspective w, 4 varyings; a few large ones so that both paths run in one draw.
Mesh small_scene(std::uint64_t seed, int triangles, const Rect& vp) {
    Rng rng(seed);
    Mesh m;
    m.nvar = 4;
    for (int t = 0; t < triangles; ++t) {
        double cx = rng.uniform(vp.x - 4.0, vp.x + vp.width + 4.0), cy = rng.uniform(vp.y - 4.0, vp.y + vp.height + 4.0);
        if (t % 3 == 0) cx = 64.0 * static_cast<double>(static_cast<int>(cx / 64.0)) + rng.uniform(-3.0, 3.0);
        if (t % 5 == 0) cy = 64.0 * static_cast<double>(static_cast<int>(cy / 64.0)) + rng.uniform(-3.0, 3.0);
        const double size = t % 17 == 0 ? rng.uniform(20.0, 90.0) : rng.uniform(0.3, 14.0);
        std::uint32_t id[3];
        for (int i = 0; i < 3; ++i) {
            const double w = rng.uniform(0.5, 3.0);
            const float v[4] = {static_cast<float>(rng.uniform(0.0, 1.0)), static_cast<float>(rng.uniform(0.0, 1.0)),
                                static_cast<float>(rng.uniform(0.0, 1.0)), static_cast<float>(rng.uniform(0.0, 1.0))};
            id[i] = m.add(ndc_x(cx + rng.uniform(-size, size), vp) * static_cast<float>(w),
                          ndc_y(cy + rng.uniform(-size, size), vp) * static_cast<float>(w),
                          static_cast<float>(rng.uniform(-0.9, 0.9) * w), static_cast<float>(w), v);
        }
        m.tri(id[0], id[1], id[2]);
    }
    return m;
}

}  // namespace

TEST_CASE("raster: the small-box path gives the bytes and statistics of the general path") {
    struct Case {
        std::int32_t w, h, ox, oy;
        Rect vp;
        bool same_stride;   // Frame's: equal colour and depth row strides where possible
    };
    // A whole frame, a strip whose origin is not block aligned (blocks straddling the job
    // rectangle take the general path), a viewport partly outside the view; the strip again
    // with colour and depth rows of one stride.
    const Case cases[] = {{200, 136, 0, 0, Rect{0, 0, 200, 136}, false},
                          {141, 70, 13, 5, Rect{-7, 3, 160, 96}, false},
                          {141, 70, 13, 5, Rect{-7, 3, 160, 96}, true}};
    const pr::FlatUniforms fu = opaque_flat(0.9f, 0.3f, 0.55f);
    pr::VaryingColorUniforms vu;
    const std::vector<Isa> isas = supported_isas();
    const PixelFormat formats[] = {PixelFormat::rgba8888, PixelFormat::rgb565};
    const DepthFormat depths[] = {DepthFormat::d16, DepthFormat::d32, DepthFormat::f32};
    const pr::DepthFunc funcs[] = {pr::DepthFunc::less, pr::DepthFunc::lequal, pr::DepthFunc::greater,
                                   pr::DepthFunc::notequal};
    const std::size_t arena = pr::Rasterizer::arena_bytes_for(256, 160, 400, 4);
    TestRasterizer ref_r(arena), r(arena);
    int compared = 0;
    std::uint64_t shaded = 0;
#if defined(PIXLIT_TEST_EMULATED)
    // qemu-user: a third of the triangles (still several flushes of the 400-triangle arena);
    // every configuration, ISA and thread count is still compared.
    const int triangles = static_cast<int>(scaled_count(500, 150));
#else
    const int triangles = static_cast<int>(scaled_count(1500, 150));
#endif
    for (const Case& k : cases) {
        const Mesh m = small_scene(77 + static_cast<std::uint64_t>(k.w), triangles, k.vp);
        for (PixelFormat cf : formats)
            for (DepthFormat df : depths)
                for (pr::DepthFunc f : funcs)
                    for (int write = 0; write < 2; ++write)
                        for (int shader = 0; shader < 2; ++shader) {
                            pr::RasterState st;
                            st.viewport = k.vp;
                            st.depth_func = f;
                            st.depth_write = write != 0;
                            Frame ref(k.w, k.h, cf, df, k.ox, k.oy, k.same_stride);
                            const pr::DrawCall rc = make_call(m, ref.cv, &ref.dv, st);
                            ref_r.r.reset_stats();
                            REQUIRE((shader == 0 ? small_box_test_general::draw_flat(ref_r.r, rc, fu)
                                                 : small_box_test_general::draw_varying(ref_r.r, rc, vu)) == Status::ok);
                            shaded += ref_r.r.stats().pixels_shaded;
                            for (Isa isa : isas)
                                for (int threads = 1; threads <= (PIXLIT_HAVE_THREADS ? 2 : 1); ++threads) {
                                    REQUIRE(r.r.set_threads(threads) == Status::ok);
                                    Frame out(k.w, k.h, cf, df, k.ox, k.oy, k.same_stride);
                                    const pr::DrawCall c = make_call(m, out.cv, &out.dv, st);
                                    r.r.reset_stats();
                                    REQUIRE((shader == 0 ? pr::draw_flat(r.r, c, fu, isa)
                                                         : pr::draw_varying_color(r.r, c, vu, isa)) == Status::ok);
                                    INFO("isa " << isa_name(isa) << " threads " << threads << " format "
                                                << static_cast<int>(cf) << " depth " << static_cast<int>(df) << " func "
                                                << static_cast<int>(f) << " write " << write << " shader " << shader
                                                << " case " << k.w << "x" << k.h << " same stride " << k.same_stride);
                                    CHECK(same_bytes(out.color, ref.color));
                                    CHECK(same_bytes(out.depth, ref.depth));
                                    CHECK(out.color.check_guards().ok());
                                    CHECK(out.depth.check_guards().ok());
                                    CHECK(r.r.stats().pixels_shaded == ref_r.r.stats().pixels_shaded);
                                    CHECK(r.r.stats().pixels_depth_failed == ref_r.r.stats().pixels_depth_failed);
                                    ++compared;
                                }
                            (void)r.r.set_threads(1);
                        }
    }
    CHECK(compared >= 3 * 2 * 3 * 4 * 2 * 2);
    CHECK(shaded > 0);   // something was drawn
}

// A tile with more small boxes in one flush than the lane counters may add up between two
// reductions (traverse.inl's kLaneCountBoxes): the vector kernels split the tile's entries
// into calls of at most that many there, the scalar lanes reduce within the call. Bytes and
// statistics must be those of the general path drawing the same triangles in flushes of 4096.
// Not on bare metal: the one flush needs an arena of about 70 MB (the MPS2 boards have 16 MB),
// and those builds have only the scalar lanes, which test the bound at every box.
#if !PIXLIT_BARE_METAL
TEST_CASE("raster: a tile with more than kLaneCountBoxes small triangles in one flush") {
    constexpr std::int32_t kBound = small_box_test_general::raster_traverse::kLaneCountBoxes;
    static_assert(kBound == (1 << 20), "the traversal's reduction bound is what this test crosses");
    const int triangles = kBound + 1000;
    const Rect vp{0, 0, 16, 16};   // one tile: every triangle's box is in it
    // Triangles index a 17 x 17 grid of pixel corners with random z (so that the depth test
    // both passes and fails), at most 3 pixels across: every box takes the small path.
    Rng rng(2026);
    Mesh m;
    for (int y = 0; y <= 16; ++y)
        for (int x = 0; x <= 16; ++x)
            m.add(ndc_x(x, vp), ndc_y(y, vp), static_cast<float>(rng.uniform(-0.9, 0.9)), 1.0f);
    for (int t = 0; t < triangles; ++t) {
        const int x = static_cast<int>(rng.uniform(0.0, 14.0)), y = static_cast<int>(rng.uniform(0.0, 14.0));
        const std::uint32_t a = static_cast<std::uint32_t>(y * 17 + x);
        const std::uint32_t b = a + 1 + static_cast<std::uint32_t>(rng.uniform(0.0, 2.0));
        const std::uint32_t c = a + 17 * (1 + static_cast<std::uint32_t>(rng.uniform(0.0, 2.0)));
        if ((t & 1) != 0) m.tri(a, b, c); else m.tri(a, c, b);
    }
    const pr::FlatUniforms fu = opaque_flat(0.2f, 0.7f, 0.4f);
    pr::RasterState st;
    st.viewport = vp;
    st.depth_func = pr::DepthFunc::lequal;
    st.depth_write = true;
    TestRasterizer ref_r(pr::Rasterizer::arena_bytes_for(16, 16, 4096, 0));
    TestRasterizer big(pr::Rasterizer::arena_bytes_for(16, 16, triangles, 0));
    Frame ref(16, 16, PixelFormat::rgba8888, DepthFormat::d32, 0, 0);
    REQUIRE(small_box_test_general::draw_flat(ref_r.r, make_call(m, ref.cv, &ref.dv, st), fu) == Status::ok);
    CHECK(ref_r.r.stats().flushes > 1);
    CHECK(ref_r.r.stats().pixels_depth_failed > 0);
    for (Isa isa : supported_isas()) {
        Frame out(16, 16, PixelFormat::rgba8888, DepthFormat::d32, 0, 0);
        big.r.reset_stats();
        REQUIRE(pr::draw_flat(big.r, make_call(m, out.cv, &out.dv, st), fu, isa) == Status::ok);
        INFO("isa " << isa_name(isa));
        REQUIRE(big.r.stats().flushes == 1);   // one flush: the tile holds every triangle
        CHECK(big.r.stats().triangles_setup > static_cast<std::uint64_t>(kBound));
        CHECK(big.r.stats().triangles_setup == ref_r.r.stats().triangles_setup);
        CHECK(same_bytes(out.color, ref.color));
        CHECK(same_bytes(out.depth, ref.depth));
        CHECK(out.color.check_guards().ok());
        CHECK(out.depth.check_guards().ok());
        CHECK(big.r.stats().pixels_shaded == ref_r.r.stats().pixels_shaded);
        CHECK(big.r.stats().pixels_depth_failed == ref_r.r.stats().pixels_depth_failed);
    }
}
#endif
