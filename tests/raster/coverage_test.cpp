// Test 1 of issue 3: the raster against a brute-force reference (exact 64-bit edge functions
// at every pixel centre, same snapping and top-left rule) on a seeded stream of triangles of
// every class; coverage must match exactly, depth within its stated bound.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "raster_test_util.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;
using namespace pixlit::test;
using namespace pixlit::test::raster;

namespace {

enum class TriClass { small, subpixel, sliver, large, huge, on_centres, axis_aligned, perspective, kCount };

const char* class_name(TriClass c) {
    switch (c) {
        case TriClass::small: return "small";
        case TriClass::subpixel: return "subpixel";
        case TriClass::sliver: return "sliver";
        case TriClass::large: return "large";
        case TriClass::huge: return "huge";
        case TriClass::on_centres: return "on_centres";
        case TriClass::axis_aligned: return "axis_aligned";
        case TriClass::perspective: return "perspective";
        default: return "?";
    }
}

// A frame position in pixels on the 1/256 grid (so that it survives the float round trip
// through NDC exactly with a 256 x 256 viewport).
double grid(Rng& rng, double lo, double hi) {
    return std::floor(rng.uniform(lo, hi) * 256.0) / 256.0;
}

struct GenTri {
    double fx[3], fy[3];   // frame positions (w = 1 classes)
    float clip[3][4];
    bool w_one = true;
};

GenTri generate(Rng& rng, TriClass c, const Rect& vp) {
    GenTri g;
    const double W = vp.width, H = vp.height;
    auto centre_x = [&]() { return grid(rng, -8.0, W + 8.0); };
    auto centre_y = [&]() { return grid(rng, -8.0, H + 8.0); };
    switch (c) {
        case TriClass::small: {
            const double cx = centre_x(), cy = centre_y();
            for (int i = 0; i < 3; ++i) {
                g.fx[i] = cx + grid(rng, -4.0, 4.0);
                g.fy[i] = cy + grid(rng, -4.0, 4.0);
            }
            break;
        }
        case TriClass::subpixel: {
            const double cx = centre_x(), cy = centre_y();
            for (int i = 0; i < 3; ++i) {
                g.fx[i] = cx + grid(rng, -0.6, 0.6);
                g.fy[i] = cy + grid(rng, -0.6, 0.6);
            }
            break;
        }
        case TriClass::sliver: {
            const double x0 = centre_x(), y0 = centre_y();
            const double ang = rng.uniform(0.0, 6.283185307179586);
            const double len = rng.uniform(5.0, 300.0);
            g.fx[0] = x0;
            g.fy[0] = y0;
            g.fx[1] = std::floor((x0 + len * std::cos(ang)) * 256.0) / 256.0;
            g.fy[1] = std::floor((y0 + len * std::sin(ang)) * 256.0) / 256.0;
            const double t = rng.uniform01();
            g.fx[2] = std::floor((x0 + t * (g.fx[1] - x0) + rng.uniform(-0.05, 0.05)) * 256.0) / 256.0;
            g.fy[2] = std::floor((y0 + t * (g.fy[1] - y0) + rng.uniform(-0.05, 0.05)) * 256.0) / 256.0;
            break;
        }
        case TriClass::large:
            for (int i = 0; i < 3; ++i) {
                g.fx[i] = grid(rng, -W, 2.0 * W);
                g.fy[i] = grid(rng, -H, 2.0 * H);
            }
            break;
        case TriClass::on_centres: {
            const double cx = std::floor(rng.uniform(0.0, W)), cy = std::floor(rng.uniform(0.0, H));
            for (int i = 0; i < 3; ++i) {
                g.fx[i] = cx + std::floor(rng.uniform(-12.0, 12.0)) + 0.5;
                g.fy[i] = cy + std::floor(rng.uniform(-12.0, 12.0)) + 0.5;
            }
            break;
        }
        case TriClass::axis_aligned: {
            const double x0 = centre_x(), y0 = centre_y();
            const double dx = grid(rng, -40.0, 40.0), dy = grid(rng, -40.0, 40.0);
            g.fx[0] = x0;
            g.fy[0] = y0;
            g.fx[1] = x0 + dx;
            g.fy[1] = y0;
            g.fx[2] = rng.coin() ? x0 : x0 + dx;
            g.fy[2] = y0 + dy;
            break;
        }
        case TriClass::huge:
        case TriClass::perspective: {
            g.w_one = false;
            for (int i = 0; i < 3; ++i) {
                float w;
                float s;
                if (c == TriClass::huge) {
                    const int kind = rng.uniform_i32(0, 3);
                    s = kind == 0 ? 1e30f : (kind == 1 ? 1e6f : 400.0f);
                    w = kind == 0 ? rng.uniformf(-1e30f, 1e30f) : rng.uniformf(-2.0f, 4.0f);
                } else {
                    s = 3.0f;
                    w = rng.uniformf(0.05f, 10.0f);
                }
                g.clip[i][0] = rng.uniformf(-s, s);
                g.clip[i][1] = rng.uniformf(-s, s);
                g.clip[i][2] = rng.uniformf(-1.0f, 1.0f) * (c == TriClass::huge ? 3.0f : std::fabs(w));
                g.clip[i][3] = w;
            }
            return g;
        }
        default: break;
    }
    for (int i = 0; i < 3; ++i) {
        g.clip[i][0] = ndc_x(g.fx[i], vp);
        g.clip[i][1] = ndc_y(g.fy[i], vp);
        g.clip[i][2] = rng.uniformf(-1.0f, 1.0f);
        g.clip[i][3] = 1.0f;
    }
    return g;
}

}  // namespace

TEST_CASE("raster: coverage and depth match the brute-force reference on seeded triangles") {
#if defined(PIXLIT_TEST_EMULATED)
    const std::int64_t total = scaled_count(20000, 2000);   // qemu-user: 20k; QEMU board: 2k
#else
    const std::int64_t total = scaled_count(100000, 2000);
#endif
    const Rect vp{0, 0, 256, 256};
    // An odd-sized view smaller than the viewport: the view clips, not the viewport.
    const std::int32_t VW = 203, VH = 157;
    Image img(VW, VH);
    TestRasterizer tr;
    Rng rng(0x5eed0001u);
    const std::vector<Isa> isas = supported_isas();
    pr::RasterState st;
    st.viewport = vp;
    st.depth_func = pr::DepthFunc::always;
    std::int64_t mismatches = 0, depth_bad = 0, overlaps = 0, pixels_checked = 0, covered = 0;
    std::int64_t snap_bad = 0;
    double worst_depth_ratio = 0.0;
    std::int64_t per_class[static_cast<int>(TriClass::kCount)] = {};
    std::vector<std::int32_t> fan(6 * pr::kMaxClipVertices);
    std::vector<std::uint8_t> ref_count(static_cast<std::size_t>(VW) * VH);

    for (std::int64_t t = 0; t < total; ++t) {
        const int r = rng.uniform_i32(0, 99);
        const TriClass c = r < 20   ? TriClass::small
                           : r < 30 ? TriClass::subpixel
                           : r < 45 ? TriClass::sliver
                           : r < 55 ? TriClass::large
                           : r < 65 ? TriClass::huge
                           : r < 77 ? TriClass::on_centres
                           : r < 89 ? TriClass::axis_aligned
                                    : TriClass::perspective;
        ++per_class[static_cast<int>(c)];
        const GenTri g = generate(rng, c, vp);
        Mesh m;
        for (int i = 0; i < 3; ++i) m.add(g.clip[i][0], g.clip[i][1], g.clip[i][2], g.clip[i][3]);
        m.tri(0, 1, 2);
        DepthView dv = img.depth_view();
        const pr::DrawCall call = make_call(m, img.color(), &dv, st);
        std::int32_t nfan = 0;
        REQUIRE(tr.r.snapped_triangles(call, fan.data(), pr::kMaxClipVertices, &nfan) == Status::ok);
        const Isa isa = isas[static_cast<std::size_t>(t) % isas.size()];
        REQUIRE(draw_flat(tr.r, call, 0xFFFFFFFFu, isa) == Status::ok);

        // Snapping of unclipped w = 1 triangles: round(frame * 256) exactly.
        if (g.w_one && nfan == 1) {
            bool same = true;
            for (int i = 0; i < 3; ++i) {
                // The raster may reorder vertices: compare as sets.
                bool found = false;
                for (int j = 0; j < 3; ++j)
                    found = found || (fan[static_cast<std::size_t>(2 * j)] == ref_snap(g.fx[i]) &&
                                      fan[static_cast<std::size_t>(2 * j + 1)] == ref_snap(g.fy[i]));
                same = same && found;
            }
            if (!same) ++snap_bad;
        }

        // Region to check: the bounding box of every fan triangle, inside the view.
        std::int64_t bx0 = VW, by0 = VH, bx1 = -1, by1 = -1;
        std::vector<SnappedTri> tris(static_cast<std::size_t>(nfan));
        for (std::int32_t k = 0; k < nfan; ++k) {
            for (int i = 0; i < 3; ++i) {
                tris[static_cast<std::size_t>(k)].X[i] = fan[static_cast<std::size_t>(6 * k + 2 * i)];
                tris[static_cast<std::size_t>(k)].Y[i] = fan[static_cast<std::size_t>(6 * k + 2 * i + 1)];
                bx0 = std::min<std::int64_t>(bx0, tris[static_cast<std::size_t>(k)].X[i] / 256 - 1);
                bx1 = std::max<std::int64_t>(bx1, tris[static_cast<std::size_t>(k)].X[i] / 256 + 1);
                by0 = std::min<std::int64_t>(by0, tris[static_cast<std::size_t>(k)].Y[i] / 256 - 1);
                by1 = std::max<std::int64_t>(by1, tris[static_cast<std::size_t>(k)].Y[i] / 256 + 1);
            }
        }
        bx0 = std::max<std::int64_t>(bx0, 0);
        by0 = std::max<std::int64_t>(by0, 0);
        bx1 = std::min<std::int64_t>(bx1, VW - 1);
        by1 = std::min<std::int64_t>(by1, VH - 1);

        // Exact depth plane for unclipped w = 1 triangles (snapped positions, window z).
        const bool check_depth = g.w_one && nfan == 1;
        double zp[3] = {0, 0, 0}, zdx = 0, zdy = 0, X0 = 0, Y0 = 0;
        if (check_depth) {
            // Match the (possibly reordered) snapped vertices to the generated ones.
            const SnappedTri& s = tris[0];
            double zw[3] = {0.0, 0.0, 0.0};
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    if (s.X[i] == ref_snap(g.fx[j]) && s.Y[i] == ref_snap(g.fy[j]))
                        zw[i] = 0.5 * (static_cast<double>(g.clip[j][2]) + 1.0);
            const double dX1 = static_cast<double>(s.X[1] - s.X[0]), dY1 = static_cast<double>(s.Y[1] - s.Y[0]);
            const double dX2 = static_cast<double>(s.X[2] - s.X[0]), dY2 = static_cast<double>(s.Y[2] - s.Y[0]);
            const double area = dX1 * dY2 - dX2 * dY1;
            zdx = ((zw[1] - zw[0]) * dY2 - (zw[2] - zw[0]) * dY1) / area * 256.0;   // per pixel
            zdy = ((zw[2] - zw[0]) * dX1 - (zw[1] - zw[0]) * dX2) / area * 256.0;
            zp[0] = zw[0];
            X0 = static_cast<double>(s.X[0]) / 256.0;
            Y0 = static_cast<double>(s.Y[0]) / 256.0;
        }
        // Stated bound (docs/raster.md): 2^-21 (1 + 64 (|dz/dx| + |dz/dy|)) per pixel.
        const double zbound = std::ldexp(1.0, -21) * (1.0 + 64.0 * (std::fabs(zdx) + std::fabs(zdy)));

        for (std::int64_t y = by0; y <= by1; ++y)
            for (std::int64_t x = bx0; x <= bx1; ++x) {
                const auto px = static_cast<std::int32_t>(x), py = static_cast<std::int32_t>(y);
                int n = 0;
                for (const SnappedTri& s : tris) n += ref_covers(s, px, py) ? 1 : 0;
                if (n > 1) {
                    if (overlaps == 0) {
                        MESSAGE("overlap tri " << t << " class " << class_name(c) << " nfan " << nfan);
                        for (int i = 0; i < 3; ++i)
                            MESSAGE("clip " << g.clip[i][0] << " " << g.clip[i][1] << " " << g.clip[i][2] << " " << g.clip[i][3]);
                        for (const SnappedTri& s : tris)
                            MESSAGE("fan " << s.X[0] << "," << s.Y[0] << "  " << s.X[1] << "," << s.Y[1] << "  " << s.X[2] << "," << s.Y[2]);
                    }
                    ++overlaps;
                }
                const bool got = img.at(px, py) != 0u;
                ++pixels_checked;
                if (got != (n > 0)) {
                    if (mismatches < 5)
                        MESSAGE("mismatch class " << class_name(c) << " tri " << t << " pixel " << px << ","
                                                  << py << " raster " << got << " reference " << n
                                                  << " isa " << isa_name(isa));
                    ++mismatches;
                }
                if (got) {
                    ++covered;
                    if (check_depth) {
                        const double ze = zp[0] + zdx * (px + 0.5 - X0) + zdy * (py + 0.5 - Y0);
                        const double zc = std::min(1.0, std::max(0.0, ze));
                        const double err = std::fabs(static_cast<double>(img.z(px, py)) - zc);
                        worst_depth_ratio = std::max(worst_depth_ratio, err / zbound);
                        if (err > zbound) ++depth_bad;
                    }
                    img.at(px, py) = 0u;
                }
            }
        // Stray writes would survive the per-box clear: sweep the whole image now and then.
        if (t % 997 == 0) {
            std::int64_t stray = 0;
            for (std::uint32_t v : img.rgba) stray += v != 0u ? 1 : 0;
            CHECK(stray == 0);
            std::fill(img.rgba.begin(), img.rgba.end(), 0u);
        }
    }
    MESSAGE("triangles " << total << ", pixels checked " << pixels_checked << ", covered " << covered
                         << ", worst depth error / bound " << worst_depth_ratio);
    for (int k = 0; k < static_cast<int>(TriClass::kCount); ++k)
        CHECK(per_class[k] > total / 50);
    CHECK(covered > total);   // the stream really draws something
    CHECK(mismatches == 0);
    CHECK(overlaps == 0);
    CHECK(depth_bad == 0);
    CHECK(snap_bad == 0);
}
