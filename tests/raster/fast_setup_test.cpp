// The set-up fast path (raster.cpp process_fast / fast_vertex: a float test on the clip-space
// vertices, then divide, viewport and snap without the clipper) must give the general path's
// snapped x, y, window z and 1/w bit for bit for every triangle it takes, and take every
// triangle well inside the clip volume. Probed per triangle (Rasterizer::probe_setup) on
// seeded vertices: inside, on and just past its |x|, |y| <= 4 w and |z| <= w bounds, between
// that bound and the guard band, w at the float extremes, 1e30, NaN and Inf, on viewports at
// the limits of validate().
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "raster_test_util.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

enum VertexClass { inside, on_bound, past_bound, z_bound, w_extreme, huge_or_bad, kClasses };

float pick(Rng& rng, std::initializer_list<float> values) {
    const std::size_t n = values.size();
    return values.begin()[static_cast<std::size_t>(rng.next_u32() % static_cast<std::uint32_t>(n))];
}

float signed_of(Rng& rng, float v) { return (rng.next_u32() & 1u) != 0 ? v : -v; }

// A clip-space vertex of class c.
void make_vertex(Rng& rng, int c, float out[4]) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    float w = static_cast<float>(std::ldexp(1.0 + rng.uniform01(), static_cast<int>(rng.next_u32() % 41u) - 20));
    float x = static_cast<float>(static_cast<double>(w) * rng.uniform(-1.5, 1.5));
    float y = static_cast<float>(static_cast<double>(w) * rng.uniform(-1.5, 1.5));
    float z = static_cast<float>(static_cast<double>(w) * rng.uniform(-1.0, 1.0));
    switch (c) {
        case on_bound: {
            // |x| or |y| at 4 w, one float either side of it, or both at it.
            const float b = 4.0f * w;
            const float v = signed_of(rng, pick(rng, {b, std::nextafter(b, inf), std::nextafter(b, 0.0f)}));
            const std::uint32_t which = rng.next_u32() % 3u;
            if (which != 1u) x = v;
            if (which != 0u) y = signed_of(rng, b);
            break;
        }
        case past_bound:   // outside the fast path's bound, mostly inside the guard band
            x = static_cast<float>(static_cast<double>(w) * rng.uniform(4.0, 9.0)) * ((rng.next_u32() & 1u) != 0 ? 1.0f : -1.0f);
            if ((rng.next_u32() & 1u) != 0) std::swap(x, y);
            break;
        case z_bound:
            z = signed_of(rng, pick(rng, {w, std::nextafter(w, inf), std::nextafter(w, 0.0f)}));
            break;
        case w_extreme:
            w = pick(rng, {0x1p-126f, std::nextafter(0x1p-126f, 0.0f), 0x1p-149f, 1e-30f, 1e-38f, 0.0f, -0.0f, -1.0f,
                           std::numeric_limits<float>::max(), std::nextafter(std::numeric_limits<float>::max(), 0.0f), 1e30f});
            x = static_cast<float>(static_cast<double>(w) * rng.uniform(-1.5, 1.5));
            y = static_cast<float>(static_cast<double>(w) * rng.uniform(-1.5, 1.5));
            z = static_cast<float>(static_cast<double>(w) * rng.uniform(-1.0, 1.0));
            if ((rng.next_u32() & 3u) == 0) x = signed_of(rng, 4.0f * w);   // may overflow to Inf
            break;
        case huge_or_bad: {
            const float bad = pick(rng, {inf, -inf, nan, 1e30f, -1e30f, 3e38f});
            const std::uint32_t k = rng.next_u32() % 4u;
            if (k == 0) x = bad;
            if (k == 1) y = bad;
            if (k == 2) z = bad;
            if (k == 3) w = bad;
            break;
        }
        default: break;
    }
    out[0] = x;
    out[1] = y;
    out[2] = z;
    out[3] = w;
}

Rect pick_viewport(Rng& rng) {
    const std::int32_t D = kMaxViewDimension;
    switch (rng.next_u32() % 5u) {
        case 0: return Rect{0, 0, 1920, 1080};
        case 1: return Rect{-D, -D, D, D};
        case 2: return Rect{D, D, D, D};
        case 3: return Rect{D, -D, 1, D};
        default: {
            const std::int32_t wv = 1 + static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(D));
            const std::int32_t hv = 1 + static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(D));
            const std::int32_t xv = static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(2 * D + 1)) - D;
            const std::int32_t yv = static_cast<std::int32_t>(rng.next_u32() % static_cast<std::uint32_t>(2 * D + 1)) - D;
            return Rect{xv, yv, wv, hv};
        }
    }
}

}  // namespace

TEST_CASE("raster: the set-up fast path snaps exactly as the general path") {
    Rng rng(0x5e7u);
    Image img(8, 8);
    const std::int64_t draws = scaled_count(400, 20);
    constexpr int kTriangles = 250;
    std::int64_t taken[kClasses] = {}, seen[kClasses] = {}, mismatches = 0, not_taken_inside = 0;
    for (std::int64_t d = 0; d < draws; ++d) {
        pr::RasterState st;
        st.viewport = pick_viewport(rng);
        st.depth_near = rng.uniform01f();
        st.depth_far = (d & 1) != 0 ? rng.uniform01f() : 1.0f;
        Mesh m;
        const int cls = static_cast<int>(d % kClasses);
        for (int t = 0; t < kTriangles; ++t) {
            std::uint32_t id[3];
            for (int i = 0; i < 3; ++i) {
                // Mostly this draw's class, some vertices inside (mixed triangles).
                float p[4];
                make_vertex(rng, rng.next_u32() % 4u == 0 ? inside : cls, p);
                id[i] = m.add(p[0], p[1], p[2], p[3]);
            }
            m.tri(id[0], id[1], id[2]);
        }
        ColorView cv = img.color();
        cv.origin_x = st.viewport.x;   // the view inside the viewport: make_context has a region
        cv.origin_y = st.viewport.y;
        const pr::DrawCall call = make_call(m, cv, nullptr, st);
        pr::Rasterizer probe;
        for (int t = 0; t < kTriangles; ++t) {
            pr::Rasterizer::SetupProbe p;
            REQUIRE(probe.probe_setup(call, t, &p) == Status::ok);
            bool all_inside = true;
            for (int i = 0; i < 3; ++i) {
                const float* v = &m.pos[4 * m.idx[static_cast<std::size_t>(3 * t + i)]];
                const bool in = v[3] >= 0x1p-126f && v[3] <= std::numeric_limits<float>::max() &&
                                std::fabs(v[2]) <= v[3] && std::fabs(v[0]) <= 4.0f * v[3] && std::fabs(v[1]) <= 4.0f * v[3];
                all_inside = all_inside && in;
            }
            ++seen[cls];
            if (p.fast) {
                ++taken[cls];
                // Taken: the general path must not have clipped (one fan triangle) and must
                // give the same bits.
                bool same = p.general == 1;
                for (int k = 0; k < 6 && same; ++k)
                    same = p.fast_xy[k] == p.general_xy[k] && p.fast_zq[k] == p.general_zq[k];
                if (!same) ++mismatches;
            } else if (all_inside && p.general == 1) {
                ++not_taken_inside;   // a triangle inside the bounds must take the fast path
            }
        }
    }
    CHECK(mismatches == 0);
    CHECK(not_taken_inside == 0);
    // Each class exercises the fast path (mixed triangles at least) and, past the bounds or
    // with bad input, also the general path.
    for (int c = 0; c < kClasses; ++c) {
        CAPTURE(c);
        CHECK(taken[c] > 0);
    }
    CHECK(taken[inside] == seen[inside]);
    CHECK(taken[past_bound] < seen[past_bound]);
    CHECK(taken[huge_or_bad] < seen[huge_or_bad]);
    MESSAGE("fast path taken per class: ", taken[0], "/", seen[0], " ", taken[1], "/", seen[1], " ", taken[2], "/",
            seen[2], " ", taken[3], "/", seen[3], " ", taken[4], "/", seen[4], " ", taken[5], "/", seen[5]);
}
