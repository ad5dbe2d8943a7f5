// Test 3 of issue 3: perspective-correct varyings (float and integer-only forms) and their
// derivatives on receding planes with far/near vertex depth ratios up to 1e4, against a
// double-precision evaluation on the snapped vertices (the bound stated in docs/raster.md)
// and against the analytic ray-plane values.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "pixlit/platform/simd_scalar.h"
#include "raster_test_util.h"
#include "rng.h"
#include "test_scale.h"

namespace persp_scalar {
namespace simd = ::pixlit::simd::scalar;
#include "pixlit/raster/traverse.inl"

// Records what the raster hands the shader, per frame pixel.
struct CaptureShader {
    static constexpr bool kWantsDerivatives = true;
    static constexpr ::pixlit::raster::ColorOutput kOutput = ::pixlit::raster::ColorOutput::float_rgba;
    struct Sample {
        float v0, v1, dx0, dy0, w;
        std::int32_t f0;
        int hits;
    };
    Sample* samples;
    std::int32_t width;
    void shade(const ::pixlit::raster::FragmentBlock<simd::kLanes>& in,
               ::pixlit::raster::ColorBlock<simd::kLanes>& out) const {
        for (int i = 0; i < simd::kLanes; ++i) {
            out.r[i] = out.g[i] = out.b[i] = out.a[i] = 1.0f;
            if (((in.mask >> i) & 1u) == 0) continue;
            Sample& s = samples[in.y * width + in.x0 + i];
            s.v0 = in.v[0][i];
            s.v1 = in.v[1][i];
            s.dx0 = in.dvdx[0][i];
            s.dy0 = in.dvdy[0][i];
            s.w = in.w[i];
            s.f0 = in.fixed_count > 0 ? in.vfixed[0][i] : 0;
            ++s.hits;
        }
    }
};
}  // namespace persp_scalar

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

struct RefPlane {   // double planes through the snapped vertices, per pixel
    double p0, dx, dy, X0, Y0;
    double at(double x, double y) const { return p0 + dx * (x - X0) + dy * (y - Y0); }
};

RefPlane ref_plane(const double X[3], const double Y[3], const double v[3]) {
    const double dX1 = X[1] - X[0], dY1 = Y[1] - Y[0], dX2 = X[2] - X[0], dY2 = Y[2] - Y[0];
    const double area = dX1 * dY2 - dX2 * dY1;
    RefPlane p;
    p.p0 = v[0];
    p.dx = ((v[1] - v[0]) * dY2 - (v[2] - v[0]) * dY1) / area;
    p.dy = ((v[2] - v[0]) * dX1 - (v[1] - v[0]) * dX2) / area;
    p.X0 = X[0];
    p.Y0 = Y[0];
    return p;
}

// Sum of magnitudes the float evaluation of a plane at pixel (x, y) adds up: the value at
// its tile's first pixel and the steps to the pixel (docs/raster.md, interpolation error).
double plane_mag(const RefPlane& p, double x, double y) {
    const double tx = std::floor(x / 64.0) * 64.0 + 0.5, ty = std::floor(y / 64.0) * 64.0 + 0.5;
    return std::fabs(p.at(tx, ty)) + 64.0 * (std::fabs(p.dx) + std::fabs(p.dy));
}

}  // namespace

TEST_CASE("raster: perspective-correct varyings on receding planes match double precision") {
    const std::int32_t W = 256, H = 256;
    const Rect vp{0, 0, W, H};
    Image img(W, H);
    TestRasterizer tr;
    Rng rng(1234);
    std::vector<persp_scalar::CaptureShader::Sample> samples(static_cast<std::size_t>(W * H));
    double worst_ratio = 0.0, worst_analytic = 0.0, worst_fixed_ratio = 0.0, worst_deriv = 0.0;
    std::int64_t checked = 0, bad = 0, bad_fixed = 0, bad_deriv = 0, bad_analytic = 0;
    const int scenes = static_cast<int>(scaled_count(60, 6));
    for (int scene = 0; scene < scenes; ++scene) {
        // A plane through the near point (0, -1, -1) receding to depth far_z; 90 degree field
        // of view, so clip x = eye x, y = eye y, w = -eye z.
        const double far_z = scene % 3 == 0 ? 1e4 : std::pow(10.0, rng.uniform(1.0, 4.0));
        const double side = rng.uniform(0.3, 1.0), tilt = rng.uniform(-0.5, 0.5);
        const double e[3][3] = {{-side, -1.0, -1.0}, {side, -1.0 + tilt, -1.0}, {rng.uniform(-1.0, 1.0) * far_z * 0.5, (-1.0 + tilt * 0.5) * far_z * 0.3, -far_z}};
        Mesh m;
        m.nvar = 2;
        m.nfix = 1;
        const double n = 0.5, f = 2e4;
        double Xs[3], Ys[3], q[3], v0[3], v1[3], fx[3];
        for (int i = 0; i < 3; ++i) {
            const float vv[2] = {static_cast<float>(e[i][0]), static_cast<float>(-e[i][2])};   // world x, distance
            const std::int32_t fv[1] = {static_cast<std::int32_t>(std::lround(-e[i][2] * 64.0))};   // distance, Q.6
            const float cz = static_cast<float>(e[i][2] * (f + n) / (n - f) + 2.0 * f * n / (n - f));
            m.add(static_cast<float>(e[i][0]), static_cast<float>(e[i][1]), cz, static_cast<float>(-e[i][2]), vv, fv);
            v0[i] = static_cast<double>(vv[0]);
            v1[i] = static_cast<double>(vv[1]);
            fx[i] = fv[0];
        }
        m.tri(0, 1, 2);
        pr::RasterState st;
        st.viewport = vp;
        const pr::DrawCall call = make_call(m, img.color(), nullptr, st);
        std::int32_t fan[6 * pr::kMaxClipVertices];
        std::int32_t nf = 0;
        REQUIRE(tr.r.snapped_triangles(call, fan, pr::kMaxClipVertices, &nf) == Status::ok);
        REQUIRE(nf == 1);   // the scenes stay inside the clip volume and the guard band
        for (int i = 0; i < 3; ++i) {
            Xs[i] = fan[2 * i] / 256.0;
            Ys[i] = fan[2 * i + 1] / 256.0;
            q[i] = 1.0 / static_cast<double>(m.pos[static_cast<std::size_t>(4 * i + 3)]);
        }
        const double qv0[3] = {q[0] * v0[0], q[1] * v0[1], q[2] * v0[2]};
        const double qv1[3] = {q[0] * v1[0], q[1] * v1[1], q[2] * v1[2]};
        const double qmax = std::max(q[0], std::max(q[1], q[2]));
        const double qn[3] = {q[0] / qmax, q[1] / qmax, q[2] / qmax};
        const double qnv0[3] = {qn[0] * v0[0], qn[1] * v0[1], qn[2] * v0[2]};
        const double qnv1[3] = {qn[0] * v1[0], qn[1] * v1[1], qn[2] * v1[2]};
        const RefPlane Pq = ref_plane(Xs, Ys, qn), Pv0 = ref_plane(Xs, Ys, qnv0), Pv1 = ref_plane(Xs, Ys, qnv1);
        const double qnf[3] = {qn[0] * fx[0], qn[1] * fx[1], qn[2] * fx[2]};
        const RefPlane Pf = ref_plane(Xs, Ys, qnf);
        (void)qv0;
        (void)qv1;

        for (auto& s : samples) s = persp_scalar::CaptureShader::Sample{0, 0, 0, 0, 0, 0, 0};
        const persp_scalar::CaptureShader shader{samples.data(), W};
        REQUIRE(tr.r.draw(call, persp_scalar::tile_kernel(shader)) == Status::ok);

        for (std::int32_t y = 0; y < H; ++y)
            for (std::int32_t x = 0; x < W; ++x) {
                const auto& s = samples[static_cast<std::size_t>(y * W + x)];
                if (s.hits == 0) continue;
                CHECK(s.hits == 1);
                ++checked;
                const double cx = x + 0.5, cy = y + 0.5;
                const double qq = Pq.at(cx, cy);
                const double r0 = Pv0.at(cx, cy) / qq, r1 = Pv1.at(cx, cy) / qq;
                // Bound: 2^-21 (|v| Mq + Mv) / q (float planes, tile-relative, one divide).
                for (int k = 0; k < 2; ++k) {
                    const RefPlane& Pv = k == 0 ? Pv0 : Pv1;
                    const double ref = k == 0 ? r0 : r1;
                    const double got = static_cast<double>(k == 0 ? s.v0 : s.v1);
                    const double bound = std::ldexp(1.0, -21) *
                                         (std::fabs(ref) * plane_mag(Pq, cx, cy) + plane_mag(Pv, cx, cy)) / qq;
                    const double err = std::fabs(got - ref);
                    worst_ratio = std::max(worst_ratio, err / bound);
                    if (err > bound) ++bad;
                }
                // w delivered to the shader is the clip w.
                const double w_ref = 1.0 / (qq * qmax);
                if (std::fabs(static_cast<double>(s.w) - w_ref) > 1e-3 * w_ref) ++bad;
                // Analytic: the eye ray through the pixel centre meets the plane of the three
                // eye-space points; distance = -z of that point.
                {
                    const double ndx = (cx / (W * 0.5)) - 1.0, ndy = 1.0 - cy / (H * 0.5);
                    const double dir[3] = {ndx, ndy, -1.0};
                    const double a[3] = {e[1][0] - e[0][0], e[1][1] - e[0][1], e[1][2] - e[0][2]};
                    const double b[3] = {e[2][0] - e[0][0], e[2][1] - e[0][1], e[2][2] - e[0][2]};
                    const double nrm[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
                    const double t = (nrm[0] * e[0][0] + nrm[1] * e[0][1] + nrm[2] * e[0][2]) /
                                     (nrm[0] * dir[0] + nrm[1] * dir[1] + nrm[2] * dir[2]);
                    const double dist = t;   // -z of t * dir
                    // Snapping moves vertices by <= 1/512 px; the relative effect on the
                    // distance grows with it: bound 2e-3 relative plus 2 units of the bound above.
                    // Snapping moves each vertex by <= 2^-9 px: the interpolated value can move
                    // by about that much times its screen gradient (4x margin for the three
                    // vertices and the perspective curvature).
                    const double grad = std::fabs(static_cast<double>(s.dx0)) * 0.0 +
                                        std::hypot((Pv1.at(cx + 0.01, cy) / Pq.at(cx + 0.01, cy) - r1) / 0.01,
                                                   (Pv1.at(cx, cy + 0.01) / Pq.at(cx, cy + 0.01) - r1) / 0.01);
                    const double err = std::fabs(static_cast<double>(s.v1) - dist);
                    const double abound = 4.0 * std::ldexp(1.0, -9) * grad + 1e-5 * dist;
                    worst_analytic = std::max(worst_analytic, err / abound);
                    if (err > abound) ++bad_analytic;
                }
                // Integer-only form: distance in Q.6. Bound (docs/raster.md):
                // (|f1 - f0| + |f2 - f0|) (2^-16 + 2^-23 w_max / w_min) + 1 LSB, against the
                // exact double value of the same fixed inputs (fx), not the float ones.
                {
                    const double ref = Pf.at(cx, cy) / qq;
                    const double span = std::fabs(fx[1] - fx[0]) + std::fabs(fx[2] - fx[0]);
                    const double wratio = qmax / std::min(q[0], std::min(q[1], q[2]));
                    const double bound = span * (std::ldexp(1.0, -16) + std::ldexp(1.0, -23) * wratio) + 1.0;
                    const double err = std::fabs(static_cast<double>(s.f0) - ref);
                    worst_fixed_ratio = std::max(worst_fixed_ratio, err / bound);
                    if (err > bound) ++bad_fixed;
                }
                // Derivatives d v0 / dx, d v0 / dy per pixel against the exact derivative of
                // the double reference.
                {
                    const double dref = (Pv0.dx - r0 * Pq.dx) / qq;   // d(p/q)/dx, exact
                    const double dyref = (Pv0.dy - r0 * Pq.dy) / qq;
                    // Float evaluation of (dp/dx - v dq/dx) / q: cancellation error 2^-20 of
                    // the terms, plus the error of v times dq/dx / q.
                    const double ev = std::fabs(static_cast<double>(s.v0) - r0);
                    const double bound = 1e-4 * (std::fabs(dref) + std::fabs(dyref)) +
                                         (std::ldexp(1.0, -20) * (std::fabs(Pv0.dx) + std::fabs(Pv0.dy) + std::fabs(r0) * (std::fabs(Pq.dx) + std::fabs(Pq.dy))) +
                                          2.0 * ev * (std::fabs(Pq.dx) + std::fabs(Pq.dy))) / qq;
                    const double err = std::max(std::fabs(static_cast<double>(s.dx0) - dref), std::fabs(static_cast<double>(s.dy0) - dyref));
                    worst_deriv = std::max(worst_deriv, err / bound);
                    if (err > bound) ++bad_deriv;
                }
            }
    }
    MESSAGE("pixels " << checked << ", worst float error / bound " << worst_ratio << ", worst error / bound vs analytic "
                      << worst_analytic << ", worst fixed error / bound " << worst_fixed_ratio
                      << ", worst derivative error / bound " << worst_deriv);
    CHECK(checked > 1000);
    CHECK(bad == 0);
    CHECK(bad_analytic == 0);
    CHECK(bad_fixed == 0);
    CHECK(bad_deriv == 0);
}
