// Private plumbing between setup (raster.cpp) and the tile scheduler (tiles.cpp).
#ifndef PIXLIT_RASTER_SRC_RASTER_INTERNAL_H
#define PIXLIT_RASTER_SRC_RASTER_INTERNAL_H

#include <cstdint>

#include "pixlit/raster/raster.h"

namespace pixlit::raster::detail {

// Every tile of one flush: TileJob template plus where each tile's bin list is.
struct TileSet {
    TileJob base;
    TileKernel kernel;
    const std::uint32_t* bins = nullptr;
    const std::uint32_t* tile_count = nullptr;   // per tile
    const std::uint32_t* tile_end = nullptr;     // per tile: one past its last bin entry
    std::int32_t tiles = 0;
    std::int32_t batch_tiles_x = 0;
    std::int32_t tile_col0 = 0, tile_row0 = 0;
    std::int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // writable frame rectangle
};

// The job of tile i of the set (false if it has no triangles).
bool make_job(const TileSet& set, std::int32_t i, TileJob* job) noexcept;

// Runs every non-empty tile once, on `threads` threads (tiles are disjoint, so the result
// does not depend on the thread count); per-thread statistics are added to *stats in
// worker order (sums, so the totals do not depend on the schedule either).
void run_tiles(const TileSet& set, ThreadPool* pool, RasterStats* stats) noexcept;

// Runs fn(ctx, i) for i in [0, count) on the pool's threads (serially without a pool or
// threads); returns when all have finished. Tasks must be independent.
using TaskFn = void (*)(void* ctx, int task);
void run_tasks(ThreadPool* pool, int count, TaskFn fn, void* ctx) noexcept;

bool threads_available() noexcept;
int pool_threads(const ThreadPool* pool) noexcept;
ThreadPool* create_pool(int count) noexcept;   // null if threads are unavailable
void destroy_pool(ThreadPool* pool) noexcept;

}  // namespace pixlit::raster::detail

#endif
