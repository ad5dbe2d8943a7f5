#include "raster_internal.h"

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

void run_tiles(const TileSet& set, int threads, RasterStats* stats) noexcept {
    (void)threads;
    TileJob job;
    for (std::int32_t i = 0; i < set.tiles; ++i)
        if (make_job(set, i, &job)) set.kernel.fn(set.kernel.shader, job, stats);
}

bool threads_available() noexcept { return false; }

}  // namespace pixlit::raster::detail
