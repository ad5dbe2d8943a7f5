// Clock, thread pool and the PIXLIT_FORCE_ISA cap.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "pixlit/config.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/cpu.h"
#include "pixlit/platform/threads.h"
#include "rng.h"
#include "test_scale.h"

TEST_CASE("clock: now_seconds never decreases") {
    double prev = pixlit::now_seconds();
    const int n = static_cast<int>(pixlit::test::scaled_count(100000, 200));
    int decreases = 0;
    for (int i = 0; i < n; ++i) {
        const double t = pixlit::now_seconds();
        if (t < prev) ++decreases;
        prev = t;
    }
    CHECK(decreases == 0);
#if !PIXLIT_BARE_METAL
    // Hosted: steady_clock must advance across a busy loop long enough for any clock.
    const double start = pixlit::now_seconds();
    volatile std::uint64_t sink = 0;
    while (pixlit::now_seconds() == start) sink = sink + 1u;
    CHECK(pixlit::now_seconds() > start);
#endif
}

TEST_CASE("cpu: isa_supported, best_isa and PIXLIT_FORCE_ISA agree") {
    using pixlit::Isa;
    CHECK(pixlit::isa_supported(Isa::scalar));
    for (int i = 0; i < pixlit::kIsaCount; ++i) {
        const auto isa = static_cast<Isa>(i);
        if (pixlit::isa_supported(isa)) CHECK(pixlit::isa_compiled(isa));
    }
    const Isa best = pixlit::best_isa();
    CHECK(pixlit::isa_supported(best));
    if (pixlit::isa_supported(Isa::avx512)) {
        CHECK(best == Isa::avx512);
        // Every dispatcher without an avx512 TU runs avx2's code there.
        CHECK(pixlit::isa_supported(Isa::avx2));
        CHECK(pixlit::isa_supported(Isa::sse2));
    } else if (pixlit::isa_supported(Isa::avx2)) {
        CHECK(best == Isa::avx2);
    }
    CHECK(std::strcmp(pixlit::isa_name(Isa::avx512), "avx512") == 0);
    if (pixlit::isa_compiled(Isa::avx512)) CHECK(pixlit::isa_compiled(Isa::avx2));
#if !PIXLIT_BARE_METAL
    const char* forced = std::getenv("PIXLIT_FORCE_ISA");
    const bool recognised = forced != nullptr &&
                            (std::strcmp(forced, "scalar") == 0 || std::strcmp(forced, "sse2") == 0 ||
                             std::strcmp(forced, "avx2") == 0 || std::strcmp(forced, "avx512") == 0 ||
                             std::strcmp(forced, "neon") == 0);
    CHECK(pixlit::isa_forced() == recognised);
    if (recognised) {
        MESSAGE("PIXLIT_FORCE_ISA=", doctest::String(forced), " best_isa=", doctest::String(pixlit::isa_name(best)));
        const bool sc = std::strcmp(forced, "scalar") == 0;
        const bool s2 = std::strcmp(forced, "sse2") == 0;
        const bool a2 = std::strcmp(forced, "avx2") == 0;
        const bool ne = std::strcmp(forced, "neon") == 0;
        if (sc) CHECK(best == Isa::scalar);
        if (sc || s2 || ne) CHECK_FALSE(pixlit::isa_supported(Isa::avx2));
        if (sc || s2 || a2 || ne) CHECK_FALSE(pixlit::isa_supported(Isa::avx512));
        if (sc || ne) CHECK_FALSE(pixlit::isa_supported(Isa::sse2));
        if (!ne) CHECK_FALSE(pixlit::isa_supported(Isa::neon));
        if (s2 && pixlit::isa_compiled(Isa::sse2)) CHECK(best == Isa::sse2);
    }
#endif
#if !PIXLIT_BARE_METAL && PIXLIT_ENABLE_AVX512 && defined(__GNUC__)
    // Detection against the compiler runtime's own (libgcc / compiler-rt, which also checks
    // that the OS saves the AVX-512 state): uncapped, avx512 is supported exactly when the
    // CPU has all four subsets.
    if (!pixlit::isa_forced()) {
        __builtin_cpu_init();
        const bool cpu_v4 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f") &&
                            __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
                            __builtin_cpu_supports("avx512vl");
        MESSAGE("CPU with AVX-512 F/DQ/BW/VL: ", doctest::String(cpu_v4 ? "yes" : "no"));
        CHECK(pixlit::isa_supported(Isa::avx512) == cpu_v4);
    }
#endif
#if PIXLIT_BARE_METAL
    CHECK_FALSE(pixlit::isa_forced());
#endif
}

#if PIXLIT_HAVE_THREADS
namespace {

struct Job {
    std::vector<int> runs;        // how often each task ran
    std::vector<std::uint64_t> out;
    std::vector<int> worker_of;
    int threads = 0;
};

std::uint64_t task_value(int task) {
    pixlit::test::Rng rng(static_cast<std::uint64_t>(task) * 7919u + 1u);
    std::uint64_t acc = 0;
    for (int i = 0; i < 50; ++i) acc += rng.next_u64() >> 8;
    return acc;
}

void job_task(void* ctx, int task, int worker) {
    Job& job = *static_cast<Job*>(ctx);
    // Each task owns its own slots, so no two tasks touch the same element.
    job.runs[static_cast<std::size_t>(task)] += 1;
    job.out[static_cast<std::size_t>(task)] = task_value(task);
    job.worker_of[static_cast<std::size_t>(task)] = worker;
}

}  // namespace

TEST_CASE("threads: every task runs exactly once and results equal a serial run, 1..8 threads") {
    const int task_counts[] = {0, 1, 2, 3, 7, 8, 9, 64, 1000};
    for (int threads = 1; threads <= 8; ++threads) {
        pixlit::ThreadPool pool(threads);
        CHECK(pool.thread_count() == threads);
        for (int repeat = 0; repeat < 5; ++repeat) {  // the same pool across many runs
            for (const int tasks : task_counts) {
                Job job;
                const std::size_t n = static_cast<std::size_t>(tasks);
                job.runs.assign(n, 0);
                job.out.assign(n, 0);
                job.worker_of.assign(n, -1);
                pool.run(tasks, &job_task, &job);
                int bad_runs = 0, bad_values = 0, bad_workers = 0;
                for (int t = 0; t < tasks; ++t) {
                    const std::size_t i = static_cast<std::size_t>(t);
                    if (job.runs[i] != 1) ++bad_runs;
                    if (job.out[i] != task_value(t)) ++bad_values;
                    if (job.worker_of[i] < 0 || job.worker_of[i] >= threads) ++bad_workers;
                }
                CHECK_MESSAGE(bad_runs == 0, "threads=", threads, " tasks=", tasks);
                CHECK(bad_values == 0);
                CHECK(bad_workers == 0);
            }
        }
    }
}

TEST_CASE("threads: degenerate arguments") {
    pixlit::ThreadPool zero(0);
    CHECK(zero.thread_count() == 1);
    pixlit::ThreadPool many(1000);
    CHECK(many.thread_count() <= pixlit::ThreadPool::kMaxThreads);
    CHECK(many.thread_count() >= 1);
    int calls = 0;
    many.run(-5, [](void* c, int, int) { ++*static_cast<int*>(c); }, &calls);
    many.run(3, nullptr, &calls);
    CHECK(calls == 0);
    CHECK(pixlit::ThreadPool::hardware_threads() >= 1);
}
namespace {
struct StealJob {
    std::atomic<int> done{0};
    std::atomic<int> runs[10] = {};
    bool timed_out = false;   // written by task 0 only
};
}  // namespace

TEST_CASE("threads: a worker whose range is done takes the tasks queued behind a slow one") {
    // 2 threads, 10 tasks: ranges [0, 5) and [5, 10). Task 0 (the calling thread's first)
    // returns only when the other nine have finished, which needs the second worker to take
    // tasks 1-4 from the back of the first range: without that, it waits for its timeout.
    pixlit::ThreadPool pool(2);
    REQUIRE(pool.thread_count() == 2);
    for (int repeat = 0; repeat < 3; ++repeat) {
        StealJob job;
        pool.run(10, [](void* c, int task, int) {
            auto& j = *static_cast<StealJob*>(c);
            j.runs[task].fetch_add(1);
            if (task == 0) {
                const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(10);
                while (j.done.load() < 9) {
                    if (std::chrono::steady_clock::now() > limit) {
                        j.timed_out = true;
                        break;
                    }
                    std::this_thread::yield();
                }
            }
            j.done.fetch_add(1);
        }, &job);
        CHECK_FALSE(job.timed_out);
        CHECK(job.done.load() == 10);
        for (int t = 0; t < 10; ++t) CHECK(job.runs[t].load() == 1);
    }
}
#endif
