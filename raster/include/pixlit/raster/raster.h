// pixlit raster: the triangle pipeline, generic over a shader. It knows nothing of lighting.
//
// Pipeline (docs/raster.md has the full story):
//   fetch (indexed triangle list, clip-space x y z w + varyings)
//   -> clip in homogeneous space against near, far and a guard band in x, y   (setup, once)
//   -> divide by w, viewport, snap to the Fx24_8 sub-pixel grid, cull, reject NaN/Inf and
//      zero area, integer edge functions with the top-left rule as a bias, planes for depth,
//      1/w and varying/w                                                      (setup, once)
//   -> bin into kTileSize x kTileSize tiles of the frame                      (setup, once)
//   -> per tile, per block of simd::kLanes pixels in a row: coverage mask, early depth test,
//      perspective-correct varyings, shader, pack to the ColorView format    (traversal)
//
// Setup (clip, snap, bin) is plain code compiled once into pixlit_raster. Traversal is a
// template over the shader, written once in traverse.inl and compiled per ISA inside an ISA
// namespace. The two meet through plain data only: TriangleRecord and TileJob below, and a
// TileKernel (a function pointer + the shader's address) that the Rasterizer calls once per
// tile (never per pixel).
//
// Writing a shader (see also shaders.inl, the two shaders that ship):
//   // my_shader_body.inl : no #include, only simd:: names (the platform lane API)
//   struct MyShader {
//       const MyUniforms* u;                       // plain data, shared by every ISA
//       static constexpr bool kWantsDerivatives = true;   // fill dvdx/dvdy (else left 0)
//       static constexpr ColorOutput kOutput = ColorOutput::float_rgba;
//       void shade(const FragmentBlock<simd::kLanes>& in, ColorBlock<simd::kLanes>& out) const;
//       // Optional facts that let pass 2 do less (traverse.inl, "Optional compile-time
//       // facts"): kVaryingCount, kFixedCount, kReadsDepthW, kOutputClamped, kLazyVaryings,
//       // and with kLazyVaryings kRowFacts (a per-chunk row_facts(RowBox) the blocks read).
//   };
//   // my_shader_avx2.cpp : compiled with pixlit_isa_source(<target> avx2 ...)
//   #include "pixlit/platform/simd_avx2.h"
//   #include "pixlit/raster/raster.h"
//   namespace mylib::avx2 {
//   namespace simd = pixlit::simd::avx2;
//   #include "pixlit/raster/traverse.inl"   // defines tile_kernel<Shader>() in this namespace
//   #include "my_shader_body.inl"
//   pixlit::Status draw_mine(pixlit::raster::Rasterizer& r, const pixlit::raster::DrawCall& c,
//                            const MyUniforms& u) {
//       const MyShader s{&u};
//       return r.draw(c, tile_kernel(s));      // s must outlive the call (it does)
//   }
//   }
// One such TU per ISA (scalar, sse2, avx2, neon); pick the function once with best_isa().
// The shader type must be declared inside the ISA namespace (the ODR rule of simd.h): a
// shader class outside it would be instantiated with different lane widths / flags.
//
// Determinism: coverage and depth are exact functions of the snapped vertices and of the
// pixel position in the frame, computed by the same IEEE operations in every kernel, so the
// output is bit-identical across ISAs, thread counts, and whole-frame versus strip/tile
// rendering, as long as shaders are themselves lane-width independent (pure per lane).
#ifndef PIXLIT_RASTER_RASTER_H
#define PIXLIT_RASTER_RASTER_H

#include <cstddef>
#include <cstdint>

#include "pixlit/config.h"
#include "pixlit/core/fixed.h"
#include "pixlit/core/status.h"
#include "pixlit/core/view.h"
#include "pixlit/platform/cpu.h"

namespace pixlit {
class ThreadPool;   // pixlit/platform/threads.h (hosted builds with PIXLIT_HAVE_THREADS only)
}

namespace pixlit::raster {

namespace detail {
struct SetupContext;   // raster.cpp
}

// ---- Fixed-point formats and the limits derived from them ----------------------------------

// Snapped screen positions: frame pixels in Fx24_8 (8 sub-pixel bits, as D3D10+ and
// llvmpipe). Pixel centres are at +0.5 (raw + 128).
using SubpixelCoord = Fx24_8;
inline constexpr int kSubpixelBits = SubpixelCoord::frac_bits;
inline constexpr std::int32_t kSubpixelOne = std::int32_t{1} << kSubpixelBits;

// Every snapped coordinate satisfies |raw| < 2^kCoordBits. Then an edge delta
// (A = Y0 - Y1, B = X1 - X0) satisfies |A|, |B| < 2^(kCoordBits + 1), and
//  - setup edge functions A*X + B*Y + C use int64: |C| < 2^(2 kCoordBits + 2) = 2^48;
//  - inside a tile that an edge crosses, the reduced edge value (the exact value / 2^8, see
//    docs/raster.md) spans at most (|A| + |B|) * kTileSize < 2^(kCoordBits + 2 + kTileShift)
//    = 2^31: traversal runs in int32 lanes with no overflow.
inline constexpr int kCoordBits = 23;
inline constexpr int kTileShift = 6;
inline constexpr std::int32_t kTileSize = std::int32_t{1} << kTileShift;   // 64 x 64 pixels
static_assert(kCoordBits + 2 + kTileShift <= 31, "crossed-tile edge values must fit int32");
static_assert(2 * kCoordBits + 2 <= 62, "setup edge functions must fit int64");
static_assert(kCoordBits + 1 <= 24, "subpixel offsets must convert to float exactly");

// Guard band: triangles are clipped in x and y only where they leave
// [-kGuardBandPixels, kGuardBandPixels] frame pixels (with a 256-pixel margin below the
// fixed-point limit for clip rounding). Ordinary off-screen triangles are never clipped.
inline constexpr std::int32_t kGuardBandPixels =
    (std::int32_t{1} << (kCoordBits - kSubpixelBits)) - 256;   // 32512
// A viewport may lie anywhere in [-kMaxViewDimension, 2 kMaxViewDimension) of the frame.
static_assert(kGuardBandPixels >= 2 * kMaxViewDimension + kMaxViewDimension / 2,
              "the guard band must contain every viewport with margin");
static_assert(kMaxViewDimension >= 4096, "the raster must support 4096 x 4096 viewports");

// Small triangles: snapped vertices spanning at most kSmallExtent sub-pixel units (64 pixels)
// in x and in y. traverse.inl's small-box path tests all three edges in int32 lanes at every
// lane of the box's rows in the tile, with no range mask and no trivial accept: for a lane
// centre (X, Y) there (within 64 pixels of the box in x, in its rows in y) and a vertex
// (Xi, Yi), |X - Xi| <= W + 256 kTileSize and |Y - Yi| <= H (W, H the vertex extents, and
// |A| <= H, |B| <= W), so the exact edge function |E| <= H (W + 256 kTileSize) + W H, and the
// reduced value (E / 256) is far from wrapping: the lanes' int32 values are exact there.
inline constexpr std::int32_t kSmallExtent = std::int32_t{1} << 14;
static_assert(static_cast<std::int64_t>(kSmallExtent) * (2 * kSmallExtent + kTileSize * kSubpixelOne) <
                  (std::int64_t{1} << 31),
              "small-box edge values must be exact in int32 lanes");

inline constexpr int kMaxVaryings = 16;        // float varyings per vertex
inline constexpr int kMaxFixedVaryings = 8;    // int32 varyings per vertex (integer rungs)
// A triangle clipped against 7 planes (near, far, w > 0, 4 guard band) has at most 3 + 7 = 10
// vertices: 8 fan triangles.
inline constexpr int kMaxClipVertices = 10;

// ---- State and inputs ----------------------------------------------------------------------

enum class CullMode : std::uint8_t { none, back, front };
enum class FrontFace : std::uint8_t { ccw, cw };   // winding in window space, GL convention
enum class DepthFunc : std::uint8_t { never, less, lequal, equal, greater, gequal, notequal, always };
enum class IndexType : std::uint8_t { u16, u32 };

struct RasterState {
    Rect viewport;                 // frame pixels (GL glViewport with y growing downward)
    float depth_near = 0.0f;       // glDepthRange, each in [0, 1]
    float depth_far = 1.0f;
    CullMode cull = CullMode::none;
    FrontFace front_face = FrontFace::ccw;
    DepthFunc depth_func = DepthFunc::less;
    bool depth_write = true;
};

// Vertex data the caller owns. Positions: 4 floats (x, y, z, w clip space) per vertex.
// Float varyings: varying_count floats per vertex (0..kMaxVaryings), interpolated
// perspective-correct. Fixed varyings: fixed_count int32 per vertex (0..kMaxFixedVaryings),
// any fixed format the shader chooses (e.g. Q16_16), interpolated perspective-correct with
// integer arithmetic only, delivered as int32 (see FragmentBlock::vfixed).
struct VertexInput {
    const float* positions = nullptr;
    std::int32_t position_stride_bytes = 16;   // >= 16, multiple of 4
    std::int32_t vertex_count = 0;
    const float* varyings = nullptr;
    std::int32_t varying_stride_bytes = 0;     // >= 4 * varying_count, multiple of 4
    std::int32_t varying_count = 0;
    const std::int32_t* fixed_varyings = nullptr;
    std::int32_t fixed_stride_bytes = 0;
    std::int32_t fixed_count = 0;
};

struct IndexInput {
    const void* indices = nullptr;   // uint16_t or uint32_t, naturally aligned
    IndexType type = IndexType::u32;
    std::int32_t count = 0;          // a multiple of 3 (triangle list)
};

// One draw. color may be a strip or tile sub-view of the frame: its origin_x/origin_y place
// it in the frame, and only frame pixels inside it (and inside the viewport) are written.
// depth, if not null, must have the same width, height and origin as color.
struct DrawCall {
    RasterState state;
    VertexInput vertices;
    IndexInput indices;
    ColorView color;
    const DepthView* depth = nullptr;
};

// ---- Statistics (compiled away when PIXLIT_HAVE_STATS == 0: every field stays 0) ----------

struct RasterStats {
    std::uint64_t triangles_in = 0;          // triangles fetched
    std::uint64_t triangles_clipped = 0;     // needed clipping (near/far or guard band)
    std::uint64_t triangles_culled = 0;      // back/front-face culled, or clipped away entirely
    std::uint64_t rejected_non_finite = 0;   // NaN/Inf in clip space or after clipping
    std::uint64_t rejected_zero_area = 0;    // zero area after snapping
    std::uint64_t triangles_setup = 0;       // fan triangles that reached binning
    std::uint64_t flushes = 0;               // arena-full flushes (plus one per draw)
    std::uint64_t pixels_shaded = 0;         // lanes passed to the shader with coverage
    std::uint64_t pixels_depth_failed = 0;   // covered lanes that failed the depth test

    void add(const RasterStats& o) noexcept {
        triangles_in += o.triangles_in;
        triangles_clipped += o.triangles_clipped;
        triangles_culled += o.triangles_culled;
        rejected_non_finite += o.rejected_non_finite;
        rejected_zero_area += o.rejected_zero_area;
        triangles_setup += o.triangles_setup;
        flushes += o.flushes;
        pixels_shaded += o.pixels_shaded;
        pixels_depth_failed += o.pixels_depth_failed;
    }
};

#if PIXLIT_HAVE_STATS
#define PIXLIT_RASTER_STAT(stats, field, n) ((stats)->field += static_cast<std::uint64_t>(n))
#else
#define PIXLIT_RASTER_STAT(stats, field, n) ((void)0)
#endif

// ---- The shader seam -------------------------------------------------------------------------

// One block of N pixels in a row of the frame: (x0 + i, y) for lane i. Lanes whose bit is
// clear in mask are not covered (or failed the depth test); their inputs are finite but
// meaningless and their outputs are ignored. Arrays are SoA: load them with simd::load_f32.
template <int N>
struct FragmentBlock {
    static constexpr int kLanes = N;
    static constexpr std::size_t kN = static_cast<std::size_t>(N);
    std::int32_t x0 = 0;             // frame pixel x of lane 0
    std::int32_t y = 0;              // frame pixel y of every lane
    std::uint32_t mask = 0;          // bit i: lane i covered and passed the depth test
    std::int32_t varying_count = 0;
    std::int32_t fixed_count = 0;
    bool front_facing = true;
    alignas(32) float z[kN];          // window depth at the pixel centre, in the depth range
    alignas(32) float w[kN];          // clip w at the pixel centre (1 / interpolated 1/w)
    // Perspective-correct varyings at the pixel centre, v[k][i] for varying k, lane i.
    alignas(32) float v[kMaxVaryings][kN];
    // Screen-space derivatives of v per pixel step in x and y (analytic, exact for the
    // interpolation model: d(p/q)/dx = (dp/dx - v dq/dx) / q); only when the shader sets
    // kWantsDerivatives, for mipmap level selection.
    alignas(32) float dvdx[kMaxVaryings][kN];
    alignas(32) float dvdy[kMaxVaryings][kN];
    // Fixed varyings, same raw format as the input (integer-only interpolation).
    alignas(32) std::int32_t vfixed[kMaxFixedVaryings][kN];
};

enum class ColorOutput : std::uint8_t {
    float_rgba,   // ColorBlock::r/g/b/a, linear, clamped to [0, 1] when packed to 8-bit formats
    rgba8,        // ColorBlock::rgba8: per lane bytes R, G, B, A in bits 0-7, 8-15, 16-23, 24-31
};

template <int N>
struct ColorBlock {
    static constexpr std::size_t kN = static_cast<std::size_t>(N);
    alignas(32) float r[kN];
    alignas(32) float g[kN];
    alignas(32) float b[kN];
    alignas(32) float a[kN];
    alignas(32) std::uint32_t rgba8[kN];
};

// ---- Plain data between setup and traversal -------------------------------------------------

// Reduced edge function at frame pixel (px, py): e = c + a * px + b * py (exact integers);
// the pixel centre is covered by the edge iff e >= 0. The top-left rule and the +0.5 centre
// are folded into c at setup (docs/raster.md derives it).
struct EdgeSetup {
    std::int32_t a = 0;
    std::int32_t b = 0;
    std::int64_t c = 0;
};

// An attribute plane in screen space: value(X, Y) = p0 + dx * (X - ref_x) + dy * (Y - ref_y)
// with X, Y in sub-pixel units (the frame pixel centre of (px, py) is X = 256 px + 128).
// Evaluated in double once per triangle and tile, then in float per pixel.
struct PlaneSetup {
    double p0 = 0.0;
    double dx = 0.0;
    double dy = 0.0;
};

// The fixed part of a set-up triangle; float_count PlaneSetup (1/w first, then v/w per
// varying) and fixed data follow it in the record when the draw has varyings (see
// record_bytes()). Records are 64-byte aligned and a multiple of 64 bytes long: two cache
// lines without varyings. The first line holds everything the small-box path of the traversal
// reads (traverse.inl), since records are read in bin order, i.e. scattered over the arena.
struct TriangleRecord {
    // ---- first cache line ----
    std::int16_t min_x = 0, min_y = 0, max_x = 0, max_y = 0;   // inclusive pixel bounds
    std::int32_t ea[3] = {0, 0, 0};        // edge k: a, b of EdgeSetup
    std::int32_t eb[3] = {0, 0, 0};
    std::uint32_t ec_lo[3] = {0, 0, 0};    // c of EdgeSetup modulo 2^32
    // The z plane as traverse.inl's tile_plane gives it for the tile that holds pixel
    // (min_x, min_y) (the same double operations, done at setup): t, dx, dy.
    float zt = 0.0f, zdx = 0.0f, zdy = 0.0f;
    bool front_facing = true;
    bool small = false;       // vertex extents <= kSmallExtent in x and y
    std::int16_t ec_hi[3] = {0, 0, 0};     // c of EdgeSetup = ec_hi 2^32 + ec_lo (edge())
    // ---- second cache line ----
    std::int32_t ref_x = 0, ref_y = 0;     // snapped vertex 0 (Fx24_8 raw)
    // Integer-only varyings (traverse.inl, interpolate_fixed): per vertex 1/w in Q24
    // normalised to the largest, the exact edge function at a pixel centre is
    // 256 * e + edge_rem[k], and edge values are shifted right by fixed_shift first.
    std::int32_t fixed_inv_w[3] = {0, 0, 0};
    std::int32_t edge_rem[3] = {0, 0, 0};
    union {
        std::int32_t fixed_shift = 0;   // draws with fixed varyings (above)
        // Draws without fixed varyings (written at set-up): the record's tile in the batch's
        // grid (row-major) if its bounds lie in one tile, else kBinManyTiles. Draw's serial
        // binning and the flush's counting sort read it instead of the four bounds.
        std::uint32_t bin_tile;
    };
    float w_min = 1.0f;       // 1/w planes are scaled by this (the smallest vertex w)
    PlaneSetup z;             // window depth

    EdgeSetup edge(int k) const noexcept {
        return EdgeSetup{ea[k], eb[k], std::int64_t{ec_hi[k]} * 4294967296 + std::int64_t{ec_lo[k]}};
    }
};
// |c| of an edge: c = floor(C' / 256) with |C'| <= |C| + 128 (|A| + |B|) + 1 < 2^(2 kCoordBits + 2)
// (raster.h's setup bound), so c / 2^32 fits int16 with room.
static_assert(2 * kCoordBits + 2 - kSubpixelBits - 32 <= 14, "edge c must fit ec_hi:ec_lo");
static_assert(offsetof(TriangleRecord, ref_x) == 64, "the small-box fields fill the first cache line");
static_assert(sizeof(TriangleRecord) == 128, "a record without varyings is two cache lines");
// Bounds are frame pixels of the region: inside [-kMaxViewDimension, 2 kMaxViewDimension].
static_assert(2 * kMaxViewDimension <= 32767 && kMaxViewDimension <= 32768, "record bounds fit int16");
inline constexpr std::size_t kRecordAlign = 64;
inline constexpr std::uint32_t kBinManyTiles = 0xFFFFFFFFu;   // TriangleRecord::bin_tile

struct TileJob {
    std::int32_t tile_x = 0, tile_y = 0;    // frame pixel origin of the tile (multiple of 64)
    std::int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;   // frame pixels to write: [x0,x1) x [y0,y1)
    const std::uint8_t* records = nullptr;  // TriangleRecord + planes, record_stride apart
    std::int32_t record_stride = 0;
    const std::uint32_t* triangles = nullptr;   // record indices for this tile, in draw order
    std::int32_t triangle_count = 0;
    std::int32_t varying_count = 0;
    std::int32_t fixed_count = 0;
    ColorView color;
    DepthView depth;
    bool has_depth = false;
    DepthFunc depth_func = DepthFunc::less;
    bool depth_write = true;
    float depth_min = 0.0f, depth_max = 1.0f;   // clamp range of window z
};

using TileKernelFn = void (*)(const void* shader, const TileJob& job, RasterStats* stats);

struct TileKernel {
    TileKernelFn fn = nullptr;
    const void* shader = nullptr;
};

// Bytes of one record for a draw with varying_count float and fixed_count fixed varyings.
std::size_t record_bytes(std::int32_t varying_count, std::int32_t fixed_count) noexcept;

inline const PlaneSetup* record_planes(const TriangleRecord* t) noexcept {
    return reinterpret_cast<const PlaneSetup*>(t + 1);   // sizeof(TriangleRecord) is a multiple of 8
}

// ---- The rasterizer -------------------------------------------------------------------------

// Owns no memory: the caller gives it an arena at construction, and it never allocates.
// Arena use per draw: per-tile counters for the tiles the colour view touches
// (8 bytes a tile), then records and bin entries. When records or bins are full, the
// triangles so far are rendered (a flush) and binning continues: output is identical to an
// unlimited arena because each tile still sees its triangles in draw order. A draw fails with
// Status::buffer_too_small, before drawing anything, if the arena cannot hold the tile
// counters plus one triangle's clipped fan binned into every tile.
//
// A Rasterizer is not thread-safe; give each thread its own (they share nothing).
class Rasterizer {
public:
    Rasterizer() noexcept = default;
    Rasterizer(void* arena, std::size_t arena_bytes) noexcept;
    ~Rasterizer();
    Rasterizer(const Rasterizer&) = delete;
    Rasterizer& operator=(const Rasterizer&) = delete;

    // Arena size that renders up to triangles_per_flush triangles (of the given varying
    // counts) between flushes, into a view of width x height pixels.
    static std::size_t arena_bytes_for(std::int32_t width, std::int32_t height,
                                       std::int32_t triangles_per_flush,
                                       std::int32_t varying_count = kMaxVaryings,
                                       std::int32_t fixed_count = 0) noexcept;

    // Tiles of each flush are rendered on the pool's threads (the caller's thread included);
    // null renders on the calling thread only. The pool must outlive the draws that use it;
    // it is the caller's (pixlit/platform/threads.h), so two rasterizers may share one but
    // not draw at the same time through it. Output does not depend on the thread count:
    // tiles are disjoint and each sees its triangles in draw order. not_available when the
    // build has no threads (PIXLIT_HAVE_THREADS == 0) and pool is not null.
    Status set_thread_pool(ThreadPool* pool) noexcept;
    // Convenience: a pool of count threads (the caller's included) owned by this Rasterizer,
    // created here (the one heap allocation, at configuration, never during a draw) and
    // joined by the destructor; 1 means no pool. invalid_value outside [1, 64];
    // not_available for count > 1 in builds without threads.
    Status set_threads(int count) noexcept;
    int threads() const noexcept;

    // Validates everything (views, state, strides, indices, varying counts), then draws.
    // On a non-ok status nothing was written.
    Status draw(const DrawCall& call, const TileKernel& kernel) noexcept;

    const RasterStats& stats() const noexcept { return stats_; }
    void reset_stats() noexcept { stats_ = RasterStats{}; }

    // For tests: the snapped fan triangles of a draw after clipping, culling and rejection
    // of zero-area and non-finite ones (including those with no pixel in the view), as Fx24_8
    // raw frame positions (x, y per vertex, in the order of the clipped polygon's fan),
    // without drawing. Returns the count
    // written (up to max_triangles) through *count.
    Status snapped_triangles(const DrawCall& call, std::int32_t* xy_out, std::int32_t max_triangles,
                             std::int32_t* count) noexcept;

    // For tests: input triangle t's window vertices by the set-up fast path (taken only for
    // some unclipped triangles) and by the general path (fetch, clip, snap), which must agree
    // bit for bit whenever the fast path takes a triangle. Per vertex: Fx24_8 x, y; window z;
    // 1 / clip w.
    struct SetupProbe {
        bool fast = false;          // the fast path took the triangle
        std::int32_t general = 0;   // fan triangles the general path emitted (after snapping)
        std::int32_t fast_xy[6] = {0, 0, 0, 0, 0, 0}, general_xy[6] = {0, 0, 0, 0, 0, 0};
        double fast_zq[6] = {0, 0, 0, 0, 0, 0}, general_zq[6] = {0, 0, 0, 0, 0, 0};   // z, q per vertex
    };
    Status probe_setup(const DrawCall& call, std::int32_t t, SetupProbe* out) const noexcept;

private:
    struct Batch;
    Status validate(const DrawCall& call) const noexcept;
    void flush(Batch& b, const DrawCall& call, const TileKernel& kernel) noexcept;
    void render_tiles(Batch& b, const DrawCall& call, const TileKernel& kernel,
                      const std::uint32_t* bins) noexcept;
    bool draw_parallel(Batch& b, const DrawCall& call, const TileKernel& kernel,
                       const detail::SetupContext& ctx) noexcept;

    std::uint8_t* arena_ = nullptr;
    std::size_t arena_bytes_ = 0;
    ThreadPool* pool_ = nullptr;
    ThreadPool* owned_pool_ = nullptr;
    RasterStats stats_;
};

}  // namespace pixlit::raster

#endif
