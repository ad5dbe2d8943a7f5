// Test 4 of issue 3: clipping against a double-precision reference clipper on random
// triangles crossing the near plane (including w <= 0 vertices), and varyings at the new
// vertices checked through the pixels they produce.
#include <doctest/doctest.h>

#include <cmath>
#include <array>
#include <vector>

#include "raster_test_util.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

struct V4 {
    double c[4];   // x y z w
    double v;      // one varying
};

// Sutherland-Hodgman against a list of homogeneous half-spaces dot(p, plane) >= 0.
std::vector<V4> ref_clip(std::vector<V4> poly, const std::vector<std::array<double, 4>>& planes) {
    for (const auto& pl : planes) {
        std::vector<V4> out;
        const std::size_t n = poly.size();
        for (std::size_t i = 0; i < n; ++i) {
            const V4& a = poly[i];
            const V4& b = poly[(i + 1) % n];
            const double da = a.c[0] * pl[0] + a.c[1] * pl[1] + a.c[2] * pl[2] + a.c[3] * pl[3];
            const double db = b.c[0] * pl[0] + b.c[1] * pl[1] + b.c[2] * pl[2] + b.c[3] * pl[3];
            if (da >= 0) out.push_back(a);
            if ((da >= 0) != (db >= 0)) {
                const double t = da / (da - db);
                V4 r;
                for (int k = 0; k < 4; ++k) r.c[k] = a.c[k] + t * (b.c[k] - a.c[k]);
                r.v = a.v + t * (b.v - a.v);
                out.push_back(r);
            }
        }
        poly = out;
        if (poly.empty()) break;
    }
    return poly;
}

}  // namespace

TEST_CASE("raster: clipping matches a double-precision reference clipper, w <= 0 included") {
    const std::int32_t W = 96, H = 80;
    const Rect vp{0, 0, W, H};
    Image img(W, H);
    std::vector<float> fcol(static_cast<std::size_t>(W * H) * 4, 0.0f);
    TestRasterizer tr;
    Rng rng(4242);
    const double G = pr::kGuardBandPixels, hw = 0.5 * W, hh = 0.5 * H;
    // The guard band as homogeneous planes, from its definition in frame pixels.
    const std::vector<std::array<double, 4>> planes = {
        {0, 0, 1, 1},                                   // near: z + w >= 0
        {0, 0, -1, 1},                                  // far: w - z >= 0
        {1, 0, 0, -((-G - vp.x) / hw - 1.0)},           // x >= gx_min w
        {-1, 0, 0, (G - vp.x) / hw - 1.0},              // x <= gx_max w
        {0, 1, 0, -(1.0 - (G - vp.y) / hh)},            // y >= gy_min w
        {0, -1, 0, 1.0 - (-G - vp.y) / hh},             // y <= gy_max w
    };
    const int count = static_cast<int>(scaled_count(3000, 200));
    std::int64_t vertex_bad = 0, missing = 0, pixel_bad = 0, pixels = 0, crossing = 0, behind = 0;
    double worst_px = 0.0, worst_v = 0.0;
    for (int t = 0; t < count; ++t) {
        Mesh m;
        m.nvar = 1;
        V4 in[3];
        for (int i = 0; i < 3; ++i) {
            const double w = rng.uniform(-2.0, 3.0);
            in[i].c[0] = rng.uniform(-2.0, 2.0);
            in[i].c[1] = rng.uniform(-2.0, 2.0);
            in[i].c[2] = rng.uniform(-3.0, 3.0);
            in[i].c[3] = i == 0 && t % 7 == 0 ? 0.0 : w;
            in[i].v = rng.uniform(-10.0, 10.0);
            for (int k = 0; k < 4; ++k) in[i].c[k] = static_cast<double>(static_cast<float>(in[i].c[k]));
            in[i].v = static_cast<double>(static_cast<float>(in[i].v));
            const float var = static_cast<float>(in[i].v);
            m.add(static_cast<float>(in[i].c[0]), static_cast<float>(in[i].c[1]), static_cast<float>(in[i].c[2]),
                  static_cast<float>(in[i].c[3]), &var);
            if (in[i].c[3] <= 0.0) ++behind;
        }
        m.tri(0, 1, 2);
        const std::vector<V4> poly = ref_clip({in[0], in[1], in[2]}, planes);
        std::vector<double> rx, ry;
        for (const V4& p : poly) {
            rx.push_back(vp.x + (p.c[0] / p.c[3] + 1.0) * hw);
            ry.push_back(vp.y + (1.0 - p.c[1] / p.c[3]) * hh);
        }
        double area = 0.0;
        for (std::size_t i = 0; i < rx.size(); ++i) {
            const std::size_t j = (i + 1) % rx.size();
            area += rx[i] * ry[j] - rx[j] * ry[i];
        }
        area = 0.5 * std::fabs(area);
        pr::RasterState st;
        st.viewport = vp;
        const ColorView cv = make_color_view(fcol.data(), W, H, W * 16, PixelFormat::rgba_f32);
        const pr::DrawCall call = make_call(m, cv, nullptr, st);
        std::int32_t fan[6 * pr::kMaxClipVertices];
        std::int32_t nf = 0;
        REQUIRE(tr.r.snapped_triangles(call, fan, pr::kMaxClipVertices, &nf) == Status::ok);
        if (poly.size() > 3 || (poly.size() == 3 && (poly[0].c[3] != in[0].c[3] || poly[1].c[3] != in[1].c[3]))) ++crossing;
        // Every raster vertex is a reference polygon vertex (within snapping, 1/512 px, plus
        // float input rounding relative 1e-9 of the coordinate).
        for (std::int32_t k = 0; k < 3 * nf; ++k) {
            const double X = fan[2 * k] / 256.0, Y = fan[2 * k + 1] / 256.0;
            double best = 1e300;
            for (std::size_t i = 0; i < rx.size(); ++i) best = std::min(best, std::max(std::fabs(X - rx[i]), std::fabs(Y - ry[i])));
            const double tol = 1.0 / 512.0 + 1e-9 * (std::fabs(X) + std::fabs(Y));
            worst_px = std::max(worst_px, best);
            if (best > tol) ++vertex_bad;
        }
        // Every reference vertex appears in the raster's fan, unless the polygon is smaller
        // than what snapping preserves.
        if (area > 1.0) {
            if (nf == 0) ++missing;
            for (std::size_t i = 0; i < rx.size(); ++i) {
                double best = 1e300;
                for (std::int32_t k = 0; k < 3 * nf; ++k)
                    best = std::min(best, std::max(std::fabs(fan[2 * k] / 256.0 - rx[i]), std::fabs(fan[2 * k + 1] / 256.0 - ry[i])));
                if (best > 1.0 / 512.0 + 1e-9 * (std::fabs(rx[i]) + std::fabs(ry[i]))) ++missing;
            }
        }
        // Pixels: the varying is linear in clip space over the triangle's plane; at a pixel
        // centre (nx, ny) solve alpha A + beta B + gamma C ~ (nx w, ny w, ., w) exactly.
        std::fill(fcol.begin(), fcol.end(), -1e9f);
        pr::VaryingColorUniforms u;
        REQUIRE(pr::draw_varying_color(tr.r, call, u, Isa::scalar) == Status::ok);
        for (std::int32_t y = 0; y < H; ++y)
            for (std::int32_t x = 0; x < W; ++x) {
                const float got = fcol[static_cast<std::size_t>(y * W + x) * 4];
                if (got == -1e9f) continue;
                ++pixels;
                const double nx = (x + 0.5 - vp.x) / hw - 1.0, ny = 1.0 - (y + 0.5 - vp.y) / hh;
                // Rows: A.x - nx A.w, A.y - ny A.w per vertex; the kernel is their cross product.
                double r1[3], r2[3];
                for (int i = 0; i < 3; ++i) {
                    r1[i] = in[i].c[0] - nx * in[i].c[3];
                    r2[i] = in[i].c[1] - ny * in[i].c[3];
                }
                auto value_at = [&](double fx, double fy) {
                    const double ndx = (fx - vp.x) / hw - 1.0, ndy = 1.0 - (fy - vp.y) / hh;
                    double a1[3], a2[3];
                    for (int i = 0; i < 3; ++i) {
                        a1[i] = in[i].c[0] - ndx * in[i].c[3];
                        a2[i] = in[i].c[1] - ndy * in[i].c[3];
                    }
                    const double k0 = a1[1] * a2[2] - a1[2] * a2[1];
                    const double k1 = a1[2] * a2[0] - a1[0] * a2[2];
                    const double k2 = a1[0] * a2[1] - a1[1] * a2[0];
                    return (k0 * in[0].v + k1 * in[1].v + k2 * in[2].v) / (k0 + k1 + k2);
                };
                (void)r1;
                (void)r2;
                const double ref = value_at(x + 0.5, y + 0.5);
                // Snapping moves each vertex by <= 2^-9 px, which moves the value by about
                // its screen gradient times that (4x margin), plus float interpolation 1e-4.
                const double h = 1e-3;
                const double grad = std::hypot(value_at(x + 0.5 + h, y + 0.5) - value_at(x + 0.5 - h, y + 0.5),
                                               value_at(x + 0.5, y + 0.5 + h) - value_at(x + 0.5, y + 0.5 - h)) / (2 * h);
                const double err = std::fabs(static_cast<double>(got) - ref);
                const double tol = 4.0 * std::ldexp(1.0, -9) * grad + 1e-4 * (1.0 + std::fabs(ref));
                worst_v = std::max(worst_v, err / tol);
                if (err > tol) ++pixel_bad;
            }
    }
    MESSAGE("triangles " << count << ", crossing/clipped " << crossing << ", behind-eye vertices " << behind
                         << ", worst vertex distance " << worst_px << " px, worst varying error / tolerance " << worst_v
                         << " over " << pixels << " pixels");
    CHECK(crossing > count / 4);
    CHECK(behind > count / 4);
    CHECK(pixels > 10000);
    CHECK(vertex_bad == 0);
    CHECK(missing == 0);
    CHECK(pixel_bad == 0);
}
