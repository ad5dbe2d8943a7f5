// pixlit-bench-threads: what ThreadPool's scheduling costs, side by side in one run.
//   round_trip: run() of 2 empty tasks on a 2-thread pool (wake the worker, wait for it).
//   tile_fill:  a 1920x1080 RGBA8 + f32 depth frame in 64x64 tiles, each tile a depth-tested
//               fill (the raster's flat-fill memory pattern without the raster), rendered
//               serially, by the pool (a consecutive range of tiles per worker), and by the
//               pool with one shared counter handing tiles to whichever thread asks first
//               (the scheduling before the ninth session, in the column-major tile order the
//               raster used with it).
// Schedules alternate within each round, so a change of the host's speed hits all of them.
// Prints a table; --json prints one JSON object; --quick runs a few rounds (seconds).
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "pixlit/config.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/threads.h"
#include "../support/bench_args.h"

namespace {

constexpr int kW = 1920, kH = 1080, kTile = 64;
constexpr int kTilesX = (kW + kTile - 1) / kTile, kTilesY = (kH + kTile - 1) / kTile;
constexpr int kTiles = kTilesX * kTilesY;

struct Frame {
    std::uint32_t* color;
    float* depth;
    float z;
    std::uint32_t rgba;
};

// Depth lequal, write on: every lane written with a select (vectorisable), as the raster's
// whole-vector blends do.
void fill_tile(const Frame& f, int tile) {
    const int tx = tile % kTilesX, ty = tile / kTilesX;
    const int x0 = tx * kTile, y0 = ty * kTile;
    const int x1 = std::min(x0 + kTile, kW), y1 = std::min(y0 + kTile, kH);
    const float z = f.z;   // locals: f's fields could alias the rows
    const std::uint32_t rgba = f.rgba;
    for (int y = y0; y < y1; ++y) {
        std::uint32_t* c = f.color + static_cast<std::size_t>(y) * kW;
        float* d = f.depth + static_cast<std::size_t>(y) * kW;
        for (int x = x0; x < x1; ++x) {
            const float dv = d[x];
            const std::uint32_t m = 0u - static_cast<std::uint32_t>(z <= dv);
            d[x] = z <= dv ? z : dv;
            c[x] = (rgba & m) | (c[x] & ~m);
        }
    }
}

void range_task(void* ctx, int task, int /*worker*/) noexcept { fill_tile(*static_cast<const Frame*>(ctx), task); }

struct Shared {
    const Frame* frame;
    alignas(64) std::atomic<int> next{0};
};
void shared_task(void* ctx, int /*task*/, int /*worker*/) noexcept {
    auto* s = static_cast<Shared*>(ctx);
    for (int i; (i = s->next.fetch_add(1, std::memory_order_relaxed)) < kTiles;)
        fill_tile(*s->frame, (i % kTilesY) * kTilesX + i / kTilesY);
}

void empty_task(void*, int, int) noexcept {}

struct Stat {
    std::vector<double> s;
    double median() {
        std::sort(s.begin(), s.end());
        return s.empty() ? 0.0 : s[s.size() / 2];
    }
    double best() const { return s.empty() ? 0.0 : *std::min_element(s.begin(), s.end()); }
};

}  // namespace

int main(int argc, char** argv) {
    pixlit::bench::BenchArgs args;
    if (!pixlit::bench::parse_bench_args(argc, argv, &args)) return 2;
    const int rounds = args.quick ? 3 : 15, frames = args.quick ? 4 : 20, trips = args.quick ? 200 : 2000;

    // 64-byte aligned rows (kW * 4 is a multiple of 64), as the raster benchmark's buffers.
    std::vector<std::uint32_t> color_store(static_cast<std::size_t>(kW) * kH + 16, 0u);
    std::vector<float> depth_store(static_cast<std::size_t>(kW) * kH + 16, 1.0f);
    const auto align = [](auto* p) {
        const auto a = reinterpret_cast<std::uintptr_t>(p);
        return reinterpret_cast<decltype(p)>((a + 63) & ~std::uintptr_t{63});
    };
    Frame f{align(color_store.data()), align(depth_store.data()), 0.5f, 0xFF204080u};

    pixlit::ThreadPool pool(2);
    const int threads = pool.thread_count();
    Stat serial, ranges, shared, trip;
    for (int r = 0; r < rounds; ++r) {
        for (int i = 0; i < frames; ++i) {
            double t0 = pixlit::now_seconds();
            for (int t = 0; t < kTiles; ++t) fill_tile(f, t);
            serial.s.push_back(pixlit::now_seconds() - t0);

            t0 = pixlit::now_seconds();
            pool.run(kTiles, &range_task, &f);
            ranges.s.push_back(pixlit::now_seconds() - t0);

            Shared sh;
            sh.frame = &f;
            t0 = pixlit::now_seconds();
            pool.run(threads, &shared_task, &sh);
            shared.s.push_back(pixlit::now_seconds() - t0);
        }
        const double t0 = pixlit::now_seconds();
        for (int i = 0; i < trips / rounds + 1; ++i) pool.run(threads, &empty_task, nullptr);
        trip.s.push_back((pixlit::now_seconds() - t0) / (trips / rounds + 1));
    }

    struct Row {
        const char* test;
        const char* schedule;
        int threads;
        Stat* st;
        bool per_frame;
    } rows[] = {{"tile_fill", "serial", 1, &serial, true},
                {"tile_fill", "pool_ranges", threads, &ranges, true},
                {"tile_fill", "shared_counter", threads, &shared, true},
                {"round_trip", "pool_ranges", threads, &trip, false}};
    const double mpix = static_cast<double>(kW) * kH * 1e-6;
    if (args.json) {
        std::printf("{\"bench\":\"threads\",\"width\":%d,\"height\":%d,\"tile\":%d,\"quick\":%s,\"results\":[", kW, kH,
                    kTile, args.quick ? "true" : "false");
        bool first = true;
        for (Row& row : rows) {
            const double med = row.st->median(), best = row.st->best();
            std::printf("%s{\"test\":\"%s\",\"schedule\":\"%s\",\"threads\":%d,\"us_median\":%.2f,\"us_best\":%.2f",
                        first ? "" : ",", row.test, row.schedule, row.threads, med * 1e6, best * 1e6);
            if (row.per_frame) std::printf(",\"mpix_s_median\":%.1f,\"mpix_s_best\":%.1f", mpix / med, mpix / best);
            std::printf("}");
            first = false;
        }
        std::printf("]}\n");
        return 0;
    }
    std::printf("pixlit-bench-threads  %dx%d, %dx%d tiles, %d rounds (median and best of %zu samples each)\n", kW, kH,
                kTile, kTile, rounds, serial.s.size());
    std::printf("%-11s %-15s %7s %12s %12s %14s %14s\n", "test", "schedule", "threads", "median us", "best us",
                "median Mpx/s", "best Mpx/s");
    for (Row& row : rows) {
        const double med = row.st->median(), best = row.st->best();
        if (row.per_frame)
            std::printf("%-11s %-15s %7d %12.1f %12.1f %14.1f %14.1f\n", row.test, row.schedule, row.threads, med * 1e6,
                        best * 1e6, mpix / med, mpix / best);
        else
            std::printf("%-11s %-15s %7d %12.2f %12.2f %14s %14s\n", row.test, row.schedule, row.threads, med * 1e6,
                        best * 1e6, "-", "-");
    }
    return 0;
}
