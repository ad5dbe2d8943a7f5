// pixlit-demo: renders the demo scene into memory (RGBA8888 and RGB565), writes PNGs, and a
// contact sheet of the same view through the paths and main rungs, each labelled with its
// measured error against the double-precision reference and its time.
//
//   pixlit-demo [--out PATH] [--sheet PATH] [--width W] [--height H] [--threads N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "font.h"
#include "scene.h"
#include "pixlit/core/color.h"
#include "pixlit/lighting/render.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/image_io.h"
#include "pixlit/platform/threads.h"
#include "pixlit/config.h"

namespace pl = pixlit::lighting;

namespace {

struct Frame {
    std::int32_t width = 0, height = 0;
    std::vector<std::uint8_t> color;
    std::vector<std::uint32_t> depth;
    std::vector<std::uint8_t> workspace;
};

pixlit::Status render_into(Frame& f, const pl::Scene& scene, const pl::RenderOptions& opt,
                           pixlit::PixelFormat format, double* seconds) {
    const std::int32_t bpp = format == pixlit::PixelFormat::rgb565 ? 2 : 4;
    f.color.assign(static_cast<std::size_t>(f.width * f.height * bpp), 0);
    f.depth.assign(static_cast<std::size_t>(f.width * f.height), 0);
    const pixlit::ColorView cv = pixlit::make_color_view(f.color.data(), f.width, f.height, f.width * bpp, format);
    const pixlit::DepthView dv = pixlit::make_depth_view(f.depth.data(), f.width, f.height, f.width * 4,
                                                         pixlit::DepthFormat::d32);
    const std::size_t ws = pl::render_workspace_bytes(scene, opt, f.width, f.height);
    if (f.workspace.size() < ws) f.workspace.resize(ws);
    double best = 1e30;
    pixlit::Status st = pixlit::Status::ok;
    for (int rep = 0; rep < 3; ++rep) {
        pixlit::clear(cv, pixlit::Rgba8{24, 26, 34, 255});
        pixlit::clear(dv, 1.0f);
        const double t0 = pixlit::now_seconds();
        pl::VariantKey missing;
        st = pl::render(scene, opt, cv, &dv, f.workspace.data(), f.workspace.size(), &missing);
        const double t1 = pixlit::now_seconds();
        if (st == pixlit::Status::variant_not_compiled) {
            char name[160];
            pl::format_variant_key(missing, name, sizeof name);
            std::fprintf(stderr, "pixlit-demo: variant not compiled: %s\n", name);
        }
        if (st != pixlit::Status::ok) return st;
        best = t1 - t0 < best ? t1 - t0 : best;
    }
    if (seconds) *seconds = best;
    return st;
}

std::vector<std::uint8_t> to_rgba(const Frame& f, pixlit::PixelFormat format) {
    if (format == pixlit::PixelFormat::rgba8888) return f.color;
    std::vector<std::uint8_t> out(static_cast<std::size_t>(f.width * f.height * 4));
    for (std::int32_t i = 0; i < f.width * f.height; ++i) {
        std::uint16_t p;
        std::memcpy(&p, &f.color[static_cast<std::size_t>(2 * i)], 2);
        const pixlit::Rgba8 c = pixlit::unpack_rgb565(p);
        out[static_cast<std::size_t>(4 * i)] = c.r;
        out[static_cast<std::size_t>(4 * i + 1)] = c.g;
        out[static_cast<std::size_t>(4 * i + 2)] = c.b;
        out[static_cast<std::size_t>(4 * i + 3)] = 255;
    }
    return out;
}

struct ErrorStats {
    int max_diff = 0;
    double rmse = 0, share_over_1 = 0;
};

ErrorStats compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& ref) {
    ErrorStats e;
    double sum = 0;
    std::size_t over = 0, n = a.size() / 4;
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(static_cast<int>(a[4 * i + static_cast<std::size_t>(c)]) -
                                   static_cast<int>(ref[4 * i + static_cast<std::size_t>(c)]));
            sum += static_cast<double>(d * d);
            worst = d > worst ? d : worst;
        }
        if (worst > 1) ++over;
        e.max_diff = worst > e.max_diff ? worst : e.max_diff;
    }
    e.rmse = std::sqrt(sum / static_cast<double>(3 * n));
    e.share_over_1 = 100.0 * static_cast<double>(over) / static_cast<double>(n);
    return e;
}

struct Cell {
    const char* label;
    pl::Path path;
    pl::Rung rung;
    std::int32_t cube_size;
};

}  // namespace

int main(int argc, char** argv) {
    std::string out = "./pixlit-demo.png";
    std::string sheet;
    std::int32_t width = 800, height = 600;
    int threads = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool has_value = i + 1 < argc;
        if (a == "--out" && has_value) out = argv[++i];
        else if (a == "--sheet" && has_value) sheet = argv[++i];
        else if (a == "--width" && has_value) width = std::atoi(argv[++i]);
        else if (a == "--height" && has_value) height = std::atoi(argv[++i]);
        else if (a == "--threads" && has_value) threads = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: pixlit-demo [--out PATH] [--sheet PATH] [--width W] [--height H] [--threads N]\n");
            return 2;
        }
    }
    if (width < 64 || height < 64 || width > 4096 || height > 4096) {
        std::fprintf(stderr, "pixlit-demo: width and height must be in [64, 4096]\n");
        return 2;
    }
    if (sheet.empty()) {
        const std::size_t dot = out.rfind(".png");
        sheet = (dot != std::string::npos && dot + 4 == out.size() ? out.substr(0, dot) : out) + "-sheet.png";
    }
    const std::string out565 = (out.size() > 4 && out.compare(out.size() - 4, 4, ".png") == 0
                                    ? out.substr(0, out.size() - 4) : out) + "-rgb565.png";

    // ---- the main image: texel-matrix path, float exact, RGBA8888 and RGB565 ----------------
    demo::OwnedScene scene;
    demo::build_demo_scene(scene, width, height);
    pl::RenderOptions opt;
    opt.path = pl::Path::texel_matrix;
    opt.rung = pl::Rung::float_exact;
    opt.filter = pl::TexFilter::trilinear;   // the objects carry their mip chains
#if PIXLIT_HAVE_THREADS
    pixlit::ThreadPool pool(threads);
    if (threads > 1) opt.pool = &pool;
#else
    (void)threads;
#endif
    Frame main_frame;
    main_frame.width = width;
    main_frame.height = height;
    double t_main = 0;
    pixlit::Status st = render_into(main_frame, scene.scene, opt, pixlit::PixelFormat::rgba8888, &t_main);
    if (st != pixlit::Status::ok) {
        std::fprintf(stderr, "pixlit-demo: render failed: %s\n", pixlit::status_name(st));
        return 1;
    }
    st = pixlit::write_png(out.c_str(), main_frame.color.data(), width, height, width * 4);
    if (st != pixlit::Status::ok) {
        std::fprintf(stderr, "pixlit-demo: cannot write %s: %s\n", out.c_str(), pixlit::status_name(st));
        return 1;
    }
    std::printf("pixlit-demo: %dx%d RGBA8888, texel-matrix path, float exact, %.2f ms: %s\n", width, height,
                t_main * 1e3, out.c_str());
    Frame f565;
    f565.width = width;
    f565.height = height;
    st = render_into(f565, scene.scene, opt, pixlit::PixelFormat::rgb565, nullptr);
    if (st == pixlit::Status::ok) {
        const std::vector<std::uint8_t> rgba = to_rgba(f565, pixlit::PixelFormat::rgb565);
        st = pixlit::write_png(out565.c_str(), rgba.data(), width, height, width * 4);
    }
    if (st != pixlit::Status::ok) {
        std::fprintf(stderr, "pixlit-demo: RGB565 render failed: %s\n", pixlit::status_name(st));
        return 1;
    }
    std::printf("pixlit-demo: the same into an RGB565 buffer (rounded to 5/6/5 bits, no dither): %s\n", out565.c_str());

    // ---- the contact sheet ---------------------------------------------------------------
    const std::int32_t cw = width / 2, ch = height / 2;
    demo::OwnedScene cell_scene;
    demo::build_demo_scene(cell_scene, cw, ch);
    const Cell cells[] = {
        {"reference (double)", pl::Path::reference, pl::Rung::float_exact, 64},
        {"per-vertex gouraud", pl::Path::per_vertex, pl::Rung::float_exact, 64},
        {"surface-local float exact", pl::Path::surface_local, pl::Rung::float_exact, 64},
        {"texel matrix float exact", pl::Path::texel_matrix, pl::Rung::float_exact, 64},
        {"texel matrix float fast", pl::Path::texel_matrix, pl::Rung::float_fast, 64},
        {"texel matrix cube map 32", pl::Path::texel_matrix, pl::Rung::cube_map, 32},
        {"surface-local newton rc", pl::Path::surface_local, pl::Rung::combiner_newton, 64},
        {"surface-local combiners", pl::Path::surface_local, pl::Rung::register_combiners, 64},
        {"texel matrix none", pl::Path::texel_matrix, pl::Rung::none, 64},
    };
    const int cols = 3, rows = 3;
    const std::int32_t sw = cw * cols, sh = ch * rows;
    std::vector<std::uint8_t> sheet_px(static_cast<std::size_t>(sw * sh * 4), 0);
    std::vector<std::uint8_t> ref;
    Frame cf;
    cf.width = cw;
    cf.height = ch;
    for (int i = 0; i < rows * cols; ++i) {
        pl::RenderOptions o = opt;
        o.path = cells[i].path;
        o.rung = cells[i].rung;
        o.cube_size = cells[i].cube_size;
        double t = 0;
        st = render_into(cf, cell_scene.scene, o, pixlit::PixelFormat::rgba8888, &t);
        if (st != pixlit::Status::ok) {
            std::fprintf(stderr, "pixlit-demo: %s failed: %s\n", cells[i].label, pixlit::status_name(st));
            return 1;
        }
        if (i == 0) ref = cf.color;
        const ErrorStats e = compare(cf.color, ref);
        const int cx = (i % cols) * cw, cy = (i / cols) * ch;
        for (std::int32_t y = 0; y < ch; ++y)
            std::memcpy(&sheet_px[static_cast<std::size_t>(((cy + y) * sw + cx) * 4)],
                        &cf.color[static_cast<std::size_t>(y * cw * 4)], static_cast<std::size_t>(cw * 4));
        char line[96];
        demo::draw_text(sheet_px.data(), sw, sh, sw * 4, cx + 6, cy + 6, cells[i].label, 2, 0xFFFFFF);
        std::snprintf(line, sizeof line, "max %d rmse %.2f >1: %.1f%%", e.max_diff, e.rmse, e.share_over_1);
        demo::draw_text(sheet_px.data(), sw, sh, sw * 4, cx + 6, cy + ch - 40, line, 2, 0xFFE080);
        std::snprintf(line, sizeof line, "%.2f ms", t * 1e3);
        demo::draw_text(sheet_px.data(), sw, sh, sw * 4, cx + 6, cy + ch - 20, line, 2, 0xA0E0FF);
        std::printf("  %-28s max %3d  rmse %6.3f  >1 LSB %5.1f%%  %7.2f ms\n", cells[i].label, e.max_diff, e.rmse,
                    e.share_over_1, t * 1e3);
    }
    for (int i = 1; i < cols; ++i)   // thin separators
        for (std::int32_t y = 0; y < sh; ++y) std::memset(&sheet_px[static_cast<std::size_t>((y * sw + i * cw) * 4)], 0, 4);
    for (int j = 1; j < rows; ++j) std::memset(&sheet_px[static_cast<std::size_t>(j * ch * sw * 4)], 0, static_cast<std::size_t>(sw * 4));
    st = pixlit::write_png(sheet.c_str(), sheet_px.data(), sw, sh, sw * 4);
    if (st != pixlit::Status::ok) {
        std::fprintf(stderr, "pixlit-demo: cannot write %s: %s\n", sheet.c_str(), pixlit::status_name(st));
        return 1;
    }
    std::printf("pixlit-demo: contact sheet (paths and rungs, error vs reference, time): %s\n", sheet.c_str());
    return 0;
}
