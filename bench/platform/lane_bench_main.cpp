// pixlit-bench-platform: ns per element of four lane kernels on every backend the build
// compiled and the CPU runs (PIXLIT_FORCE_ISA caps them). Prints a table; --json prints one
// JSON object instead; --quick runs a tenth of the repetitions. Times are the best of 7
// trials. Exit status 1 if any backend's output differs from the scalar one.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "lane_bench.h"
#include "pixlit/config.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/cpu.h"
#include "../support/bench_args.h"

namespace {

using namespace pixlit::bench::lanes;

struct Result {
    const char* isa;
    const char* kernel;
    double ns_per_element;
    std::uint64_t checksum;  // keeps the work observable; equal across ISAs for the exact kernels
};

std::uint64_t checksum(const void* p, std::size_t bytes) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    std::uint64_t h = 1469598103934665603u;
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ b[i]) * 1099511628211u;
    return h;
}

}  // namespace

int main(int argc, char** argv) {
    pixlit::bench::BenchArgs args;
    if (!pixlit::bench::parse_bench_args(argc, argv, &args)) return 2;
    const bool json = args.json, quick = args.quick;
    const int count = 4096;  // 16 KiB per float array: stays in L1/L2
    const int reps = quick ? 300 : 3000;
    std::vector<float> x(count), y(count), out_f(count);
    std::vector<std::int16_t> p(2 * count), q(2 * count), out_h(2 * count);
    std::vector<std::int32_t> index(count), table(256), out_i(count);
    std::uint32_t s = 12345u;
    auto next = [&s] { s = s * 1664525u + 1013904223u; return s; };
    for (int i = 0; i < count; ++i) {
        x[static_cast<std::size_t>(i)] = static_cast<float>(next() >> 8) * (1.0f / 16777216.0f);
        y[static_cast<std::size_t>(i)] = static_cast<float>(next() >> 8) * (1.0f / 8388608.0f) - 1.0f;
        index[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(next() >> 24);
    }
    for (std::int16_t& v : p) v = static_cast<std::int16_t>(next() >> 16);
    for (std::int16_t& v : q) v = static_cast<std::int16_t>(next() >> 16);
    for (std::int32_t& v : table) v = static_cast<std::int32_t>(next() >> 1);
    const Arrays arrays{x.data(), y.data(), out_f.data(), p.data(), q.data(), out_h.data(),
                        index.data(), table.data(), out_i.data(), count};

    std::vector<KernelSet> sets;
    sets.push_back(scalar_kernels());
#if PIXLIT_ENABLE_SSE2
    if (pixlit::isa_supported(pixlit::Isa::sse2)) sets.push_back(sse2_kernels());
#endif
#if PIXLIT_ENABLE_AVX2
    if (pixlit::isa_supported(pixlit::Isa::avx2)) sets.push_back(avx2_kernels());
#endif
#if PIXLIT_ENABLE_NEON
    if (pixlit::isa_supported(pixlit::Isa::neon)) sets.push_back(neon_kernels());
#endif

    std::vector<Result> results;
    for (const KernelSet& k : sets) {
        const struct {
            const char* name;
            Kernel fn;
            const void* out;
            std::size_t bytes;
        } kernels[] = {
            {"float_math", k.float_math, out_f.data(), out_f.size() * sizeof(float)},
            {"q15_math", k.q15_math, out_h.data(), out_h.size() * sizeof(std::int16_t)},
            {"gather", k.gather, out_i.data(), out_i.size() * sizeof(std::int32_t)},
            {"pack_rgba", k.pack_rgba, out_i.data(), out_i.size()},
        };
        for (const auto& kern : kernels) {
            kern.fn(arrays);  // warm up
            // The best of kTrials: on a shared machine the minimum is the least disturbed.
            constexpr int kTrials = 7;
            double best = 1e300;
            for (int t = 0; t < kTrials; ++t) {
                const double t0 = pixlit::now_seconds();
                for (int r = 0; r < reps / kTrials; ++r) kern.fn(arrays);
                const double dt = pixlit::now_seconds() - t0;
                if (dt < best) best = dt;
            }
            results.push_back({k.isa, kern.name, best * 1e9 / (static_cast<double>(reps / kTrials) * count),
                               checksum(kern.out, kern.bytes)});
        }
    }

    if (json) {
        std::printf("{\"bench\":\"platform\",\"elements\":%d,\"reps\":%d,\"best_isa\":\"%s\",\"results\":[",
                    count, reps, pixlit::isa_name(pixlit::best_isa()));
        for (std::size_t i = 0; i < results.size(); ++i)
            std::printf("%s{\"isa\":\"%s\",\"kernel\":\"%s\",\"ns_per_element\":%.4f,\"checksum\":\"%016llx\"}",
                        i ? "," : "", results[i].isa, results[i].kernel, results[i].ns_per_element,
                        static_cast<unsigned long long>(results[i].checksum));
        std::printf("]}\n");
    } else {
        std::printf("pixlit-bench-platform: %d elements x %d reps (ns per element; checksums equal "
                    "across ISAs = same bits)\n", count, reps);
        std::printf("%-8s %-12s %12s  %s\n", "isa", "kernel", "ns/element", "checksum");
        for (const Result& r : results)
            std::printf("%-8s %-12s %12.4f  %016llx\n", r.isa, r.kernel, r.ns_per_element,
                        static_cast<unsigned long long>(r.checksum));
    }
    // Every kernel is exact, so every ISA must produce the scalar checksum.
    int mismatches = 0;
    for (const Result& r : results)
        for (const Result& ref : results)
            if (std::strcmp(ref.isa, "scalar") == 0 && std::strcmp(ref.kernel, r.kernel) == 0 && ref.checksum != r.checksum)
                ++mismatches;
    if (mismatches) std::fprintf(stderr, "pixlit-bench-platform: %d kernels differ from scalar\n", mismatches);
    return mismatches ? 1 : 0;
}
