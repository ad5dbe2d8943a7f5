#include "pixlit/config.h"
#include "raster_internal.h"

#if PIXLIT_HAVE_THREADS
#include <new>

#include "pixlit/platform/threads.h"
#endif

namespace pixlit::raster::detail {

bool make_job(const TileSet& set, std::int32_t i, TileJob* job) noexcept {
    const std::uint32_t n = set.tile_count[i];
    if (n == 0) return false;
    *job = set.base;
    const std::int32_t tx = i % set.batch_tiles_x + set.tile_col0;
    const std::int32_t ty = i / set.batch_tiles_x + set.tile_row0;
    job->tile_x = tx * kTileSize;
    job->tile_y = ty * kTileSize;
    job->x0 = job->tile_x > set.x0 ? job->tile_x : set.x0;
    job->y0 = job->tile_y > set.y0 ? job->tile_y : set.y0;
    job->x1 = job->tile_x + kTileSize < set.x1 ? job->tile_x + kTileSize : set.x1;
    job->y1 = job->tile_y + kTileSize < set.y1 ? job->tile_y + kTileSize : set.y1;
    job->triangles = set.bins + (set.tile_end[i] - n);
    job->triangle_count = static_cast<std::int32_t>(n);
    return true;
}

#if PIXLIT_HAVE_THREADS

namespace {

// One cache line (at least) per worker: the counters are written at the end of every tile.
struct alignas(64) WorkerStats {
    RasterStats s;
};

struct ParallelRun {
    const TileSet* set;
    WorkerStats stats[ThreadPool::kMaxThreads];
};

// Tasks are tiles in row-major order, so the pool's consecutive ranges are horizontal bands:
// each thread starts far from the others and walks its band in the serial order. Tiles that
// run at the same time are next to each other only where a thief meets a range's owner at
// its last tiles. (Horizontally adjacent tiles can share a cache line on every row, unless
// the row start is 64-byte aligned and a tile row a multiple of 64 bytes; with one shared
// task counter, row-major order had made 2 threads slower than 1 on a full-screen fill, and
// the order was column-major until the pool gave each thread its own range.)
void run_one(void* ctx, int task, int worker) noexcept {
    auto* run = static_cast<ParallelRun*>(ctx);
    TileJob job;
    if (make_job(*run->set, task, &job))
        run->set->kernel.fn(run->set->kernel.shader, job, &run->stats[worker].s);
}

}  // namespace

void run_tiles(const TileSet& set, ThreadPool* pool, RasterStats* stats) noexcept {
    if (pool == nullptr || pool->thread_count() <= 1) {
        TileJob job;
        for (std::int32_t i = 0; i < set.tiles; ++i)
            if (make_job(set, i, &job)) set.kernel.fn(set.kernel.shader, job, stats);
        return;
    }
    ParallelRun run;
    run.set = &set;
    pool->run(set.tiles, &run_one, &run);
    for (int w = 0; w < pool->thread_count(); ++w) stats->add(run.stats[w].s);
}

namespace {
struct TaskRun {
    TaskFn fn;
    void* ctx;
};
void run_task(void* ctx, int task, int /*worker*/) noexcept {
    const auto* r = static_cast<const TaskRun*>(ctx);
    r->fn(r->ctx, task);
}
}  // namespace

void run_tasks(ThreadPool* pool, int count, TaskFn fn, void* ctx) noexcept {
    if (pool == nullptr || pool->thread_count() <= 1) {
        for (int i = 0; i < count; ++i) fn(ctx, i);
        return;
    }
    TaskRun r{fn, ctx};
    pool->run(count, &run_task, &r);
}

bool threads_available() noexcept { return true; }
int pool_threads(const ThreadPool* pool) noexcept { return pool != nullptr ? pool->thread_count() : 1; }
ThreadPool* create_pool(int count) noexcept { return new (std::nothrow) ThreadPool(count); }
void destroy_pool(ThreadPool* pool) noexcept { delete pool; }

#else

void run_tiles(const TileSet& set, ThreadPool* /*pool*/, RasterStats* stats) noexcept {
    TileJob job;
    for (std::int32_t i = 0; i < set.tiles; ++i)
        if (make_job(set, i, &job)) set.kernel.fn(set.kernel.shader, job, stats);
}

void run_tasks(ThreadPool* /*pool*/, int count, TaskFn fn, void* ctx) noexcept {
    for (int i = 0; i < count; ++i) fn(ctx, i);
}

bool threads_available() noexcept { return false; }
int pool_threads(const ThreadPool* /*pool*/) noexcept { return 1; }
ThreadPool* create_pool(int /*count*/) noexcept { return nullptr; }
void destroy_pool(ThreadPool* /*pool*/) noexcept {}

#endif

}  // namespace pixlit::raster::detail
