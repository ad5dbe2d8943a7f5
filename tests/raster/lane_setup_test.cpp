// Set-up in lanes (raster/src/setup_lanes.h: four fast-path triangles at once, AVX2) against
// its scalar twin, the one-triangle fast path: the same fast-test decision, the same record
// bytes, the same accepted, culled and zero-area triangles, the same statistics, on seeded
// groups of small, large, degenerate, off-view, near-bound and past-bound triangles under
// every cull mode and winding; then
// whole draws through the lanes against the same triangles drawn one per call (which never
// forms a group): identical colour, depth and statistics, at 1 and 2 threads.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "raster_test_util.h"
#include "rng.h"
#include "setup_lanes.h"
#include "test_scale.h"

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

constexpr int kLanes = pr::detail::kSetupLanes;

// A frame position near the view [vx, vx + vw) x [vy, vy + vh) (sometimes outside it).
void frame_point(Rng& rng, const ColorView& cv, double* fx, double* fy) {
    *fx = cv.origin_x + rng.uniform(-0.25, 1.25) * cv.width;
    *fy = cv.origin_y + rng.uniform(-0.25, 1.25) * cv.height;
}

// One triangle's clip-space vertices of class cls, all inside the fast path's bound.
void make_triangle(Rng& rng, int cls, const Rect& vp, const ColorView& cv, float out[3][4]) {
    double fx[3], fy[3];
    double cx, cy;
    frame_point(rng, cv, &cx, &cy);
    const double r = cls == 0 || cls == 7 ? rng.uniform(0.5, 6.0) : cls == 1 ? rng.uniform(10.0, 300.0) : rng.uniform(0.0, 0.01);
    for (int i = 0; i < 3; ++i) {
        fx[i] = cx + rng.uniform(-r, r);
        fy[i] = cy + rng.uniform(-r, r);
        if (cls == 3) {   // on pixel centres and edges through them
            fx[i] = std::floor(fx[i]) + 0.5;
            fy[i] = std::floor(fy[i]) + ((rng.next_u32() & 1u) != 0 ? 0.5 : 0.0);
        }
    }
    if (cls == 4) {   // collinear or repeated vertices: zero area after snapping
        fx[2] = fx[0] + 2.0 * (fx[1] - fx[0]);
        fy[2] = fy[0] + 2.0 * (fy[1] - fy[0]);
        if ((rng.next_u32() & 1u) != 0) {
            fx[1] = fx[0];
            fy[1] = fy[0];
        }
    }
    // Class 7: one NDC depth for the three vertices and w a power of two (z w and its
    // division by w exact: one window depth), so the z plane's numerators are zeros of
    // either sign, on both windings.
    const float z_flat = cls == 7 ? static_cast<float>(rng.uniform(-1.0, 1.0)) : 0.0f;
    for (int i = 0; i < 3; ++i) {
        const float w = static_cast<float>(std::ldexp(cls == 7 ? 1.0 : 1.0 + rng.uniform01(), static_cast<int>(rng.next_u32() % 21u) - 10));
        float x = ndc_x(fx[i], vp), y = ndc_y(fy[i], vp);
        if (cls == 5) {   // at the fast bound |x|, |y| <= 4 w and the depth clamp |z| = w
            x = (rng.next_u32() & 1u) != 0 ? 4.0f : -4.0f;
            if ((rng.next_u32() & 1u) != 0) y = (rng.next_u32() & 1u) != 0 ? 4.0f : -4.0f;
        }
        if (x > 4.0f) x = 4.0f;
        if (x < -4.0f) x = -4.0f;
        if (y > 4.0f) y = 4.0f;
        if (y < -4.0f) y = -4.0f;
        float z = static_cast<float>(rng.uniform(-1.0, 1.0));
        if (cls == 5 && (rng.next_u32() & 1u) != 0) z = (rng.next_u32() & 1u) != 0 ? 1.0f : -1.0f;
        if (cls == 7) z = z_flat;
        out[i][0] = x * w;
        out[i][1] = y * w;
        out[i][2] = z * w;
        out[i][3] = w;
        if (cls == 6 && rng.next_u32() % 3u == 0) {
            // At and past the fast test's edges (the lanes must decline exactly when the
            // one-triangle test does): |x| = 4 w one float either side, |z| = w + 1 ulp,
            // w at 2^-126 and below, FLT_MAX, 0, negative, Inf, NaN.
            const float inf = std::numeric_limits<float>::infinity();
            const float ws[] = {0x1p-126f, std::nextafter(0x1p-126f, 0.0f), 0x1p-149f, std::numeric_limits<float>::max(),
                                0.0f, -0.0f, -1.0f, inf, std::numeric_limits<float>::quiet_NaN()};
            switch (rng.next_u32() % 4u) {
                case 0: out[i][0] = std::nextafter(4.0f * w, (rng.next_u32() & 1u) != 0 ? inf : 0.0f); break;
                case 1: out[i][1] = -std::nextafter(4.0f * w, (rng.next_u32() & 1u) != 0 ? inf : 0.0f); break;
                case 2: out[i][2] = std::nextafter(w, (rng.next_u32() & 1u) != 0 ? inf : 0.0f); break;
                default: {
                    const float wn = ws[rng.next_u32() % 9u];
                    out[i][3] = wn;
                    out[i][0] = out[i][1] = out[i][2] = 0.5f * wn;
                    break;
                }
            }
        }
    }
}

pr::RasterState make_state(Rng& rng, const Rect& vp) {
    pr::RasterState st;
    st.viewport = vp;
    st.cull = static_cast<pr::CullMode>(rng.next_u32() % 3u);
    st.front_face = static_cast<pr::FrontFace>(rng.next_u32() % 2u);
    st.depth_near = rng.uniform01f();
    st.depth_far = (rng.next_u32() & 1u) != 0 ? rng.uniform01f() : 1.0f;
    return st;
}

[[maybe_unused]] Rect make_viewport(Rng& rng) {   // only the lane comparison uses it
    const std::int32_t D = kMaxViewDimension;
    switch (rng.next_u32() % 4u) {
        case 0: return Rect{0, 0, 1920, 1080};
        case 1: return Rect{-D, -D, D, D};
        case 2: return Rect{D, D, D, D};
        default: {
            const std::int32_t wv = 1 + static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(D));
            const std::int32_t hv = 1 + static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(D));
            const std::int32_t xv = static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(2 * D + 1)) - D;
            const std::int32_t yv = static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(2 * D + 1)) - D;
            return Rect{xv, yv, wv, hv};
        }
    }
}

bool same_stats(const pr::RasterStats& a, const pr::RasterStats& b) {
    return a.triangles_in == b.triangles_in && a.triangles_clipped == b.triangles_clipped &&
           a.triangles_culled == b.triangles_culled && a.rejected_non_finite == b.rejected_non_finite &&
           a.rejected_zero_area == b.rejected_zero_area && a.triangles_setup == b.triangles_setup &&
           a.pixels_shaded == b.pixels_shaded && a.pixels_depth_failed == b.pixels_depth_failed;
}

}  // namespace

// Where the build has no AVX2 lanes there is nothing to compare (and no probe).
#if PIXLIT_ENABLE_AVX2
TEST_CASE("raster: set-up in lanes writes the one-triangle fast path's records") {
    const bool lanes_here = PIXLIT_ENABLE_AVX2 != 0 && isa_supported(Isa::avx2);
    Rng rng(0x1a9e5u);
    Image img(96, 64);
    const std::int64_t groups = scaled_count(40000, 400);
    constexpr int kClasses = 8;
    const std::size_t stride = pr::record_bytes(0, 0);
    std::int64_t ran = 0, mismatches = 0, accepted = 0, culled = 0, zero = 0, dropped = 0;
    std::vector<std::uint8_t> a(stride * kLanes), b(stride * kLanes);
    for (std::int64_t g = 0; g < groups; ++g) {
        const Rect vp = make_viewport(rng);
        ColorView cv = img.color();
        // The view somewhere in or at the edge of the viewport.
        cv.origin_x = vp.x + static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(vp.width));
        cv.origin_y = vp.y + static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(vp.height));
        const pr::RasterState st = make_state(rng, vp);
        Mesh m;
        for (int l = 0; l < kLanes; ++l) {
            // Mostly one class per group, sometimes mixed.
            const int cls = static_cast<int>((rng.next_u32() % 4u == 0 ? rng.next_u32() : static_cast<std::uint32_t>(g)) % kClasses);
            float v[3][4];
            make_triangle(rng, cls, vp, cv, v);
            std::uint32_t id[3];
            for (int i = 0; i < 3; ++i) id[i] = m.add(v[i][0], v[i][1], v[i][2], v[i][3]);
            m.tri(id[0], id[1], id[2]);
        }
        const pr::DrawCall call = make_call(m, cv, nullptr, st);
        std::memset(a.data(), 0xA5, a.size());
        std::memset(b.data(), 0xA5, b.size());
        pr::RasterStats sa, sb;
        std::int32_t na = -1, nb = -1;
        const bool scalar_ok = pr::detail::probe_lane_setup(call, 0, false, b.data(), &nb, &sb);
        const bool lanes_ok = pr::detail::probe_lane_setup(call, 0, true, a.data(), &na, &sa);
        // Where the CPU (or PIXLIT_FORCE_ISA) has no AVX2 the lanes do not run at all.
        CHECK(lanes_ok == (scalar_ok && lanes_here));
        if (!scalar_ok) {
            ++dropped;   // a vertex past the fast test
            continue;
        }
        if (!lanes_ok) continue;
        ++ran;
        const bool same = na == nb && same_stats(sa, sb) && std::memcmp(a.data(), b.data(), a.size()) == 0;
        if (!same) ++mismatches;
        accepted += nb;
        culled += static_cast<std::int64_t>(sb.triangles_culled);
        zero += static_cast<std::int64_t>(sb.rejected_zero_area);
    }
    CHECK(mismatches == 0);
    // Groups past the fast test: class 6's (about 1 in 8 groups) and no others.
    CHECK(dropped > groups / 50);
    CHECK(dropped < groups / 4);
    if (lanes_here) {
        CHECK(ran > groups / 2);
        // Every outcome occurs: records written, culled, zero area, and off-view (the rest).
        CHECK(accepted > ran / 2);
        CHECK(culled > ran / 10);
        CHECK(zero > ran / 20);
        CHECK(accepted + culled + zero < ran * kLanes);
    }
    MESSAGE("lane groups compared: ", ran, ", records ", accepted, ", culled ", culled, ", zero area ", zero);
}
#endif

TEST_CASE("raster: draws through the lanes equal the same triangles one per draw") {
    Rng rng(0x2b7c1u);
    const int tris = static_cast<int>(scaled_count(3000, 200));
    for (int threads = 1; threads <= 2; ++threads) {
        for (int round = 0; round < 4; ++round) {
            CAPTURE(threads);
            CAPTURE(round);
            Image img_a(200, 120), img_b(200, 120);
            const Rect vp{0, 0, 200, 120};
            pr::RasterState st = make_state(rng, vp);
            st.depth_func = pr::DepthFunc::less;
            Mesh m;
            ColorView cv = img_a.color();
            for (int t = 0; t < tris; ++t) {
                float v[3][4];
                // Some triangles past the fast bound (the general path between groups).
                make_triangle(rng, static_cast<int>(rng.next_u32() % 7u), vp, cv, v);
                if (rng.next_u32() % 16u == 0) v[0][0] = 5.0f * v[0][3];
                std::uint32_t id[3];
                for (int i = 0; i < 3; ++i) id[i] = m.add(v[i][0], v[i][1], v[i][2], v[i][3]);
                m.tri(id[0], id[1], id[2]);
            }
            const DepthView dva = img_a.depth_view(), dvb = img_b.depth_view();
            // A small arena in half the rounds: flushes between groups (2 KB: about 12
            // records); else one flush natively (3,000 records), a few on the emulated Cortex-M.
            const std::size_t big = PIXLIT_BARE_METAL ? std::size_t{96} << 10 : std::size_t{1} << 20;
            TestRasterizer ra((round & 1) != 0 ? std::size_t{2} << 10 : big), rb(std::size_t{32} << 10);
#if PIXLIT_HAVE_THREADS
            REQUIRE(ra.r.set_threads(threads) == Status::ok);
#else
            if (threads > 1) continue;
#endif
            REQUIRE(draw_flat(ra.r, make_call(m, img_a.color(), &dva, st), 0xFF3366CCu) == Status::ok);
            for (int t = 0; t < tris; ++t) {
                pr::DrawCall one = make_call(m, img_b.color(), &dvb, st);
                one.indices.indices = m.idx.data() + 3 * t;
                one.indices.count = 3;
                REQUIRE(draw_flat(rb.r, one, 0xFF3366CCu) == Status::ok);
            }
            CHECK(img_a.rgba == img_b.rgba);
            CHECK(std::memcmp(img_a.depth.data(), img_b.depth.data(), img_a.depth.size() * sizeof(float)) == 0);
            CHECK(same_stats(ra.r.stats(), rb.r.stats()));
            {
                // The same draw with uint16_t indices (the lanes' other index load).
                Image img_c(200, 120);
                const DepthView dvc = img_c.depth_view();
                const std::vector<std::uint16_t> idx16(m.idx.begin(), m.idx.end());
                REQUIRE(m.idx.size() < 65536u);
                TestRasterizer rc(big);
#if PIXLIT_HAVE_THREADS
                REQUIRE(rc.r.set_threads(threads) == Status::ok);
#endif
                pr::DrawCall c16 = make_call(m, img_c.color(), &dvc, st);
                c16.indices.indices = idx16.data();
                c16.indices.type = pr::IndexType::u16;
                REQUIRE(draw_flat(rc.r, c16, 0xFF3366CCu) == Status::ok);
                CHECK(img_c.rgba == img_a.rgba);
                CHECK(std::memcmp(img_c.depth.data(), img_a.depth.data(), img_a.depth.size() * sizeof(float)) == 0);
                CHECK(same_stats(rc.r.stats(), rb.r.stats()));
            }
            CHECK(rb.r.stats().triangles_setup > 0);
            if ((round & 1) != 0) {
                CAPTURE(rb.r.stats().triangles_setup);
                CHECK(ra.r.stats().flushes > 1);
            }
        }
    }
}

TEST_CASE("raster: the index range scan in lanes finds the scalar maximum") {
    Rng rng(0x3d11u);
    std::vector<std::uint32_t> a32(300);
    std::vector<std::uint16_t> a16(300);
    std::int64_t checked = 0;
    for (int round = 0; round < 2000; ++round) {
        // Lengths around the 8- and 16-lane steps, start offsets 0..3 (unaligned loads),
        // values small, at the type's top, or one large index at a random place.
        const std::int32_t n = static_cast<std::int32_t>(rng.next_u32() % 70u) - 1;
        const std::size_t off = rng.next_u32() % 4u;
        const std::uint32_t top = (rng.next_u32() & 1u) != 0 ? 0xFFFFFFFFu : 1000u;
        for (std::size_t i = 0; i < a32.size(); ++i) {
            a32[i] = rng.next_u32() % top;
            a16[i] = static_cast<std::uint16_t>(rng.next_u32() % (top > 0xFFFFu ? 0x10000u : top));
        }
        if (n > 0 && (round & 3) == 0) {
            const std::size_t at = off + rng.next_u32() % static_cast<std::uint32_t>(n);
            a32[at] = 0xFFFFFFFFu - (rng.next_u32() & 1u);
            a16[at] = static_cast<std::uint16_t>(0xFFFFu - (rng.next_u32() & 1u));
        }
        const std::uint32_t s32 = pr::detail::max_index_scalar(a32.data() + off, n);
        const std::uint32_t s16 = pr::detail::max_index_scalar(a16.data() + off, n);
        std::uint32_t e32 = 0, e16 = 0;
        for (std::int32_t i = 0; i < n; ++i) {
            e32 = std::max(e32, a32[off + static_cast<std::size_t>(i)]);
            e16 = std::max<std::uint32_t>(e16, a16[off + static_cast<std::size_t>(i)]);
        }
        CHECK(s32 == e32);
        CHECK(s16 == e16);
        // The dispatching form (AVX2 where the CPU has it) equals the scalar one.
        CHECK(pr::detail::max_index(a32.data() + off, n) == s32);
        CHECK(pr::detail::max_index(a16.data() + off, n) == s16);
        ++checked;
    }
    CHECK(checked == 2000);
}
