// pixlit-bench-raster: throughput of the raster with the built-in shaders.
//   small: 100k triangles of about 10 pixels per frame at 1920x1080, depth test -> Mtri/s
//   mesh:  the same count and size as one strip-ordered grid mesh (consecutive triangles
//          share an edge and mostly the same blocks, as a tessellated surface does) -> Mtri/s
//   fill:  two triangles covering 1920x1080, depth test lequal + write -> Mpixel/s
//   vary16: the same fill with 16 perspective-correct varyings (varyings-as-colour shader),
//           the interpolation cost a per-pixel lighting kernel pays -> Mpixel/s
// for every supported ISA kernel and 1 and 2 threads, plus memset of the same colour and
// depth buffers (the bandwidth limit) and fill rates as a fraction of it. The buffers are
// 64-byte aligned, as frame buffers normally are (an unaligned buffer splits every other
// 32-byte vector across two cache lines).
// Usage: pixlit-bench-raster [--json] [--quick] [--isa scalar|sse2|avx2|neon] [--test small|mesh|fill|vary16]
//        [--threads N]   (the filters are for profilers: callgrind, perf record)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <time.h>   // clock_gettime (host-only benchmark)

#include "pixlit/config.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/cpu.h"
#include "pixlit/raster/raster.h"
#include "pixlit/raster/shaders.h"

using namespace pixlit;
namespace pr = pixlit::raster;

namespace {

// Process CPU seconds (all threads): rates per CPU second are per-core rates, and unlike
// wall-clock they hold on a machine shared with other jobs.
double cpu_seconds() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

constexpr std::int32_t kW = 1920, kH = 1080;

struct Scene {
    std::vector<float> pos;
    std::vector<std::uint32_t> idx;
};

// Deterministic LCG (benchmark input only).
struct Lcg {
    std::uint64_t s;
    double next() {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
    }
};

Scene small_triangles(int n) {
    Scene s;
    Lcg rng{12345};
    for (int t = 0; t < n; ++t) {
        // Right triangles with legs of 4.5 px: area ~10 px.
        const double x = rng.next() * (kW - 6), y = rng.next() * (kH - 6);
        const double z = rng.next() * 2.0 - 1.0;
        const double px[3] = {x, x + 4.5, x}, py[3] = {y, y, y + 4.5};
        for (int i = 0; i < 3; ++i) {
            s.pos.push_back(static_cast<float>(px[i] / (kW * 0.5) - 1.0));
            s.pos.push_back(static_cast<float>(1.0 - py[i] / (kH * 0.5)));
            s.pos.push_back(static_cast<float>(z));
            s.pos.push_back(1.0f);
            s.idx.push_back(static_cast<std::uint32_t>(3 * t + i));
        }
    }
    return s;
}

// The small triangles' size as a grid mesh drawn in strip order: rows of 200 quads (two
// triangles each, the second sharing the first's diagonal, the next quad's first sharing
// the second's right edge), 230 rows a band; each further band lies over the first, shifted
// down by a quarter pixel a band, with z falling row by row so that every row passes
// `less` (as many triangles of the same size as `small`, whose random places almost never
// put two consecutive triangles on the same 8-pixel block).
Scene mesh_triangles(int n) {
    Scene s;
    constexpr int kCols = 200, kBandRows = 230;
    constexpr double kStep = 4.5, kX0 = 10.0, kY0 = 10.0;
    const int rows = n / (2 * kCols);
    for (int j = 0; j < rows; ++j) {
        // Each quad row has its own two vertex rows (so a band's last row does not reach
        // the next band's first), the same values where rows meet.
        const double z = 0.9 - 0.8 * j / rows;
        const double ytop = kY0 + (j % kBandRows) * kStep + 0.25 * (j / kBandRows);
        const std::uint32_t base = static_cast<std::uint32_t>(s.pos.size() / 4);
        for (int k = 0; k < 2; ++k)
            for (int i = 0; i <= kCols; ++i) {
                const double x = kX0 + i * kStep, y = ytop + k * kStep;
                s.pos.push_back(static_cast<float>(x / (kW * 0.5) - 1.0));
                s.pos.push_back(static_cast<float>(1.0 - y / (kH * 0.5)));
                s.pos.push_back(static_cast<float>(z));
                s.pos.push_back(1.0f);
            }
        for (int i = 0; i < kCols; ++i) {
            const std::uint32_t a = base + static_cast<std::uint32_t>(i), b = a + 1, c = a + kCols + 1, d = c + 1;
            // Both with the winding of small_triangles' (x, y), (x + 4.5, y), (x, y + 4.5).
            for (std::uint32_t v : {a, b, c, b, d, c}) s.idx.push_back(v);
        }
    }
    return s;
}

Scene full_screen() {
    Scene s;
    const float v[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& p : v) {
        s.pos.push_back(p[0]);
        s.pos.push_back(p[1]);
        s.pos.push_back(0.0f);
        s.pos.push_back(1.0f);
    }
    s.idx = {0, 1, 2, 0, 2, 3};
    return s;
}

constexpr int kVaryings = 16;

// The full-screen quad tilted in depth (w from 1 to 4: perspective matters) with 16
// varyings per vertex.
Scene full_screen_varyings(std::vector<float>* var) {
    Scene s;
    const float v[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const float w[4] = {1.0f, 1.0f, 4.0f, 4.0f};
    for (int i = 0; i < 4; ++i) {
        s.pos.push_back(v[i][0] * w[i]);
        s.pos.push_back(v[i][1] * w[i]);
        s.pos.push_back(0.0f);
        s.pos.push_back(w[i]);
        for (int k = 0; k < kVaryings; ++k) var->push_back(static_cast<float>((i * 7 + k * 3) % 11) / 10.0f);
    }
    s.idx = {0, 1, 2, 0, 2, 3};
    return s;
}

// A 64-byte aligned block inside a vector.
template <class T>
T* aligned_in(std::vector<T>& v) {
    const std::uintptr_t p = reinterpret_cast<std::uintptr_t>(v.data());
    return v.data() + ((64u - p % 64u) % 64u) / sizeof(T);
}

pr::DrawCall make_call(const Scene& s, const ColorView& c, const DepthView* d, pr::DepthFunc f) {
    pr::DrawCall call;
    call.state.viewport = Rect{0, 0, kW, kH};
    call.state.depth_func = f;
    call.vertices.positions = s.pos.data();
    call.vertices.vertex_count = static_cast<std::int32_t>(s.pos.size() / 4);
    call.indices.indices = s.idx.data();
    call.indices.count = static_cast<std::int32_t>(s.idx.size());
    call.color = c;
    call.depth = d;
    return call;
}

struct Row {
    const char* test;
    Isa isa;
    int threads;
    double rate;       // Mtri/s or Mpixel/s, wall clock
    double fraction;   // of memset (fill only), else 0
    double per_core;   // Mtri or Mpixel per CPU second
    double core_fraction;   // per-core fill rate / per-core memset rate
};

}  // namespace

int main(int argc, char** argv) {
    bool json = false, quick = false;
    const char* only_isa = nullptr;
    const char* only_test = nullptr;
    int only_threads = 0;
    // Anything else (a misspelt option, a missing value) prints the usage line and exits
    // with status 2, as the other benchmarks do: never a silent full-length run.
    for (int i = 1; i < argc; ++i) {
        const bool has_value = i + 1 < argc;
        if (std::strcmp(argv[i], "--json") == 0) json = true;
        else if (std::strcmp(argv[i], "--quick") == 0) quick = true;
        else if (std::strcmp(argv[i], "--isa") == 0 && has_value) only_isa = argv[++i];
        else if (std::strcmp(argv[i], "--test") == 0 && has_value) only_test = argv[++i];
        else if (std::strcmp(argv[i], "--threads") == 0 && has_value) only_threads = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr,
                         "usage: %s [--json] [--quick] [--isa scalar|sse2|avx2|neon] [--test small|mesh|fill|vary16] "
                         "[--threads 1|2]\n",
                         argv[0]);
            return 2;
        }
    }
    const auto want = [&](const char* test) { return only_test == nullptr || std::strcmp(only_test, test) == 0; };
    const int reps = quick ? 2 : 10;
    const std::size_t npix = static_cast<std::size_t>(kW) * kH;
    std::vector<std::uint32_t> color_store(npix + 16);
    std::vector<float> depth_store(npix + 16, 1.0f);
    std::uint32_t* const color = aligned_in(color_store);
    float* const depth = aligned_in(depth_store);
    const ColorView cv = make_color_view(color, kW, kH, kW * 4, PixelFormat::rgba8888);
    const DepthView dv = make_depth_view(depth, kW, kH, kW * 4, DepthFormat::f32);
    const std::size_t arena_bytes = pr::Rasterizer::arena_bytes_for(kW, kH, 110000, 0);
    std::vector<std::uint8_t> arena(arena_bytes);
    pr::Rasterizer rast(arena.data(), arena.size());
    pr::FlatUniforms u;

    // The arena holds a whole frame of small triangles: one flush, so each tile's colour
    // and depth are fetched once (smaller arenas re-touch every tile per flush).
    // memset limit: colour + depth written once, best of reps.
    double memset_s = 1e30, memset_cpu = 1e30;
    for (int r = 0; r < reps + 2; ++r) {
        const double t0 = now_seconds(), c0 = cpu_seconds();
        std::memset(color, r & 0xFF, npix * 4);
        std::memset(depth, 0x3F, npix * 4);
        memset_s = std::min(memset_s, now_seconds() - t0);
        memset_cpu = std::min(memset_cpu, cpu_seconds() - c0);
    }
    const double memset_mpix = static_cast<double>(kW) * kH / memset_s * 1e-6;
    const double memset_core = static_cast<double>(kW) * kH / memset_cpu * 1e-6;

    const Scene small = small_triangles(quick ? 20000 : 100000);
    const Scene mesh = mesh_triangles(quick ? 20000 : 100000);
    const Scene fill = full_screen();
    std::vector<float> vary_values;
    const Scene vary = full_screen_varyings(&vary_values);
    pr::VaryingColorUniforms vu;
    std::vector<Row> rows;
    for (Isa isa : {Isa::scalar, Isa::sse2, Isa::avx2, Isa::neon}) {
        if (!isa_supported(isa)) continue;
        if (only_isa != nullptr && std::strcmp(only_isa, isa_name(isa)) != 0) continue;
        for (int threads = 1; threads <= 2; ++threads) {
            if (only_threads != 0 && threads != only_threads) continue;
            if (rast.set_threads(threads) != Status::ok) continue;
            // Small triangles (scattered, then the mesh), depth less against a cleared buffer
            // each frame.
            const auto time_triangles = [&](const char* test, const Scene& scene, const char* row) {
                double best_w = 1e30, best_c = 1e30;
                for (int r = 0; r < (want(test) ? reps : 0); ++r) {
                    std::fill(depth, depth + npix, 1.0f);
                    const double t0 = now_seconds(), c0 = cpu_seconds();
                    if (pr::draw_flat(rast, make_call(scene, cv, &dv, pr::DepthFunc::less), u, isa) != Status::ok)
                        return false;
                    best_w = std::min(best_w, now_seconds() - t0);
                    best_c = std::min(best_c, cpu_seconds() - c0);
                }
                const double ntri = static_cast<double>(scene.idx.size() / 3);
                if (want(test)) rows.push_back({row, isa, threads, ntri / best_w * 1e-6, 0.0, ntri / best_c * 1e-6, 0.0});
                return true;
            };
            if (!time_triangles("small", small, "small_tri_mtri_s") || !time_triangles("mesh", mesh, "mesh_tri_mtri_s"))
                return 1;
            double best = 1e30, best_cpu = 1e30;
            for (int r = 0; r < (want("fill") ? reps : 0); ++r) {
                const double t0 = now_seconds(), c0 = cpu_seconds();
                if (pr::draw_flat(rast, make_call(fill, cv, &dv, pr::DepthFunc::lequal), u, isa) != Status::ok) return 1;
                best = std::min(best, now_seconds() - t0);
                best_cpu = std::min(best_cpu, cpu_seconds() - c0);
            }
            const double mpix = static_cast<double>(kW) * kH / best * 1e-6;
            const double mpix_core = static_cast<double>(kW) * kH / best_cpu * 1e-6;
            if (want("fill")) rows.push_back({"fill_mpix_s", isa, threads, mpix, mpix / memset_mpix, mpix_core, mpix_core / memset_core});
            best = 1e30;
            best_cpu = 1e30;
            for (int r = 0; r < (want("vary16") ? reps : 0); ++r) {
                std::fill(depth, depth + npix, 1.0f);
                pr::DrawCall call = make_call(vary, cv, &dv, pr::DepthFunc::lequal);
                call.vertices.varyings = vary_values.data();
                call.vertices.varying_count = kVaryings;
                call.vertices.varying_stride_bytes = kVaryings * 4;
                const double t0 = now_seconds(), c0 = cpu_seconds();
                if (pr::draw_varying_color(rast, call, vu, isa) != Status::ok) return 1;
                best = std::min(best, now_seconds() - t0);
                best_cpu = std::min(best_cpu, cpu_seconds() - c0);
            }
            const double vpix = static_cast<double>(kW) * kH / best * 1e-6;
            const double vpix_core = static_cast<double>(kW) * kH / best_cpu * 1e-6;
            if (want("vary16")) rows.push_back({"vary16_mpix_s", isa, threads, vpix, vpix / memset_mpix, vpix_core, vpix_core / memset_core});
        }
    }
    (void)rast.set_threads(1);

    if (json) {
        std::printf("{\"bench\":\"raster\",\"width\":%d,\"height\":%d,\"quick\":%s,\"memset_mpix_s\":%.1f,"
                    "\"memset_mpix_per_cpu_s\":%.1f,\"results\":[", kW, kH, quick ? "true" : "false", memset_mpix, memset_core);
        for (std::size_t i = 0; i < rows.size(); ++i)
            std::printf("%s{\"test\":\"%s\",\"isa\":\"%s\",\"threads\":%d,\"rate\":%.3f,\"fraction_of_memset\":%.4f,"
                        "\"rate_per_cpu_s\":%.3f,\"per_core_fraction_of_memset\":%.4f}",
                        i ? "," : "", rows[i].test, isa_name(rows[i].isa), rows[i].threads, rows[i].rate, rows[i].fraction,
                        rows[i].per_core, rows[i].core_fraction);
        std::printf("]}\n");
    } else {
        std::printf("pixlit-bench-raster  %dx%d  rgba8888 + f32 depth  (memset colour+depth: %.1f Mpixel/s wall, "
                    "%.1f Mpixel per CPU s)\n", kW, kH, memset_mpix, memset_core);
        std::printf("%-18s %-7s %-7s %14s %10s %16s %10s\n", "test", "isa", "threads", "wall rate", "of memset", "per CPU second",
                    "of memset");
        for (const Row& r : rows) {
            if (r.fraction > 0.0)
                std::printf("%-18s %-7s %-7d %9.1f Mp/s %9.1f%% %11.1f Mp/s %9.1f%%\n", r.test, isa_name(r.isa), r.threads, r.rate,
                            100.0 * r.fraction, r.per_core, 100.0 * r.core_fraction);
            else
                std::printf("%-18s %-7s %-7d %9.2f Mt/s %10s %11.2f Mt/s %10s\n", r.test, isa_name(r.isa), r.threads, r.rate, "-",
                            r.per_core, "-");
        }
    }
    return 0;
}
