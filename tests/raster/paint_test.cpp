// The paint passes (traverse.inl: a shader with kUniformColor gets its colour stored during
// the depth pass, no pass 2) must give the bytes of the ordinary shade path. draw_flat takes
// the paint path on every ISA; the reference is a constant-colour shader without
// kUniformColor, compiled here with the scalar lanes, so it takes the two-pass path.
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

namespace paint_test_scalar {
namespace simd = ::pixlit::simd::scalar;
#include "pixlit/raster/traverse.inl"

// The colour FlatShader packs, written by shade() (the seam's ordinary form).
struct ShadedConstant {
    std::uint32_t packed = 0;
    static constexpr bool kWantsDerivatives = false;
    static constexpr ::pixlit::raster::ColorOutput kOutput = ::pixlit::raster::ColorOutput::rgba8;
    void shade(const ::pixlit::raster::FragmentBlock<simd::kLanes>& /*in*/,
               ::pixlit::raster::ColorBlock<simd::kLanes>& out) const {
        for (int i = 0; i < simd::kLanes; ++i) out.rgba8[i] = packed;
    }
};

::pixlit::Status draw_shaded(::pixlit::raster::Rasterizer& r, const ::pixlit::raster::DrawCall& c, std::uint32_t packed) {
    const ShadedConstant s{packed};
    return r.draw(c, tile_kernel(s));
}
}  // namespace paint_test_scalar

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

// Overlapping triangles of every size (the depth test decides many pixels), a few
// crossing the near plane, some larger than a tile.
Mesh paint_scene(std::uint64_t seed, int triangles) {
    Rng rng(seed);
    Mesh m;
    for (int t = 0; t < triangles; ++t) {
        const double cx = rng.uniform(-1.2, 1.2), cy = rng.uniform(-1.2, 1.2);
        const double size = t % 9 == 0 ? rng.uniform(0.3, 2.0) : rng.uniform(0.005, 0.15);
        std::uint32_t id[3];
        for (int i = 0; i < 3; ++i) {
            const double w = t % 13 == 0 ? rng.uniform(-0.5, 2.0) : rng.uniform(0.5, 3.0);
            id[i] = m.add(static_cast<float>((cx + rng.uniform(-size, size)) * w),
                          static_cast<float>((cy + rng.uniform(-size, size)) * w),
                          static_cast<float>(rng.uniform(-1.1, 1.1) * w), static_cast<float>(w));
        }
        m.tri(id[0], id[1], id[2]);
    }
    return m;
}

// FlatShader's packing of the uniform colour (shaders.inl).
std::uint32_t pack(const pr::FlatUniforms& u) {
    std::uint32_t p = 0;
    for (int c = 0; c < 4; ++c) {
        float x = u.rgba[c];
        x = x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
        p |= static_cast<std::uint32_t>(static_cast<std::int32_t>(x * 255.0f + 0.5f)) << (8 * c);
    }
    return p;
}

}  // namespace

TEST_CASE("raster: painting uniform-colour shaders gives the bytes of the shade path") {
#if defined(PIXLIT_TEST_EMULATED)
    // qemu-user: a third of the triangles (still four flushes of the 300-triangle arena);
    // every configuration, ISA and thread count is still compared.
    const Mesh m = paint_scene(2024, static_cast<int>(scaled_count(400, 120)));
#else
    const Mesh m = paint_scene(2024, static_cast<int>(scaled_count(1200, 120)));
#endif
    pr::FlatUniforms u;
    u.rgba[0] = 0.2f;
    u.rgba[1] = 0.45f;
    u.rgba[2] = 0.8f;
    u.rgba[3] = 0.6f;
    const std::uint32_t packed = pack(u);
    // Arenas for 300 triangles: the 1,200-triangle scene also paints across flushes.
    const std::size_t arena = pr::Rasterizer::arena_bytes_for(256, 128, 300, 0);
    TestRasterizer ref_r(arena), r(arena);
    const std::vector<Isa> isas = supported_isas();
    const PixelFormat formats[] = {PixelFormat::rgba8888, PixelFormat::bgra8888, PixelFormat::rgb565};
    const DepthFormat depths[] = {DepthFormat::d16, DepthFormat::d32, DepthFormat::f32};
    const pr::DepthFunc funcs[] = {pr::DepthFunc::less, pr::DepthFunc::lequal, pr::DepthFunc::greater,
                                   pr::DepthFunc::always, pr::DepthFunc::notequal};
    // Whole frame, a strip whose origin is not block aligned, and a viewport partly outside
    // the view (blocks that straddle the job rectangle take the per-lane path).
    struct Case {
        std::int32_t w, h, ox, oy;
        Rect vp;
    };
#if PIXLIT_BARE_METAL
    // Emulated Cortex-M (small heap): one small straddling case.
    const Case cases[] = {{77, 45, 13, 5, Rect{-7, 3, 96, 48}}};
#else
    const Case cases[] = {{141, 90, 13, 5, Rect{-7, 3, 160, 96}},
                          {203, 117, 0, 0, Rect{0, 0, 203, 117}},
                          {203, 37, 0, 45, Rect{0, 0, 203, 117}}};
#endif
    const int ncases = static_cast<int>(sizeof(cases) / sizeof(cases[0]));
    int compared = 0;
    for (int ki = 0; ki < ncases; ++ki)
        for (PixelFormat cf : formats)
            for (DepthFormat df : depths)
                for (pr::DepthFunc f : funcs)
                    for (int with_depth = 0; with_depth < 2; ++with_depth)
                        for (int write = 0; write < 2; ++write) {
                            if (!with_depth && (write || df != DepthFormat::d16 || f != pr::DepthFunc::less)) continue;
                            const Case& k = cases[ki];
                            pr::RasterState st;
                            st.viewport = k.vp;
                            st.depth_func = f;
                            st.depth_write = write != 0;
                            st.depth_near = 0.05f;
                            st.depth_far = 0.95f;
                            Frame ref(k.w, k.h, cf, df, k.ox, k.oy);
                            const pr::DrawCall rc = make_call(m, ref.cv, with_depth ? &ref.dv : nullptr, st);
                            ref_r.r.reset_stats();
                            REQUIRE(paint_test_scalar::draw_shaded(ref_r.r, rc, packed) == Status::ok);
                            // Something is drawn in every configuration (the comparison is
                            // not between two untouched buffers).
                            CHECK(ref.color.count_pixel_bytes_equal(0x5A) <
                                  static_cast<std::size_t>(k.w) * static_cast<std::size_t>(k.h) *
                                      static_cast<std::size_t>(bytes_per_pixel(cf)));
                            REQUIRE(ref.color.check_guards().ok());
                            for (Isa isa : isas)
                                for (int threads = 1; threads <= (PIXLIT_HAVE_THREADS ? 2 : 1); ++threads) {
                                    REQUIRE(r.r.set_threads(threads) == Status::ok);
                                    Frame out(k.w, k.h, cf, df, k.ox, k.oy);
                                    const pr::DrawCall c = make_call(m, out.cv, with_depth ? &out.dv : nullptr, st);
                                    r.r.reset_stats();
                                    REQUIRE(pr::draw_flat(r.r, c, u, isa) == Status::ok);
                                    INFO("isa " << isa_name(isa) << " threads " << threads << " format "
                                                << static_cast<int>(cf) << " depth " << static_cast<int>(df)
                                                << " func " << static_cast<int>(f) << " depth " << with_depth
                                                << " write " << write << " case " << k.w << "x" << k.h);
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
    CHECK(compared >= ncases * 3 * (3 * 5 * 2 + 1));
}
