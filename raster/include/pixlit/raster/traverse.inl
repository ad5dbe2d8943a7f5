// Tile traversal, written once against the platform lane API and compiled per ISA.
//
// Include inside an ISA namespace that defines the alias `simd` (see raster.h and
// platform/simd.h), after pixlit/raster/raster.h and the simd backend header:
//     namespace mylib::avx2 { namespace simd = pixlit::simd::avx2;
//     #include "pixlit/raster/traverse.inl"
//     ... }
// It defines, in that namespace:
//     template <class Shader> ::pixlit::raster::TileKernel tile_kernel(const Shader& s);
// and the traversal templates behind it. No #include here on purpose.
//
// Exactness contract (every kernel, every lane width):
//  - coverage: reduced edge values are exact integers (int64 at the tile corner, then int32
//    wrapping lane arithmetic, exact because every value inside the tile's rectangle fits
//    int32, raster.h derives it); lanes outside the rectangle are masked before use;
//  - depth, 1/w, v/w: per pixel value = (t + dyf * j) + dxf * i in float, where t is the
//    plane at the tile's first pixel centre (evaluated in double, rounded once to float),
//    dxf/dyf the per-pixel gradients rounded to float, i/j the pixel offset in the tile.
//    The same IEEE operations in the same order in every kernel: identical bits.

namespace raster_traverse {

namespace pr = ::pixlit::raster;
inline constexpr int kN = simd::kLanes;
static_assert(pr::kTileSize % kN == 0, "blocks must tile a tile exactly");

struct TilePlane {
    float t;    // value at the tile's pixel (tile_x, tile_y) centre
    float dx;   // per pixel in x
    float dy;   // per pixel in y
};

inline TilePlane tile_plane(const pr::PlaneSetup& p, const pr::TriangleRecord& tri,
                            std::int32_t tile_x, std::int32_t tile_y) {
    const double X = static_cast<double>(tile_x * pr::kSubpixelOne + pr::kSubpixelOne / 2 - tri.ref_x);
    const double Y = static_cast<double>(tile_y * pr::kSubpixelOne + pr::kSubpixelOne / 2 - tri.ref_y);
    TilePlane r;
    r.t = static_cast<float>(p.p0 + p.dx * X + p.dy * Y);
    r.dx = static_cast<float>(p.dx * pr::kSubpixelOne);
    r.dy = static_cast<float>(p.dy * pr::kSubpixelOne);
    return r;
}

// Lane i of the block at tile offset (i0, j): (t + dy * j) + dx * (i0 + i).
inline simd::F32 eval_plane(const TilePlane& p, simd::F32 fi, float fj) {
    const float row = p.t + p.dy * fj;
    return simd::set1_f32(row) + simd::set1_f32(p.dx) * fi;
}

inline std::int32_t wrap_i32(std::int64_t v) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(v)));
}

// Window z to the buffer's integer format. d16: round(z * 65535) in float (exact rounding of
// the float product, error <= 0.5 LSB + float error of z). d32: z * 2^32 rounded to nearest
// in float, saturated to 2^32 - 128 (float keeps 24 significant bits: error <= 2^-24 z
// relative, stated in docs/raster.md). Both are monotonic in z.
inline simd::I32 depth_to_d16(simd::F32 z) {
    return simd::trunc_i32(z * simd::set1_f32(65535.0f) + simd::set1_f32(0.5f));
}
// Returns the d32 value with its top bit flipped (so that signed lane compares order it).
inline simd::I32 depth_to_d32_biased(simd::F32 z) {
    const simd::F32 s = z * simd::set1_f32(4294967296.0f) - simd::set1_f32(2147483648.0f);
    return simd::round_i32(simd::min(s, simd::set1_f32(2147483520.0f)));
}

template <class T>
inline simd::M32 depth_compare(pr::DepthFunc f, T frag, T stored) {
    switch (f) {
        case pr::DepthFunc::never: return simd::mask_false();
        case pr::DepthFunc::less: return frag < stored;
        case pr::DepthFunc::lequal: return frag <= stored;
        case pr::DepthFunc::equal: return frag == stored;
        case pr::DepthFunc::greater: return frag > stored;
        case pr::DepthFunc::gequal: return frag >= stored;
        case pr::DepthFunc::notequal: return frag != stored;
        case pr::DepthFunc::always: return simd::mask_true();
    }
    return simd::mask_false();
}

// Bit count of a lane mask without a libgcc call on ISAs without popcnt.
inline std::uint64_t count_bits(std::uint32_t m) {
#if defined(__POPCNT__)
    return static_cast<std::uint64_t>(__builtin_popcount(m));   // one instruction (avx2 TUs)
#else
    m = m - ((m >> 1) & 0x55555555u);
    m = (m & 0x33333333u) + ((m >> 2) & 0x33333333u);
    m = (m + (m >> 4)) & 0x0F0F0F0Fu;
    return static_cast<std::uint64_t>((m * 0x01010101u) >> 24);
#endif
}

inline float clamp_unit(float x) { return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x); }

// Float colour channel -> 8 bits: clamp to [0, 1] (NaN -> 0, as core/color.h), then
// trunc(fl(fl(c * 255) + 0.5)). This equals core's round(c * 255) (computed in double)
// except where c * 255 lies within 2^-16 of a half-integer (float rounding of the product),
// where it may be 1 higher; identical on every ISA.
inline simd::I32 to_u8(simd::F32 c) {
    const simd::F32 cl = simd::min(simd::max(c, simd::set1_f32(0.0f)), simd::set1_f32(1.0f));
    return simd::trunc_i32(cl * simd::set1_f32(255.0f) + simd::set1_f32(0.5f));
}

template <class Shader>
inline void pack_rgba8(const pr::ColorBlock<kN>& c, std::uint32_t* out) {
    if constexpr (Shader::kOutput == pr::ColorOutput::rgba8) {
        for (int i = 0; i < kN; ++i) out[i] = c.rgba8[i];
    } else {
        const simd::I32 r = to_u8(simd::load_f32(c.r));
        const simd::I32 g = to_u8(simd::load_f32(c.g));
        const simd::I32 b = to_u8(simd::load_f32(c.b));
        const simd::I32 a = to_u8(simd::load_f32(c.a));
        const simd::I32 v = r | simd::sll<8>(g) | simd::sll<16>(b) | simd::sll<24>(a);
        simd::store(reinterpret_cast<std::int32_t*>(out), v);
    }
}

// Writes lanes [lo, hi) that are set in mask; p points at lane 0's pixel (may be outside the
// view for lanes outside [lo, hi): never dereferenced there).
template <class Shader>
inline void write_color(const ::pixlit::ColorView& view, std::int32_t vx0, std::int32_t vy,
                        std::uint32_t mask, bool full, const pr::ColorBlock<kN>& c) {
    std::uint8_t* row = view.row(vy);
    // The whole-vector path stores packed 32-bit lanes as they sit in memory, which is the
    // RGBA8888 byte order only on little-endian hosts; big-endian hosts take the per-byte path.
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    constexpr bool kLanesInByteOrder = false;
#else
    constexpr bool kLanesInByteOrder = true;
#endif
    if (kLanesInByteOrder && full &&
        (view.format == ::pixlit::PixelFormat::rgba8888 || view.format == ::pixlit::PixelFormat::bgra8888)) {
        // Every lane is inside the view: blend with the old pixels and store whole vectors.
        simd::I32 v;
        if constexpr (Shader::kOutput == pr::ColorOutput::rgba8) {
            // Packed already: no copy through a staging array.
            v = simd::load_i32(reinterpret_cast<const std::int32_t*>(c.rgba8));
        } else {
            alignas(32) std::uint32_t px[kN];
            pack_rgba8<Shader>(c, px);
            v = simd::load_i32(reinterpret_cast<const std::int32_t*>(px));
        }
        if (view.format == ::pixlit::PixelFormat::bgra8888)
            v = (v & simd::set1_i32(static_cast<std::int32_t>(0xFF00FF00u))) |
                simd::sll<16>(v & simd::set1_i32(0xFF)) | (simd::srl<16>(v) & simd::set1_i32(0xFF));
        std::uint8_t* d = row + static_cast<std::ptrdiff_t>(vx0) * 4;
        if (mask != (1u << kN) - 1u) v = simd::select(simd::mask_from_bits(mask), v, simd::load_bytes(d));
        simd::store_bytes(d, v);
        return;
    }
    switch (view.format) {
        case ::pixlit::PixelFormat::rgba8888:
        case ::pixlit::PixelFormat::bgra8888: {
            alignas(32) std::uint32_t px[kN];
            pack_rgba8<Shader>(c, px);
            const bool swap = view.format == ::pixlit::PixelFormat::bgra8888;
            for (int i = 0; i < kN; ++i) {
                if (((mask >> i) & 1u) == 0) continue;
                std::uint32_t v = px[i];
                if (swap) v = (v & 0xFF00FF00u) | ((v & 0xFFu) << 16) | ((v >> 16) & 0xFFu);
                std::uint8_t* d = row + static_cast<std::ptrdiff_t>(vx0 + i) * 4;
                d[0] = static_cast<std::uint8_t>(v);
                d[1] = static_cast<std::uint8_t>(v >> 8);
                d[2] = static_cast<std::uint8_t>(v >> 16);
                d[3] = static_cast<std::uint8_t>(v >> 24);
            }
            break;
        }
        case ::pixlit::PixelFormat::rgb565: {
            alignas(32) std::uint32_t px[kN];
            pack_rgba8<Shader>(c, px);
            std::uint16_t* d = reinterpret_cast<std::uint16_t*>(row) + vx0;
            for (int i = 0; i < kN; ++i) {
                if (((mask >> i) & 1u) == 0) continue;
                // 8-bit -> 5/6-bit by round(c * 31 / 255) in integers (exact rounding).
                const std::uint32_t v = px[i];
                const std::uint32_t r5 = ((v & 0xFFu) * 31u + 127u) / 255u;
                const std::uint32_t g6 = (((v >> 8) & 0xFFu) * 63u + 127u) / 255u;
                const std::uint32_t b5 = (((v >> 16) & 0xFFu) * 31u + 127u) / 255u;
                d[i] = static_cast<std::uint16_t>((r5 << 11) | (g6 << 5) | b5);
            }
            break;
        }
        case ::pixlit::PixelFormat::l8: {
            alignas(32) std::uint32_t px[kN];
            pack_rgba8<Shader>(c, px);
            std::uint8_t* d = row + vx0;
            for (int i = 0; i < kN; ++i) {
                if (((mask >> i) & 1u) == 0) continue;
                // Rec. 601 luma in integers: (77 R + 150 G + 29 B + 128) >> 8, exact.
                const std::uint32_t v = px[i];
                const std::uint32_t l =
                    (77u * (v & 0xFFu) + 150u * ((v >> 8) & 0xFFu) + 29u * ((v >> 16) & 0xFFu) + 128u) >> 8;
                d[i] = static_cast<std::uint8_t>(l);
            }
            break;
        }
        case ::pixlit::PixelFormat::rgba_f32: {
            float* d = reinterpret_cast<float*>(row) + static_cast<std::ptrdiff_t>(vx0) * 4;
            for (int i = 0; i < kN; ++i) {
                if (((mask >> i) & 1u) == 0) continue;
                if constexpr (Shader::kOutput == pr::ColorOutput::rgba8) {
                    const std::uint32_t v = c.rgba8[i];
                    for (int k = 0; k < 4; ++k)
                        d[i * 4 + k] = static_cast<float>((v >> (8 * k)) & 0xFFu) * (1.0f / 255.0f);
                } else {
                    d[i * 4 + 0] = c.r[i];
                    d[i * 4 + 1] = c.g[i];
                    d[i * 4 + 2] = c.b[i];
                    d[i * 4 + 3] = c.a[i];
                }
            }
            break;
        }
    }
}

// Integer-only perspective-correct interpolation of the fixed varyings for the lanes in
// mask (scalar per lane: this is the path for cores without an FPU, where lanes are plain
// arrays anyway; it needs 64-bit multiplies and one 64-bit division per pixel).
// Barycentric weight of vertex k+2 is the exact edge function E_k at the pixel centre
// (256 e + edge_rem); perspective weights u_i = E * inv_w_i with inv_w_i in Q24 normalised
// to the largest; normalised to Q16 barycentrics by one division.
// Error (docs/raster.md): |v - exact| <= (|f1 - f0| + |f2 - f0|) (2^-16 + 2^-23 w_max/w_min)
// + 1 LSB of the raw format (the final floor), for w_max/w_min <= 2^20.
inline void interpolate_fixed(const pr::TriangleRecord& tri, const std::int32_t* fixed,
                              std::int32_t fixed_count, std::int32_t px0, std::int32_t py,
                              std::uint32_t mask, pr::FragmentBlock<kN>& fb) {
    for (int i = 0; i < kN; ++i) {
        if (((mask >> i) & 1u) == 0) {
            for (std::int32_t k = 0; k < fixed_count; ++k) fb.vfixed[k][i] = 0;
            continue;
        }
        const std::int64_t px = px0 + i;
        std::int64_t u[3];
        for (int k = 0; k < 3; ++k) {
            const pr::EdgeSetup& e = tri.edge[k];
            const std::int64_t ev = e.c + static_cast<std::int64_t>(e.a) * px + static_cast<std::int64_t>(e.b) * py;
            std::int64_t E = ev * 256 + tri.edge_rem[k];
            if (E < 0) E = 0;
            u[(k + 2) % 3] = (E >> tri.fixed_shift) * tri.fixed_inv_w[(k + 2) % 3];
        }
        std::int64_t s = u[0] + u[1] + u[2];
        // Keep s < 2^46 so that u * 2^16 fits int64.
        int sh = 0;
        while ((s >> sh) >= (std::int64_t{1} << 46)) ++sh;
        for (int k = 0; k < 3; ++k) u[k] >>= sh;
        s = u[0] + u[1] + u[2];
        if (s <= 0) s = 1;
        const std::int64_t b1 = (u[1] * 65536) / s;
        const std::int64_t b2 = (u[2] * 65536) / s;
        for (std::int32_t k = 0; k < fixed_count; ++k) {
            const std::int64_t f0 = fixed[3 * k + 0];
            const std::int64_t f1 = fixed[3 * k + 1];
            const std::int64_t f2 = fixed[3 * k + 2];
            const std::int64_t d = (f1 - f0) * b1 + (f2 - f0) * b2;
            // floor division by 2^16 without right-shifting a negative value.
            const std::int64_t q = d >= 0 ? d / 65536 : -((-d + 65535) / 65536);
            fb.vfixed[k][i] = static_cast<std::int32_t>(f0 + q);
        }
    }
}

template <class Shader>
void rasterize_tile(const Shader& shader, const pr::TileJob& job, pr::RasterStats* stats) {
    alignas(32) pr::FragmentBlock<kN> fb;
    alignas(32) pr::ColorBlock<kN> cb;
    fb.varying_count = job.varying_count;
    fb.fixed_count = job.fixed_count;
    for (int k = 0; k < pr::kMaxVaryings; ++k)
        for (int i = 0; i < kN; ++i) {
            fb.v[k][i] = 0.0f;
            fb.dvdx[k][i] = 0.0f;
            fb.dvdy[k][i] = 0.0f;
        }
    for (int i = 0; i < kN; ++i) {
        fb.w[i] = 1.0f;
        cb.r[i] = cb.g[i] = cb.b[i] = 0.0f;
        cb.a[i] = 1.0f;
        cb.rgba8[i] = 0xFF000000u;
    }

    std::uint64_t shaded = 0, depth_failed = 0;
    simd::F32 lane_f;
    {
        alignas(32) float tmp[kN];
        for (int i = 0; i < kN; ++i) tmp[i] = static_cast<float>(i);
        lane_f = simd::load_f32(tmp);
    }
    const simd::I32 lane_i = simd::iota_i32(0);
    const std::int32_t nvary = job.varying_count;

    for (std::int32_t ti = 0; ti < job.triangle_count; ++ti) {
        const auto* tri = reinterpret_cast<const pr::TriangleRecord*>(
            job.records + static_cast<std::size_t>(job.triangles[ti]) * static_cast<std::size_t>(job.record_stride));
#if defined(__GNUC__)
        // Records are visited in bin order, scattered over the arena: fetch ahead.
        if (ti + 2 < job.triangle_count) {
            const std::uint8_t* next = job.records + static_cast<std::size_t>(job.triangles[ti + 2]) *
                                                         static_cast<std::size_t>(job.record_stride);
            __builtin_prefetch(next);
            __builtin_prefetch(next + 64);
            __builtin_prefetch(next + 128);
        }
#endif
        const std::int32_t rx0 = tri->min_x > job.x0 ? tri->min_x : job.x0;
        const std::int32_t ry0 = tri->min_y > job.y0 ? tri->min_y : job.y0;
        const std::int32_t rx1 = tri->max_x + 1 < job.x1 ? tri->max_x + 1 : job.x1;
        const std::int32_t ry1 = tri->max_y + 1 < job.y1 ? tri->max_y + 1 : job.y1;
        if (rx0 >= rx1 || ry0 >= ry1) continue;

        // Trivial reject / accept per edge over the rectangle [rx0, rx1) x [ry0, ry1).
        int live = 0;
        std::int32_t ea[3], eb[3];
        std::int64_t ec[3];
        bool rejected = false;
        for (int k = 0; k < 3; ++k) {
            const pr::EdgeSetup& e = tri->edge[k];
            const std::int64_t e00 = e.c + static_cast<std::int64_t>(e.a) * rx0 + static_cast<std::int64_t>(e.b) * ry0;
            const std::int64_t sx = static_cast<std::int64_t>(e.a) * (rx1 - 1 - rx0);
            const std::int64_t sy = static_cast<std::int64_t>(e.b) * (ry1 - 1 - ry0);
            const std::int64_t emin = e00 + (sx < 0 ? sx : 0) + (sy < 0 ? sy : 0);
            const std::int64_t emax = e00 + (sx > 0 ? sx : 0) + (sy > 0 ? sy : 0);
            if (emax < 0) {
                rejected = true;
                break;
            }
            if (emin >= 0) continue;   // trivially accepted over the rectangle
            ea[live] = e.a;
            eb[live] = e.b;
            ec[live] = e.c;
            ++live;
        }
        if (rejected) continue;

        const pr::PlaneSetup* planes = pr::record_planes(tri);
        const std::int32_t* fixed = reinterpret_cast<const std::int32_t*>(planes + 1 + nvary);
        const TilePlane zp = tile_plane(tri->z, *tri, job.tile_x, job.tile_y);
        TilePlane qp{0.0f, 0.0f, 0.0f};
        TilePlane vp[pr::kMaxVaryings];
        if (nvary > 0) {
            qp = tile_plane(planes[0], *tri, job.tile_x, job.tile_y);
            for (std::int32_t k = 0; k < nvary; ++k)
                vp[k] = tile_plane(planes[1 + k], *tri, job.tile_x, job.tile_y);
        }
        fb.front_facing = tri->front_facing;

        // Blocks are aligned to kN inside the tile, so every lane is inside the tile.
        const std::int32_t bx_begin = job.tile_x + ((rx0 - job.tile_x) / kN) * kN;
        for (std::int32_t py = ry0; py < ry1; ++py) {
            const float fj = static_cast<float>(py - job.tile_y);
#if defined(__GNUC__)
            // Tile rows are a stride apart, which hardware prefetchers follow poorly: fetch
            // the colour and depth bytes of the row two ahead.
            if (py + 2 < ry1) {
                const std::int32_t vyp = py + 2 - job.color.origin_y;
                const std::uint8_t* cp = job.color.row(vyp) +
                    static_cast<std::ptrdiff_t>(rx0 - job.color.origin_x) * ::pixlit::bytes_per_pixel(job.color.format);
                const std::ptrdiff_t cbytes = static_cast<std::ptrdiff_t>(rx1 - rx0) * ::pixlit::bytes_per_pixel(job.color.format);
                for (std::ptrdiff_t o = 0; o < cbytes; o += 64) __builtin_prefetch(cp + o, 1);
                if (job.has_depth) {
                    const std::uint8_t* dp = job.depth.row(vyp) +
                        static_cast<std::ptrdiff_t>(rx0 - job.depth.origin_x) * ::pixlit::bytes_per_depth(job.depth.format);
                    const std::ptrdiff_t dbytes = static_cast<std::ptrdiff_t>(rx1 - rx0) * ::pixlit::bytes_per_depth(job.depth.format);
                    for (std::ptrdiff_t o = 0; o < dbytes; o += 64) __builtin_prefetch(dp + o, 1);
                }
            }
#endif
            simd::I32 erow[3];
            for (int k = 0; k < live; ++k)
                erow[k] = simd::set1_i32(wrap_i32(ec[k] + static_cast<std::int64_t>(ea[k]) * bx_begin +
                                                  static_cast<std::int64_t>(eb[k]) * py)) +
                          simd::mullo(simd::set1_i32(ea[k]), lane_i);
            for (std::int32_t bx = bx_begin; bx < rx1; bx += kN) {
                // Blocks wholly inside [rx0, rx1) need no range compare.
                simd::M32 cover = (bx >= rx0 && bx + kN <= rx1)
                                      ? simd::mask_true()
                                      : (simd::iota_i32(bx) >= simd::set1_i32(rx0)) &
                                            (simd::iota_i32(bx) < simd::set1_i32(rx1));
                for (int k = 0; k < live; ++k) {
                    cover = cover & (erow[k] >= simd::set1_i32(0));
                    erow[k] = erow[k] + simd::set1_i32(static_cast<std::int32_t>(
                                            static_cast<std::uint32_t>(ea[k]) * static_cast<std::uint32_t>(kN)));
                }
                std::uint32_t mask = simd::movemask(cover);
                if (mask == 0) continue;

                const simd::F32 fi = simd::set1_f32(static_cast<float>(bx - job.tile_x)) + lane_f;
                simd::F32 z = eval_plane(zp, fi, fj);
                z = simd::max(simd::min(z, simd::set1_f32(job.depth_max)), simd::set1_f32(job.depth_min));
                const std::int32_t vx0 = bx - job.depth.origin_x;   // view-relative x of lane 0
                const std::int32_t vy = py - job.color.origin_y;
                const int lo = rx0 > bx ? rx0 - bx : 0;             // lanes [lo, hi) in the view
                const int hi = rx1 - bx < kN ? rx1 - bx : kN;
                // Whole-vector loads and stores (blending unchanged lanes back) are allowed
                // when every lane is inside the rectangle this tile job owns: inside the view
                // and viewport, and written by no other thread.
                const bool full = bx >= job.x0 && bx + kN <= job.x1;
                if (job.has_depth) {
                    std::uint8_t* drow = job.depth.row(vy);
                    const std::uint32_t before = mask;
                    switch (job.depth.format) {
                        case ::pixlit::DepthFormat::d16: {
                            std::uint16_t* d = reinterpret_cast<std::uint16_t*>(drow) + vx0;
                            const simd::I32 q = depth_to_d16(z);
                            if (full) {
                                const simd::I32 old = simd::load_u16(d);
                                mask &= simd::movemask(depth_compare(job.depth_func, q, old));
                                if (job.depth_write && mask != 0)
                                    simd::store_u16(d, simd::select(simd::mask_from_bits(mask), q, old));
                                break;
                            }
                            alignas(32) std::int32_t old[kN] = {};
                            for (int i = lo; i < hi; ++i) old[i] = d[i];
                            mask &= simd::movemask(depth_compare(job.depth_func, q, simd::load_i32(old)));
                            if (job.depth_write && mask != 0) {
                                alignas(32) std::int32_t nq[kN];
                                simd::store(nq, q);
                                for (int i = lo; i < hi; ++i)
                                    if ((mask >> i) & 1u) d[i] = static_cast<std::uint16_t>(nq[i]);
                            }
                            break;
                        }
                        case ::pixlit::DepthFormat::d32: {
                            std::uint32_t* d = reinterpret_cast<std::uint32_t*>(drow) + vx0;
                            const simd::I32 q = depth_to_d32_biased(z);
                            if (full) {
                                const simd::I32 bias = simd::set1_i32(static_cast<std::int32_t>(0x80000000u));
                                const simd::I32 old = simd::load_i32(reinterpret_cast<const std::int32_t*>(d)) ^ bias;
                                mask &= simd::movemask(depth_compare(job.depth_func, q, old));
                                if (job.depth_write && mask != 0)
                                    simd::store(reinterpret_cast<std::int32_t*>(d),
                                                simd::select(simd::mask_from_bits(mask), q, old) ^ bias);
                                break;
                            }
                            alignas(32) std::int32_t old[kN] = {};
                            for (int i = lo; i < hi; ++i)
                                old[i] = static_cast<std::int32_t>(d[i] ^ 0x80000000u);
                            mask &= simd::movemask(depth_compare(job.depth_func, q, simd::load_i32(old)));
                            if (job.depth_write && mask != 0) {
                                alignas(32) std::int32_t nq[kN];
                                simd::store(nq, q);
                                for (int i = lo; i < hi; ++i)
                                    if ((mask >> i) & 1u)
                                        d[i] = static_cast<std::uint32_t>(nq[i]) ^ 0x80000000u;
                            }
                            break;
                        }
                        case ::pixlit::DepthFormat::f32: {
                            float* d = reinterpret_cast<float*>(drow) + vx0;
                            if (full) {
                                const simd::F32 old = simd::load_f32(d);
                                mask &= simd::movemask(depth_compare(job.depth_func, z, old));
                                if (job.depth_write && mask != 0)
                                    simd::store(d, simd::select(simd::mask_from_bits(mask), z, old));
                                break;
                            }
                            alignas(32) float old[kN] = {};
                            for (int i = lo; i < hi; ++i) old[i] = d[i];
                            mask &= simd::movemask(depth_compare(job.depth_func, z, simd::load_f32(old)));
                            if (job.depth_write && mask != 0) {
                                alignas(32) float nz[kN];
                                simd::store(nz, z);
                                for (int i = lo; i < hi; ++i)
                                    if ((mask >> i) & 1u) d[i] = nz[i];
                            }
                            break;
                        }
                    }
                    if (before != mask) depth_failed += count_bits(before & ~mask);
                    if (mask == 0) continue;
                }

                fb.x0 = bx;
                fb.y = py;
                fb.mask = mask;
                simd::store(fb.z, z);
                if (nvary > 0) {
                    const simd::F32 q = eval_plane(qp, fi, fj);
                    // Uncovered lanes may hold any q (even 0 or negative): force 1 there so
                    // that every lane stays finite.
                    const simd::F32 qs = simd::select(cover, q, simd::set1_f32(1.0f));
                    const simd::F32 w = simd::set1_f32(1.0f) / qs;
                    // The 1/w planes are scaled by 1/w_min (so their values stay <= 1 for any
                    // clip w); the true clip w is w * w_min.
                    simd::store(fb.w, w * simd::set1_f32(tri->w_min));
                    for (std::int32_t k = 0; k < nvary; ++k) {
                        const simd::F32 v = eval_plane(vp[k], fi, fj) * w;
                        simd::store(fb.v[k], v);
                        if constexpr (Shader::kWantsDerivatives) {
                            const simd::F32 ddx = (simd::set1_f32(vp[k].dx) - v * simd::set1_f32(qp.dx)) * w;
                            const simd::F32 ddy = (simd::set1_f32(vp[k].dy) - v * simd::set1_f32(qp.dy)) * w;
                            simd::store(fb.dvdx[k], ddx);
                            simd::store(fb.dvdy[k], ddy);
                        }
                    }
                }
                if (job.fixed_count > 0)
                    interpolate_fixed(*tri, fixed, job.fixed_count, bx, py, mask, fb);

                shader.shade(fb, cb);
                write_color<Shader>(job.color, bx - job.color.origin_x, vy, mask, full, cb);
                shaded += count_bits(mask);
            }
        }
    }
    PIXLIT_RASTER_STAT(stats, pixels_shaded, shaded);
    PIXLIT_RASTER_STAT(stats, pixels_depth_failed, depth_failed);
    (void)stats;
    (void)shaded;
    (void)depth_failed;
}

template <class Shader>
void tile_kernel_entry(const void* shader, const pr::TileJob& job, pr::RasterStats* stats) {
    rasterize_tile(*static_cast<const Shader*>(shader), job, stats);
}

}  // namespace raster_traverse

// The kernel for Shader compiled with this namespace's lanes. s must outlive the draw.
template <class Shader>
::pixlit::raster::TileKernel tile_kernel(const Shader& s) {
    ::pixlit::raster::TileKernel k;
    k.fn = &raster_traverse::tile_kernel_entry<Shader>;
    k.shader = &s;
    return k;
}
