// A fork-join pool for rendering tiles on several cores. Hosted builds only
// (PIXLIT_HAVE_THREADS == 1); bare-metal builds have neither this header's types nor threads.
//
// The pool is an object the caller owns (no global pool): its threads are created once, in
// the constructor, and joined in the destructor. run() allocates nothing, takes a plain
// function pointer and a context pointer (no std::function), runs tasks on the calling
// thread as well, and returns when every task has finished. Every index in [0, task_count)
// runs exactly once; which worker runs it, and in what order, is unspecified, so tasks must
// be independent (e.g. one tile each) for the result to equal a serial run.
//
// Scheduling: [0, task_count) is cut into thread_count() consecutive ranges, one per worker.
// A worker runs its own range from the front, then takes tasks from the backs of the others'
// until none is left. So when the load is even, a given task runs on the same worker in
// every run(): a tile rendered frame after frame stays in the caches of the core that
// renders it. (A single shared counter handed the tiles to whichever thread came first;
// on the 2-vCPU development VM, whose cores do not share a last-level cache, that made
// each tile of a full-screen fill 2-4x slower than in one thread, and 2 threads slower
// than 1: docs/raster.md, ninth session.)
#ifndef PIXLIT_PLATFORM_THREADS_H
#define PIXLIT_PLATFORM_THREADS_H

#include "pixlit/config.h"

#if PIXLIT_HAVE_THREADS

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include <pthread.h>  // POSIX threads: creation failure is an error code, not an abort

namespace pixlit {

class ThreadPool {
public:
    // task: the task index in [0, task_count); worker: which thread runs it, in
    // [0, thread_count()) (0 is the thread that called run()), e.g. for per-thread scratch.
    using TaskFn = void (*)(void* ctx, int task, int worker);

    static constexpr int kMaxThreads = 64;

    // thread_count counts the calling thread: 1 creates no thread and run() is serial.
    // Values below 1 mean 1, above kMaxThreads mean kMaxThreads. If the OS refuses to start
    // a thread, the pool keeps the ones it has (thread_count() tells how many).
    explicit ThreadPool(int thread_count) noexcept;
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int thread_count() const noexcept { return 1 + worker_count_; }

    // Runs fn(ctx, i, worker) for every i in [0, task_count) and returns when all are done.
    // task_count <= 0 or a null fn does nothing. Calls from several threads on one pool are
    // serialised; a task must not call run() on its own pool.
    void run(int task_count, TaskFn fn, void* ctx) noexcept;

    // std::thread::hardware_concurrency(), at least 1, at most kMaxThreads.
    static int hardware_threads() noexcept;

private:
    static void* worker_main(void* arg) noexcept;
    void work(int worker) noexcept;
    void drain(int worker) noexcept;

    struct Slot {
        ThreadPool* pool;
        int index;
    };

    std::mutex run_mutex_;  // one run() at a time
    std::mutex mutex_;      // guards generation_, stop_, busy_
    std::condition_variable wake_;
    std::condition_variable done_;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
    int busy_ = 0;  // workers still inside the current generation

    // A worker's tasks [next, end), packed as next << 32 | end so that its owner (taking
    // next) and thieves (taking end - 1) agree with one compare-and-swap. One cache line
    // each: the owner's claims do not contend with the other workers' until they steal.
    struct alignas(64) Range {
        std::atomic<std::uint64_t> span{0};
    };
    static int take_front(Range& r) noexcept;
    static int take_back(Range& r) noexcept;

    // The current job; written under mutex_ before generation_ changes.
    TaskFn fn_ = nullptr;
    void* ctx_ = nullptr;
    Range ranges_[kMaxThreads];

    int worker_count_ = 0;
    Slot slots_[kMaxThreads];
    pthread_t threads_[kMaxThreads];
};

}  // namespace pixlit

#endif  // PIXLIT_HAVE_THREADS
#endif
