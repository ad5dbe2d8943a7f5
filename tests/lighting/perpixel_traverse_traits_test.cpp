// The optional shader facts of traverse.inl that the per-pixel kernels declare
// (kVaryingCount, kFixedCount, kReadsDepthW): pass 2 then unrolls its per-varying loop and
// keeps the FragmentBlock and ColorBlock per block. It must deliver the same varyings and
// derivatives, hence the same bytes, as the general path, and a draw whose counts differ
// from the declared ones must draw nothing (and touch nothing).
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "pixlit/platform/simd_scalar.h"
#include "pixlit/raster/raster.h"
#include "rng.h"
#include "test_scale.h"

namespace traits_test_scalar {
namespace simd = ::pixlit::simd::scalar;
#include "pixlit/raster/traverse.inl"

namespace pr = ::pixlit::raster;
inline constexpr int kVar = 7;

// r, g, b of lane i: every varying weighted by its slot (v(k) is varying k at lane i).
template <class V>
void mix_rgb(V v, int i, pr::ColorBlock<simd::kLanes>& out) {
    float c[3] = {0.0f, 0.0f, 0.0f};
    for (int k = 0; k < kVar; ++k) c[k % 3] += v(k) * static_cast<float>(k + 1);
    out.r[i] = c[0];
    out.g[i] = c[1];
    out.b[i] = c[2];
}

// Every varying and the uv derivatives reach the colour (float output into rgba_f32, so a
// difference in any bit of any input shows).
struct Plain {
    static constexpr bool kWantsDerivatives = true;
    static constexpr std::int32_t kDerivativeVaryings = 2;
    static constexpr pr::ColorOutput kOutput = pr::ColorOutput::float_rgba;
    void shade(const pr::FragmentBlock<simd::kLanes>& in, pr::ColorBlock<simd::kLanes>& out) const {
        for (int i = 0; i < simd::kLanes; ++i) {
            mix_rgb([&](int k) { return in.v[k][i]; }, i, out);
            out.a[i] = (in.dvdx[0][i] + 2.0f * in.dvdy[0][i]) + (3.0f * in.dvdx[1][i] + 4.0f * in.dvdy[1][i]);
        }
    }
};
// The varying count only: constant trip count, the shared FragmentBlock.
struct CountOnly : Plain {
    static constexpr std::int32_t kVaryingCount = kVar;
};
// Every fact: blocks local to pass 2's loop.
struct Local : Plain {
    static constexpr std::int32_t kVaryingCount = kVar;
    static constexpr std::int32_t kFixedCount = 0;
    static constexpr bool kReadsDepthW = false;
};
// Every fact plus kLazyVaryings, with derivatives: varyings and the uv derivatives read
// through LazyBlock::v, dvdx and dvdy (the colour of Plain, lane by lane).
struct LazyDeriv : Local {
    static constexpr bool kLazyVaryings = true;
    using Local::shade;
    void shade(const raster_traverse::LazyBlock& in, pr::ColorBlock<simd::kLanes>& out) const {
        alignas(16) float lane[kVar][simd::kLanes];
        alignas(16) float d[4][simd::kLanes];
        for (int k = 0; k < kVar; ++k) simd::store(lane[k], in.v(k));
        simd::store(d[0], in.dvdx(0));
        simd::store(d[1], in.dvdy(0));
        simd::store(d[2], in.dvdx(1));
        simd::store(d[3], in.dvdy(1));
        for (int i = 0; i < simd::kLanes; ++i) {
            mix_rgb([&](int k) { return lane[k][i]; }, i, out);
            out.a[i] = (d[0][i] + 2.0f * d[1][i]) + (3.0f * d[2][i] + 4.0f * d[3][i]);
        }
    }
};
// No derivatives, and every fact plus kLazyVaryings: varyings read through LazyBlock::v.
struct PlainNoDeriv {
    static constexpr bool kWantsDerivatives = false;
    static constexpr pr::ColorOutput kOutput = pr::ColorOutput::float_rgba;
    template <class B, class V>
    static void colour(const B& in, V v, pr::ColorBlock<simd::kLanes>& out) {
        alignas(16) float lane[kVar][simd::kLanes];
        for (int k = 0; k < kVar; ++k) simd::store(lane[k], v(k));
        for (int i = 0; i < simd::kLanes; ++i) {
            mix_rgb([&](int k) { return lane[k][i]; }, i, out);
            out.a[i] = ((in.mask >> i) & 1u) != 0 ? 1.0f : 0.0f;
        }
    }
    void shade(const pr::FragmentBlock<simd::kLanes>& in, pr::ColorBlock<simd::kLanes>& out) const {
        colour(in, [&](int k) { return simd::load_f32(in.v[k]); }, out);
    }
};
struct LazyNoDeriv : PlainNoDeriv {
    static constexpr std::int32_t kVaryingCount = kVar;
    static constexpr std::int32_t kFixedCount = 0;
    static constexpr bool kReadsDepthW = false;
    static constexpr bool kLazyVaryings = true;
    using PlainNoDeriv::shade;
    void shade(const raster_traverse::LazyBlock& in, pr::ColorBlock<simd::kLanes>& out) const {
        colour(in, [&](int k) { return in.v(k); }, out);
    }
};
static_assert(!raster_traverse::local_blocks<Plain>() && !raster_traverse::local_blocks<CountOnly>() &&
                  raster_traverse::local_blocks<Local>(),
              "trait detection");
static_assert(!raster_traverse::LazyVaryings<Local>::value && raster_traverse::LazyVaryings<LazyNoDeriv>::value &&
                  raster_traverse::LazyVaryings<LazyDeriv>::value,
              "lazy detection");

template <class S>
::pixlit::Status draw(pr::Rasterizer& r, const pr::DrawCall& c) {
    const S s{};
    return r.draw(c, tile_kernel(s));
}
}  // namespace traits_test_scalar

using namespace pixlit;
namespace tt = traits_test_scalar;

namespace {

constexpr std::int32_t kW = 200, kH = 136;   // several tiles, partial ones at the edges

struct Scene {
    std::vector<float> pos, var;
    std::vector<std::int32_t> fix;
    std::vector<std::uint32_t> idx;
};

// Overlapping triangles of every size, perspective (w from 0.5 to 3), depth deciding many
// pixels; nvar varyings per vertex in [0, 1).
Scene scene(std::uint64_t seed, int triangles, int nvar) {
    pixlit::test::Rng rng(seed);
    Scene s;
    for (int t = 0; t < triangles; ++t) {
        const double cx = rng.uniform(-1.0, 1.0), cy = rng.uniform(-1.0, 1.0);
        const double size = t % 5 == 0 ? rng.uniform(0.5, 2.5) : rng.uniform(0.01, 0.3);
        for (int i = 0; i < 3; ++i) {
            const double w = rng.uniform(0.5, 3.0);
            s.pos.insert(s.pos.end(), {static_cast<float>((cx + rng.uniform(-size, size)) * w),
                                       static_cast<float>((cy + rng.uniform(-size, size)) * w),
                                       static_cast<float>(rng.uniform(-0.9, 0.9) * w), static_cast<float>(w)});
            for (int k = 0; k < nvar; ++k) s.var.push_back(static_cast<float>(rng.uniform(0.0, 1.0)));
            s.fix.push_back(static_cast<std::int32_t>(rng.uniform(0.0, 65536.0)));
            s.idx.push_back(static_cast<std::uint32_t>(s.idx.size()));
        }
    }
    return s;
}

struct Target {
    std::vector<float> color = std::vector<float>(static_cast<std::size_t>(kW * kH * 4), -1.0f);
    std::vector<float> depth = std::vector<float>(static_cast<std::size_t>(kW * kH), 1.0f);
    ColorView cv{color.data(), kW, kH, kW * 16, PixelFormat::rgba_f32, 0, 0};
    DepthView dv{depth.data(), kW, kH, kW * 4, DepthFormat::f32, 0, 0};
};

raster::DrawCall call(const Scene& s, int nvar, bool fixed, Target& t) {
    raster::DrawCall c;
    c.state.viewport = {0, 0, kW, kH};
    c.state.depth_func = raster::DepthFunc::lequal;
    c.vertices.positions = s.pos.data();
    c.vertices.vertex_count = static_cast<std::int32_t>(s.pos.size() / 4);
    c.vertices.varyings = s.var.data();
    c.vertices.varying_stride_bytes = 4 * nvar;
    c.vertices.varying_count = nvar;
    if (fixed) {
        c.vertices.fixed_varyings = s.fix.data();
        c.vertices.fixed_stride_bytes = 4;
        c.vertices.fixed_count = 1;
    }
    c.indices.indices = s.idx.data();
    c.indices.type = raster::IndexType::u32;
    c.indices.count = static_cast<std::int32_t>(s.idx.size());
    c.color = t.cv;
    c.depth = &t.dv;
    return c;
}

struct Arena {
    std::vector<unsigned char> bytes;
    raster::Rasterizer r;
    Arena() : bytes(raster::Rasterizer::arena_bytes_for(kW, kH, 256)), r(bytes.data(), bytes.size()) {}
};

bool same_bits(const Target& a, const Target& b) {
    return std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(float)) == 0 &&
           std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("traverse traits: kVaryingCount / kFixedCount / kReadsDepthW give the general path's bytes") {
    const int triangles = PIXLIT_BARE_METAL ? 12 : 60;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Scene s = scene(seed, triangles, tt::kVar);
        Arena a;
        Target plain, count_only, local, lazy;
        REQUIRE(tt::draw<tt::Plain>(a.r, call(s, tt::kVar, false, plain)) == Status::ok);
        REQUIRE(tt::draw<tt::CountOnly>(a.r, call(s, tt::kVar, false, count_only)) == Status::ok);
        REQUIRE(tt::draw<tt::Local>(a.r, call(s, tt::kVar, false, local)) == Status::ok);
        REQUIRE(tt::draw<tt::LazyDeriv>(a.r, call(s, tt::kVar, false, lazy)) == Status::ok);
        // Not vacuous: the draw wrote pixels (a colour that is not the clear value). The
        // bare-metal scenes' 12 triangles cover less of the frame (seed 1: 1,561 of 27,200
        // pixels; the scene is the same on every target) than the hosted scenes' 60.
        std::size_t written = 0;
        for (std::size_t i = 0; i < plain.color.size(); i += 4) written += plain.color[i] != -1.0f ? 1u : 0u;
        CHECK(written > static_cast<std::size_t>(kW * kH / (PIXLIT_BARE_METAL ? 20 : 4)));
        CHECK(same_bits(plain, count_only));
        CHECK(same_bits(plain, local));
        CHECK(same_bits(plain, lazy));
        Target plain_nd, lazy_nd;
        REQUIRE(tt::draw<tt::PlainNoDeriv>(a.r, call(s, tt::kVar, false, plain_nd)) == Status::ok);
        REQUIRE(tt::draw<tt::LazyNoDeriv>(a.r, call(s, tt::kVar, false, lazy_nd)) == Status::ok);
        CHECK(same_bits(plain_nd, lazy_nd));
        CHECK(!same_bits(plain_nd, Target{}));
    }
}

TEST_CASE("traverse traits: a draw with other counts than the shader declares draws nothing") {
    const Scene s = scene(7, 20, tt::kVar);
    Arena a;
    const Target untouched;
    Target fewer, fixed, general_fixed;
    // One varying fewer than kVaryingCount (the same vertex data, a narrower stride is valid).
    CHECK(tt::draw<tt::Local>(a.r, call(s, tt::kVar - 1, false, fewer)) == Status::ok);
    CHECK(same_bits(fewer, untouched));
    // A fixed varying where kFixedCount is 0.
    CHECK(tt::draw<tt::Local>(a.r, call(s, tt::kVar, true, fixed)) == Status::ok);
    CHECK(same_bits(fixed, untouched));
    // Without kFixedCount the same draw is drawn.
    CHECK(tt::draw<tt::CountOnly>(a.r, call(s, tt::kVar, true, general_fixed)) == Status::ok);
    CHECK(!same_bits(general_fixed, untouched));
}
