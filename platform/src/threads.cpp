#include "pixlit/platform/threads.h"

#include <thread>

namespace pixlit {

ThreadPool::ThreadPool(int thread_count) noexcept {
    const int wanted = thread_count < 1 ? 1 : (thread_count > kMaxThreads ? kMaxThreads : thread_count);
    for (int i = 1; i < wanted; ++i) {
        slots_[worker_count_] = Slot{this, i};
        if (pthread_create(&threads_[worker_count_], nullptr, &ThreadPool::worker_main,
                           &slots_[worker_count_]) != 0)
            break;  // keep the threads that started
        ++worker_count_;
    }
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (int i = 0; i < worker_count_; ++i) pthread_join(threads_[i], nullptr);
}

int ThreadPool::hardware_threads() noexcept {
    const unsigned n = std::thread::hardware_concurrency();
    if (n == 0) return 1;
    return n > static_cast<unsigned>(kMaxThreads) ? kMaxThreads : static_cast<int>(n);
}

void* ThreadPool::worker_main(void* arg) noexcept {
    const Slot* slot = static_cast<const Slot*>(arg);
    slot->pool->work(slot->index);
    return nullptr;
}

// Relaxed order suffices: tasks are independent, and run() learns that all have finished
// through busy_ under mutex_.
int ThreadPool::take_front(Range& r) noexcept {
    std::uint64_t s = r.span.load(std::memory_order_relaxed);
    for (;;) {
        const auto next = static_cast<std::uint32_t>(s >> 32), end = static_cast<std::uint32_t>(s);
        if (next >= end) return -1;
        if (r.span.compare_exchange_weak(s, s + (std::uint64_t{1} << 32), std::memory_order_relaxed)) return static_cast<int>(next);
    }
}

int ThreadPool::take_back(Range& r) noexcept {
    std::uint64_t s = r.span.load(std::memory_order_relaxed);
    for (;;) {
        const auto next = static_cast<std::uint32_t>(s >> 32), end = static_cast<std::uint32_t>(s);
        if (next >= end) return -1;
        if (r.span.compare_exchange_weak(s, s - 1, std::memory_order_relaxed)) return static_cast<int>(end - 1);
    }
}

void ThreadPool::drain(int worker) noexcept {
    const int threads = 1 + worker_count_;
    for (int task; (task = take_front(ranges_[worker])) >= 0;) fn_(ctx_, task, worker);
    // Others' ranges from the back: far from where their owners are working (for tiles, far
    // from the lines those owners are writing) until a range is nearly done.
    for (int k = 1; k < threads; ++k) {
        Range& r = ranges_[(worker + k) % threads];
        for (int task; (task = take_back(r)) >= 0;) fn_(ctx_, task, worker);
    }
}

void ThreadPool::work(int worker) noexcept {
    std::uint64_t seen = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        // fn_, ctx_ and the ranges were written before generation_ under mutex_, so the
        // lock above made them visible; fn_ and ctx_ do not change until busy_ reaches 0,
        // and the ranges only through their atomics.
        drain(worker);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            --busy_;
        }
        done_.notify_one();
    }
}

void ThreadPool::run(int task_count, TaskFn fn, void* ctx) noexcept {
    if (task_count <= 0 || fn == nullptr) return;
    std::lock_guard<std::mutex> run_lock(run_mutex_);
    if (worker_count_ == 0 || task_count == 1) {
        for (int i = 0; i < task_count; ++i) fn(ctx, i, 0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        fn_ = fn;
        ctx_ = ctx;
        const std::int64_t threads = 1 + worker_count_;
        for (std::int64_t w = 0; w < threads; ++w) {
            const auto begin = static_cast<std::uint64_t>(task_count * w / threads);
            const auto end = static_cast<std::uint64_t>(task_count * (w + 1) / threads);
            ranges_[w].span.store(begin << 32 | end, std::memory_order_relaxed);
        }
        busy_ = worker_count_;
        ++generation_;
    }
    wake_.notify_all();
    drain(0);
    // Every worker takes part in every generation (it may find no task left), so the job
    // stays in place until all of them have let go of it.
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
}

}  // namespace pixlit
