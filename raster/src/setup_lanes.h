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
    std::uint32_t cull;                  // CullMode as a number
    std::uint32_t front_ccw;             // 1 if FrontFace::ccw
};

// Lane bit masks of one group (bit l = triangle l of the group).
struct LaneResult {
    unsigned accepted;    // records written, in lane order, at rec0, rec0 + stride, ...
    unsigned zero_area;   // RasterStats::rejected_zero_area
    unsigned culled;      // RasterStats::triangles_culled
};

// p[i][l]: clip-space vertex i (x, y, z, w floats) of triangle l, every one having passed
// raster.cpp's fast test (*). Records of accepted triangles go to rec0 + k * stride, k their
// rank among the accepted; the other lanes' stores go to scratch (one record, 128 bytes).
using LaneSetupFn = LaneResult (*)(const LaneSetup& s, const float* const p[3][kSetupLanes],
                                   std::uint8_t* rec0, std::size_t stride, std::uint8_t* scratch);

#if PIXLIT_ENABLE_AVX2
LaneResult setup_lanes_avx2(const LaneSetup& s, const float* const p[3][kSetupLanes], std::uint8_t* rec0,
                            std::size_t stride, std::uint8_t* scratch) noexcept;
#endif

// Test hook: sets up input triangles [t0, t0 + kSetupLanes) of `call` (which validates, has no
// varyings and whose triangles all pass the fast test) through the lanes (lanes = true,
// where compiled and supported by the CPU) or through the one-triangle fast path, writing
// the accepted records compacted at recs (kSetupLanes * record_bytes(0, 0) bytes) and adding
// the statistics to *stats. Returns false (nothing done) if the group cannot take the
// requested path.
bool probe_lane_setup(const DrawCall& call, std::int32_t t0, bool lanes, std::uint8_t* recs,
                      std::int32_t* accepted, RasterStats* stats) noexcept;

}  // namespace pixlit::raster::detail

#endif
