// Set-up of kSetupLanes fast-path triangles at a time in SIMD lanes (setup_avx2.cpp), for
// draws without varyings. Its scalar twin is the one-triangle fast path of raster.cpp
// (process_fast -> fast_vertex -> setup_triangle): the lanes write the same record bytes,
// accept, cull and reject the same triangles (tests/raster/lane_setup_test.cpp compares
// both on seeded triangles; the raster suite's brute-force reference runs through draw()).
#ifndef PIXLIT_RASTER_SRC_SETUP_LANES_H
#define PIXLIT_RASTER_SRC_SETUP_LANES_H

#include <cstddef>
#include <cstdint>

#include "pixlit/raster/raster.h"

namespace pixlit::raster::detail {

inline constexpr int kSetupLanes = 4;

// Per-draw constants: SetupContext's viewport map and region, and the draw's face rules.
struct LaneSetup {
    double vp_x, vp_y, vp_hw, vp_hh;     // viewport origin and half size
    double depth_n, depth_half;          // window depth = depth_n + depth_half (nz + 1)
    std::int32_t x0, y0, x1, y1;         // writable frame rectangle
    // The batch's tile grid (TriangleRecord::bin_tile): tiles in a row, tile_row0 tiles_x + tile_col0.
    std::int32_t tiles_x, tile_base;
    // The face rules as lane masks (bit l: lane l): front = ccw ^ front_flip, culled = (front
    // ^ cull_flip) & cull_mask (back: 0xF, 0xF; front: 0, 0xF; none: 0, 0).
    std::uint32_t front_flip;            // 0xF for FrontFace::cw, else 0
    std::uint32_t cull_flip, cull_mask;
    // The draw's indices and positions (setup_group_avx2): index k's vertex at
    // positions + index * position_stride (position_stride < 2^31: validate()).
    const void* indices;
    std::uint32_t index_u16;             // 1: uint16_t indices, 0: uint32_t
    const std::uint8_t* positions;
    std::size_t position_stride;
};

// raster.cpp's kFastNdc (static_assert there): the fast test's bound |x|, |y| <= 4 w.
inline constexpr float kLaneFastNdc = 4.0f;

// Triangle counts of one group (popcounts of the lanes' masks, where the set-up's TU has the
// instruction).
struct LaneResult {
    bool fast;            // every vertex passed the fast test; else nothing was done
    unsigned accepted;    // records written, in lane order, at rec0, rec0 + stride, ...
    unsigned zero_area;   // RasterStats::rejected_zero_area
    unsigned culled;      // RasterStats::triangles_culled
};

// Input triangles [t, t + kSetupLanes) of the draw (LaneSetup's indices and positions, the
// vertex pointers formed in vector registers). If a vertex fails raster.cpp's fast test (*),
// returns fast = false having written nothing. Records of accepted triangles go to rec0 + k *
// stride, k their rank among the accepted; the other lanes' stores go to scratch (one record,
// 128 bytes).
using LaneGroupFn = LaneResult (*)(const LaneSetup& s, std::int32_t t, std::uint8_t* rec0, std::size_t stride,
                                   std::uint8_t* scratch);

// A run of groups of draw's serial set-up (setup_run_avx2): the batch's counts in and out.
// Groups [t, t + kSetupLanes) run while t + kSetupLanes <= t_end, the group passes the fast
// test and record_count * stride + bin_entries * 4 <= room (the caller's room less one
// group's worst case: 4 records and 4 bins a tile, so no flush falls inside a group). A
// group's lanes that are not accepted store to the slot after its accepted records (within
// those 4 records; nothing reads a slot at or past record_count). Each
// record is binned as draw bins it: one count of tile_count[bin_tile], or its tiles' counts
// from its bounds (kBinManyTiles).
struct LaneRun {
    std::int32_t t, t_end;                 // in: first triangle; out: first not set up
    // The batch's records (slot record_count is next), sizeof(TriangleRecord) bytes apart:
    // record_bytes(0, 0) of a draw without varyings or fixed data, the only draws in lanes.
    std::uint8_t* records;
    std::size_t record_count, bin_entries; // in and out
    std::size_t room;
    std::uint32_t* tile_count;             // the batch's per-tile counts (tiles_x a row)
    std::int32_t tiles_x, tile_col0, tile_row0;
    // A counter past the grid that nothing reads before the flush sets it (tile_count +
    // spare_tile is the batch's tile_offset[0]): lanes that count no bin add 1 there.
    std::uint32_t spare_tile;
    std::uint64_t zero_area, culled;       // out: the run's statistics (triangles_in = 4 groups)
};
using LaneRunFn = void (*)(const LaneSetup& s, LaneRun& run);

// count_record_bins (below) adds 1 to the count of each tile of the grid (tiles_x a row,
// tile (col0, row0) at tile_count[0]) that record tri's bounds touch, and returns how many.
// At most 2 x 2 tiles (every small record: vertex extents <= kSmallExtent, 64 pixels, give
// at most 65 pixel columns and rows) without a loop: the tiles it does not touch get + 0 at
// its first tile.
// Internal linkage: raster.cpp and the -mavx2 setup_avx2.cpp both include this header, and
// the linker must not merge an AVX2 copy into baseline code.
// count_bins_at: the same from the record's first tile's counter c and its tile columns and
// rows less one (dx, dy), as the lanes have them in registers.
static inline std::size_t count_bins_at(std::uint32_t* c, std::int32_t tiles_x, std::uint32_t dx,
                                        std::uint32_t dy) noexcept {
    if ((dx | dy) <= 1) {
        const std::uint32_t row = dy * static_cast<std::uint32_t>(tiles_x);
        ++c[0];
        c[dx] += dx;
        c[row] += dy;
        c[row + dx] += dx & dy;
        return static_cast<std::size_t>((dx + 1) * (dy + 1));
    }
    std::uint32_t* row = c;
    for (std::uint32_t j = 0; j <= dy; ++j, row += tiles_x)
        for (std::uint32_t i = 0; i <= dx; ++i) ++row[i];
    return static_cast<std::size_t>(dx + 1) * static_cast<std::size_t>(dy + 1);
}

static inline std::size_t count_record_bins(const TriangleRecord* tri, std::uint32_t* tile_count,
                                            std::int32_t tiles_x, std::int32_t col0, std::int32_t row0) noexcept {
    const std::int32_t tx0 = (tri->min_x >> kTileShift) - col0;
    const std::int32_t tx1 = (tri->max_x >> kTileShift) - col0;
    const std::int32_t ty0 = (tri->min_y >> kTileShift) - row0;
    const std::int32_t ty1 = (tri->max_y >> kTileShift) - row0;
    return count_bins_at(tile_count + (ty0 * tiles_x + tx0), tiles_x, static_cast<std::uint32_t>(tx1 - tx0),
                         static_cast<std::uint32_t>(ty1 - ty0));
}

#if PIXLIT_ENABLE_AVX2
void setup_run_avx2(const LaneSetup& s, LaneRun& run) noexcept;
LaneResult setup_group_avx2(const LaneSetup& s, std::int32_t t, std::uint8_t* rec0, std::size_t stride,
                            std::uint8_t* scratch) noexcept;
// The largest index of p[0..count), 0 for count <= 0 (validate()'s range check; scalar twin:
// max_index_scalar).
std::uint32_t max_index_avx2(const std::uint32_t* p, std::int32_t count) noexcept;
std::uint32_t max_index_avx2(const std::uint16_t* p, std::int32_t count) noexcept;
#endif

// The largest index of p[0..count), 0 for count <= 0: scalar, or AVX2 where the CPU has it.
std::uint32_t max_index(const std::uint32_t* p, std::int32_t count) noexcept;
std::uint32_t max_index(const std::uint16_t* p, std::int32_t count) noexcept;
std::uint32_t max_index_scalar(const std::uint32_t* p, std::int32_t count) noexcept;
std::uint32_t max_index_scalar(const std::uint16_t* p, std::int32_t count) noexcept;

// Test hook: sets up input triangles [t0, t0 + kSetupLanes) of `call` (which validates and
// has no varyings) through the lanes (lanes = true, where compiled and supported by the
// CPU) or through the one-triangle fast path, writing the accepted records compacted at
// recs (kSetupLanes * record_bytes(0, 0) bytes) and adding the statistics to *stats.
// Returns false (nothing done) if the group cannot take the requested path: no lanes, or
// a vertex fails the fast test (the lanes' test, or fast_inside3 for the scalar path).
// Compiled where the lanes are (not in bare-metal builds).
#if PIXLIT_ENABLE_AVX2
bool probe_lane_setup(const DrawCall& call, std::int32_t t0, bool lanes, std::uint8_t* recs,
                      std::int32_t* accepted, RasterStats* stats) noexcept;
#endif

}  // namespace pixlit::raster::detail

#endif
