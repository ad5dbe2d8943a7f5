// pixlit-bench-core: the frame clears an application calls every frame (pixlit::clear of
// a ColorView in every pixel format and of a DepthView in every depth format), each next to
// memset of the same bytes in the same run, as ns per pixel, GB/s and the fraction of the
// memset rate. Two frame sizes: 1920x1080 and 320x240 (an embedded frame). Prints a table;
// --json prints one JSON object; --quick runs a tenth of the repetitions. Exit status 1 if a
// clear fails or leaves a pixel other than the one it was asked for.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "pixlit/core/color.h"
#include "pixlit/core/view.h"
#include "pixlit/platform/clock.h"
#include "../support/bench_args.h"

namespace {

struct Row {
    int w, h;
    const char* kind;     // "color" or "depth"
    const char* format;
    int bytes_per_pixel;
    double clear_ns_per_px, memset_ns_per_px;
};

// The best of kTrials timings of reps calls: on a shared machine the minimum is the least
// disturbed run.
template <class F>
double best_seconds_per_call(int reps, F&& f) {
    constexpr int kTrials = 5;
    double best = 1e300;
    f();  // warm-up: page faults and the first touch of the buffer are not the clear's cost
    for (int t = 0; t < kTrials; ++t) {
        const double t0 = pixlit::now_seconds();
        for (int r = 0; r < reps; ++r) f();
        const double dt = (pixlit::now_seconds() - t0) / reps;
        if (dt < best) best = dt;
    }
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    pixlit::bench::BenchArgs args;
    if (!pixlit::bench::parse_bench_args(argc, argv, &args)) return 2;
    const bool json = args.json, quick = args.quick;
    const pixlit::PixelFormat colors[] = {pixlit::PixelFormat::rgba8888, pixlit::PixelFormat::bgra8888,
                                          pixlit::PixelFormat::rgb565, pixlit::PixelFormat::l8,
                                          pixlit::PixelFormat::rgba_f32};
    const pixlit::DepthFormat depths[] = {pixlit::DepthFormat::d16, pixlit::DepthFormat::d32,
                                          pixlit::DepthFormat::f32};
    // A colour whose packed bytes differ (no clear degenerates into one memset byte) and a depth
    // of 0.5 (d32 0x7FFFFFFF, f32 0x3F000000: not one repeated byte either).
    const pixlit::RgbaF color{0.2f, 0.4f, 0.6f, 1.0f};
    const float depth = 0.5f;
    const struct {
        int w, h;
    } sizes[] = {{1920, 1080}, {320, 240}};
    std::vector<Row> rows;
    int failures = 0;
    for (const auto& sz : sizes) {
        const int reps = (sz.w * sz.h > 1000000 ? 50 : 2000) / (quick ? 10 : 1);
        std::vector<std::uint8_t> buf(static_cast<std::size_t>(sz.w) * static_cast<std::size_t>(sz.h) * 16);
        auto check = [&](const std::uint8_t* px, int bpp) {
            std::uint8_t* p = buf.data();
            const std::size_t n = static_cast<std::size_t>(sz.w) * static_cast<std::size_t>(sz.h);
            for (std::size_t i = 0; i < n; ++i, p += bpp)
                if (std::memcmp(p, px, static_cast<std::size_t>(bpp)) != 0) return false;
            return true;
        };
        // Times one clear and memset of the same bytes, and checks every pixel afterwards.
        auto measure = [&](const char* kind, const char* name, int bpp, auto&& clear_once, const std::uint8_t* px) {
            const std::size_t bytes = static_cast<std::size_t>(sz.w) * static_cast<std::size_t>(sz.h) * static_cast<std::size_t>(bpp);
            bool ok = true;
            const double tc = best_seconds_per_call(reps, [&] { ok = ok && clear_once() == pixlit::Status::ok; });
            if (!ok || !check(px, bpp)) ++failures;
            const double tm = best_seconds_per_call(reps, [&] { std::memset(buf.data(), 0x5A, bytes); });
            const double n = static_cast<double>(sz.w) * sz.h;
            rows.push_back({sz.w, sz.h, kind, name, bpp, tc * 1e9 / n, tm * 1e9 / n});
        };
        for (pixlit::PixelFormat f : colors) {
            const int bpp = pixlit::bytes_per_pixel(f);
            const pixlit::ColorView v = pixlit::make_color_view(buf.data(), sz.w, sz.h, sz.w * bpp, f);
            std::uint8_t px[16];
            pixlit::pack_pixel(f, color, px);
            measure("color", pixlit::format_name(f), bpp, [&] { return pixlit::clear(v, color); }, px);
        }
        for (pixlit::DepthFormat f : depths) {
            const int bpp = pixlit::bytes_per_depth(f);
            const pixlit::DepthView v = pixlit::make_depth_view(buf.data(), sz.w, sz.h, sz.w * bpp, f);
            std::uint8_t px[4];
            if (pixlit::write_depth(pixlit::make_depth_view(px, 1, 1, bpp, f), 0, 0, depth) != pixlit::Status::ok) ++failures;
            measure("depth", pixlit::format_name(f), bpp, [&] { return pixlit::clear(v, depth); }, px);
        }
    }
    if (json) {
        std::printf("{\"bench\":\"core\",\"quick\":%s,\"failures\":%d,\"clears\":[", quick ? "true" : "false", failures);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Row& r = rows[i];
            std::printf("%s{\"width\":%d,\"height\":%d,\"kind\":\"%s\",\"format\":\"%s\",\"bytes_per_pixel\":%d,"
                        "\"clear_ns_per_px\":%.4f,\"memset_ns_per_px\":%.4f,\"fraction_of_memset\":%.3f}",
                        i ? "," : "", r.w, r.h, r.kind, r.format, r.bytes_per_pixel, r.clear_ns_per_px,
                        r.memset_ns_per_px, r.memset_ns_per_px / r.clear_ns_per_px);
        }
        std::printf("]}\n");
    } else {
        std::printf("pixlit-bench-core: pixlit::clear against memset of the same bytes, best of 5 trials\n");
        std::printf("%-10s %-6s %-9s %4s %10s %8s %11s %9s\n", "frame", "kind", "format", "Bpp", "clear ns/px",
                    "GB/s", "memset ns/px", "of memset");
        for (const Row& r : rows) {
            char frame[24];
            std::snprintf(frame, sizeof frame, "%dx%d", r.w, r.h);
            std::printf("%-10s %-6s %-9s %4d %10.3f %8.2f %11.3f %8.0f%%\n", frame, r.kind, r.format, r.bytes_per_pixel,
                        r.clear_ns_per_px, r.bytes_per_pixel / r.clear_ns_per_px, r.memset_ns_per_px,
                        100.0 * r.memset_ns_per_px / r.clear_ns_per_px);
        }
    }
    if (failures) std::fprintf(stderr, "pixlit-bench-core: %d clears failed or wrote other bytes\n", failures);
    return failures ? 1 : 0;
}
