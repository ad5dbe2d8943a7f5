// Setup half of the raster: validation, fetch, clipping, snapping, culling, plane setup and
// binning. Compiled once (no ISA flags); the traversal half is traverse.inl, per ISA.
#include "pixlit/raster/raster.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "pixlit/platform/cpu.h"
#include "raster_internal.h"
#include "setup_lanes.h"

namespace pixlit::raster {

namespace {

constexpr std::size_t align8(std::size_t n) noexcept { return (n + 7u) & ~std::size_t{7}; }
constexpr std::size_t align_record(std::size_t n) noexcept { return (n + kRecordAlign - 1u) & ~(kRecordAlign - 1u); }
// The record area starts at the first 64-byte boundary at or after p.
std::uint8_t* align_records(std::uint8_t* p) noexcept {
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p);
    return p + ((kRecordAlign - a % kRecordAlign) % kRecordAlign);
}

// floor(a / 2^kSubpixelBits): an arithmetic shift (>> of a negative value is arithmetic in
// C++20 and in every supported compiler; draw() relies on it for tile indices too).
constexpr std::int64_t floor_subpixel(std::int64_t a) noexcept { return a >> kSubpixelBits; }
static_assert(floor_subpixel(-1) == -1 && floor_subpixel(-256) == -1 && floor_subpixel(-257) == -2 &&
                  floor_subpixel(255) == 0,
              "arithmetic shift");

bool finite(double x) noexcept { return std::isfinite(x); }

// Round to nearest, ties to even (= nearbyint in the default rounding mode) for
// |x| < 2^51, without a libm call: adding and subtracting 1.5 * 2^52 leaves no fraction bits.
double round_even(double x) noexcept {
    constexpr double kMagic = 6755399441055744.0;
    return (x + kMagic) - kMagic;
}

// 2^-floor(log2(m)) for finite m > 0 whose exponent is in [-1022, 1022] (every float is),
// built from the exponent bits: exact, and no ilogb/ldexp library calls.
double pow2_scale(double m) noexcept {
    std::uint64_t bits;
    std::memcpy(&bits, &m, sizeof bits);
    const std::int64_t e = static_cast<std::int64_t>((bits >> 52) & 0x7FFu) - 1023;
    const std::uint64_t sbits = static_cast<std::uint64_t>(1023 - e) << 52;
    double r;
    std::memcpy(&r, &sbits, sizeof r);
    return r;
}

// A clip-space vertex scaled by a positive factor s (homogeneous: the same point): inputs are
// scaled by a power of two so that max(|x|, |y|, |z|, |w|) is in [1, 2), which keeps every
// plane distance and intersection well conditioned even for 1e30 coordinates. Varyings are
// the true (unscaled) values; interpolation parameters are corrected for the scale.
struct ClipVertex {
    double x, y, z, w;
    double s;
    double v[kMaxVaryings];
    double f[kMaxFixedVaryings];
};

// Plane distances; a vertex is inside a plane iff its distance is >= 0.
struct ClipPlanes {
    double gx_min, gx_max, gy_min, gy_max;   // guard band in NDC units
};

constexpr int kPlaneCount = 7;
// Below this w a vertex counts as behind the eye (w > 0 plane): 1 / kMinW stays finite in
// double and the guard band keeps x / w, y / w bounded.
constexpr double kMinW = 1e-30;

double plane_distance(const ClipVertex& p, int plane, const ClipPlanes& g) noexcept {
    switch (plane) {
        case 0: return p.z + p.w;                 // near: z >= -w
        case 1: return p.w - p.z;                 // far: z <= w
        case 2: return p.w - kMinW;               // w > 0
        case 3: return p.x - g.gx_min * p.w;      // guard band
        case 4: return g.gx_max * p.w - p.x;
        case 5: return p.y - g.gy_min * p.w;
        default: return g.gy_max * p.w - p.y;
    }
}

// Point on segment (in, out) where the plane distance is 0, always computed from the inside
// vertex towards the outside one, so that two triangles sharing an edge (in either
// direction) produce bit-identical new vertices: that keeps clipped meshes watertight.
void intersect(const ClipVertex& in, double d_in, const ClipVertex& out, double d_out,
               int nv, int nf, ClipVertex* r) noexcept {
    const double t = d_in / (d_in - d_out);
    r->x = in.x + t * (out.x - in.x);
    r->y = in.y + t * (out.y - in.y);
    r->z = in.z + t * (out.z - in.z);
    r->w = in.w + t * (out.w - in.w);
    // r = (1 - t) in + t out in scaled coordinates = s_r * ((1 - ta) in_true + ta out_true)
    // with s_r = (1 - t) s_in + t s_out and ta = t s_out / s_r: varyings interpolate by ta,
    // exactly as clipping unscaled vertices would.
    r->s = in.s + t * (out.s - in.s);
    const double ta = t * out.s / r->s;
    for (int k = 0; k < nv; ++k) r->v[k] = in.v[k] + ta * (out.v[k] - in.v[k]);
    for (int k = 0; k < nf; ++k) r->f[k] = in.f[k] + ta * (out.f[k] - in.f[k]);
}

// Sutherland-Hodgman against the planes in clip_mask. Returns the vertex count (0 if the
// triangle is clipped away).
int clip_polygon(ClipVertex* a, ClipVertex* b, int n, unsigned clip_mask, const ClipPlanes& g,
                 int nv, int nf, ClipVertex** result) noexcept {
    ClipVertex* src = a;
    ClipVertex* dst = b;
    for (int plane = 0; plane < kPlaneCount && n > 0; ++plane) {
        if (((clip_mask >> plane) & 1u) == 0) continue;
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const ClipVertex& p = src[i];
            const ClipVertex& q = src[(i + 1) % n];
            const double dp = plane_distance(p, plane, g);
            const double dq = plane_distance(q, plane, g);
            if (dp >= 0.0) dst[m++] = p;
            if ((dp >= 0.0) != (dq >= 0.0)) {
                if (dp >= 0.0)
                    intersect(p, dp, q, dq, nv, nf, &dst[m]);
                else
                    intersect(q, dq, p, dp, nv, nf, &dst[m]);
                ++m;
            }
        }
        n = m;
        ClipVertex* t = src;
        src = dst;
        dst = t;
    }
    *result = src;
    return n;
}

struct WindowVertex {
    std::int32_t X, Y;   // Fx24_8 raw
    double z;            // window depth
    double q;            // 1 / clip w
};

std::int32_t snap(double v) noexcept {
    // Round to nearest (ties away from zero): a fixed rule that the reference in the tests
    // reproduces. The guard band keeps |v| < 2^(kCoordBits - 8); clamp anyway for the
    // rounding slack of the clipper.
    const double lim = static_cast<double>((std::int32_t{1} << kCoordBits) - 1);
    double s = v * kSubpixelOne;
    if (s > lim) s = lim;
    if (s < -lim) s = -lim;
    return static_cast<std::int32_t>(round_even(s));
}

}  // namespace

std::size_t record_bytes(std::int32_t varying_count, std::int32_t fixed_count) noexcept {
    // The 1/w plane and the v/w planes are written and read only with varyings; fixed data
    // sits after the 1/w plane's slot (traverse.inl: planes + 1 + varying_count).
    const std::size_t planes = varying_count > 0 || fixed_count > 0 ? static_cast<std::size_t>(1 + varying_count) : 0u;
    return align_record(sizeof(TriangleRecord) + sizeof(PlaneSetup) * planes +
                        sizeof(std::int32_t) * 3u * static_cast<std::size_t>(fixed_count));
}

Rasterizer::Rasterizer(void* arena, std::size_t arena_bytes) noexcept {
    // Align the arena start to 8 bytes (records hold int64 and double).
    const std::uintptr_t p = reinterpret_cast<std::uintptr_t>(arena);
    const std::uintptr_t a = (p + 7u) & ~std::uintptr_t{7};
    if (arena != nullptr && arena_bytes >= a - p) {
        arena_ = reinterpret_cast<std::uint8_t*>(a);
        arena_bytes_ = arena_bytes - (a - p);
    }
}

std::size_t Rasterizer::arena_bytes_for(std::int32_t width, std::int32_t height,
                                        std::int32_t triangles_per_flush,
                                        std::int32_t varying_count,
                                        std::int32_t fixed_count) noexcept {
    if (width <= 0 || height <= 0 || triangles_per_flush <= 0) return 0;
    // A view may start anywhere inside a frame tile: one extra tile column and row.
    const std::size_t tiles = static_cast<std::size_t>(width / kTileSize + 2) *
                              static_cast<std::size_t>(height / kTileSize + 2);
    const std::size_t per_tri = record_bytes(varying_count, fixed_count) + 2u * sizeof(std::uint32_t);
    return 8u + kRecordAlign + tiles * 2u * sizeof(std::uint32_t) + tiles * sizeof(std::uint32_t) +
           record_bytes(varying_count, fixed_count) +
           per_tri * static_cast<std::size_t>(triangles_per_flush);
}

Status Rasterizer::set_thread_pool(ThreadPool* pool) noexcept {
    if (pool != nullptr && !detail::threads_available()) return Status::not_available;
    pool_ = pool;
    return Status::ok;
}

int Rasterizer::threads() const noexcept { return detail::pool_threads(pool_); }

Rasterizer::~Rasterizer() { detail::destroy_pool(owned_pool_); }

Status Rasterizer::set_threads(int count) noexcept {
    if (count < 1 || count > 64) return Status::invalid_value;
    if (count > 1 && !detail::threads_available()) return Status::not_available;
    if (pool_ == owned_pool_) pool_ = nullptr;
    detail::destroy_pool(owned_pool_);
    owned_pool_ = nullptr;
    if (count == 1) return Status::ok;
    owned_pool_ = detail::create_pool(count);
    if (owned_pool_ == nullptr) return Status::not_available;
    pool_ = owned_pool_;
    return Status::ok;
}

namespace {
template <class Index>
std::uint32_t max_of(const Index* p, std::int32_t count) noexcept {
    std::uint32_t m = 0;
    for (std::int32_t i = 0; i < count; ++i) m = p[i] > m ? p[i] : m;
    return m;
}
// Whether any of p[0..count) is >= n: the largest decides (no branch per index).
template <class Index>
bool any_index_at_least(const Index* p, std::int32_t count, std::uint32_t n) noexcept {
    return count > 0 && detail::max_index(p, count) >= n;
}
}  // namespace

std::uint32_t detail::max_index_scalar(const std::uint32_t* p, std::int32_t count) noexcept { return max_of(p, count); }
std::uint32_t detail::max_index_scalar(const std::uint16_t* p, std::int32_t count) noexcept { return max_of(p, count); }
std::uint32_t detail::max_index(const std::uint32_t* p, std::int32_t count) noexcept {
#if PIXLIT_ENABLE_AVX2
    if (isa_supported(Isa::avx2)) return max_index_avx2(p, count);
#endif
    return max_of(p, count);
}
std::uint32_t detail::max_index(const std::uint16_t* p, std::int32_t count) noexcept {
#if PIXLIT_ENABLE_AVX2
    if (isa_supported(Isa::avx2)) return max_index_avx2(p, count);
#endif
    return max_of(p, count);
}

Status Rasterizer::validate(const DrawCall& c) const noexcept {
    Status s = ::pixlit::validate(c.color);
    if (s != Status::ok) return s;
    if (c.depth != nullptr) {
        s = ::pixlit::validate(*c.depth);
        if (s != Status::ok) return s;
        if (c.depth->width != c.color.width || c.depth->height != c.color.height ||
            c.depth->origin_x != c.color.origin_x || c.depth->origin_y != c.color.origin_y)
            return Status::format_mismatch;
    }
    const RasterState& st = c.state;
    const Rect& vp = st.viewport;
    if (vp.width <= 0 || vp.height <= 0 || vp.width > kMaxViewDimension || vp.height > kMaxViewDimension)
        return Status::invalid_size;
    if (vp.x < -kMaxViewDimension || vp.x > kMaxViewDimension || vp.y < -kMaxViewDimension ||
        vp.y > kMaxViewDimension)
        return Status::invalid_value;
    if (c.color.origin_x < -kMaxViewDimension || c.color.origin_x > kMaxViewDimension ||
        c.color.origin_y < -kMaxViewDimension || c.color.origin_y > kMaxViewDimension)
        return Status::invalid_value;
    if (!std::isfinite(st.depth_near) || !std::isfinite(st.depth_far)) return Status::non_finite;
    if (st.depth_near < 0.0f || st.depth_near > 1.0f || st.depth_far < 0.0f || st.depth_far > 1.0f)
        return Status::invalid_value;
    if (static_cast<unsigned>(st.cull) > 2u || static_cast<unsigned>(st.front_face) > 1u ||
        static_cast<unsigned>(st.depth_func) > 7u)
        return Status::invalid_value;

    const VertexInput& v = c.vertices;
    if (v.varying_count < 0 || v.fixed_count < 0 || v.vertex_count < 0) return Status::invalid_size;
    if (v.varying_count > kMaxVaryings || v.fixed_count > kMaxFixedVaryings)
        return Status::too_many_varyings;
    const IndexInput& ix = c.indices;
    if (ix.count < 0 || ix.count % 3 != 0) return Status::invalid_size;
    if (static_cast<unsigned>(ix.type) > 1u) return Status::invalid_value;
    if (ix.count == 0) return Status::ok;
    if (ix.indices == nullptr || v.positions == nullptr) return Status::null_pointer;
    if (v.varying_count > 0 && v.varyings == nullptr) return Status::null_pointer;
    if (v.fixed_count > 0 && v.fixed_varyings == nullptr) return Status::null_pointer;
    if (v.position_stride_bytes < 16 || v.position_stride_bytes % 4 != 0) return Status::invalid_stride;
    if (v.varying_count > 0 &&
        (v.varying_stride_bytes < 4 * v.varying_count || v.varying_stride_bytes % 4 != 0))
        return Status::invalid_stride;
    if (v.fixed_count > 0 && (v.fixed_stride_bytes < 4 * v.fixed_count || v.fixed_stride_bytes % 4 != 0))
        return Status::invalid_stride;
    const std::uintptr_t ia = reinterpret_cast<std::uintptr_t>(ix.indices);
    if ((ix.type == IndexType::u16 && ia % 2u != 0) || (ix.type == IndexType::u32 && ia % 4u != 0))
        return Status::misaligned;
    if (reinterpret_cast<std::uintptr_t>(v.positions) % 4u != 0 ||
        (v.varyings != nullptr && reinterpret_cast<std::uintptr_t>(v.varyings) % 4u != 0) ||
        (v.fixed_varyings != nullptr && reinterpret_cast<std::uintptr_t>(v.fixed_varyings) % 4u != 0))
        return Status::misaligned;
    const std::uint32_t n = static_cast<std::uint32_t>(v.vertex_count);
    const bool bad = ix.type == IndexType::u16 ? any_index_at_least(static_cast<const std::uint16_t*>(ix.indices), ix.count, n)
                                               : any_index_at_least(static_cast<const std::uint32_t*>(ix.indices), ix.count, n);
    return bad ? Status::index_out_of_range : Status::ok;
}

namespace detail {
// Shared by draw() and snapped_triangles(): clip, snap, cull, set up one input triangle; the
// sink receives each fan triangle's record (already filled) and returns false to stop.
struct SetupContext {
    const DrawCall* call;
    ClipPlanes guard;
    double vp_x, vp_y, vp_hw, vp_hh;   // viewport origin and half size
    double depth_n, depth_f, depth_half;   // depth_half = (depth_f - depth_n) * 0.5
    std::int32_t x0, y0, x1, y1;       // writable frame rectangle
    // The batch's tile grid (Rasterizer::draw's Batch: the tiles that hold the rectangle).
    std::int32_t tile_col0, tile_row0, tiles_x, tiles_y;
    std::int32_t nv, nf;
    RasterStats* stats;
};
}  // namespace detail

// Per-draw binning state in the arena.
struct Rasterizer::Batch {
    // Region of the frame this draw may write: view rectangle intersected with the viewport.
    std::int32_t x0, y0, x1, y1;
    std::int32_t tile_col0, tile_row0, tiles_x, tiles_y;
    std::uint32_t* tile_count;    // tiles_x * tiles_y
    std::uint32_t* tile_offset;   // tiles_x * tiles_y
    std::uint8_t* records;
    std::size_t record_stride;
    std::size_t space;            // bytes for records + bins
    std::uint32_t record_count;
    std::size_t bin_entries;
    std::int32_t varying_count, fixed_count;
};

namespace {

using detail::SetupContext;

// Normalised device coordinates to frame coordinates (fx, fy) and a clamped nz: the one mapping
// of both set-up paths (process_triangle, process_fast), so that they snap alike.
struct WindowPoint {
    double fx, fy, nz;
};
inline WindowPoint to_window(const SetupContext& ctx, double nx, double ny, double nz) noexcept {
    if (nz < -1.0) nz = -1.0;
    if (nz > 1.0) nz = 1.0;
    return {ctx.vp_x + (nx + 1.0) * ctx.vp_hw, ctx.vp_y + (1.0 - ny) * ctx.vp_hh, nz};
}
// n + (f - n) / 2 (nz + 1), with (f - n) * 0.5 formed once per draw (the same operation).
inline double window_depth(const SetupContext& ctx, double nz) noexcept {
    return ctx.depth_n + ctx.depth_half * (nz + 1.0);
}
inline WindowVertex snap_window(const SetupContext& ctx, const WindowPoint& p, double q) noexcept {
    return {snap(p.fx), snap(p.fy), window_depth(ctx, p.nz), q};
}

// The float and fixed varyings of vertex `index` into out (both set-up paths); false if a
// float varying is not finite.
inline bool fetch_attributes(const SetupContext& ctx, std::uint32_t index, ClipVertex* out) noexcept {
    const VertexInput& v = ctx.call->vertices;
    bool ok = true;
    if (ctx.nv > 0) {
        const float* a = reinterpret_cast<const float*>(reinterpret_cast<const std::uint8_t*>(v.varyings) +
                                                        static_cast<std::size_t>(index) *
                                                            static_cast<std::size_t>(v.varying_stride_bytes));
        for (std::int32_t k = 0; k < ctx.nv; ++k) {
            out->v[k] = static_cast<double>(a[k]);
            ok = ok && finite(out->v[k]);
        }
    }
    if (ctx.nf > 0) {
        const std::int32_t* a = reinterpret_cast<const std::int32_t*>(
            reinterpret_cast<const std::uint8_t*>(v.fixed_varyings) +
            static_cast<std::size_t>(index) * static_cast<std::size_t>(v.fixed_stride_bytes));
        for (std::int32_t k = 0; k < ctx.nf; ++k) out->f[k] = static_cast<double>(a[k]);
    }
    return ok;
}

void fetch(const SetupContext& ctx, std::uint32_t index, ClipVertex* out) noexcept {
    const VertexInput& v = ctx.call->vertices;
    const float* p = reinterpret_cast<const float*>(reinterpret_cast<const std::uint8_t*>(v.positions) +
                                                    static_cast<std::size_t>(index) *
                                                        static_cast<std::size_t>(v.position_stride_bytes));
    out->x = static_cast<double>(p[0]);
    out->y = static_cast<double>(p[1]);
    out->z = static_cast<double>(p[2]);
    out->w = static_cast<double>(p[3]);
    out->s = 1.0;
    double m = std::fabs(out->x);
    if (std::fabs(out->y) > m) m = std::fabs(out->y);
    if (std::fabs(out->z) > m) m = std::fabs(out->z);
    if (std::fabs(out->w) > m) m = std::fabs(out->w);
    if (m > 0.0 && std::isfinite(m)) {
        out->s = pow2_scale(m);   // exact power of two
        out->x *= out->s;
        out->y *= out->s;
        out->z *= out->s;
        out->w *= out->s;
    }
    // The general path rejects non-finite varyings itself, before and after clipping
    // (process_triangle).
    (void)fetch_attributes(ctx, index, out);
}

// Fills rec (record_stride bytes) for window triangle (a, b, c) with clip vertices (ca, cb,
// cc). Returns false if the triangle is rejected (zero area, culled, outside the region).
bool setup_triangle(const SetupContext& ctx, const WindowVertex* wv[3], const ClipVertex* cv[3],
                    std::uint8_t* rec_bytes, bool keep_outside = false) noexcept {
    const std::int64_t X0 = wv[0]->X, Y0 = wv[0]->Y;
    std::int64_t dX1 = wv[1]->X - X0, dY1 = wv[1]->Y - Y0;
    std::int64_t dX2 = wv[2]->X - X0, dY2 = wv[2]->Y - Y0;
    // Cross product in frame coordinates (y down): > 0 means clockwise as seen on screen.
    std::int64_t area2 = dX1 * dY2 - dX2 * dY1;
    if (area2 == 0) {
        PIXLIT_RASTER_STAT(ctx.stats, rejected_zero_area, 1);
        return false;
    }
    // GL winding is judged in window space as seen (NDC y up = screen up), so a triangle
    // that is counter-clockwise on screen has area2 < 0 in y-down frame coordinates.
    const bool ccw = area2 < 0;
    const bool front = ctx.call->state.front_face == FrontFace::ccw ? ccw : !ccw;
    const CullMode cull = ctx.call->state.cull;
    if ((cull == CullMode::back && !front) || (cull == CullMode::front && front)) {
        PIXLIT_RASTER_STAT(ctx.stats, triangles_culled, 1);
        return false;
    }
    // Order so that area2 > 0: edges are then positive inside.
    int o[3] = {0, 1, 2};
    if (area2 < 0) {
        o[1] = 2;
        o[2] = 1;
        std::int64_t t = dX1; dX1 = dX2; dX2 = t;
        t = dY1; dY1 = dY2; dY2 = t;
        area2 = -area2;
    }
    const WindowVertex* p[3] = {wv[o[0]], wv[o[1]], wv[o[2]]};
    const ClipVertex* c[3] = {cv[o[0]], cv[o[1]], cv[o[2]]};

    std::int64_t min_X = p[0]->X, max_X = p[0]->X, min_Y = p[0]->Y, max_Y = p[0]->Y;
    for (int i = 1; i < 3; ++i) {
        if (p[i]->X < min_X) min_X = p[i]->X;
        if (p[i]->X > max_X) max_X = p[i]->X;
        if (p[i]->Y < min_Y) min_Y = p[i]->Y;
        if (p[i]->Y > max_Y) max_Y = p[i]->Y;
    }
    // Pixel px has its centre at 256 px + 128: the pixels whose centres lie in the box.
    std::int64_t px0 = floor_subpixel(min_X - kSubpixelOne / 2 + kSubpixelOne - 1);
    std::int64_t px1 = floor_subpixel(max_X - kSubpixelOne / 2);
    std::int64_t py0 = floor_subpixel(min_Y - kSubpixelOne / 2 + kSubpixelOne - 1);
    std::int64_t py1 = floor_subpixel(max_Y - kSubpixelOne / 2);
    if (px0 < ctx.x0) px0 = ctx.x0;
    if (py0 < ctx.y0) py0 = ctx.y0;
    if (px1 > ctx.x1 - 1) px1 = ctx.x1 - 1;
    if (py1 > ctx.y1 - 1) py1 = ctx.y1 - 1;
    if ((px0 > px1 || py0 > py1) && !keep_outside) return false;   // no pixel centre of the region in the box

    // Every field is assigned below (no zero fill of the whole record first).
    auto* rec = reinterpret_cast<TriangleRecord*>(rec_bytes);
    rec->min_x = static_cast<std::int16_t>(px0);
    rec->max_x = static_cast<std::int16_t>(px1);
    rec->min_y = static_cast<std::int16_t>(py0);
    rec->max_y = static_cast<std::int16_t>(py1);
    rec->ref_x = p[0]->X;
    rec->ref_y = p[0]->Y;
    rec->front_facing = front;
    rec->small = max_X - min_X <= kSmallExtent && max_Y - min_Y <= kSmallExtent;
    if (ctx.nf == 0) {
        // The record's tile for the serial binning (TriangleRecord::bin_tile; the lanes form
        // it alike). Bounds inside the region: tile indices >= 0.
        const std::int64_t tx0 = (px0 >> kTileShift) - ctx.tile_col0, tx1 = (px1 >> kTileShift) - ctx.tile_col0;
        const std::int64_t ty0 = (py0 >> kTileShift) - ctx.tile_row0, ty1 = (py1 >> kTileShift) - ctx.tile_row0;
        rec->bin_tile = tx0 == tx1 && ty0 == ty1 ? static_cast<std::uint32_t>(ty0 * ctx.tiles_x + tx0) : kBinManyTiles;
    }

    // Edge k from p[k] to p[k+1]: E = A X + B Y + C, A = Yi - Yj, B = Xj - Xi, positive inside.
    // Top-left rule (y down): the edge owns its pixels iff A > 0 (left) or A == 0 && B > 0
    // (top). E' = E - (owned ? 0 : 1) >= 0 <=> covered. With X = 256 px + 128:
    // E' = 256 (A px + B py) + C', C' = 128 (A + B) + C - bias, and for q = floor(C' / 256),
    // E' >= 0 <=> q + A px + B py >= 0 (C' - 256 q is in [0, 256)), exactly.
    std::int32_t edge_rem[3];
    for (int k = 0; k < 3; ++k) {
        const WindowVertex* pi = p[k];
        const WindowVertex* pj = p[(k + 1) % 3];
        const std::int64_t A = static_cast<std::int64_t>(pi->Y) - pj->Y;
        const std::int64_t B = static_cast<std::int64_t>(pj->X) - pi->X;
        const std::int64_t C = -A * pi->X - B * pi->Y;
        const bool owned = A > 0 || (A == 0 && B > 0);
        const std::int64_t Cp = (kSubpixelOne / 2) * (A + B) + C - (owned ? 0 : 1);
        const std::int64_t q = floor_subpixel(Cp);
        rec->ea[k] = static_cast<std::int32_t>(A);
        rec->eb[k] = static_cast<std::int32_t>(B);
        rec->ec_lo[k] = static_cast<std::uint32_t>(static_cast<std::uint64_t>(q));
        rec->ec_hi[k] = static_cast<std::int16_t>(q >> 32);   // arithmetic shift (see floor_subpixel)
        // E = E' + bias = 256 e + (C' - 256 q) + bias.
        edge_rem[k] = static_cast<std::int32_t>(Cp - q * kSubpixelOne) + (owned ? 0 : 1);
    }
    if (ctx.nf > 0) {
        // Read only by the integer-only varyings (traverse.inl, interpolate_fixed).
        for (int k = 0; k < 3; ++k) rec->edge_rem[k] = edge_rem[k];
        // Inside the triangle each E_k <= area2 < 2^49; shift so that E * inv_w (Q24) < 2^61.
#if defined(__GNUC__)
        const int bits = 64 - __builtin_clzll(static_cast<unsigned long long>(area2));   // area2 > 0
#else
        int bits = 0;
        while (bits < 62 && (area2 >> bits) != 0) ++bits;
#endif
        rec->fixed_shift = bits > 37 ? bits - 37 : 0;
    }

    // Planes through the snapped vertices (so that they agree with coverage).
    const double inv_area = 1.0 / static_cast<double>(area2);
    const double fdX1 = static_cast<double>(dX1), fdY1 = static_cast<double>(dY1);
    const double fdX2 = static_cast<double>(dX2), fdY2 = static_cast<double>(dY2);
    auto plane = [&](double v0, double v1, double v2) {
        PlaneSetup s;
        s.p0 = v0;
        s.dx = ((v1 - v0) * fdY2 - (v2 - v0) * fdY1) * inv_area;
        s.dy = ((v2 - v0) * fdX1 - (v1 - v0) * fdX2) * inv_area;
        return s;
    };
    rec->z = plane(p[0]->z, p[1]->z, p[2]->z);
    {
        // traverse.inl's tile_plane for the tile holding (min_x, min_y), operation for operation.
        const std::int32_t tile_x = (rec->min_x >> kTileShift) * kTileSize;
        const std::int32_t tile_y = (rec->min_y >> kTileShift) * kTileSize;
        const double X = static_cast<double>(tile_x * kSubpixelOne + kSubpixelOne / 2 - rec->ref_x);
        const double Y = static_cast<double>(tile_y * kSubpixelOne + kSubpixelOne / 2 - rec->ref_y);
        rec->zt = static_cast<float>(rec->z.p0 + rec->z.dx * X + rec->z.dy * Y);
        rec->zdx = static_cast<float>(rec->z.dx * kSubpixelOne);
        rec->zdy = static_cast<float>(rec->z.dy * kSubpixelOne);
    }
    auto* planes = reinterpret_cast<PlaneSetup*>(rec + 1);
    if (ctx.nv == 0 && ctx.nf == 0) {
        // Nothing reads 1/w, nor the fixed-varying fields, without varyings (traverse.inl):
        // skip its divisions.
        rec->w_min = 1.0f;
        return true;
    }
    // 1/w scaled by w_min so that values lie in (0, 1] whatever the clip w.
    double qmax = p[0]->q;
    if (p[1]->q > qmax) qmax = p[1]->q;
    if (p[2]->q > qmax) qmax = p[2]->q;
    const double qs[3] = {p[0]->q / qmax, p[1]->q / qmax, p[2]->q / qmax};
    rec->w_min = static_cast<float>(1.0 / qmax);
    for (int i = 0; i < 3; ++i) {
        std::int32_t fq = static_cast<std::int32_t>(round_even(qs[i] * 16777216.0));
        rec->fixed_inv_w[i] = fq < 1 ? 1 : fq;
    }
    if (ctx.nv > 0) {
        planes[0] = plane(qs[0], qs[1], qs[2]);
        for (std::int32_t k = 0; k < ctx.nv; ++k)
            planes[1 + k] = plane(c[0]->v[k] * qs[0], c[1]->v[k] * qs[1], c[2]->v[k] * qs[2]);
    }
    auto* fixed = reinterpret_cast<std::int32_t*>(planes + 1 + ctx.nv);
    for (std::int32_t k = 0; k < ctx.nf; ++k)
        for (int i = 0; i < 3; ++i) {
            double f = std::nearbyint(c[i]->f[k]);
            if (f > 2147483647.0) f = 2147483647.0;
            if (f < -2147483648.0) f = -2147483648.0;
            fixed[3 * k + i] = static_cast<std::int32_t>(f);
        }
    return true;
}

bool make_context(const DrawCall& call, RasterStats* stats, SetupContext* ctx) noexcept {
    const Rect& vp = call.state.viewport;
    ctx->call = &call;
    ctx->stats = stats;
    ctx->nv = call.vertices.varying_count;
    ctx->nf = call.vertices.fixed_count;
    ctx->vp_x = vp.x;
    ctx->vp_y = vp.y;
    ctx->vp_hw = 0.5 * vp.width;
    ctx->vp_hh = 0.5 * vp.height;
    ctx->depth_n = static_cast<double>(call.state.depth_near);
    ctx->depth_f = static_cast<double>(call.state.depth_far);
    ctx->depth_half = (ctx->depth_f - ctx->depth_n) * 0.5;
    const double G = kGuardBandPixels;
    // frame x = vp_x + (ndc_x + 1) hw; frame y = vp_y + (1 - ndc_y) hh (NDC y up, rows down).
    ctx->guard.gx_min = (-G - ctx->vp_x) / ctx->vp_hw - 1.0;
    ctx->guard.gx_max = (G - ctx->vp_x) / ctx->vp_hw - 1.0;
    ctx->guard.gy_min = 1.0 - (G - ctx->vp_y) / ctx->vp_hh;
    ctx->guard.gy_max = 1.0 - (-G - ctx->vp_y) / ctx->vp_hh;
    std::int32_t x0 = call.color.origin_x, y0 = call.color.origin_y;
    std::int32_t x1 = x0 + call.color.width, y1 = y0 + call.color.height;
    if (vp.x > x0) x0 = vp.x;
    if (vp.y > y0) y0 = vp.y;
    if (vp.x + vp.width < x1) x1 = vp.x + vp.width;
    if (vp.y + vp.height < y1) y1 = vp.y + vp.height;
    ctx->x0 = x0;
    ctx->y0 = y0;
    ctx->x1 = x1;
    ctx->y1 = y1;
    // Frame tiles are aligned to multiples of kTileSize (>> on negative values: arithmetic
    // shift, which C++20 guarantees and every supported compiler does).
    ctx->tile_col0 = x0 >> kTileShift;
    ctx->tile_row0 = y0 >> kTileShift;
    ctx->tiles_x = ((x1 - 1) >> kTileShift) - ctx->tile_col0 + 1;
    ctx->tiles_y = ((y1 - 1) >> kTileShift) - ctx->tile_row0 + 1;
    return x0 < x1 && y0 < y1;
}

std::uint32_t index_at(const IndexInput& ix, std::int32_t i) noexcept {
    return ix.type == IndexType::u16 ? static_cast<const std::uint16_t*>(ix.indices)[i]
                                     : static_cast<const std::uint32_t*>(ix.indices)[i];
}

// Clips and snaps input triangle t; calls emit(wv, cv) for each fan triangle. Returns false
// if emit asked to stop.
template <class Emit>
bool process_triangle(const SetupContext& ctx, std::int32_t t, Emit&& emit) noexcept {
    const IndexInput& ix = ctx.call->indices;
    ClipVertex buf_a[kMaxClipVertices], buf_b[kMaxClipVertices];
    PIXLIT_RASTER_STAT(ctx.stats, triangles_in, 1);
    for (int i = 0; i < 3; ++i) fetch(ctx, index_at(ix, 3 * t + i), &buf_a[i]);
    for (int i = 0; i < 3; ++i) {
        const ClipVertex& v = buf_a[i];
        bool ok = finite(v.x) && finite(v.y) && finite(v.z) && finite(v.w);
        for (std::int32_t k = 0; k < ctx.nv && ok; ++k) ok = finite(v.v[k]);
        if (!ok) {
            PIXLIT_RASTER_STAT(ctx.stats, rejected_non_finite, 1);
            return true;
        }
    }
    unsigned out_any = 0, out_all = (1u << kPlaneCount) - 1u;
    for (int i = 0; i < 3; ++i) {
        // The seven distances of plane_distance(), written out (same operations) so that no
        // switch runs per plane and vertex.
        const ClipVertex& v = buf_a[i];
        const ClipPlanes& g = ctx.guard;
        unsigned out = 0;
        out |= !(v.z + v.w >= 0.0) ? 1u : 0u;
        out |= !(v.w - v.z >= 0.0) ? 2u : 0u;
        out |= !(v.w - kMinW >= 0.0) ? 4u : 0u;
        out |= !(v.x - g.gx_min * v.w >= 0.0) ? 8u : 0u;
        out |= !(g.gx_max * v.w - v.x >= 0.0) ? 16u : 0u;
        out |= !(v.y - g.gy_min * v.w >= 0.0) ? 32u : 0u;
        out |= !(g.gy_max * v.w - v.y >= 0.0) ? 64u : 0u;
        static_assert(kPlaneCount == 7, "one term per clip plane");
        out_any |= out;
        out_all &= out;
    }
    if (out_all != 0) {
        PIXLIT_RASTER_STAT(ctx.stats, triangles_culled, 1);
        return true;
    }
    ClipVertex* poly = buf_a;
    int n = 3;
    if (out_any != 0) {
        PIXLIT_RASTER_STAT(ctx.stats, triangles_clipped, 1);
        n = clip_polygon(buf_a, buf_b, 3, out_any, ctx.guard, ctx.nv, ctx.nf, &poly);
        if (n < 3) {
            PIXLIT_RASTER_STAT(ctx.stats, triangles_culled, 1);
            return true;
        }
    }
    WindowVertex wv[kMaxClipVertices];
    for (int i = 0; i < n; ++i) {
        const ClipVertex& v = poly[i];
        const double rw = 1.0 / v.w;
        const double q = v.s * rw;   // 1 / unscaled clip w
        const WindowPoint wp = to_window(ctx, v.x * rw, v.y * rw, v.z * rw);
        bool ok = finite(wp.fx) && finite(wp.fy) && finite(wp.nz) && finite(q) && q > 0.0;
        for (std::int32_t k = 0; k < ctx.nv && ok; ++k) ok = finite(v.v[k] * q);
        for (std::int32_t k = 0; k < ctx.nf && ok; ++k) ok = finite(v.f[k]);
        if (!ok) {
            PIXLIT_RASTER_STAT(ctx.stats, rejected_non_finite, 1);
            return true;
        }
        wv[i] = snap_window(ctx, wp, q);
    }
    for (int i = 1; i + 1 < n; ++i) {
        const WindowVertex* w3[3] = {&wv[0], &wv[i], &wv[i + 1]};
        const ClipVertex* c3[3] = {&poly[0], &poly[i], &poly[i + 1]};
        if (!emit(w3, c3)) return false;
    }
    return true;
}

// The common case of process_triangle, without its general machinery: a triangle whose three
// vertices are finite and well inside every clip plane, set up from unscaled vertices. Returns
// -1, having done nothing (no statistic), when the triangle needs process_triangle; else 1, or
// 0 if emit asked to stop. Same snapped vertices, depths, 1/w and varyings as
// process_triangle (the note below says why), so it may take any subset of the unclipped
// triangles: it takes those whose vertices pass fast_inside's float test.
//
// fast_inside's test, on the clip-space floats (x, y, z, w):
//   2^-126 <= w <= FLT_MAX, |z| <= w, |x| <= kFastNdc w, |y| <= kFastNdc w      (*)
// (NaN fails every comparison; an infinite x, y or z fails one of the last three.) Why (*)
// puts the vertex inside all seven planes of process_triangle, as it tests them:
//  - process_triangle tests the vertex scaled by fetch's power of two s; every operation on
//    the scaled values is exact scaling of the same operation on the unscaled ones (double
//    has the range: s in [2^-130, 2^126] here), so planes 0, 1, 3..6 have the signs of the
//    unscaled distances, and the unscaled ones are what the rest of this note bounds.
//  - near, far: fl(z + w) >= 0 and fl(w - z) >= 0 hold exactly when z >= -w and z <= w
//    (a correctly rounded sum has the sign of the exact one).
//  - w > kMinW: max(|x|, |y|, |z|, |w|) = m <= kFastNdc w and m s >= 1, so w s >= 1 / kFastNdc.
//  - guard band: with D = kMaxViewDimension, validate() gives vp_x >= -D, vp_x + 2 hw <= 2D,
//    hw <= D / 2 (same in y). So (G - vp_x) / hw >= (G - 2D) / (D/2) + 2 and
//    (-G - vp_x) / hw <= -(G - D) / (D/2); make_context's gx_max = fl(fl((G - vp_x) / hw) - 1)
//    is then >= kGuardNdc = 2 (G - 2D) / D + 1 (monotone rounding, and that bound is a double
//    with few bits), gx_min <= -kGuardNdc, and likewise gy_min, gy_max. Then fl(gx_max w) >=
//    kGuardNdc w > kFastNdc w >= x, so fl(fl(gx_max w) - x) >= 0; the other three alike.
// Past the test, |x/w|, |y/w| <= kFastNdc put frame x, y within
// [-D - (kFastNdc - 1) D/2, 2D + (kFastNdc - 1) D/2], inside snap()'s clamp limits with
// margin, so fast_vertex rounds without clamping (same value); and 1/w <= 2^126 is finite.
// kFastNdc is a power of two, so fl(|x| / kFastNdc) <= w decides |x| <= kFastNdc w exactly for
// w >= 2^-126 (the quotient is exact unless |x| < 2^-124, and then both hold).
constexpr float kFastNdc = 4.0f;
static_assert(kFastNdc == detail::kLaneFastNdc, "the lanes test the same bound");
constexpr double kGuardNdc = 2.0 * (kGuardBandPixels - 2.0 * kMaxViewDimension) / kMaxViewDimension + 1.0;
static_assert(kGuardNdc > static_cast<double>(kFastNdc) + 0.5, "the fast path's bound must be well inside the guard band");
static_assert((2.0 * kMaxViewDimension + (static_cast<double>(kFastNdc) - 1.0) * kMaxViewDimension / 2.0 + 1.0) * kSubpixelOne <
                  static_cast<double>((std::int32_t{1} << kCoordBits) - 1),
              "fast-path frame coordinates need no clamp");

// 2^-126 <= w <= FLT_MAX on w's bits: positive floats order as their bits, and every
// negative float, -0, Inf and NaN lies outside the unsigned range.
inline bool fast_w_in_range(const float* p) noexcept {
    std::uint32_t b;
    std::memcpy(&b, p + 3, sizeof b);
    const bool in = b - 0x00800000u <= 0x7F7FFFFFu - 0x00800000u;
    return in;
}

#if defined(__GNUC__)
// Test (*) on clip-space vertices a, b, c, the three |x|, |y|, |z| tests of a vertex in the
// lanes of one 4-float vector (GCC vector extensions: SSE on x86-64, NEON on aarch64, scalar
// code elsewhere). The same IEEE comparisons as the scalar form below: fl(|v| * s) <= w
// with s = 1 / kFastNdc for x and y, 1 for z and w (lane 3 holds |w| <= w, implied by the
// range test).
using FastF4 = float __attribute__((vector_size(16)));
using FastI4 = std::int32_t __attribute__((vector_size(16)));
inline FastI4 fast_lanes(const float* p) noexcept {
    FastF4 v;
    std::memcpy(&v, p, sizeof v);
    const FastF4 a = reinterpret_cast<FastF4>(reinterpret_cast<FastI4>(v) & 0x7FFFFFFF);   // |v|
    const FastF4 s = {1.0f / kFastNdc, 1.0f / kFastNdc, 1.0f, 1.0f};
    const FastF4 w = {p[3], p[3], p[3], p[3]};
    return a * s <= w;
}
inline bool fast_inside3(const float* a, const float* b, const float* c) noexcept {
    const FastI4 m = fast_lanes(a) & fast_lanes(b) & fast_lanes(c);
    const bool xyz = (m[0] & m[1] & m[2]) != 0;
    const bool wa = fast_w_in_range(a), wb = fast_w_in_range(b), wc = fast_w_in_range(c);
    return xyz & wa & wb & wc;
}
#else
inline bool fast_inside(const float* p) noexcept {
    const float x = p[0], y = p[1], z = p[2], w = p[3];
    constexpr float kInv = 1.0f / kFastNdc;
    const bool wr = fast_w_in_range(p), zr = std::fabs(z) <= w;
    const bool xr = std::fabs(x) * kInv <= w, yr = std::fabs(y) * kInv <= w;
    return wr & zr & xr & yr;
}
inline bool fast_inside3(const float* a, const float* b, const float* c) noexcept {
    const bool ia = fast_inside(a), ib = fast_inside(b), ic = fast_inside(c);
    return ia & ib & ic;
}
#endif

// The window vertex of p (which passed (*)) as process_triangle computes it: to_window and
// snap_window operation for operation, snap without its clamp (see above).
inline WindowVertex fast_vertex(const SetupContext& ctx, const float* p) noexcept {
    const double rw = 1.0 / static_cast<double>(p[3]);
    const WindowPoint wp = to_window(ctx, static_cast<double>(p[0]) * rw, static_cast<double>(p[1]) * rw,
                                     static_cast<double>(p[2]) * rw);
    return {static_cast<std::int32_t>(round_even(wp.fx * kSubpixelOne)),
            static_cast<std::int32_t>(round_even(wp.fy * kSubpixelOne)), window_depth(ctx, wp.nz), rw};
}

template <class Emit>
int process_fast(const SetupContext& ctx, std::int32_t t, Emit&& emit) noexcept {
    const DrawCall& call = *ctx.call;
    const IndexInput& ix = call.indices;
    const VertexInput& vin = call.vertices;
    ClipVertex cv[3];
    WindowVertex wv[3];
    std::uint32_t indices[3];
    if (ix.type == IndexType::u16) {
        const std::uint16_t* p = static_cast<const std::uint16_t*>(ix.indices) + 3 * t;
        for (int i = 0; i < 3; ++i) indices[i] = p[i];
    } else {
        const std::uint32_t* p = static_cast<const std::uint32_t*>(ix.indices) + 3 * t;
        for (int i = 0; i < 3; ++i) indices[i] = p[i];
    }
    const auto* pos = reinterpret_cast<const std::uint8_t*>(vin.positions);
    const std::size_t pstride = static_cast<std::size_t>(vin.position_stride_bytes);
    const float* p3[3];
    for (int i = 0; i < 3; ++i) p3[i] = reinterpret_cast<const float*>(pos + indices[i] * pstride);
    // All three tests first, one branch: the three vertices' divisions then overlap.
    if (!fast_inside3(p3[0], p3[1], p3[2])) return -1;
    for (int i = 0; i < 3; ++i) wv[i] = fast_vertex(ctx, p3[i]);
    if (ctx.nv > 0 || ctx.nf > 0)
        for (int i = 0; i < 3; ++i)
            if (!fetch_attributes(ctx, indices[i], &cv[i])) return -1;
    PIXLIT_RASTER_STAT(ctx.stats, triangles_in, 1);
    const WindowVertex* w3[3] = {&wv[0], &wv[1], &wv[2]};
    const ClipVertex* c3[3] = {&cv[0], &cv[1], &cv[2]};
    return emit(w3, c3) ? 1 : 0;
}

// ---- Set-up in lanes (setup_lanes.h) ---------------------------------------------------------
//
// Draws without varyings set up groups of kSetupLanes consecutive input triangles at once
// when all of them pass the fast test and the group surely fits in the record space (so no
// flush or chunk stop can fall inside it); any other group runs triangle by triangle. The
// lanes write the one-triangle path's records in the same order with the same statistics,
// so the output and RasterStats do not depend on which path ran.


#if PIXLIT_ENABLE_AVX2
// The lane set-up function for this draw, or null (varyings, or no AVX2 on this CPU or under
// PIXLIT_FORCE_ISA). Only where the lanes are compiled: builds without them have no caller.
detail::LaneGroupFn lane_setup_fn(const SetupContext& ctx) noexcept {
    if (ctx.nv == 0 && ctx.nf == 0 && isa_supported(Isa::avx2)) return &detail::setup_group_avx2;
    return nullptr;
}
#endif

// The lanes' run of groups for draw's serial set-up, where lane_setup_fn has lanes; null too
// unless a record without varyings is sizeof(TriangleRecord), the run's step.
detail::LaneRunFn lane_run_fn(const SetupContext& ctx) noexcept {
#if PIXLIT_ENABLE_AVX2
    if (lane_setup_fn(ctx) != nullptr && record_bytes(0, 0) == sizeof(TriangleRecord)) return &detail::setup_run_avx2;
#else
    (void)ctx;
#endif
    return nullptr;
}

detail::LaneSetup lane_setup(const SetupContext& ctx) noexcept {
    detail::LaneSetup s;
    s.vp_x = ctx.vp_x;
    s.vp_y = ctx.vp_y;
    s.vp_hw = ctx.vp_hw;
    s.vp_hh = ctx.vp_hh;
    s.depth_n = ctx.depth_n;
    s.depth_half = ctx.depth_half;
    s.x0 = ctx.x0;
    s.y0 = ctx.y0;
    s.x1 = ctx.x1;
    s.y1 = ctx.y1;
    s.tiles_x = ctx.tiles_x;
    s.tile_base = ctx.tile_row0 * ctx.tiles_x + ctx.tile_col0;
    s.front_flip = ctx.call->state.front_face == FrontFace::ccw ? 0u : 0xFu;
    s.cull_flip = ctx.call->state.cull == CullMode::back ? 0xFu : 0u;
    s.cull_mask = ctx.call->state.cull == CullMode::none ? 0u : 0xFu;
    s.indices = ctx.call->indices.indices;
    s.index_u16 = ctx.call->indices.type == IndexType::u16 ? 1u : 0u;
    s.positions = reinterpret_cast<const std::uint8_t*>(ctx.call->vertices.positions);
    s.position_stride = static_cast<std::size_t>(ctx.call->vertices.position_stride_bytes);
    return s;
}

#if PIXLIT_ENABLE_AVX2
// (Only the test hook needs these: draw() lets the lanes run the fast test.)
// Clip-space vertex pointers of input triangle t; whether they pass the fast test (*).
inline bool fast_pointers(const SetupContext& ctx, std::int32_t t, const float* out[3]) noexcept {
    const IndexInput& ix = ctx.call->indices;
    const auto* pos = reinterpret_cast<const std::uint8_t*>(ctx.call->vertices.positions);
    const std::size_t pstride = static_cast<std::size_t>(ctx.call->vertices.position_stride_bytes);
    for (int i = 0; i < 3; ++i)
        out[i] = reinterpret_cast<const float*>(pos + index_at(ix, 3 * t + i) * pstride);
    return fast_inside3(out[0], out[1], out[2]);
}

// Pointers of group [t, t + kSetupLanes); whether every triangle passes the fast test.
inline bool gather_group(const SetupContext& ctx, std::int32_t t, const float* p[3][detail::kSetupLanes]) noexcept {
    bool ok = true;
    for (int l = 0; l < detail::kSetupLanes; ++l) {
        const float* q[3];
        ok = fast_pointers(ctx, t + l, q) && ok;
        for (int i = 0; i < 3; ++i) p[i][l] = q[i];
    }
    return ok;
}

#endif

#if PIXLIT_ENABLE_AVX2
// The lanes' statistics (the one-triangle path counts the same per triangle). Only
// probe_lane_setup reads a group's result; the runs count their own.
inline void lane_stats(const detail::LaneResult& r, RasterStats* stats) noexcept {
    PIXLIT_RASTER_STAT(stats, triangles_in, detail::kSetupLanes);
    PIXLIT_RASTER_STAT(stats, rejected_zero_area, r.zero_area);
    PIXLIT_RASTER_STAT(stats, triangles_culled, r.culled);
    PIXLIT_RASTER_STAT(stats, triangles_setup, r.accepted);
    (void)r;
    (void)stats;
}
#endif

// A run of lane groups (draw's serial set-up, or a parallel chunk's) and its statistics.
inline void run_lanes(detail::LaneRunFn lanes, const detail::LaneSetup& ls, detail::LaneRun& run,
                      RasterStats* stats) noexcept {
    const std::int32_t t0 = run.t;
    const std::size_t records0 = run.record_count;
    lanes(ls, run);
    PIXLIT_RASTER_STAT(stats, triangles_in, run.t - t0);
    PIXLIT_RASTER_STAT(stats, rejected_zero_area, run.zero_area);
    PIXLIT_RASTER_STAT(stats, triangles_culled, run.culled);
    PIXLIT_RASTER_STAT(stats, triangles_setup, run.record_count - records0);
    (void)t0;
    (void)records0;
    (void)stats;
}

}  // namespace

#if PIXLIT_ENABLE_AVX2
bool detail::probe_lane_setup(const DrawCall& call, std::int32_t t0, bool lanes, std::uint8_t* recs,
                              std::int32_t* accepted, RasterStats* stats) noexcept {
    SetupContext ctx;
    if (recs == nullptr || accepted == nullptr || stats == nullptr || !make_context(call, stats, &ctx)) return false;
    if (ctx.nv != 0 || ctx.nf != 0 || t0 < 0 || t0 + kSetupLanes > call.indices.count / 3) return false;
    const float* p[3][kSetupLanes];
    const std::size_t stride = record_bytes(0, 0);
    if (lanes) {
        // The lanes' own fast test decides (the scalar branch below uses fast_inside3).
        const LaneGroupFn fn = lane_setup_fn(ctx);
        if (fn == nullptr) return false;
        alignas(8) std::uint8_t scratch[sizeof(TriangleRecord)];
        const LaneResult r = fn(lane_setup(ctx), t0, recs, stride, scratch);
        if (!r.fast) return false;
        lane_stats(r, stats);
        *accepted = static_cast<std::int32_t>(r.accepted);
        return true;
    }
    if (!gather_group(ctx, t0, p)) return false;
    std::int32_t n = 0;
    for (std::int32_t t = t0; t < t0 + kSetupLanes; ++t)
        process_fast(ctx, t, [&](const WindowVertex* w3[3], const ClipVertex* c3[3]) {
            if (setup_triangle(ctx, w3, c3, recs + static_cast<std::size_t>(n) * stride)) {
                PIXLIT_RASTER_STAT(ctx.stats, triangles_setup, 1);
                ++n;
            }
            return true;
        });
    *accepted = n;
    return true;
}
#endif

Status Rasterizer::snapped_triangles(const DrawCall& call, std::int32_t* xy_out,
                                     std::int32_t max_triangles, std::int32_t* count) noexcept {
    if (count == nullptr || (xy_out == nullptr && max_triangles > 0)) return Status::null_pointer;
    *count = 0;
    const Status s = validate(call);
    if (s != Status::ok) return s;
    SetupContext ctx;
    RasterStats local;
    if (!make_context(call, &local, &ctx)) return Status::ok;
    alignas(8) std::uint8_t rec[sizeof(TriangleRecord) + sizeof(PlaneSetup) * (kMaxVaryings + 1) +
                                12 * kMaxFixedVaryings];
    std::int32_t n = 0;
    for (std::int32_t t = 0; t < call.indices.count / 3; ++t) {
        // Always the general path (not process_fast): the tests compare what draw() covers
        // with these vertices, which checks process_fast's snapping against it.
        const bool go = process_triangle(ctx, t, [&](const WindowVertex* w3[3], const ClipVertex* c3[3]) {
            if (!setup_triangle(ctx, w3, c3, rec, true)) return true;
            if (n >= max_triangles) return false;
            for (int i = 0; i < 3; ++i) {
                xy_out[6 * n + 2 * i] = w3[i]->X;
                xy_out[6 * n + 2 * i + 1] = w3[i]->Y;
            }
            ++n;
            return true;
        });
        if (!go) break;
    }
    *count = n;
    return Status::ok;
}

Status Rasterizer::probe_setup(const DrawCall& call, std::int32_t t, SetupProbe* out) const noexcept {
    if (out == nullptr) return Status::null_pointer;
    *out = SetupProbe{};
    const Status s = validate(call);
    if (s != Status::ok) return s;
    if (t < 0 || t >= call.indices.count / 3) return Status::invalid_value;
    SetupContext ctx;
    RasterStats local;
    if (!make_context(call, &local, &ctx)) return Status::ok;
    const auto copy = [](const WindowVertex* w3[3], std::int32_t* xy, double* zq) {
        for (int i = 0; i < 3; ++i) {
            xy[2 * i] = w3[i]->X;
            xy[2 * i + 1] = w3[i]->Y;
            zq[2 * i] = w3[i]->z;
            zq[2 * i + 1] = w3[i]->q;
        }
    };
    out->fast = process_fast(ctx, t, [&](const WindowVertex* w3[3], const ClipVertex* [3]) {
                    copy(w3, out->fast_xy, out->fast_zq);
                    return true;
                }) > 0;
    process_triangle(ctx, t, [&](const WindowVertex* w3[3], const ClipVertex* [3]) {
        if (out->general == 0) copy(w3, out->general_xy, out->general_zq);
        ++out->general;
        return true;
    });
    return Status::ok;
}

void Rasterizer::flush(Batch& b, const DrawCall& call, const TileKernel& kernel) noexcept {
    PIXLIT_RASTER_STAT(&stats_, flushes, 1);
    const std::int32_t tiles = b.tiles_x * b.tiles_y;
    if (b.record_count == 0) return;
    // Counting sort of (triangle, tile) pairs: bins go at the end of the space, contiguous
    // per tile, triangles in draw order within each tile.
    std::uint32_t* bins = reinterpret_cast<std::uint32_t*>(
        b.records + b.space - b.bin_entries * sizeof(std::uint32_t));
    std::uint32_t run = 0;
    for (std::int32_t i = 0; i < tiles; ++i) {
        b.tile_offset[i] = run;
        run += b.tile_count[i];
    }
    // Locals: the stores to bins and tile_offset (uint32) may alias any uint32 field of b, so
    // fields read in the loop would be reloaded per record.
    const std::uint32_t count = b.record_count;
    const std::uint8_t* const records = b.records;
    const std::size_t stride = b.record_stride;
    const std::int32_t col0 = b.tile_col0, row0 = b.tile_row0, tiles_x = b.tiles_x;
    std::uint32_t* const offset = b.tile_offset;
    // Keyed (draws without fixed varyings): the set-up left each record's one tile in
    // bin_tile, so only records over several tiles read their bounds here.
    const auto sort = [&](auto keyed) {
        for (std::uint32_t r = 0; r < count; ++r) {
            const auto* tri = reinterpret_cast<const TriangleRecord*>(records + r * stride);
            if constexpr (decltype(keyed)::value) {
                const std::uint32_t tile = tri->bin_tile;
                if (tile != kBinManyTiles) {
                    // The store, then the count's add in memory (four instructions; as
                    // bins[offset[tile]++], GCC formed the sum in a register and stored it:
                    // five).
                    bins[offset[tile]] = r;
                    ++offset[tile];
                    continue;
                }
            }
            const std::int32_t tx0 = (tri->min_x >> kTileShift) - col0;
            const std::int32_t tx1 = (tri->max_x >> kTileShift) - col0;
            const std::int32_t ty0 = (tri->min_y >> kTileShift) - row0;
            const std::int32_t ty1 = (tri->max_y >> kTileShift) - row0;
            std::uint32_t* const o = offset + (ty0 * tiles_x + tx0);
            if (((tx1 - tx0) | (ty1 - ty0)) <= 1) {   // at most 2 x 2 tiles (every small record): no loop
                // Each bin as the keyed one-tile bin above (the store, then the add in memory).
                const auto put = [&](std::uint32_t* at) {
                    bins[*at] = r;
                    ++*at;
                };
                put(o);
                if (tx1 != tx0) put(o + 1);
                if (ty1 != ty0) {
                    put(o + tiles_x);
                    if (tx1 != tx0) put(o + tiles_x + 1);
                }
                continue;
            }
            std::uint32_t* row = o;
            for (std::int32_t ty = ty0; ty <= ty1; ++ty, row += tiles_x)
                for (std::int32_t tx = 0; tx <= tx1 - tx0; ++tx) bins[row[tx]++] = r;
        }
    };
    if (b.fixed_count == 0) sort(std::true_type{});
    else sort(std::false_type{});
    // tile_offset now points at each tile's end.
    render_tiles(b, call, kernel, bins);
}

void Rasterizer::render_tiles(Batch& b, const DrawCall& call, const TileKernel& kernel,
                              const std::uint32_t* bins) noexcept {
    const std::int32_t tiles = b.tiles_x * b.tiles_y;
    detail::TileSet set;
    set.batch_tiles_x = b.tiles_x;
    set.tiles = tiles;
    set.kernel = kernel;
    set.bins = bins;
    set.tile_count = b.tile_count;
    set.tile_end = b.tile_offset;
    TileJob& base = set.base;
    base.records = b.records;
    base.record_stride = static_cast<std::int32_t>(b.record_stride);
    base.varying_count = b.varying_count;
    base.fixed_count = b.fixed_count;
    base.color = call.color;
    base.has_depth = call.depth != nullptr;
    if (call.depth != nullptr) base.depth = *call.depth;
    base.depth_func = call.state.depth_func;
    base.depth_write = call.state.depth_write;
    const float dn = call.state.depth_near, df = call.state.depth_far;
    base.depth_min = dn < df ? dn : df;
    base.depth_max = dn < df ? df : dn;
    set.tile_col0 = b.tile_col0;
    set.tile_row0 = b.tile_row0;
    set.x0 = b.x0;
    set.y0 = b.y0;
    set.x1 = b.x1;
    set.y1 = b.y1;
    detail::run_tiles(set, pool_, &stats_);
    for (std::int32_t i = 0; i < tiles; ++i) b.tile_count[i] = 0;
    b.record_count = 0;
    b.bin_entries = 0;
}


// ---- Parallel setup ------------------------------------------------------------------------
//
// With a pool of T >= 2 threads and enough triangles, setup (clip, snap, planes) and binning
// run in parallel too, else they would bound small-triangle throughput at any thread count.
// Each round splits the remaining input triangles into T consecutive chunks; chunk c writes
// its records into its own slots [c * cap, (c + 1) * cap) of the record area and counts its
// bins per tile. A chunk that runs out of record slots or bin budget stops before the input
// triangle that did not fit (that triangle's fan records, tile counts and statistics are
// undone). The round then commits chunks 0..k, k the first chunk that stopped early (its
// records up to the stop), discards the later chunks' work, renders (one flush) and resumes
// at the stop. Record indices are slot indices (gaps are never binned) and bins are written
// chunk by chunk, so every tile sees its triangles in draw order: the output is the serial
// output; only the flush points (and so RasterStats::flushes) may differ.

namespace {

constexpr std::int32_t kMaxSetupChunks = 8;
constexpr std::int32_t kParallelSetupMinTriangles = 512;
constexpr std::uint32_t kMaxFan = kMaxClipVertices - 2;   // records per input triangle, at most

struct SetupChunk {
    std::int32_t t_begin = 0, t_end = 0;   // input triangles of the chunk
    std::uint32_t slot0 = 0;               // first record slot
    std::uint32_t* tile_count = nullptr;   // per tile (this chunk's bins), then its bin cursor
    std::uint32_t records = 0;             // slots used
    std::size_t bins = 0;                  // bin entries
    std::int32_t t_stop = 0;               // first input triangle not set up
    RasterStats stats;
};

struct ParallelSetup {
    const SetupContext* ctx = nullptr;
    SetupChunk* chunks = nullptr;
    std::uint8_t* records = nullptr;
    std::size_t stride = 0;
    std::uint32_t slot_cap = 0;
    std::size_t bin_cap = 0;
    std::int32_t tiles = 0, tiles_x = 0, tile_col0 = 0, tile_row0 = 0;
    std::uint32_t* bins = nullptr;
};

struct TileRange {
    std::int32_t tx0, tx1, ty0, ty1;
};

TileRange tile_range(const TriangleRecord* tri, const ParallelSetup& ps) noexcept {
    return TileRange{(tri->min_x >> kTileShift) - ps.tile_col0, (tri->max_x >> kTileShift) - ps.tile_col0,
                     (tri->min_y >> kTileShift) - ps.tile_row0, (tri->max_y >> kTileShift) - ps.tile_row0};
}

void setup_chunk(void* p, int c) noexcept {
    auto* ps = static_cast<ParallelSetup*>(p);
    SetupChunk& ch = ps->chunks[c];
    SetupContext ctx = *ps->ctx;
    ch.stats = RasterStats{};
    ctx.stats = &ch.stats;
    for (std::int32_t i = 0; i < ps->tiles; ++i) ch.tile_count[i] = 0;
    ch.records = 0;
    ch.bins = 0;
    ch.t_stop = ch.t_end;
    // Counts the bins of the record at the chunk's next slot; false if they do not fit.
    const auto count_bins = [&](const std::uint8_t* rec) {
        const TileRange r = tile_range(reinterpret_cast<const TriangleRecord*>(rec), *ps);
        const std::size_t n = static_cast<std::size_t>(r.tx1 - r.tx0 + 1) * static_cast<std::size_t>(r.ty1 - r.ty0 + 1);
        if (ch.bins + n > ps->bin_cap) return false;
        if (n == 1)
            ++ch.tile_count[r.ty0 * ps->tiles_x + r.tx0];
        else
            for (std::int32_t ty = r.ty0; ty <= r.ty1; ++ty)
                for (std::int32_t tx = r.tx0; tx <= r.tx1; ++tx) ++ch.tile_count[ty * ps->tiles_x + tx];
        ch.bins += n;
        ++ch.records;
        return true;
    };
    // One input triangle; false if the chunk is full (the triangle's work undone, t_stop set).
    const auto one = [&](std::int32_t t) {
        const std::uint32_t rec0 = ch.records;
        const std::size_t bins0 = ch.bins;
        const RasterStats stats0 = ch.stats;
        bool full = false;
        const auto emit = [&](const WindowVertex* w3[3], const ClipVertex* c3[3]) {
            if (ch.records >= ps->slot_cap) {
                full = true;
                return false;
            }
            std::uint8_t* rec = ps->records + static_cast<std::size_t>(ch.slot0 + ch.records) * ps->stride;
            if (!setup_triangle(ctx, w3, c3, rec)) return true;
            if (!count_bins(rec)) {
                full = true;
                return false;
            }
            PIXLIT_RASTER_STAT(ctx.stats, triangles_setup, 1);
            return true;
        };
        if (process_fast(ctx, t, emit) < 0) process_triangle(ctx, t, emit);
        if (full) {
            // Undo the part of this input triangle's fan that fitted.
            for (std::uint32_t k = rec0; k < ch.records; ++k) {
                const TileRange r = tile_range(reinterpret_cast<const TriangleRecord*>(
                                                   ps->records + static_cast<std::size_t>(ch.slot0 + k) * ps->stride),
                                               *ps);
                for (std::int32_t ty = r.ty0; ty <= r.ty1; ++ty)
                    for (std::int32_t tx = r.tx0; tx <= r.tx1; ++tx) --ch.tile_count[ty * ps->tiles_x + tx];
            }
            ch.records = rec0;
            ch.bins = bins0;
            ch.stats = stats0;
            ch.t_stop = t;
            return false;
        }
        return true;
    };
    const detail::LaneRunFn lanes = lane_run_fn(ctx);
    detail::LaneSetup ls{};
    if (lanes != nullptr) ls = lane_setup(ctx);
    constexpr std::int32_t L = detail::kSetupLanes;
    constexpr std::size_t ul = static_cast<std::size_t>(L);
    // Groups in lanes from t (draw's serial run of groups, binning as it does) while they
    // surely fit and pass the fast test; returns the first triangle not set up. The run has
    // one room for records and bins together: each call gets the smaller of the two budgets
    // left (less a group's worst case: L records, L bins a tile), so a group it starts fits
    // both. A call runs at least one group unless the fast test stops it (never more calls
    // than groups); with draw_parallel's share (two bins a slot, so the bins' budget is the
    // smaller while records take 128 bytes of it each) a call runs about a sixteenth of the
    // chunk's slots left.
    const auto lane_run = [&](std::int32_t t) {
        for (;;) {
            const std::size_t slots_left = ps->slot_cap - ch.records, bins_left = ps->bin_cap - ch.bins;
            const std::size_t group_bins = ul * static_cast<std::size_t>(ps->tiles);
            if (slots_left < ul || bins_left < group_bins) return t;
            const std::size_t by_slots = (slots_left - ul) * sizeof(TriangleRecord);
            const std::size_t by_bins = (bins_left - group_bins) * sizeof(std::uint32_t);
            detail::LaneRun run;
            run.t = t;
            run.t_end = ch.t_end;
            run.records = ps->records + static_cast<std::size_t>(ch.slot0 + ch.records) * ps->stride;
            run.record_count = 0;
            run.bin_entries = 0;
            run.room = by_slots < by_bins ? by_slots : by_bins;
            run.tile_count = ch.tile_count;
            run.tiles_x = ps->tiles_x;
            run.tile_col0 = ps->tile_col0;
            run.tile_row0 = ps->tile_row0;
            // The chunk's counter past its grid (draw_parallel's layout): nothing reads it.
            run.spare_tile = static_cast<std::uint32_t>(ps->tiles);
            run_lanes(lanes, ls, run, ctx.stats);
            ch.records += static_cast<std::uint32_t>(run.record_count);
            ch.bins += run.bin_entries;
            const bool out_of_room = run.t + L <= ch.t_end &&
                                     run.record_count * sizeof(TriangleRecord) + run.bin_entries * sizeof(std::uint32_t) > run.room;
            t = run.t;
            if (!out_of_room) return t;
        }
    };
    for (std::int32_t t = ch.t_begin; t < ch.t_end;) {
        if (lanes != nullptr) t = lane_run(t);
        const std::int32_t end = lanes == nullptr || t + L > ch.t_end ? ch.t_end : t + L;
        for (; t < end; ++t)
            if (!one(t)) return;
    }
}

// Writes chunk c's bins at its per-tile cursors (tile_count holds them after the prefix sum).
void bin_chunk(void* p, int c) noexcept {
    auto* ps = static_cast<ParallelSetup*>(p);
    SetupChunk& ch = ps->chunks[c];
    // Without fixed data the set-up left each record's one tile in bin_tile (as flush's
    // sort reads it), so only records over several tiles read their bounds.
    const bool keyed = ps->ctx->nf == 0;
    // Locals: the bins' and counters' uint32 stores may alias ch's and ps's int32 and uint32
    // fields, which would be reloaded per record.
    const std::uint32_t slot0 = ch.slot0, count = ch.records;
    const std::uint8_t* rec = ps->records + static_cast<std::size_t>(slot0) * ps->stride;
    const std::size_t stride = ps->stride;
    std::uint32_t* const bins = ps->bins;
    std::uint32_t* const cursor = ch.tile_count;
    const std::int32_t tiles_x = ps->tiles_x;
    for (std::uint32_t slot = slot0; slot < slot0 + count; ++slot, rec += stride) {
        const auto* tri = reinterpret_cast<const TriangleRecord*>(rec);
        if (keyed && tri->bin_tile != kBinManyTiles) {
            bins[cursor[tri->bin_tile]++] = slot;
            continue;
        }
        const TileRange r = tile_range(tri, *ps);
        if ((r.tx0 ^ r.tx1) == 0 && (r.ty0 ^ r.ty1) == 0) {
            bins[cursor[r.ty0 * tiles_x + r.tx0]++] = slot;
            continue;
        }
        for (std::int32_t ty = r.ty0; ty <= r.ty1; ++ty)
            for (std::int32_t tx = r.tx0; tx <= r.tx1; ++tx) bins[cursor[ty * tiles_x + tx]++] = slot;
    }
}

}  // namespace

bool Rasterizer::draw_parallel(Batch& b, const DrawCall& call, const TileKernel& kernel,
                               const SetupContext& ctx) noexcept {
    const std::int32_t ntri = call.indices.count / 3;
    int chunks = detail::pool_threads(pool_);
    if (chunks > kMaxSetupChunks) chunks = kMaxSetupChunks;
    if (chunks < 2 || ntri < kParallelSetupMinTriangles) return false;
    const std::int32_t tiles = b.tiles_x * b.tiles_y;
    const std::size_t ut = static_cast<std::size_t>(tiles);
    // Space: per-chunk tile counters, then the record slots, then the bins.
    // (The record slots start at a 64-byte boundary: `counters` includes the padding.)
    // Each chunk's counters are tiles + 1 apart: the last is the lanes' spare counter
    // (LaneRun::spare_tile), which nothing reads.
    const std::size_t counters =
        align_record(static_cast<std::size_t>(chunks) * (ut + 1) * sizeof(std::uint32_t));
    if (b.space <= counters) return false;
    const std::size_t avail = b.space - counters;
    // Records take the share arena_bytes_for() gives them (a record and two bins a triangle).
    const std::size_t per_tri = b.record_stride + 2u * sizeof(std::uint32_t);
    const std::size_t slot_cap = (avail / per_tri) / static_cast<std::size_t>(chunks);
    const std::size_t record_bytes_all = slot_cap * static_cast<std::size_t>(chunks) * b.record_stride;
    const std::size_t bin_cap = (avail - record_bytes_all) / sizeof(std::uint32_t) / static_cast<std::size_t>(chunks);
    // Every chunk must hold the worst input triangle (a full fan over every tile), so that
    // chunk 0 always makes progress; and be worth splitting.
    if (slot_cap < 64 || bin_cap < kMaxFan * ut) return false;

    SetupChunk ch[kMaxSetupChunks];
    ParallelSetup ps;
    ps.ctx = &ctx;
    ps.chunks = ch;
    ps.records = b.records + counters;
    ps.stride = b.record_stride;
    ps.slot_cap = static_cast<std::uint32_t>(slot_cap);
    ps.bin_cap = bin_cap;
    ps.tiles = tiles;
    ps.tiles_x = b.tiles_x;
    ps.tile_col0 = b.tile_col0;
    ps.tile_row0 = b.tile_row0;
    ps.bins = reinterpret_cast<std::uint32_t*>(ps.records + record_bytes_all);
    for (int c = 0; c < chunks; ++c) {
        ch[c].tile_count = reinterpret_cast<std::uint32_t*>(b.records) + static_cast<std::size_t>(c) * (ut + 1);
        ch[c].slot0 = static_cast<std::uint32_t>(static_cast<std::size_t>(c) * slot_cap);
    }

    std::int32_t t = 0;
    while (t < ntri) {
        // Chunks of at most slot_cap - kMaxFan triangles: unclipped triangles always fit.
        std::int32_t per = (ntri - t + chunks - 1) / chunks;
        const std::int32_t max_per = static_cast<std::int32_t>(slot_cap - kMaxFan);
        if (per > max_per) per = max_per;
        int used = 0;
        for (int c = 0; c < chunks; ++c) {
            const std::int32_t t0 = t + c * per;
            if (t0 >= ntri) break;
            ch[c].t_begin = t0;
            ch[c].t_end = t0 + per < ntri ? t0 + per : ntri;
            ++used;
        }
        detail::run_tasks(pool_, used, &setup_chunk, &ps);
        int commit = used;
        for (int c = 0; c < used; ++c)
            if (ch[c].t_stop < ch[c].t_end) {
                commit = c + 1;
                break;
            }
        // Per-tile totals and each chunk's cursor into the bins (chunk order = draw order).
        std::size_t entries = 0;
        for (std::int32_t i = 0; i < tiles; ++i) {
            b.tile_count[i] = 0;
            for (int c = 0; c < commit; ++c) b.tile_count[i] += ch[c].tile_count[i];
        }
        std::uint32_t run = 0;
        for (std::int32_t i = 0; i < tiles; ++i) {
            for (int c = 0; c < commit; ++c) {
                const std::uint32_t n = ch[c].tile_count[i];
                ch[c].tile_count[i] = run;
                run += n;
            }
            b.tile_offset[i] = run;   // each tile's end
        }
        for (int c = 0; c < commit; ++c) {
            entries += ch[c].bins;
            stats_.add(ch[c].stats);
        }
        (void)entries;
        detail::run_tasks(pool_, commit, &bin_chunk, &ps);
        PIXLIT_RASTER_STAT(&stats_, flushes, 1);
        b.records = ps.records;   // record indices are slot indices from here
        render_tiles(b, call, kernel, ps.bins);
        b.records = ps.records - counters;
        t = ch[commit - 1].t_stop;
    }
    return true;
}

Status Rasterizer::draw(const DrawCall& call, const TileKernel& kernel) noexcept {
    if (kernel.fn == nullptr || kernel.shader == nullptr) return Status::null_pointer;
    const Status s = validate(call);
    if (s != Status::ok) return s;
    if (arena_ == nullptr) return Status::buffer_too_small;
    SetupContext ctx;
    if (!make_context(call, &stats_, &ctx)) return Status::ok;   // nothing of the view in the viewport

    Batch b;
    b.x0 = ctx.x0;
    b.y0 = ctx.y0;
    b.x1 = ctx.x1;
    b.y1 = ctx.y1;
    b.tile_col0 = ctx.tile_col0;
    b.tile_row0 = ctx.tile_row0;
    b.tiles_x = ctx.tiles_x;
    b.tiles_y = ctx.tiles_y;
    const std::size_t tiles = static_cast<std::size_t>(b.tiles_x) * static_cast<std::size_t>(b.tiles_y);
    b.varying_count = ctx.nv;
    b.fixed_count = ctx.nf;
    b.record_stride = record_bytes(ctx.nv, ctx.nf);
    // Tile counters, then the records from the next 64-byte boundary.
    const std::size_t counters = align8(tiles * 2u * sizeof(std::uint32_t));
    const std::size_t head = counters + static_cast<std::size_t>(align_records(arena_ + counters) - (arena_ + counters));
    if (arena_bytes_ < head || arena_bytes_ - head < b.record_stride + tiles * sizeof(std::uint32_t))
        return Status::buffer_too_small;
    b.tile_count = reinterpret_cast<std::uint32_t*>(arena_);
    b.tile_offset = b.tile_count + tiles;
    b.records = arena_ + head;
    b.space = (arena_bytes_ - head) & ~std::size_t{7};
    b.record_count = 0;
    b.bin_entries = 0;
    for (std::size_t i = 0; i < tiles; ++i) b.tile_count[i] = 0;
    if (draw_parallel(b, call, kernel, ctx)) return Status::ok;

    const std::int32_t ntri = call.indices.count / 3;
    // The grid as locals: the counters' stores may alias b's int32 fields, which would be
    // reloaded after each.
    const std::int32_t col0 = b.tile_col0, row0 = b.tile_row0, tiles_x = b.tiles_x;
    std::uint32_t* const tile_count = b.tile_count;
    // A record over several tiles, or any record where the set-up wrote no bin_tile.
    const auto bin_tiles = [&](const TriangleRecord* tri) {
        return detail::count_record_bins(tri, tile_count, tiles_x, col0, row0);
    };
    // Counts the bins of the record just written at slot b.record_count and takes the slot.
    // Keyed (no fixed varyings): the set-up left the record's one tile in bin_tile.
    const auto bin = [&](const std::uint8_t* rec, auto keyed) {
        const auto* tri = reinterpret_cast<const TriangleRecord*>(rec);
        ++b.record_count;
        if constexpr (decltype(keyed)::value) {
            const std::uint32_t tile = tri->bin_tile;
            if (tile != kBinManyTiles) {
                ++tile_count[tile];
                ++b.bin_entries;
                return;
            }
        }
        b.bin_entries += bin_tiles(tri);
    };
    const auto emit = [&](const WindowVertex* w3[3], const ClipVertex* c3[3]) {
        // Worst case this triangle needs a record and one bin per tile.
        if (static_cast<std::size_t>(b.record_count + 1) * b.record_stride +
                (b.bin_entries + tiles) * sizeof(std::uint32_t) > b.space)
            flush(b, call, kernel);
        std::uint8_t* rec = b.records + b.record_count * b.record_stride;
        if (!setup_triangle(ctx, w3, c3, rec)) return true;
        PIXLIT_RASTER_STAT(&stats_, triangles_setup, 1);
        if (b.fixed_count == 0) bin(rec, std::true_type{});
        else bin(rec, std::false_type{});
        return true;
    };
    const detail::LaneRunFn lanes = lane_run_fn(ctx);
    detail::LaneSetup ls{};
    if (lanes != nullptr) ls = lane_setup(ctx);
    constexpr std::uint32_t L = detail::kSetupLanes;
    // Room for the worst group: every triangle of it would have found room by emit's test,
    // so no flush falls inside a group.
    const std::size_t group_need = L * b.record_stride + L * tiles * sizeof(std::uint32_t);
    // Groups in lanes from t while they surely fit and pass the fast test (the lanes count
    // their records' bins as bin() does, and step sizeof(TriangleRecord), which is
    // b.record_stride = record_bytes(0, 0): lanes run only without varyings or fixed data);
    // returns the first triangle not set up.
    const auto lane_run = [&](std::int32_t t) {
        if (b.space < group_need) return t;
        detail::LaneRun run;
        run.t = t;
        run.t_end = ntri;
        run.records = b.records;
        run.record_count = b.record_count;
        run.bin_entries = b.bin_entries;
        run.room = b.space - group_need;
        run.tile_count = tile_count;
        run.tiles_x = tiles_x;
        run.tile_col0 = col0;
        run.tile_row0 = row0;
        // tile_count[tiles] is tile_offset[0] (the arena's layout above): flush sets it
        // before it reads it.
        run.spare_tile = static_cast<std::uint32_t>(tiles);
        run_lanes(lanes, ls, run, &stats_);
        b.record_count = static_cast<std::uint32_t>(run.record_count);
        b.bin_entries = run.bin_entries;
        return run.t;
    };
    for (std::int32_t t = 0; t < ntri;) {
        if (lanes != nullptr) t = lane_run(t);
        // One triangle at a time: the group the lanes declined, or (without lanes) all.
        const std::int32_t end = lanes == nullptr || t + static_cast<std::int32_t>(L) > ntri ? ntri : t + static_cast<std::int32_t>(L);
        for (; t < end; ++t)
            if (process_fast(ctx, t, emit) < 0) process_triangle(ctx, t, emit);
    }
    flush(b, call, kernel);
    return Status::ok;
}

}  // namespace pixlit::raster
