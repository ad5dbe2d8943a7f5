// Test 2 of issue 3: meshes that share edges cover every pixel inside their silhouette
// exactly once (count buffer), including meshes clipped by the near plane and the guard band.
#include <doctest/doctest.h>

#include <cmath>

#include "raster_test_util.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST_CASE("raster: a fan of 1000 triangles around a vertex covers its disc exactly once") {
    const std::int32_t W = 211, H = 173;
    const Rect vp{0, 0, 256, 256};
    Image img(W, H);
    TestRasterizer tr;
    pr::RasterState st;
    st.viewport = vp;
    Rng rng(77);
    const int n = static_cast<int>(scaled_count(1000, 200));
    for (int variant = 0; variant < 3; ++variant) {
        // Centre on a pixel centre, on a pixel corner, and anywhere.
        const double cx = variant == 0 ? 100.5 : (variant == 1 ? 100.0 : 100.0 + rng.uniform01());
        const double cy = variant == 0 ? 80.5 : (variant == 1 ? 80.0 : 80.0 + rng.uniform01());
        const double radius = 95.0;
        Mesh m;
        const auto c = m.add(ndc_x(cx, vp), ndc_y(cy, vp), 0.0f, 1.0f);
        std::vector<std::uint32_t> ring;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * kPi * (i + (variant == 2 ? 0.8 * rng.uniform01() : 0.0)) / n;
            ring.push_back(m.add(ndc_x(cx + radius * std::cos(a), vp), ndc_y(cy + radius * std::sin(a), vp), 0.0f, 1.0f));
        }
        for (int i = 0; i < n; ++i) m.tri(c, ring[static_cast<std::size_t>(i)], ring[static_cast<std::size_t>((i + 1) % n)]);
        std::vector<std::int32_t> counts(static_cast<std::size_t>(W * H), 0);
        CHECK(accumulate_coverage(tr, m, st, img, counts) == 0);
        std::int64_t holes = 0, doubles = 0, inside = 0;
        const double r_in = radius * std::cos(kPi / n) * (variant == 2 ? std::cos(0.8 * kPi / n) : 1.0) - 0.75;
        for (std::int32_t y = 0; y < H; ++y)
            for (std::int32_t x = 0; x < W; ++x) {
                const std::int32_t k = counts[static_cast<std::size_t>(y * W + x)];
                if (k > 1) ++doubles;
                const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
                if (d < r_in) {
                    ++inside;
                    if (k != 1) ++holes;
                }
                if (d > radius + 0.75 && k != 0) ++doubles;
            }
        CHECK(inside > 20000);
        CHECK(holes == 0);
        CHECK(doubles == 0);
    }
}

TEST_CASE("raster: a jittered grid with vertices on pixel centres covers its hull exactly once") {
    const std::int32_t W = 200, H = 150;
    const Rect vp{0, 0, 256, 256};
    Image img(W, H);
    TestRasterizer tr;
    pr::RasterState st;
    st.viewport = vp;
    st.cull = pr::CullMode::back;   // every grid triangle is front-facing: nothing culled
    Rng rng(99);
    const int gx = 24, gy = 18;
    const double x0 = 10.0, y0 = 7.0, step = 7.5;
    Mesh m;
    for (int j = 0; j <= gy; ++j)
        for (int i = 0; i <= gx; ++i) {
            double x = x0 + i * step, y = y0 + j * step;
            if (i > 0 && i < gx && j > 0 && j < gy) {
                if (rng.coin()) {   // exactly on a pixel centre
                    x = std::floor(x + rng.uniform(-2.0, 2.0)) + 0.5;
                    y = std::floor(y + rng.uniform(-2.0, 2.0)) + 0.5;
                } else {
                    x += std::floor(rng.uniform(-2.5, 2.5) * 256.0) / 256.0;
                    y += std::floor(rng.uniform(-2.5, 2.5) * 256.0) / 256.0;
                }
            }
            m.add(ndc_x(x, vp), ndc_y(y, vp), 0.0f, 1.0f);
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (gx + 1) + i); };
    for (int j = 0; j < gy; ++j)
        for (int i = 0; i < gx; ++i) {
            // Counter-clockwise as seen on screen (GL front face): (i,j) (i,j+1) (i+1,j).
            if (rng.coin()) {
                m.tri(id(i, j), id(i, j + 1), id(i + 1, j));
                m.tri(id(i + 1, j), id(i, j + 1), id(i + 1, j + 1));
            } else {
                m.tri(id(i, j), id(i + 1, j + 1), id(i + 1, j));
                m.tri(id(i, j), id(i, j + 1), id(i + 1, j + 1));
            }
        }
    std::vector<std::int32_t> counts(static_cast<std::size_t>(W * H), 0);
    CHECK(accumulate_coverage(tr, m, st, img, counts) == 0);
    CHECK(tr.r.stats().triangles_culled == 0);
    std::int64_t bad = 0, inside = 0;
    for (std::int32_t y = 0; y < H; ++y)
        for (std::int32_t x = 0; x < W; ++x) {
            const std::int32_t k = counts[static_cast<std::size_t>(y * W + x)];
            const double px = x + 0.5, py = y + 0.5;
            const bool in = px > x0 + 0.01 && px < x0 + gx * step - 0.01 && py > y0 + 0.01 && py < y0 + gy * step - 0.01;
            if (in) {
                ++inside;
                if (k != 1) ++bad;
            } else if (k != 0 && (px < x0 - 0.01 || py < y0 - 0.01 || px > x0 + gx * step + 0.01 || py > y0 + gy * step + 0.01)) {
                ++bad;
            } else if (k > 1) {
                ++bad;
            }
        }
    CHECK(inside > 15000);
    CHECK(bad == 0);
}

TEST_CASE("raster: a floor crossing the near plane and the guard band is watertight") {
    // Eye at the origin looking down -z, floor y = -1 from z = +20 (behind the eye) to
    // z = -3000, x in [-1e5, 1e5]: it crosses the near plane, leaves the guard band sideways
    // and ends below the horizon. Perspective: 90 degree vertical field of view.
    const std::int32_t W = 160, H = 120;
    const Rect vp{0, 0, W, H};
    Image img(W, H);
    TestRasterizer tr;
    pr::RasterState st;
    st.viewport = vp;
    const double n = 0.1, f = 5000.0, aspect = static_cast<double>(W) / H;
    auto project = [&](double x, double y, double z, float out[4]) {
        out[0] = static_cast<float>(x / aspect);
        out[1] = static_cast<float>(y);
        out[2] = static_cast<float>(z * (f + n) / (n - f) + 2.0 * f * n / (n - f));
        out[3] = static_cast<float>(-z);
    };
    Rng rng(5);
    const int gx = 30, gz = 40;
    Mesh m;
    for (int j = 0; j <= gz; ++j)
        for (int i = 0; i <= gx; ++i) {
            const double x = -1e5 + 2e5 * i / gx;
            // Rows dense near the eye, sparse far away; one row exactly at z = 0 (w = 0).
            const double tz = static_cast<double>(j) / gz;
            const double z = 20.0 - 3020.0 * tz * tz * (j == 5 ? 1.0 : 1.0 + 0.1 * rng.uniform01());
            float c[4];
            project(x, -1.0, j == 3 ? 0.0 : z, c);
            m.add(c[0], c[1], c[2], c[3]);
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (gx + 1) + i); };
    for (int j = 0; j < gz; ++j)
        for (int i = 0; i < gx; ++i) {
            m.tri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
            m.tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
        }
    std::vector<std::int32_t> counts(static_cast<std::size_t>(W * H), 0);
    CHECK(accumulate_coverage(tr, m, st, img, counts) == 0);
    CHECK(tr.r.stats().triangles_clipped > 0);
    // The far edge (z = -3000, y = -1) is at ndc y = -1/3000: rows below the horizon by more
    // than 2 pixels are inside the silhouette.
    std::int64_t bad = 0, inside = 0;
    for (std::int32_t y = 0; y < H; ++y)
        for (std::int32_t x = 0; x < W; ++x) {
            const std::int32_t k = counts[static_cast<std::size_t>(y * W + x)];
            if (k > 1) ++bad;
            if (y + 0.5 > H / 2.0 + 2.0) {
                ++inside;
                if (k != 1) ++bad;
            }
            if (y + 0.5 < H / 2.0 - 0.5 && k != 0) ++bad;
        }
    CHECK(inside > 5000);
    CHECK(bad == 0);
}
