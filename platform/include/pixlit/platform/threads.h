// A fork-join pool for rendering tiles on several cores. Hosted builds only
// (PIXLIT_HAVE_THREADS == 1); bare-metal builds have neither this header's types nor threads.
//
// The pool is an object the caller owns (no global pool): its threads are created once, in
// the constructor, and joined in the destructor. run() allocates nothing, takes a plain
// function pointer and a context pointer (no std::function), hands task indices out one at a
// time from an atomic counter, runs tasks on the calling thread as well, and returns when
// every task has finished. Every index in [0, task_count) runs exactly once; which worker
// runs it, and in what order, is unspecified, so tasks must be independent (e.g. one tile
// each) for the result to equal a serial run.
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

    // The current job; written under mutex_ before generation_ changes.
    TaskFn fn_ = nullptr;
    void* ctx_ = nullptr;
    int task_count_ = 0;
    std::atomic<int> next_task_{0};

    int worker_count_ = 0;
    Slot slots_[kMaxThreads];
    pthread_t threads_[kMaxThreads];
};

}  // namespace pixlit

#endif  // PIXLIT_HAVE_THREADS
#endif
