// pixlit-bench-perpixel: the per-pixel trade-off table. For quad-dir, quad-dir diffuse-only
// and quad-spot (full-screen quads, brick normal map 256x256 tiled 3x2), every (path, rung)
// pair this build compiled (compiled_variant()), in two texture settings: trilinear with a
// box-filtered mip chain (the main one) and nearest without mipmaps. Per row: error against
// the double-precision reference in the same setting (max per-channel difference in 8-bit
// units, RMSE, PSNR, share of pixels more than 1 LSB off), ns/pixel and Mpixel/s from the
// render thread's CPU time (1 thread: what the core spent, robust on a shared machine), and
// wall-clock Mpixel/s on 1 and 2 threads, for each SIMD kernel this CPU runs.
//
//   pixlit-bench-perpixel [--quick] [--json] [--filter trilinear|nearest|bilinear|both]
//                         [--path P] [--rung R] [--scene S] [--isa I] [--reps N]
//                         [--width W --height H]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>
#if defined(__unix__) || defined(__APPLE__)
#include <time.h>
#define PP_BENCH_THREAD_CPU 1
#endif

#include "scene.h"
#include "pixlit/config.h"
#include "pixlit/core/color.h"
#include "pixlit/lighting/render.h"
#include "pixlit/lighting/sampling.h"
#include "pixlit/lighting/variant.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/cpu.h"
#include "../support/quad_bench.h"
#if PIXLIT_HAVE_THREADS
#include "pixlit/platform/threads.h"
#endif

namespace pl = pixlit::lighting;

namespace {

const char* isa_label(pixlit::Isa i) {
    switch (i) {
        case pixlit::Isa::scalar: return "scalar";
        case pixlit::Isa::sse2: return "sse2";
        case pixlit::Isa::avx2: return "avx2";
        case pixlit::Isa::neon: return "neon";
        case pixlit::Isa::avx512: return "avx512";
    }
    return "?";
}

struct Target {
    std::int32_t w, h;
    std::vector<std::uint8_t> px;
    std::vector<std::uint32_t> depth;
    std::vector<std::uint8_t> ws;
};

// CPU time of this thread: on a shared machine a 1-thread render's CPU time is what the
// core spent on it (wall time also counts the time other processes had the core).
double thread_cpu_seconds() {
#ifdef PP_BENCH_THREAD_CPU
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
#else
    return pixlit::now_seconds();
#endif
}

pixlit::Status run(Target& t, const pl::Scene& s, const pl::RenderOptions& o, int reps, double* best,
                   double* best_cpu = nullptr) {
    const pixlit::ColorView cv = pixlit::make_color_view(t.px.data(), t.w, t.h, t.w * 4, pixlit::PixelFormat::rgba8888);
    const pixlit::DepthView dv = pixlit::make_depth_view(t.depth.data(), t.w, t.h, t.w * 4, pixlit::DepthFormat::d32);
    const std::size_t need = pl::render_workspace_bytes(s, o, t.w, t.h);
    if (t.ws.size() < need) t.ws.resize(need);
    *best = 1e30;
    if (best_cpu != nullptr) *best_cpu = 1e30;
    for (int r = 0; r < reps; ++r) {
        pixlit::clear(cv, pixlit::Rgba8{0, 0, 0, 255});
        pixlit::clear(dv, 1.0f);
        const double c0 = thread_cpu_seconds();
        const double t0 = pixlit::now_seconds();
        const pixlit::Status st = pl::render(s, o, cv, &dv, t.ws.data(), t.ws.size());
        const double t1 = pixlit::now_seconds();
        const double c1 = thread_cpu_seconds();
        if (st != pixlit::Status::ok) return st;
        if (t1 - t0 < *best) *best = t1 - t0;
        if (best_cpu != nullptr && c1 - c0 < *best_cpu) *best_cpu = c1 - c0;
    }
    return pixlit::Status::ok;
}

struct Err {
    int max_diff = 0;
    double rmse = 0, psnr = 0, over1 = 0;
};

Err compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& ref) {
    Err e;
    double sum = 0;
    std::size_t over = 0;
    const std::size_t n = a.size() / 4;
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int d = std::abs(static_cast<int>(a[4 * i + c]) - static_cast<int>(ref[4 * i + c]));
            sum += static_cast<double>(d * d);
            worst = d > worst ? d : worst;
        }
        over += worst > 1 ? 1u : 0u;
        e.max_diff = worst > e.max_diff ? worst : e.max_diff;
    }
    e.rmse = std::sqrt(sum / static_cast<double>(3 * n));
    e.psnr = e.rmse > 0 ? 20.0 * std::log10(255.0 / e.rmse) : 99.0;
    e.over1 = 100.0 * static_cast<double>(over) / static_cast<double>(n);
    return e;
}

struct Config {
    pl::Path path;
    pl::Rung rung;
    bool per_pixel_attenuation = true;
};

// Every compiled (path, rung) pair, in path then rung order, and the per-vertex attenuation
// row of texel_matrix/float_exact.
std::vector<Config> compiled_configs() {
    bool have[pl::kPathCount][pl::kRungCount] = {};
    for (std::size_t i = 0; i < pl::compiled_variant_count(); ++i) {
        const pl::VariantKey k = pl::compiled_variant(i);
        have[static_cast<int>(k.path)][static_cast<int>(k.rung)] = true;
    }
    std::vector<Config> out;
    for (int p = 0; p < pl::kPathCount; ++p)
        for (int r = 0; r < pl::kRungCount; ++r) {
            if (!have[p][r]) continue;
            out.push_back({static_cast<pl::Path>(p), static_cast<pl::Rung>(r), true});
            if (static_cast<pl::Path>(p) == pl::Path::texel_matrix && static_cast<pl::Rung>(r) == pl::Rung::float_exact)
                out.push_back({pl::Path::texel_matrix, pl::Rung::float_exact, false});
        }
    return out;
}

using pixlit::bench::filter_label;

}  // namespace

int main(int argc, char** argv) {
    bool quick = false, json = false;
    std::int32_t w = 1920, h = 1080;
    std::string only_path, only_rung, only_scene, only_isa, filter_arg = "both";
    int reps_arg = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick") quick = true;
        else if (a == "--json") json = true;
        else if (a == "--nearest") filter_arg = "nearest";
        else if (a == "--filter" && i + 1 < argc) filter_arg = argv[++i];
        else if (a == "--width" && i + 1 < argc) w = std::atoi(argv[++i]);
        else if (a == "--height" && i + 1 < argc) h = std::atoi(argv[++i]);
        else if (a == "--path" && i + 1 < argc) only_path = argv[++i];
        else if (a == "--rung" && i + 1 < argc) only_rung = argv[++i];
        else if (a == "--scene" && i + 1 < argc) only_scene = argv[++i];
        else if (a == "--isa" && i + 1 < argc) only_isa = argv[++i];
        else if (a == "--reps" && i + 1 < argc) reps_arg = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr,
                         "usage: pixlit-bench-perpixel [--quick] [--json] [--filter trilinear|nearest|bilinear|both] "
                         "[--path P] [--rung R] [--scene S] [--isa I] [--reps N] [--width W --height H]\n");
            return 2;
        }
    }
    std::vector<pl::TexFilter> filters;
    if (!pixlit::bench::parse_filters(filter_arg, true, &filters)) {
        std::fprintf(stderr, "pixlit-bench-perpixel: unknown --filter %s\n", filter_arg.c_str());
        return 2;
    }
    if (quick) {
        w = 320;
        h = 180;
    }
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192) {
        std::fprintf(stderr, "pixlit-bench-perpixel: bad size %dx%d\n", w, h);
        return 2;
    }
    const int reps = reps_arg > 0 ? reps_arg : (quick ? 1 : 3);
    const std::vector<Config> configs = compiled_configs();
    const struct {
        const char* name;
        demo::QuadScene kind;
    } scenes[] = {{"quad-dir", demo::QuadScene::dir}, {"quad-dir-diffuse", demo::QuadScene::dir_diffuse_only},
                  {"quad-spot", demo::QuadScene::spot}};
    // avx512 beside avx2 (the same bytes), so the pair of rows is the side-by-side ratio of
    // one run.
    const pixlit::Isa isas[] = {pixlit::Isa::scalar, pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::avx512,
                                pixlit::Isa::neon};
    bool isa_known = only_isa.empty();
    for (pixlit::Isa isa : isas) {
        if (only_isa == isa_label(isa)) isa_known = true;
        if (!only_isa.empty() && only_isa != isa_label(isa)) continue;
        if (pixlit::isa_compiled(isa) && !pixlit::isa_supported(isa))
            std::fprintf(stderr, "pixlit-bench-perpixel: isa %s compiled but not run (CPU lacks it or PIXLIT_FORCE_ISA caps it)\n",
                         isa_label(isa));
        else if (!only_isa.empty() && !pixlit::isa_compiled(isa))
            std::fprintf(stderr, "pixlit-bench-perpixel: isa %s not compiled in this build: no rows\n", isa_label(isa));
    }
    if (!isa_known) {
        std::fprintf(stderr, "pixlit-bench-perpixel: unknown --isa %s (scalar sse2 avx2 avx512 neon)\n", only_isa.c_str());
        return 2;
    }
#if PIXLIT_HAVE_THREADS
    pixlit::ThreadPool pool2(2);
    const int max_threads = 2;
#else
    const int max_threads = 1;
#endif
    Target t{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u),
             std::vector<std::uint32_t>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)), {}};
    const double pixels = static_cast<double>(w) * static_cast<double>(h);
    std::string js = "{\"bench\":\"perpixel\",\"width\":" + std::to_string(w) + ",\"height\":" + std::to_string(h) +
                     ",\"filters\":[";
    for (std::size_t f = 0; f < filters.size(); ++f) js += std::string(f ? "," : "") + "\"" + filter_label(filters[f]) + "\"";
    js += "],\"results\":[";
    bool first_json = true;
    // Fastest texel_matrix float_exact kernel, 1 thread (CPU time), main filter: [scene].
    double best_mpix[3] = {};
    if (!json)
        std::printf("%-16s %-9s %-13s %-19s %-6s %4s %6s %6s %6s %7s %8s %8s %8s\n", "scene", "filter", "path", "rung",
                    "isa", "max", "rmse", "psnr", ">1LSB%", "ns/px", "Mpx/s", "wall 1t", "wall 2t");
    for (int si = 0; si < 3; ++si) {
        if (!only_scene.empty() && only_scene != scenes[si].name) continue;
        demo::OwnedScene s;
        demo::build_quad_scene(s, scenes[si].kind, w, h);
        // The normal map's box-filtered chain (normal-map content: renormalised per level).
        const pixlit::TextureView nm = s.objects[0].normal_map;
        pixlit::bench::NormalMapChain mips;
        if (mips.build(nm) != pixlit::Status::ok) {
            std::fprintf(stderr, "pixlit-bench-perpixel: mip chain failed\n");
            return 1;
        }
        for (std::size_t fi = 0; fi < filters.size(); ++fi) {
            const pl::TexFilter filter = filters[fi];
            // Nearest (and bilinear) run without mipmaps, trilinear with the chain.
            s.objects[0].normal_map_mips = filter == pl::TexFilter::trilinear ? &mips.chain : nullptr;
            pl::RenderOptions ref_opt;
            ref_opt.path = pl::Path::reference;
            ref_opt.filter = filter;
            double tref = 0;
            if (run(t, s.scene, ref_opt, 1, &tref) != pixlit::Status::ok) {
                if (!json)
                    std::printf("%-16s %-9s reference not compiled for this scene: skipped\n", scenes[si].name,
                                filter_label(filter));
                continue;
            }
            const std::vector<std::uint8_t> ref = t.px;
            for (const Config& c : configs) {
                pl::RenderOptions o = ref_opt;
                o.path = c.path;
                o.rung = c.rung;
                o.per_pixel_attenuation = c.per_pixel_attenuation;
                o.isa = pixlit::Isa::scalar;
                // The per-vertex attenuation row only differs where there are local lights.
                if (!c.per_pixel_attenuation && scenes[si].kind != demo::QuadScene::spot) continue;
                if (!only_path.empty() && only_path != pl::path_name(c.path)) continue;
                if (!only_rung.empty() && only_rung != pl::rung_name(c.rung)) continue;
                const char* rung_label = c.per_pixel_attenuation ? pl::rung_name(c.rung) : "float_exact/vtx-att";
                double tt = 0;
                pixlit::Status st = run(t, s.scene, o, 1, &tt);
                if (st == pixlit::Status::variant_not_compiled) continue;   // compiled for other scenes
                if (st != pixlit::Status::ok) {
                    if (!json)
                        std::printf("%-16s %-9s %-13s %-19s (%s)\n", scenes[si].name, filter_label(filter),
                                    pl::path_name(c.path), rung_label, pixlit::status_name(st));
                    continue;
                }
                for (pixlit::Isa isa : isas) {
                    if (!pixlit::isa_supported(isa)) continue;
                    if (c.path == pl::Path::reference && isa != pixlit::Isa::scalar) continue;
                    if (!only_isa.empty() && only_isa != isa_label(isa)) continue;
                    o.isa = isa;
                    double sec[2] = {0, 0}, cpu1 = 0;
                    for (int th = 1; th <= max_threads; ++th) {
#if PIXLIT_HAVE_THREADS
                        o.pool = th == 2 ? &pool2 : nullptr;
#endif
                        st = run(t, s.scene, o, c.path == pl::Path::reference ? 1 : reps, &sec[th - 1],
                                 th == 1 ? &cpu1 : nullptr);
                        if (st != pixlit::Status::ok) break;
                    }
                    o.pool = nullptr;
                    if (st != pixlit::Status::ok) continue;
                    // Each ISA's own image (its last render): equal columns across ISAs are then
                    // a measured result, not one scalar figure copied to every row.
                    const Err e = compare(t.px, ref);
                    const double mpc = pixels / cpu1 / 1e6;
                    const double mp1 = pixels / sec[0] / 1e6;
                    const double mp2 = max_threads > 1 ? pixels / sec[1] / 1e6 : 0.0;
                    if (fi == 0 && c.path == pl::Path::texel_matrix && c.rung == pl::Rung::float_exact &&
                        c.per_pixel_attenuation && mpc > best_mpix[si])
                        best_mpix[si] = mpc;
                    if (!json)
                        std::printf("%-16s %-9s %-13s %-19s %-6s %4d %6.3f %6.2f %6.2f %7.2f %8.1f %8.1f %8.1f\n",
                                    scenes[si].name, filter_label(filter), pl::path_name(c.path), rung_label,
                                    isa_label(isa), e.max_diff, e.rmse, e.psnr, e.over1, cpu1 * 1e9 / pixels, mpc, mp1,
                                    mp2);
                    char buf[640];
                    std::snprintf(buf, sizeof buf,
                                  "%s{\"scene\":\"%s\",\"filter\":\"%s\",\"path\":\"%s\",\"rung\":\"%s\",\"isa\":\"%s\","
                                  "\"max_diff\":%d,\"rmse\":%.4f,\"psnr\":%.2f,\"share_over_1lsb\":%.3f,"
                                  "\"ns_per_pixel\":%.3f,\"mpix_per_s_1t_cpu\":%.2f,\"mpix_per_s_1t\":%.2f,"
                                  "\"mpix_per_s_2t\":%.2f}",
                                  first_json ? "" : ",", scenes[si].name, filter_label(filter), pl::path_name(c.path),
                                  rung_label, isa_label(isa), e.max_diff, e.rmse, e.psnr, e.over1, cpu1 * 1e9 / pixels,
                                  mpc, mp1, mp2);
                    js += buf;
                    first_json = false;
                }
            }
        }
    }
    // The summary compares the two quad-dir scenes; a scene that was filtered out (or whose
    // texel_matrix/float_exact variant is not compiled) has no figure: n/a, JSON null.
    const auto fig = [](double v, char* buf, std::size_t n) {
        if (v > 0.0) std::snprintf(buf, n, "%.2f", v);
        else std::snprintf(buf, n, "null");
        return buf;
    };
    char full_s[32], diff_s[32];
    fig(best_mpix[0], full_s, sizeof full_s);
    fig(best_mpix[1], diff_s, sizeof diff_s);
    char tail[320];
    std::snprintf(tail, sizeof tail,
                  "],\"diffuse_only_vs_full\":{\"scene\":\"quad-dir\",\"filter\":\"%s\",\"path\":\"texel_matrix\","
                  "\"rung\":\"float_exact\",\"full_mpix_per_s\":%s,\"diffuse_only_mpix_per_s\":%s}}",
                  filter_label(filters[0]), full_s, diff_s);
    js += tail;
    if (json) {
        std::printf("%s\n", js.c_str());
    } else if (best_mpix[0] > 0.0 || best_mpix[1] > 0.0) {
        const auto txt = [](double v, char* buf, std::size_t n) {
            if (v > 0.0) std::snprintf(buf, n, "%.1f Mpx/s", v);
            else std::snprintf(buf, n, "n/a");
            return buf;
        };
        txt(best_mpix[0], full_s, sizeof full_s);
        txt(best_mpix[1], diff_s, sizeof diff_s);
        std::printf("\nquad-dir texel_matrix float_exact, %s, best kernel, 1 thread (CPU time): full %s, "
                    "diffuse-only %s\n",
                    filter_label(filters[0]), full_s, diff_s);
    }
    return 0;
}
