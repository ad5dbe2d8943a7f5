// pixlit-bench-perpixel: the per-pixel trade-off table. For quad-dir, quad-dir diffuse-only
// and quad-spot (full-screen quads, brick normal map 256x256 tiled 3x2), every path and rung:
// error against the double-precision reference (max per-channel difference in 8-bit units,
// RMSE, PSNR, share of pixels more than 1 LSB off), ns/pixel and Mpixel/s on 1 and 2 threads,
// for each SIMD kernel this CPU runs.
//
//   pixlit-bench-perpixel [--quick] [--json] [--nearest] [--width W --height H]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "scene.h"
#include "pixlit/config.h"
#include "pixlit/core/color.h"
#include "pixlit/lighting/render.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/cpu.h"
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
    }
    return "?";
}

struct Target {
    std::int32_t w, h;
    std::vector<std::uint8_t> px;
    std::vector<std::uint32_t> depth;
    std::vector<std::uint8_t> ws;
};

pixlit::Status run(Target& t, const pl::Scene& s, const pl::RenderOptions& o, int reps, double* best) {
    const pixlit::ColorView cv = pixlit::make_color_view(t.px.data(), t.w, t.h, t.w * 4, pixlit::PixelFormat::rgba8888);
    const pixlit::DepthView dv = pixlit::make_depth_view(t.depth.data(), t.w, t.h, t.w * 4, pixlit::DepthFormat::d32);
    const std::size_t need = pl::render_workspace_bytes(s, o, t.w, t.h);
    if (t.ws.size() < need) t.ws.resize(need);
    *best = 1e30;
    for (int r = 0; r < reps; ++r) {
        pixlit::clear(cv, pixlit::Rgba8{0, 0, 0, 255});
        pixlit::clear(dv, 1.0f);
        const double t0 = pixlit::now_seconds();
        const pixlit::Status st = pl::render(s, o, cv, &dv, t.ws.data(), t.ws.size());
        const double t1 = pixlit::now_seconds();
        if (st != pixlit::Status::ok) return st;
        if (t1 - t0 < *best) *best = t1 - t0;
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

}  // namespace

int main(int argc, char** argv) {
    bool quick = false, json = false, nearest = false;
    std::int32_t w = 1920, h = 1080;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick") quick = true;
        else if (a == "--json") json = true;
        else if (a == "--nearest") nearest = true;
        else if (a == "--width" && i + 1 < argc) w = std::atoi(argv[++i]);
        else if (a == "--height" && i + 1 < argc) h = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: pixlit-bench-perpixel [--quick] [--json] [--nearest] [--width W --height H]\n");
            return 2;
        }
    }
    if (quick) {
        w = 320;
        h = 180;
    }
    const int reps = quick ? 1 : 3;
    const Config configs[] = {
        {pl::Path::per_vertex, pl::Rung::float_exact},
        {pl::Path::surface_local, pl::Rung::float_exact},
        {pl::Path::surface_local, pl::Rung::float_fast},
        {pl::Path::surface_local, pl::Rung::cube_map},
        {pl::Path::surface_local, pl::Rung::combiner_newton},
        {pl::Path::surface_local, pl::Rung::register_combiners},
        {pl::Path::surface_local, pl::Rung::none},
        {pl::Path::texel_matrix, pl::Rung::float_exact},
        {pl::Path::texel_matrix, pl::Rung::float_exact, false},
        {pl::Path::texel_matrix, pl::Rung::float_fast},
        {pl::Path::texel_matrix, pl::Rung::cube_map},
        {pl::Path::texel_matrix, pl::Rung::none},
        {pl::Path::reference, pl::Rung::float_exact},
    };
    const struct {
        const char* name;
        demo::QuadScene kind;
    } scenes[] = {{"quad-dir", demo::QuadScene::dir}, {"quad-dir-diffuse", demo::QuadScene::dir_diffuse_only},
                  {"quad-spot", demo::QuadScene::spot}};
    const pixlit::Isa isas[] = {pixlit::Isa::scalar, pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::neon};
#if PIXLIT_HAVE_THREADS
    pixlit::ThreadPool pool2(2);
    const int max_threads = 2;
#else
    const int max_threads = 1;
#endif
    Target t{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h * 4)),
             std::vector<std::uint32_t>(static_cast<std::size_t>(w * h)), {}};
    const double pixels = static_cast<double>(w) * static_cast<double>(h);
    std::string js = "{\"bench\":\"perpixel\",\"width\":" + std::to_string(w) + ",\"height\":" + std::to_string(h) +
                     ",\"filter\":\"" + (nearest ? "nearest" : "bilinear") + "\",\"results\":[";
    bool first_json = true;
    double best_mpix[3][2] = {};   // [scene][0: diffuse-only check] fastest tm float_exact avx2 1 thread
    if (!json)
        std::printf("%-17s %-14s %-19s %-6s %4s %6s %6s %6s %8s %9s %9s\n", "scene", "path", "rung", "isa", "max",
                    "rmse", "psnr", ">1LSB%", "ns/px", "Mpx/s 1t", "Mpx/s 2t");
    for (int si = 0; si < 3; ++si) {
        demo::OwnedScene s;
        demo::build_quad_scene(s, scenes[si].kind, w, h);
        pl::RenderOptions ref_opt;
        ref_opt.path = pl::Path::reference;
        ref_opt.filter = nearest ? pl::TexFilter::nearest : pl::TexFilter::bilinear;
        double tref = 0;
        if (run(t, s.scene, ref_opt, 1, &tref) != pixlit::Status::ok) {
            std::fprintf(stderr, "pixlit-bench-perpixel: reference variant of %s not compiled\n", scenes[si].name);
            return 1;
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
            const char* rung_label = c.per_pixel_attenuation ? pl::rung_name(c.rung) : "float_exact/vtx-att";
            double tt = 0;
            pixlit::Status st = run(t, s.scene, o, 1, &tt);
            if (st != pixlit::Status::ok) {
                if (!json) std::printf("%-17s %-14s %-19s (%s)\n", scenes[si].name, pl::path_name(c.path), pl::rung_name(c.rung), pixlit::status_name(st));
                continue;
            }
            const Err e = compare(t.px, ref);
            for (pixlit::Isa isa : isas) {
                if (!pixlit::isa_supported(isa)) continue;
                if (c.path == pl::Path::reference && isa != pixlit::Isa::scalar) continue;
                o.isa = isa;
                double sec[2] = {0, 0};
                for (int th = 1; th <= max_threads; ++th) {
#if PIXLIT_HAVE_THREADS
                    o.pool = th == 2 ? &pool2 : nullptr;
#endif
                    st = run(t, s.scene, o, c.path == pl::Path::reference ? 1 : reps, &sec[th - 1]);
                    if (st != pixlit::Status::ok) break;
                }
                o.pool = nullptr;
                if (st != pixlit::Status::ok) continue;
                const double mp1 = pixels / sec[0] / 1e6;
                const double mp2 = max_threads > 1 ? pixels / sec[1] / 1e6 : 0.0;
                if (c.path == pl::Path::texel_matrix && c.rung == pl::Rung::float_exact && c.per_pixel_attenuation &&
                    mp1 > best_mpix[si][0])
                    best_mpix[si][0] = mp1;
                if (!json)
                    std::printf("%-17s %-14s %-19s %-6s %4d %6.3f %6.2f %6.2f %8.2f %9.1f %9.1f\n", scenes[si].name,
                                pl::path_name(c.path), rung_label, isa_label(isa), e.max_diff, e.rmse, e.psnr,
                                e.over1, sec[0] * 1e9 / pixels, mp1, mp2);
                char buf[512];
                std::snprintf(buf, sizeof buf,
                              "%s{\"scene\":\"%s\",\"path\":\"%s\",\"rung\":\"%s\",\"isa\":\"%s\",\"max_diff\":%d,"
                              "\"rmse\":%.4f,\"psnr\":%.2f,\"share_over_1lsb\":%.3f,\"ns_per_pixel\":%.3f,"
                              "\"mpix_per_s_1t\":%.2f,\"mpix_per_s_2t\":%.2f}",
                              first_json ? "" : ",", scenes[si].name, pl::path_name(c.path), rung_label,
                              isa_label(isa), e.max_diff, e.rmse, e.psnr, e.over1, sec[0] * 1e9 / pixels, mp1, mp2);
                js += buf;
                first_json = false;
            }
        }
    }
    char tail[256];
    std::snprintf(tail, sizeof tail,
                  "],\"diffuse_only_vs_full\":{\"scene\":\"quad-dir\",\"path\":\"texel_matrix\",\"rung\":\"float_exact\","
                  "\"full_mpix_per_s\":%.2f,\"diffuse_only_mpix_per_s\":%.2f}}",
                  best_mpix[0][0], best_mpix[1][0]);
    js += tail;
    if (json) std::printf("%s\n", js.c_str());
    else
        std::printf("\nquad-dir texel_matrix float_exact, best kernel, 1 thread: full %.1f Mpx/s, diffuse-only %.1f Mpx/s\n",
                    best_mpix[0][0], best_mpix[1][0]);
    return 0;
}
