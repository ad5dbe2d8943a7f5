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

#ifndef PIXLIT_RASTER_SPECIALIZE
#error "include pixlit/raster/raster.h (which brings pixlit/config.h) before traverse.inl"
#endif

// Small helpers that must be inlined whatever GCC's unit-growth budget says (a TU with many
// instantiations made GCC call to_u8 out of line per block: scalar float shading 2x slower).
#ifndef PIXLIT_RASTER_INLINE
#if defined(__GNUC__)
#define PIXLIT_RASTER_INLINE inline __attribute__((always_inline))
#else
#define PIXLIT_RASTER_INLINE inline
#endif
#endif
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
PIXLIT_RASTER_INLINE simd::F32 eval_plane(const TilePlane& p, simd::F32 fi, float fj) {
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
PIXLIT_RASTER_INLINE simd::I32 depth_to_d16(simd::F32 z) {
    return simd::trunc_i32(z * simd::set1_f32(65535.0f) + simd::set1_f32(0.5f));
}
// Returns the d32 value with its top bit flipped (so that signed lane compares order it).
PIXLIT_RASTER_INLINE simd::I32 depth_to_d32_biased(simd::F32 z) {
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

#if defined(__POPCNT__)
inline constexpr bool kFastPopcount = true;
#else
inline constexpr bool kFastPopcount = false;
#endif
// Bit count of a lane mask without a libgcc call on ISAs without popcnt.
PIXLIT_RASTER_INLINE std::uint64_t count_bits(std::uint32_t m) {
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
PIXLIT_RASTER_INLINE simd::I32 to_u8(simd::F32 c) {
    const simd::F32 cl = simd::min(simd::max(c, simd::set1_f32(0.0f)), simd::set1_f32(1.0f));
    return simd::trunc_i32(cl * simd::set1_f32(255.0f) + simd::set1_f32(0.5f));
}

// Optional: static constexpr bool kOutputClamped = true; declares that shade() stores every
// float channel as simd::min(simd::max(x, 0), 1) already (to_u8's clamp, same operations,
// same operand order). Clamping such a value again returns it unchanged whatever the ISA
// does with NaN (a NaN that survived the first clamp survives the second, a number in
// [0, 1] is kept; -0 and +0 pack alike), so the pack skips it: the same bytes.
template <class Shader, class = void>
struct OutputClamped {
    static constexpr bool value = false;
};
template <class Shader>
struct OutputClamped<Shader, decltype(void(Shader::kOutputClamped))> {
    static constexpr bool value = Shader::kOutputClamped;
};

// to_u8 of a value already clamped by to_u8's clamp.
PIXLIT_RASTER_INLINE simd::I32 clamped_to_u8(simd::F32 c) {
    return simd::trunc_i32(c * simd::set1_f32(255.0f) + simd::set1_f32(0.5f));
}

// Optional, with kOutputClamped: static constexpr bool kUniformAlpha = true and
// float uniform_alpha() const: shade() stores this value (clamped as kOutputClamped says) in
// every lane of c.a for the whole draw. Pass 2 then packs it once per chunk (alpha_word) and
// its whole-vector colour store ors that word in instead of packing c.a on every block.
template <class Shader, class = void>
struct UniformAlpha {
    static constexpr bool value = false;
};
template <class Shader>
struct UniformAlpha<Shader, decltype(void(Shader::kUniformAlpha))> {
    static constexpr bool value = Shader::kUniformAlpha && OutputClamped<Shader>::value;
};

// The packed alpha byte in bits 24..31, by the lane operations pack_rgba8 applies to c.a.
PIXLIT_RASTER_INLINE std::uint32_t alpha_word(float a) {
    alignas(32) std::int32_t w[kN];
    simd::store(w, simd::sll<24>(clamped_to_u8(simd::set1_f32(a))));
    return static_cast<std::uint32_t>(w[0]);
}

// kAlphaWord: UniformAlpha<Shader>, and alpha_w is alpha_word(shader.uniform_alpha()).
template <class Shader, bool kAlphaWord = false>
PIXLIT_RASTER_INLINE void pack_rgba8(const pr::ColorBlock<kN>& c, std::uint32_t* out, std::uint32_t alpha_w = 0) {
    (void)alpha_w;
    if constexpr (Shader::kOutput == pr::ColorOutput::rgba8) {
        for (int i = 0; i < kN; ++i) out[i] = c.rgba8[i];
    } else if constexpr (OutputClamped<Shader>::value) {
        const simd::I32 r = clamped_to_u8(simd::load_f32(c.r));
        const simd::I32 g = clamped_to_u8(simd::load_f32(c.g));
        const simd::I32 b = clamped_to_u8(simd::load_f32(c.b));
        simd::I32 a_hi;
        if constexpr (kAlphaWord) a_hi = simd::set1_i32(static_cast<std::int32_t>(alpha_w));
        else a_hi = simd::sll<24>(clamped_to_u8(simd::load_f32(c.a)));
        const simd::I32 v = r | simd::sll<8>(g) | simd::sll<16>(b) | a_hi;
        simd::store(reinterpret_cast<std::int32_t*>(out), v);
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
void write_color_row_lanes(::pixlit::PixelFormat format, std::uint8_t* row, std::int32_t vx0,
                           std::uint32_t mask, const pr::ColorBlock<kN>& c);

// The whole-vector path is forced inline at the call site and the per-lane formats stay out
// of line: as one function, GCC stopped inlining it into the row loop once the kernels'
// translation units grew, and the call per block cost the float shaders 7-10 %.
// The whole-vector path stores packed 32-bit lanes as they sit in memory, which is the
// RGBA8888 byte order only on little-endian hosts; big-endian hosts take the per-byte path.
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
constexpr bool kLanesInByteOrder = false;
#else
constexpr bool kLanesInByteOrder = true;
#endif

// Whether write_color_row may take its whole-vector path for this view format (the format
// is per draw: pass 2 tests it once, not per block).
inline bool whole_vector_format(::pixlit::PixelFormat format) {
    return kLanesInByteOrder &&
           (format == ::pixlit::PixelFormat::rgba8888 || format == ::pixlit::PixelFormat::bgra8888);
}

// kLocalBlock: c is a ColorBlock local to the caller's block (local_blocks()).
// kFullTested: full already implies whole_vector_format(format) (the caller tested it).
// kAlphaWord: alpha_w is the shader's uniform alpha packed (pack_rgba8).
template <class Shader, bool kLocalBlock = false, bool kFullTested = false, bool kAlphaWord = false>
PIXLIT_RASTER_INLINE void write_color_row(::pixlit::PixelFormat format, std::uint8_t* row, std::int32_t vx0,
                                          std::uint32_t mask, bool full, const pr::ColorBlock<kN>& c,
                                          std::uint32_t alpha_w = 0) {
    if (full && (kFullTested || whole_vector_format(format))) {
        // Every lane is inside the view: blend with the old pixels and store whole vectors.
        simd::I32 v;
        if constexpr (Shader::kOutput == pr::ColorOutput::rgba8) {
            // Packed already: no copy through a staging array.
            v = simd::load_i32(reinterpret_cast<const std::int32_t*>(c.rgba8));
        } else {
            alignas(32) std::uint32_t px[kN];
            pack_rgba8<Shader, kAlphaWord>(c, px, alpha_w);
            v = simd::load_i32(reinterpret_cast<const std::int32_t*>(px));
        }
        if (format == ::pixlit::PixelFormat::bgra8888)
            v = (v & simd::set1_i32(static_cast<std::int32_t>(0xFF00FF00u))) |
                simd::sll<16>(v & simd::set1_i32(0xFF)) | (simd::srl<16>(v) & simd::set1_i32(0xFF));
        std::uint8_t* d = row + static_cast<std::ptrdiff_t>(vx0) * 4;
        if (mask != (1u << kN) - 1u) v = simd::select(simd::mask_from_bits(mask), v, simd::load_bytes(d));
        simd::store_bytes(d, v);
        return;
    }
    if constexpr (kLocalBlock) {
        // A copy: c (shade_rows' block-local ColorBlock) then does not escape, so the whole-
        // vector path above reads the shader's colours from registers and GCC drops their
        // stores (8 a block with paired AVX2 lanes).
        const pr::ColorBlock<kN> copy = c;
        write_color_row_lanes<Shader>(format, row, vx0, mask, copy);
    } else {
        write_color_row_lanes<Shader>(format, row, vx0, mask, c);
    }
}

template <class Shader>
void write_color_row_lanes(::pixlit::PixelFormat format, std::uint8_t* row, std::int32_t vx0,
                           std::uint32_t mask, const pr::ColorBlock<kN>& c) {
    switch (format) {
        case ::pixlit::PixelFormat::rgba8888:
        case ::pixlit::PixelFormat::bgra8888: {
            alignas(32) std::uint32_t px[kN];
            pack_rgba8<Shader>(c, px);
            const bool swap = format == ::pixlit::PixelFormat::bgra8888;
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
            const pr::EdgeSetup e = tri.edge(k);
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

// ---- Traversal ----------------------------------------------------------------------------
//
// Per tile and triangle, the rows of the triangle's pixel box are walked in chunks of rows
// (at most kChunkFloats lanes each), two passes per chunk:
//  1. coverage + early depth test (depth_rows, specialised per depth format, depth function
//     and "any live edge", and independent of the shader): per block the coverage mask, the
//     mask of lanes that passed, and window z, into small arrays; depth is tested and
//     written here, with whole-vector loads and stores for blocks inside the job rectangle;
//  2. varyings, shader and colour (shade_rows, per shader): only blocks with a passing lane.
// Nothing changes order or value against a one-pass walk: the shader never sees or changes
// depth, so testing and writing the depth of a chunk before shading it gives the same bytes.
//
// Values keep their exact operations:
//  - edge values per lane: int32 wrapping arithmetic, started in int64 at the triangle's
//    first row and stepped by B per row and A * kN per block (exact modulo 2^32, as before,
//    so every in-box value is the exact integer);
//  - planes (t + dy * j) + dx * (i0 + i): the row term is a scalar per plane and row, and
//    the products dx * fl(i0 + i) are computed once per triangle and tile for the blocks its
//    box spans (the same float operands as before), then added per block.
// Same IEEE operations, same bits, fewer of them.

enum class DepthKind : int { none, d16, d32, f32 };

// Lanes of one chunk (bounds the stack arrays of RowMasks: 4 KiB of z). Bare metal: one
// tile row (256 B of z, 6 KiB less stack); chunks only group rows, so the bytes are the same.
inline constexpr std::int32_t kChunkFloats = PIXLIT_BARE_METAL ? pr::kTileSize : 1024;
static_assert(kChunkFloats >= pr::kTileSize, "a chunk holds at least one tile row");

// Small per-block lambdas of the row loops must be inlined (a call per block doubles the
// cost of small triangles). Not forced where PIXLIT_RASTER_SPECIALIZE is 0 (bare-metal
// default), which trades that speed for code size as the rest of that option does.
#ifndef PIXLIT_RASTER_LAMBDA_INLINE
#if defined(__GNUC__) && PIXLIT_RASTER_SPECIALIZE
#define PIXLIT_RASTER_LAMBDA_INLINE __attribute__((always_inline))
#else
#define PIXLIT_RASTER_LAMBDA_INLINE
#endif
#endif

#ifndef PIXLIT_RASTER_PREFETCH_ROWS
#define PIXLIT_RASTER_PREFETCH_ROWS 4
#endif
inline constexpr std::int32_t kPrefetchRows = PIXLIT_RASTER_PREFETCH_ROWS;
inline constexpr std::int32_t kPrefetchMinRows = 8;
#ifndef PIXLIT_RASTER_PREFETCH_TILE_TRIANGLES
#define PIXLIT_RASTER_PREFETCH_TILE_TRIANGLES 8
#endif
// Tiles with at least this many triangles are prefetched whole before traversal.
inline constexpr std::int32_t kPrefetchTileTriangles = PIXLIT_RASTER_PREFETCH_TILE_TRIANGLES;
#ifndef PIXLIT_RASTER_PREFETCH_RECORDS
#define PIXLIT_RASTER_PREFETCH_RECORDS 8
#endif
// Records are fetched this many bin entries ahead (8: +14 % small-triangle rate over 2 on
// the AVX2 host; 6 to 12 measured alike).
inline constexpr std::int32_t kPrefetchRecords = PIXLIT_RASTER_PREFETCH_RECORDS;

// Pass-1 inputs for the rows of a triangle inside a tile (chunk by chunk).
struct RowBlocks {
    std::int32_t bx_begin = 0;   // frame x of block 0 (aligned to kN within the tile)
    std::int32_t nb = 0;         // blocks per row
    std::int32_t rx0 = 0, rx1 = 0;   // covered frame x range [rx0, rx1) of the box
    std::int32_t full_b0 = 0, full_b1 = 0;   // blocks [full_b0, full_b1) lie inside the job rect
    std::int32_t inner_b0 = 0, inner_b1 = 0; // blocks [inner_b0, inner_b1) lie inside [rx0, rx1)
    int live = 0;                // edges that are not trivially accepted
    std::int32_t ea[3] = {0, 0, 0};
    std::int32_t eb[3] = {0, 0, 0};
    simd::I32 erow[3];           // edge values of the lanes of block 0 in row py (advanced per call)
    std::int32_t py = 0;         // first frame row of the chunk
    std::int32_t rows = 0;       // rows in the chunk
    std::int32_t tile_y = 0;
    float zt = 0.0f, zdy = 0.0f;  // z plane at the tile origin and per row
    const float* zx = nullptr;   // dx * (x - tile_x) for the z plane, from x = bx_begin
    float zmin = 0.0f, zmax = 1.0f;
    std::uint8_t* depth = nullptr;       // depth bytes of (bx_begin, py) (advanced per call)
    std::ptrdiff_t depth_stride = 0;
    bool depth_write = true;
    pr::DepthFunc depth_func = pr::DepthFunc::less;
    // Prefetch of the colour and depth bytes two rows ahead, for rows below pf_end.
    const std::uint8_t* color_pf = nullptr;   // colour bytes of (rx0, py)
    const std::uint8_t* depth_pf = nullptr;   // depth bytes of (rx0, py), or null
    std::ptrdiff_t color_stride = 0, color_bytes = 0, depth_bytes = 0;
    std::int32_t pf_end = 0;
    // Lines fetched by earlier chunks of this tile (their rows [pf_y0, pf_y1) of the frame
    // columns [pf_x0, pf_x1), depth touched or prefetched, colour prefetched): a chunk whose
    // prefetches all fall inside it issues none. Empty at the tile's start (rx1 > 0).
    std::int32_t pf_x0 = 0, pf_x1 = 0, pf_y0 = 0, pf_y1 = 0;
    // Paint passes only (uniform-colour shaders into 32-bit colour): the colour bytes of
    // (bx_begin, py) (advanced per call), the packed colour as stored, lanes painted so far.
    std::uint8_t* color = nullptr;
    std::uint32_t paint = 0;
    std::uint64_t painted = 0;
};

// Per chunk, block (row r, block b) at index r * nb + b; z lanes at (r * nb + b) * kN.
struct RowMasks {
    std::uint32_t cover[kChunkFloats / kN];
    std::uint32_t pass[kChunkFloats / kN];
    alignas(32) float z[kChunkFloats];
};

// less and lequal (the common depth functions) get their own pass-1 code; every other
// function shares one copy that switches per block (kDynamicFunc): fewer instantiations
// (code size on small cores).
inline constexpr int kDynamicFunc = -1;

template <int F, class T>
PIXLIT_RASTER_INLINE simd::M32 depth_compare_fixed(pr::DepthFunc f, T frag, T stored) {
    if constexpr (F == static_cast<int>(pr::DepthFunc::less)) return frag < stored;
    else if constexpr (F == static_cast<int>(pr::DepthFunc::lequal)) return frag <= stored;
    else return depth_compare(f, frag, stored);
}

// Depth test (and write) of one block of covered lanes `mask` (vector form `cover`), z
// already clamped. Full: every lane is inside the job rectangle (whole-vector access);
// otherwise only lanes [lo, hi) are touched. Masked (Full, 4-byte depth): the passing lanes
// are written with a masked store instead of a blend of the whole block (the same bytes).
// Returns the passing lanes.
template <DepthKind DK, int F, bool Full, bool Masked = false>
inline std::uint32_t depth_block(std::uint8_t* lane0, simd::M32 cover, std::uint32_t mask, simd::F32 z,
                                 bool write, int lo, int hi, pr::DepthFunc func, simd::M32& pass_out) {
    // Full blocks lie inside the job rectangle (written by this thread only): they are
    // blended and stored whatever the mask, so that no branch depends on the data (random
    // pass patterns, e.g. over an earlier scene's depth, would mispredict every block).
    pass_out = cover;   // the Full paths below narrow it to the passing lanes
    static_assert(!Masked || (Full && (DK == DepthKind::d32 || DK == DepthKind::f32)),
                  "masked depth stores: whole blocks of 4-byte depth (no 16-bit masked store)");
    if constexpr (DK == DepthKind::d16) {
        std::uint16_t* d = reinterpret_cast<std::uint16_t*>(lane0);
        const simd::I32 q = depth_to_d16(z);
        if constexpr (Full) {
            const simd::I32 old = simd::load_u16(d);
            const simd::M32 pass = cover & depth_compare_fixed<F>(func, q, old);
            pass_out = pass;
            mask = simd::movemask(pass);
            if (write) simd::store_u16(d, simd::select(pass, q, old));
        } else {
            alignas(32) std::int32_t old[kN] = {};
            for (int i = lo; i < hi; ++i) old[i] = d[i];
            mask &= simd::movemask(depth_compare_fixed<F>(func, q, simd::load_i32(old)));
            if (write && mask != 0) {
                alignas(32) std::int32_t nq[kN];
                simd::store(nq, q);
                for (int i = lo; i < hi; ++i)
                    if ((mask >> i) & 1u) d[i] = static_cast<std::uint16_t>(nq[i]);
            }
        }
    } else if constexpr (DK == DepthKind::d32) {
        std::uint32_t* d = reinterpret_cast<std::uint32_t*>(lane0);
        const simd::I32 q = depth_to_d32_biased(z);
        if constexpr (Full) {
            const simd::I32 bias = simd::set1_i32(static_cast<std::int32_t>(0x80000000u));
            const simd::I32 old = simd::load_i32(reinterpret_cast<const std::int32_t*>(d)) ^ bias;
            const simd::M32 pass = cover & depth_compare_fixed<F>(func, q, old);
            pass_out = pass;
            mask = simd::movemask(pass);
            if (write) {
                if constexpr (Masked) simd::store_masked(reinterpret_cast<std::int32_t*>(d), pass, q ^ bias);
                else simd::store(reinterpret_cast<std::int32_t*>(d), simd::select(pass, q, old) ^ bias);
            }
        } else {
            alignas(32) std::int32_t old[kN] = {};
            for (int i = lo; i < hi; ++i) old[i] = static_cast<std::int32_t>(d[i] ^ 0x80000000u);
            mask &= simd::movemask(depth_compare_fixed<F>(func, q, simd::load_i32(old)));
            if (write && mask != 0) {
                alignas(32) std::int32_t nq[kN];
                simd::store(nq, q);
                for (int i = lo; i < hi; ++i)
                    if ((mask >> i) & 1u) d[i] = static_cast<std::uint32_t>(nq[i]) ^ 0x80000000u;
            }
        }
    } else if constexpr (DK == DepthKind::f32) {
        float* d = reinterpret_cast<float*>(lane0);
        if constexpr (Full) {
            const simd::F32 old = simd::load_f32(d);
            const simd::M32 pass = cover & depth_compare_fixed<F>(func, z, old);
            pass_out = pass;
            mask = simd::movemask(pass);
            if (write) {
                if constexpr (Masked) simd::store_masked(d, pass, z);
                else simd::store(d, simd::select(pass, z, old));
            }
        } else {
            alignas(32) float old[kN] = {};
            for (int i = lo; i < hi; ++i) old[i] = d[i];
            mask &= simd::movemask(depth_compare_fixed<F>(func, z, simd::load_f32(old)));
            if (write && mask != 0) {
                alignas(32) float nz[kN];
                simd::store(nz, z);
                for (int i = lo; i < hi; ++i)
                    if ((mask >> i) & 1u) d[i] = nz[i];
            }
        }
    } else {
        (void)lane0;
        (void)cover;
        (void)z;
        (void)write;
        (void)lo;
        (void)hi;
        (void)func;
    }
    return mask;
}

#if defined(__GNUC__)
// Prefetch for writing the 64-byte lines at p + o, o = 0, 64, ... below bytes. Up to four
// lines (a box row of at most a tile of 4-byte pixels) without a loop: one jump into the run
// of prefetches instead of a compare and branch per line.
PIXLIT_RASTER_INLINE void prefetch_span(const std::uint8_t* p, std::ptrdiff_t bytes) {
    switch ((bytes + 63) >> 6) {
        case 4: __builtin_prefetch(p + 192, 1); [[fallthrough]];
        case 3: __builtin_prefetch(p + 128, 1); [[fallthrough]];
        case 2: __builtin_prefetch(p + 64, 1); [[fallthrough]];
        case 1: __builtin_prefetch(p, 1); [[fallthrough]];
        case 0: return;
        default: break;
    }
    for (std::ptrdiff_t o = 0; o < bytes; o += 64) __builtin_prefetch(p + o, 1);
}

// The same for two spans of one length (a row's colour and 4-byte depth beside 4-byte colour):
// the lines of both, one jump.
PIXLIT_RASTER_INLINE void prefetch_span2(const std::uint8_t* p, const std::uint8_t* q, std::ptrdiff_t bytes) {
    switch ((bytes + 63) >> 6) {
        case 4: __builtin_prefetch(p + 192, 1); __builtin_prefetch(q + 192, 1); [[fallthrough]];
        case 3: __builtin_prefetch(p + 128, 1); __builtin_prefetch(q + 128, 1); [[fallthrough]];
        case 2: __builtin_prefetch(p + 64, 1); __builtin_prefetch(q + 64, 1); [[fallthrough]];
        case 1: __builtin_prefetch(p, 1); __builtin_prefetch(q, 1); [[fallthrough]];
        case 0: return;
        default: break;
    }
    prefetch_span(p, bytes);
    prefetch_span(q, bytes);
}
#endif

// A compile-time bool for the generic lambdas of the row loops.
template <bool B>
struct BoolTag {
    static constexpr bool value = B;
};

// Pass 1 for the rows of one chunk. Returns the number of covered lanes that failed the
// depth test. Edges: false when every edge is trivially accepted over the box (no edge test
// at all); true tests three edges, the trivially accepted ones replaced by a constant
// positive value (one code path for 1..3 live edges; the values stay in registers).
// Paint: the shader's colour is one constant (Shader::kUniformColor) and the view is 32-bit
// RGBA/BGRA: the passing lanes get r.paint right here (a masked whole-vector store inside
// the job rectangle, per lane outside it) and nothing goes to `out` or to a pass 2: the
// bytes are those of pass 2 (which would store the same constant in the same lanes).
//
// Edges' code comes in two forms (depth_rows_n's Live): 1 tests edge 0 only (one live edge,
// the common case: a mesh triangle's diagonal crossing the tile), 3 tests all three. The
// masks are the same (the dead edges' constant is positive), with 2 ORs, 4 adds and the row
// state of two edges less per block and row in the first.
template <DepthKind DK, int F, int Live, bool Paint, bool StoreZ = true>
inline std::uint64_t depth_rows_n(RowBlocks& r, RowMasks& out) {
    constexpr bool Edges = Live > 0;
    constexpr std::ptrdiff_t kDepthBytes = DK == DepthKind::d16 ? 2 : 4;
    const simd::I32 lane_i = simd::iota_i32(0);
    // e > -1 with a known -1 becomes e >= 0, which AVX2 forms as min(e, 0) == 0 (two
    // instructions a vector); hidden from the optimiser it stays one compare (AVX2 only: the
    // scalar lanes' sign tests are cheaper with the constant known).
    std::int32_t minus1_s = -1;
#if defined(__GNUC__)
    if constexpr (simd::kIsa == ::pixlit::Isa::avx2) __asm__("" : "+r"(minus1_s));
#endif
    const simd::I32 minus1 = simd::set1_i32(minus1_s);
    std::uint64_t failed = 0;
    simd::I32 r0 = simd::set1_i32(0x3FFFFFFF), r1 = r0, r2 = r0;   // row starts
    simd::I32 s0 = simd::set1_i32(0), s1 = s0, s2 = s0;            // block steps
    simd::I32 t0 = s0, t1 = s0, t2 = s0;                           // row steps
    if constexpr (Edges) {
        const auto step = [](std::int32_t a) {
            return simd::set1_i32(static_cast<std::int32_t>(static_cast<std::uint32_t>(a) *
                                                            static_cast<std::uint32_t>(kN)));
        };
        if (r.live > 0) {   // live == 0 runs here too when PIXLIT_RASTER_SPECIALIZE is 0
            r0 = r.erow[0];
            s0 = step(r.ea[0]);
            t0 = simd::set1_i32(r.eb[0]);
        }
        if (Live > 1 && r.live > 1) {
            r1 = r.erow[1];
            s1 = step(r.ea[1]);
            t1 = simd::set1_i32(r.eb[1]);
        }
        if (Live > 1 && r.live > 2) {
            r2 = r.erow[2];
            s2 = step(r.ea[2]);
            t2 = simd::set1_i32(r.eb[2]);
        }
    }
    // Every field in a local: stores through the SIMD types may alias anything, so fields
    // read through r would be reloaded after every store.
    const std::int32_t nb = r.nb, inner_b0 = r.inner_b0, inner_b1 = r.inner_b1;
    const std::int32_t full_b0 = r.full_b0, full_b1 = r.full_b1;
    const std::int32_t bx_begin = r.bx_begin, rx0 = r.rx0, rx1 = r.rx1;
    const float* const zx = r.zx;
    const float zt = r.zt, zdy = r.zdy;
    const simd::F32 zmin = simd::set1_f32(r.zmin), zmax = simd::set1_f32(r.zmax);
    // Only blocks 0 and nb - 1 can reach outside [rx0, rx1): their range masks, once.
    const simd::I32 range_lo = simd::set1_i32(rx0 - 1), range_hi = simd::set1_i32(rx1);
    const simd::I32 x_first = simd::set1_i32(bx_begin) + lane_i;
    const simd::I32 x_last = simd::set1_i32(bx_begin + (nb - 1) * kN) + lane_i;
    const simd::M32 range_first = (x_first > range_lo) & (x_first < range_hi);
    const simd::M32 range_last = (x_last > range_lo) & (x_last < range_hi);
    std::uint8_t* depth = r.depth;
    const std::ptrdiff_t depth_stride = r.depth_stride;
    const bool depth_write = r.depth_write;
    const pr::DepthFunc func = r.depth_func;
    const std::uint8_t* color_pf = r.color_pf;
    const std::uint8_t* depth_pf = r.depth_pf;
    const std::ptrdiff_t color_stride = r.color_stride, color_bytes = r.color_bytes, depth_bytes = r.depth_bytes;
    const std::int32_t py0 = r.py, rows = r.rows, tile_y = r.tile_y;
    // The rows this chunk would prefetch, [py0 + kPrefetchRows, pf_hi): none when an earlier
    // chunk of the tile fetched them (a quad's second triangle has the first one's box, so
    // its lines are cached already). Only the prefetches change, never a byte drawn.
#if defined(__GNUC__)
    std::int32_t pf_end = r.pf_end;
    if (pf_end > py0) {
        const std::int32_t ahead = py0 + rows + kPrefetchRows;
        const std::int32_t pf_hi = ahead < pf_end ? ahead : pf_end;
        if (rx0 >= r.pf_x0 && rx1 <= r.pf_x1 && py0 >= r.pf_y0 && pf_hi <= r.pf_y1) {
            pf_end = py0;
        } else if (rx0 == r.pf_x0 && rx1 == r.pf_x1 && py0 >= r.pf_y0 && py0 <= r.pf_y1) {
            r.pf_y1 = pf_hi;   // the next chunk of the same columns
        } else {
            r.pf_x0 = rx0;
            r.pf_x1 = rx1;
            r.pf_y0 = py0;
            r.pf_y1 = pf_hi;
        }
    }
#endif
    std::uint32_t* const out_cover = out.cover;
    std::uint32_t* const out_pass = out.pass;
    float* const out_z = out.z;
    constexpr std::uint32_t kAll = (1u << kN) - 1u;
    std::uint8_t* color = r.color;
    const std::uint32_t paint = r.paint;
    const simd::I32 paint_v = simd::set1_i32(static_cast<std::int32_t>(paint));
    std::uint64_t painted = 0;
    // Paint: passing lanes of block b get the colour (pass: the passing lanes as a vector,
    // valid when the block is inside the job rectangle).
    const auto paint_lanes = [&](std::ptrdiff_t b, std::uint32_t mask, simd::M32 pass, bool full) PIXLIT_RASTER_LAMBDA_INLINE {
        std::uint8_t* c = color + static_cast<std::ptrdiff_t>(b) * kN * 4;
        if (full) {
            // No branch on the mask (see depth_block); the load costs no extra traffic (the
            // store fetches the line anyway).
            simd::store_bytes(c, simd::select(pass, paint_v, simd::load_bytes(c)));
        } else {
            for (int i = 0; i < kN; ++i) {
                if (((mask >> i) & 1u) == 0) continue;
                std::uint8_t* d = c + i * 4;
                d[0] = static_cast<std::uint8_t>(paint);
                d[1] = static_cast<std::uint8_t>(paint >> 8);
                d[2] = static_cast<std::uint8_t>(paint >> 16);
                d[3] = static_cast<std::uint8_t>(paint >> 24);
            }
        }
    };
    const auto paint_block = [&](std::ptrdiff_t b, std::uint32_t mask, simd::M32 pass, bool full) PIXLIT_RASTER_LAMBDA_INLINE {
        paint_lanes(b, mask, pass, full);
        painted += count_bits(mask);
    };
    (void)paint_block;
    // Blocks [f0, f1) are inside both the box and the job rectangle: no range mask, whole
    // vectors; the blocks before and after take the general path.
    std::int32_t f0 = inner_b0 > full_b0 ? inner_b0 : full_b0;
    std::int32_t f1 = inner_b1 < full_b1 ? inner_b1 : full_b1;
    if (f1 < f0) f1 = f0;
    if (f0 > nb) f0 = f1 = nb;

#if defined(__GNUC__)
    const bool pf_pair = depth_pf != nullptr && depth_bytes == color_bytes;
#endif
    // fl(py - tile_y) by a float counter: the rows lie in one tile (|py - tile_y| < 2^24, so
    // each sum of 1.0f is exact and equals the conversion).
    float fy = static_cast<float>(py0 - tile_y);
    for (std::int32_t row = 0; row < rows; ++row, fy += 1.0f) {
        const std::int32_t py = py0 + row;
#if defined(__GNUC__)
        // Tile rows are a stride apart, which hardware prefetchers follow poorly: fetch the
        // colour and depth bytes of the row kPrefetchRows ahead.
        if (py + kPrefetchRows < pf_end) {
            if (pf_pair) {
                prefetch_span2(color_pf + kPrefetchRows * color_stride, depth_pf + kPrefetchRows * depth_stride,
                               color_bytes);
            } else {
                prefetch_span(color_pf + kPrefetchRows * color_stride, color_bytes);
                if (depth_pf != nullptr) prefetch_span(depth_pf + kPrefetchRows * depth_stride, depth_bytes);
            }
        }
        color_pf += color_stride;
        if (depth_pf != nullptr) depth_pf += depth_stride;
#endif
        const simd::F32 zrow = simd::set1_f32(zt + zdy * fy);
        simd::I32 e0 = r0, e1 = r1, e2 = r2;
        std::uint32_t* const cov = out_cover + row * nb;
        std::uint32_t* const pas = out_pass + row * nb;
        float* const zo = out_z + row * nb * kN;
        (void)zo;

        const auto general = [&](std::int32_t b) PIXLIT_RASTER_LAMBDA_INLINE {
            const std::int32_t bx = bx_begin + b * kN;
            simd::M32 cover = simd::mask_true();
            if (b < inner_b0 || b >= inner_b1) cover = b == 0 ? range_first : range_last;
            if constexpr (Edges) {
                if constexpr (Live > 1) {
                    cover = cover & ((e0 | e1 | e2) > minus1);   // every e >= 0: no sign bit in the OR
                    e1 = e1 + s1;
                    e2 = e2 + s2;
                } else {
                    cover = cover & (e0 > minus1);
                }
                e0 = e0 + s0;
            }
            std::uint32_t mask = simd::movemask(cover);
            if constexpr (!Paint) cov[b] = mask;
            if (mask == 0) {
                if constexpr (!Paint) pas[b] = 0;
                return;
            }
            simd::F32 z = zrow + simd::load_f32(zx + b * kN);
            z = simd::max(simd::min(z, zmax), zmin);
            if constexpr (!Paint && StoreZ) simd::store(zo + b * kN, z);
            const bool full = b >= full_b0 && b < full_b1;
            simd::M32 pass = cover;
            if constexpr (DK != DepthKind::none) {
                const std::uint32_t before = mask;
                std::uint8_t* lane0 = depth + b * kN * kDepthBytes;
                if (full) {
                    mask = depth_block<DK, F, true>(lane0, cover, mask, z, depth_write, 0, kN, func, pass);
                } else {
                    const int lo = rx0 > bx ? rx0 - bx : 0;   // lanes [lo, hi) are in the view
                    const int hi = rx1 - bx < kN ? rx1 - bx : kN;
                    mask = depth_block<DK, F, false>(lane0, cover, mask, z, depth_write, lo, hi, func, pass);
                }
                if (kFastPopcount || before != mask) failed += count_bits(before ^ mask);   // mask is in before
            }
            if constexpr (Paint) {
                if (mask != 0) paint_block(b, mask, pass, full);
            } else {
                pas[b] = mask;
            }
        };
        // Without live edges every lane of [f0, f1) is covered, so the failed and painted
        // counts of the row follow from one sum of passing lanes (one popcount a block in
        // place of two, and no complement).
        constexpr bool kSumPassed = !Edges && (Paint || kFastPopcount);
        std::uint64_t passed = 0;
        std::int32_t b = 0;
        for (; b < f0; ++b) general(b);
        // A pointer-width index: the int32 b * kN would be sign-extended on every block.
        // Unswitched on depth_write (a test and branch a block otherwise).
        const auto full_blocks = [&](auto write_tag) PIXLIT_RASTER_LAMBDA_INLINE {
            constexpr bool kWrite = decltype(write_tag)::value;
            for (std::ptrdiff_t bi = b; bi < f1; ++bi) {
                simd::M32 cover = simd::mask_true();
                std::uint32_t mask = kAll;
                if constexpr (Edges) {
                    if constexpr (Live > 1) {
                        cover = (e0 | e1 | e2) > minus1;   // every e >= 0: no sign bit in the OR
                        e1 = e1 + s1;
                        e2 = e2 + s2;
                    } else {
                        cover = e0 > minus1;
                    }
                    e0 = e0 + s0;
                    mask = simd::movemask(cover);
                    if (mask == 0) {
                        if constexpr (!Paint) {
                            cov[bi] = 0;
                            pas[bi] = 0;
                        }
                        continue;
                    }
                }
                if constexpr (!Paint) cov[bi] = mask;
                simd::F32 z = zrow + simd::load_f32(zx + bi * kN);
                z = simd::max(simd::min(z, zmax), zmin);
                if constexpr (!Paint && StoreZ) simd::store(zo + bi * kN, z);
                simd::M32 pass = cover;
                if constexpr (DK != DepthKind::none) {
                    const std::uint32_t before = mask;
                    mask = depth_block<DK, F, true>(depth + bi * kN * kDepthBytes, cover, mask, z, kWrite, 0, kN, func,
                                                    pass);
                    if constexpr (!kSumPassed) {
                        if (kFastPopcount || before != mask) failed += count_bits(before ^ mask);   // mask is in before
                    } else {
                        (void)before;
                    }
                }
                if constexpr (kSumPassed) passed += count_bits(mask);
                if constexpr (Paint) {
                    if constexpr (kSumPassed) paint_lanes(bi, mask, pass, true);
                    else paint_block(bi, mask, pass, true);
                } else {
                    pas[bi] = mask;
                }
            }
        };
        if constexpr (DK == DepthKind::none) full_blocks(BoolTag<true>{});
        else if (depth_write) full_blocks(BoolTag<true>{});
        else full_blocks(BoolTag<false>{});
        if constexpr (kSumPassed) {
            const std::uint64_t lanes = static_cast<std::uint64_t>(f1 - f0) * static_cast<std::uint64_t>(kN);
            if constexpr (DK != DepthKind::none) failed += lanes - passed;
            if constexpr (Paint) painted += passed;
        }
        (void)passed;
        b = f1;
        for (; b < nb; ++b) general(b);
        if constexpr (Edges) r0 = r0 + t0;
        if constexpr (Live > 1) {
            r1 = r1 + t1;
            r2 = r2 + t2;
        }
        depth += depth_stride;
        if constexpr (Paint) color += color_stride;
    }
    // Hand the state of the next row to the next chunk.
    r.erow[0] = r0;
    r.erow[1] = r1;
    r.erow[2] = r2;
    r.depth = depth;
    r.color = color;
    r.painted += painted;
    r.color_pf = color_pf;
    r.depth_pf = depth_pf;
    r.py = py0 + rows;
    return failed;
}

// Pass 1 for the rows of one chunk (depth_rows_n): Edges false for no live edge, true for
// one to three (one copy for all where PIXLIT_RASTER_SPECIALIZE is 0: code size).
template <DepthKind DK, int F, bool Edges, bool Paint = false, bool StoreZ = true>
inline std::uint64_t depth_rows(RowBlocks& r, RowMasks& out) {
    if constexpr (!Edges) {
        return depth_rows_n<DK, F, 0, Paint, StoreZ>(r, out);
    } else {
#if PIXLIT_RASTER_SPECIALIZE
        if (r.live == 1) return depth_rows_n<DK, F, 1, Paint, StoreZ>(r, out);
#endif
        return depth_rows_n<DK, F, 3, Paint, StoreZ>(r, out);
    }
}

// ---- Small boxes ----------------------------------------------------------------------------
//
// Pass 1 for a small triangle (TriangleRecord::small) whose box spans at most kSmallBlocks
// blocks per row, all inside the job rectangle, in one chunk. Same lanes, same operations on
// the same operands as depth_rows, hence the same bytes, with less around them:
//  - all three edges are tested in int32 at every lane: exact there (raster.h, kSmallExtent),
//    and a lane whose centre passes the three exact tests lies in the triangle, hence in the
//    box (whose columns are clamped only to the region, which contains the job rectangle): no
//    range mask, no trivial accept or reject, one code path;
//  - every block is inside the job rectangle: whole-vector depth and colour blends, no branch
//    on the coverage (as depth_rows' full blocks);
//  - the z products dx * fl(o + i) are formed here (plane_products' operands and operation).
// Spans of kSmallSpan pixels: two AVX2 blocks, four 4-lane ones.
inline constexpr std::int32_t kSmallSpan = 16;
inline constexpr std::int32_t kSmallBlocks = kSmallSpan / kN;
static_assert(kSmallBlocks >= 1 && kSmallBlocks * kN <= pr::kTileSize, "a small span fits a tile");

// A block count of 1 known at compile time (small_rows' row loop).
struct OneBlock {
    constexpr operator std::int32_t() const { return 1; }
};

// Per-job inputs of small_rows (constant over a tile job's triangles).
struct SmallJob {
    const pr::TileJob* job = nullptr;
    RowMasks* out = nullptr;
    std::ptrdiff_t cbpp = 0, dbpp = 0;   // colour and depth bytes per pixel (dbpp 0: no depth)
    std::uint32_t paint = 0;             // paint passes: the packed colour as stored
    std::uint64_t painted = 0;           // paint passes: lanes painted so far
    std::uint64_t failed = 0;            // small_paint_run: lanes that failed the depth test
};

// -1 in every lane, read from memory by the covered-lane count (small_box).
alignas(64) inline constexpr std::int32_t kMinusOnes[16] = {-1, -1, -1, -1, -1, -1, -1, -1,
                                                          -1, -1, -1, -1, -1, -1, -1, -1};
static_assert(kN <= 16, "kMinusOnes holds a vector");
// kMinusOnes through a pointer hidden from GCC (an empty asm): with its value known GCC
// rewrote the covered count's `> -1` as `>= 0` (a min and a compare on AVX2). Hidden once a
// run of boxes (SmallCtx), where small_box formed the address every box.
PIXLIT_RASTER_INLINE const std::int32_t* kMinusOnes_ptr() {
    const std::int32_t* p = kMinusOnes;
#if defined(__GNUC__)
    if constexpr (simd::kIsa == ::pixlit::Isa::avx2) __asm__("" : "+r"(p));
#endif
    return p;
}

// The job's values that small_box reads, as locals (formed once per small_rows call, or once
// per run of triangles in small_paint_run, where they stay in registers or the stack frame
// across triangles: stores through the SIMD types may alias any field read through a pointer).
// Fields that only AVX2's small_box reads are an empty type elsewhere: in the scalar lanes'
// SmallCtx the tile origin as two vectors cost +145 instructions a small triangle and the
// -1 pointer +1.1 (GCC's allocation).
struct NotAvx2 {};
template <class T>
using Avx2Only = std::conditional_t<simd::kIsa == ::pixlit::Isa::avx2, T, NotAvx2>;
template <DepthKind DK>
struct SmallCtx {
    std::int32_t tile_x = 0, tile_y = 0;
    simd::F32 zmin, zmax;
    simd::I32 paint_v;
    // Addresses of frame pixel (0, 0) of the views as integers (that address may lie outside
    // the buffer, so it is never a pointer; wrapping unsigned arithmetic), and the strides.
    std::uintptr_t color = 0;
    std::ptrdiff_t color_stride = 0;
    std::uintptr_t depth = 0;
    std::ptrdiff_t depth_stride = 0;
    std::uintptr_t depth_offset = 0;   // depth - color (small_box's SameRows)
    bool depth_write = true;
    pr::DepthFunc func = pr::DepthFunc::less;
    std::uint32_t* out_cover = nullptr;
    std::uint32_t* out_pass = nullptr;
    float* out_z = nullptr;
    Avx2Only<simd::I32> tile_x_v, tile_y_v;   // tile_x, tile_y in every lane
    Avx2Only<const std::int32_t*> minus1{};   // kMinusOnes, hidden from GCC once a run (small_box)
};

template <DepthKind DK, bool Paint>
PIXLIT_RASTER_INLINE SmallCtx<DK> small_ctx(const SmallJob& sj) {
    constexpr std::ptrdiff_t kDepthBytes = DK == DepthKind::d16 ? 2 : 4;
    const pr::TileJob& job = *sj.job;
    SmallCtx<DK> c;
    c.tile_x = job.tile_x;
    c.tile_y = job.tile_y;
    if constexpr (simd::kIsa == ::pixlit::Isa::avx2) {
        c.tile_x_v = simd::set1_i32(job.tile_x);
        c.tile_y_v = simd::set1_i32(job.tile_y);
    }
    c.zmin = simd::set1_f32(job.depth_min);
    c.zmax = simd::set1_f32(job.depth_max);
    c.paint_v = simd::set1_i32(static_cast<std::int32_t>(sj.paint));
    // Depth rows are addressed with the colour view's origin, as rasterize_tile does (the
    // two views have the same origin: validate()).
    if constexpr (Paint) {
        c.color_stride = job.color.stride_bytes;
        c.color = reinterpret_cast<std::uintptr_t>(job.color.data) -
                  static_cast<std::uintptr_t>(static_cast<std::ptrdiff_t>(job.color.origin_y) * c.color_stride +
                                              static_cast<std::ptrdiff_t>(job.color.origin_x) * 4);
    }
    if constexpr (DK != DepthKind::none) {
        c.depth_stride = job.depth.stride_bytes;
        c.depth = reinterpret_cast<std::uintptr_t>(job.depth.data) -
                  static_cast<std::uintptr_t>(static_cast<std::ptrdiff_t>(job.color.origin_y) * c.depth_stride +
                                              static_cast<std::ptrdiff_t>(job.depth.origin_x) * kDepthBytes);
        c.depth_offset = c.depth - c.color;
    }
    c.depth_write = job.depth_write;
    c.func = job.depth_func;
    c.out_cover = sj.out->cover;
    c.out_pass = sj.out->pass;
    c.out_z = sj.out->z;
    if constexpr (simd::kIsa == ::pixlit::Isa::avx2) c.minus1 = kMinusOnes_ptr();
    return c;
}

// The whole small-box pass of one triangle in one tile: its edge start values, z plane and
// row pointers are formed here from the record (the operations rasterize_tile forms them
// with for depth_rows), so that they stay in registers (no RowBlocks round trip, no spills
// in rasterize_tile's loop). Box: blocks [bx_begin, bx_begin + nb kN) x rows [ry0, ry0 + rows).
// Paint: 32-bit colour (4 bytes a pixel). OneRow: nb is 1 (compiled apart from the other
// block counts: no values for the second block live across the row loop). Adds to failed and
// painted.
// Lane counts of small boxes. Painting with a depth buffer, small_box counts per lane in
// vectors (one subtract a block for the uncovered lanes and one for the passing ones, where a
// movemask, a popcount and an add each took three), reduced by small_paint_run or small_rows:
// covered = lanes - uncovered, failed = covered - passed. On AVX2 (kSmallCountCovered) the
// covered lanes are counted instead (the edge test's mask as it is, no box total of lanes: -4
// instructions a box). Otherwise it adds to failed and painted directly. A lane counter grows
// by at most kSmallBlocks a row, kTileSize kSmallBlocks a box; kLaneCountBoxes boxes between
// reductions keep it below 2^31.
inline constexpr bool kSmallCountCovered = simd::kIsa == ::pixlit::Isa::avx2;
struct SmallCounts {
    std::uint64_t failed = 0, painted = 0;
    std::uint64_t lanes = 0;   // lanes of the boxes counted in the vectors (not kSmallCountCovered)
    // Per lane: uncovered lanes (covered ones where kSmallCountCovered), passing lanes.
    simd::I32 uncovered = simd::set1_i32(0), passed = simd::set1_i32(0);
};
inline constexpr std::int32_t kLaneCountBoxes = 1 << 20;
static_assert(static_cast<std::int64_t>(kLaneCountBoxes) * pr::kTileSize * kSmallBlocks < (std::int64_t{1} << 31),
              "small-box lane counters fit int32");

template <DepthKind DK, bool Paint>
inline constexpr bool kSmallLaneCounts = Paint && DK != DepthKind::none;

// Moves the vector lane counts into failed and painted.
PIXLIT_RASTER_INLINE void reduce_small_counts(SmallCounts& n) {
    alignas(32) std::int32_t u[kN], p[kN];
    simd::store(u, n.uncovered);
    simd::store(p, n.passed);
    std::uint64_t uncovered = 0, passed = 0;
    for (int i = 0; i < kN; ++i) {
        uncovered += static_cast<std::uint32_t>(u[i]);
        passed += static_cast<std::uint32_t>(p[i]);
    }
    if constexpr (kSmallCountCovered) n.failed += uncovered - passed;   // (covered - passed)
    else n.failed += n.lanes - uncovered - passed;
    n.painted += passed;
    n.lanes = 0;
    n.uncovered = simd::set1_i32(0);
    n.passed = simd::set1_i32(0);
}

// small_box forms some per-triangle values in the lanes on AVX2 (8 lanes, or 16 in pairs),
// in scalar registers elsewhere (see there).
inline constexpr bool kAvx2Lanes = simd::kIsa == ::pixlit::Isa::avx2;

// small_box's row term in a float or in every lane (row_splat(x, T{}): x as a T).
PIXLIT_RASTER_INLINE float row_splat(float x, float) { return x; }
PIXLIT_RASTER_INLINE simd::F32 row_splat(float x, simd::F32) { return simd::set1_f32(x); }
PIXLIT_RASTER_INLINE simd::F32 row_splat(simd::F32 x, simd::F32) { return x; }
template <bool Lanes>
struct RowFloat {
    using type = float;
};
template <>
struct RowFloat<true> {
    using type = simd::F32;
};

// Painting on AVX2, small_box writes the passing lanes of a block with masked stores (vmaskmov
// neither reads nor writes the other lanes), where the whole-vector blend loaded the block,
// blended and stored it back: the same bytes (the block lies in the job rectangle, written by
// this thread only), no branch on the data, two instructions fewer a block for the colour and
// two for a 4-byte depth (depth_block's Masked). A 2-byte depth keeps the blend (no 16-bit
// masked store).
inline constexpr bool kSmallMaskedStores = simd::kIsa == ::pixlit::Isa::avx2;

// SameRows (painting, small_paint_run tests it): a 4-byte depth whose rows are the colour
// rows' stride apart, so that a depth address is the colour address plus the job's
// depth_offset: the box forms no depth pointer and one pointer steps a row (AVX2 -6.6, SSE2
// -6.4 instructions a small triangle; GCC still forms the row's depth address, an lea).
template <DepthKind DK, int F, bool Paint, bool OneRow = false, int Write = -1, bool SameRows = false>
PIXLIT_RASTER_INLINE void small_box(const SmallCtx<DK>& c, const pr::TriangleRecord& tri, std::int32_t bx_begin,
                                    std::int32_t nb, std::int32_t ry0, std::int32_t rows, SmallCounts& counts) {
    constexpr std::ptrdiff_t kDepthBytes = DK == DepthKind::d16 ? 2 : 4;
    const simd::I32 minus1 = simd::set1_i32(-1);
    // Edge values of block 0's lanes in row ry0, modulo 2^32 (exact: raster.h).
    const simd::I32 lanes_x = simd::set1_i32(bx_begin) + simd::iota_i32(0);
    const simd::I32 ry0_v = simd::set1_i32(ry0);
    const simd::I32 t0 = simd::set1_i32(tri.eb[0]), t1 = simd::set1_i32(tri.eb[1]), t2 = simd::set1_i32(tri.eb[2]);
    // ec_lo + eb ry0 + ea x, mod 2^32. On AVX2 all of it in the lanes: every operand a
    // broadcast from the record, the row step t the eb vector (-8 instructions a small
    // triangle); other ISAs form ec_lo + eb ry0 in a scalar register (SSE2 has no 32-bit lane
    // multiply: +24 there, +140 on the scalar lanes).
    // On AVX2 the block step s = ea kN is also formed from the ea vector (a shift, only where
    // a row has more than one block), not from ea in a scalar register.
    const auto start = [&](int k, simd::I32 t, simd::I32 a) {
        if constexpr (kAvx2Lanes) {
            (void)ry0_v;
            return simd::set1_i32(static_cast<std::int32_t>(tri.ec_lo[k])) + simd::mullo(t, ry0_v) + simd::mullo(a, lanes_x);
        } else {
            (void)t;
            const std::uint32_t c0 = tri.ec_lo[k] + static_cast<std::uint32_t>(tri.eb[k]) * static_cast<std::uint32_t>(ry0);
            return simd::set1_i32(static_cast<std::int32_t>(c0)) + simd::mullo(a, lanes_x);
        }
    };
    const auto step = [](std::int32_t a, simd::I32 a_v) {
        constexpr int kLog2N = kN == 8 ? 3 : kN == 16 ? 4 : kN == 32 ? 5 : -1;
        static_assert(!kAvx2Lanes || kLog2N > 0, "block step as a shift");
        if constexpr (kAvx2Lanes) {
            (void)a;
            return simd::sll<kLog2N>(a_v);
        } else {
            (void)a_v;
            return simd::set1_i32(static_cast<std::int32_t>(static_cast<std::uint32_t>(a) * static_cast<std::uint32_t>(kN)));
        }
    };
    const simd::I32 a0 = simd::set1_i32(tri.ea[0]), a1 = simd::set1_i32(tri.ea[1]), a2 = simd::set1_i32(tri.ea[2]);
    simd::I32 r0 = start(0, t0, a0), r1 = start(1, t1, a1), r2 = start(2, t2, a2);
    const simd::I32 s0 = step(tri.ea[0], a0), s1 = step(tri.ea[1], a1), s2 = step(tri.ea[2], a2);
    // The z plane of the triangle's first tile was formed at setup (same operations); other
    // tiles evaluate it here.
    float zt, zdx, zdy;
    // Painting on the vector ISAs: taken where pixel (min_x, min_y) is a lane of the box's
    // first block in its first row (min_y - ry0 is 0 or negative: ry0 >= min_y): such a lane
    // lies in the job rectangle, hence in this tile, the record's. Other boxes of the first
    // tile (one starting right of min_x or below min_y, in a narrower job rectangle) evaluate
    // the plane here: the same operations, the same values. The test does not read the tile's
    // origin (AVX2 -5.5, SSE2 -6 instructions a small triangle; the scalar lanes +141, GCC's
    // allocation, so they and small_rows' aligned blocks keep the tile test:
    // (tri.min_x >> kTileShift) * kTileSize == tile_x, tile_x a multiple of kTileSize).
    constexpr bool kBoxPlaneTest = Paint && simd::kIsa != ::pixlit::Isa::scalar;
    const bool first_tile =
        kBoxPlaneTest
            ? (static_cast<std::uint32_t>(tri.min_x - bx_begin) | static_cast<std::uint32_t>(tri.min_y - ry0)) <
                  static_cast<std::uint32_t>(kN)
            : static_cast<std::uint32_t>(tri.min_x - c.tile_x) < static_cast<std::uint32_t>(pr::kTileSize) &&
                  static_cast<std::uint32_t>(tri.min_y - c.tile_y) < static_cast<std::uint32_t>(pr::kTileSize);
    if (first_tile) {
        zt = tri.zt;
        zdx = tri.zdx;
        zdy = tri.zdy;
    } else {
        const TilePlane zp = tile_plane(tri.z, tri, c.tile_x, c.tile_y);
        zt = zp.t;
        zdx = zp.dx;
        zdy = zp.dy;
    }
    const simd::F32 zmin = c.zmin, zmax = c.zmax;
    simd::F32 zx[kSmallBlocks];
    {
        const simd::F32 lane_f = simd::iota_f32(0.0f);
        const simd::F32 d = simd::set1_f32(zdx);
        const std::int32_t o_begin = bx_begin - c.tile_x;
        // On AVX2 fl(o + i) is converted from the lanes' int32 offsets: the same value as
        // fl(o) + i (both exact: 0 <= o + i < kTileSize).
        if constexpr (kAvx2Lanes) {
            (void)lane_f;
            (void)o_begin;
            const simd::I32 o = lanes_x - c.tile_x_v;
            for (std::int32_t b = 0; b < nb; ++b) zx[b] = d * simd::to_f32(o + simd::set1_i32(b * kN));
        } else {
            for (std::int32_t b = 0; b < nb; ++b)
                zx[b] = d * (simd::set1_f32(static_cast<float>(o_begin + b * kN)) + lane_f);
        }
    }
    static_assert(!SameRows || (Paint && kDepthBytes == 4), "SameRows: painting, 4-byte depth");
    std::uint8_t* depth = nullptr;
    if constexpr (DK != DepthKind::none && !SameRows)
        depth = reinterpret_cast<std::uint8_t*>(
            c.depth + static_cast<std::uintptr_t>(static_cast<std::ptrdiff_t>(ry0) * c.depth_stride +
                                                  static_cast<std::ptrdiff_t>(bx_begin) * kDepthBytes));
    const std::ptrdiff_t depth_stride = c.depth_stride;
    // Write: the job's depth write flag at compile time (0, 1), or read here (-1).
    const bool depth_write = Write < 0 ? c.depth_write : Write != 0;
    const pr::DepthFunc func = c.func;
    std::uint8_t* color = nullptr;
    if constexpr (Paint)
        color = reinterpret_cast<std::uint8_t*>(
            c.color + static_cast<std::uintptr_t>(static_cast<std::ptrdiff_t>(ry0) * c.color_stride +
                                                  static_cast<std::ptrdiff_t>(bx_begin) * 4));
    const std::ptrdiff_t color_stride = c.color_stride;
    const simd::I32 paint_v = c.paint_v;
    std::uint32_t* const out_cover = c.out_cover;
    std::uint32_t* const out_pass = c.out_pass;
    float* const out_z = c.out_z;
    // With a popcount instruction, the failed lanes are the covered ones less the passing
    // ones (two popcounts a block, where popcount(covered & ~passed) took four instructions);
    // without one, only blocks where some lane failed are counted.
    constexpr bool kLaneCounts = kSmallLaneCounts<DK, Paint>;
    constexpr bool kCountCovered = kFastPopcount && DK != DepthKind::none && !kLaneCounts;
    // (The depth test of a Full block ignores its input mask: it is the pass mask's.)
    const simd::I32 zero = simd::set1_i32(0);
    constexpr bool kMaskedColor = Paint && kSmallMaskedStores;
    constexpr bool kMaskedDepth = kMaskedColor && kLaneCounts && (DK == DepthKind::d32 || DK == DepthKind::f32);
    (void)kMaskedDepth;   // (no depth test without a depth buffer)
    // Where the covered lanes are counted, -1 is read each row through a pointer hidden from
    // GCC (an empty asm): with its value known GCC rewrote `> -1` as `>= 0` (a min and a
    // compare on AVX2), and with the value in a register the row steps were spilled (a memory
    // operand of the compare instead: -2.2 instructions a small triangle). The pointer is
    // SmallCtx::minus1 (kMinusOnes_ptr).
    const std::int32_t* minus1_p = kMinusOnes;
    if constexpr (kSmallCountCovered) minus1_p = c.minus1;
    simd::I32 uncovered_v = counts.uncovered, passed_v = counts.passed;
    std::uint64_t failed = 0, painted = 0, covered = 0, passed = 0;
    const std::int32_t j0 = ry0 - c.tile_y;
    // The row loop with the block count nbv: a compile-time 1 (OneBlock, the common case of
    // one block per row: no inner loop, fewer live vectors) or the run-time nb. Forced
    // inline where PIXLIT_RASTER_SPECIALIZE is on: outlined (GCC does so for the scalar
    // lanes), the captures live in memory (+200 instructions per small triangle).
    const auto run = [&](auto nbv) PIXLIT_RASTER_LAMBDA_INLINE {
        const std::int32_t nbk = nbv;
        // fl(j0 + row), exact (|j| < kTileSize). On AVX2 it sits in every lane and the row
        // term is formed in all lanes at once, the scalar form's operations, without a
        // broadcast a row (-4 instructions a small triangle; +2 on SSE2, +160 on the scalar
        // lanes).
        using RowF = typename RowFloat<kAvx2Lanes>::type;
        // (AVX2: converted from the ry0 vector the edge start values use, exact as fl(j0).)
        RowF fj;
        if constexpr (kAvx2Lanes) fj = simd::to_f32(ry0_v - c.tile_y_v);
        else fj = row_splat(static_cast<float>(j0), RowF{});
        const RowF zt_r = row_splat(zt, RowF{}), zdy_r = row_splat(zdy, RowF{}), one = row_splat(1.0f, RowF{});
        // Paint: on the vector ISAs the rows are counted down (a subtract and a branch a row,
        // as the compare with an end address, without forming that address per box: AVX2 -1.1
        // and SSE2 -1.1 instructions a small triangle); the scalar lanes' loop ends at the
        // colour address past the last row (an integer: that address may lie outside the
        // buffer), as the countdown there cost +121 (GCC's allocation of those registers).
        constexpr bool kCountdown = Paint && simd::kIsa != ::pixlit::Isa::scalar;
        std::int32_t rows_left = rows;
        const std::uintptr_t color_end =
            Paint && !kCountdown ? reinterpret_cast<std::uintptr_t>(color) +
                                       static_cast<std::uintptr_t>(static_cast<std::ptrdiff_t>(rows) * color_stride)
                                 : 0;
        for (std::int32_t row = 0;
             kCountdown ? rows_left != 0 : Paint ? reinterpret_cast<std::uintptr_t>(color) != color_end : row < rows;
             ++row) {
            // The row term as depth_rows forms it: zt + zdy * fl(py - tile_y).
            const simd::F32 zrow = row_splat(zt_r + zdy_r * fj, simd::F32{});
            fj = fj + one;
            simd::I32 e0 = r0, e1 = r1, e2 = r2;
            if constexpr (SameRows)
                depth = reinterpret_cast<std::uint8_t*>(reinterpret_cast<std::uintptr_t>(color) + c.depth_offset);
            for (std::int32_t b = 0; b < nbk; ++b) {
                // Every e >= 0: no sign bit in the OR. Painting with a depth test and a popcount
                // instruction counts the uncovered lanes (covered = lanes - uncovered at the end)
                // and tests the sign (one compare with zero; GCC turned `> -1` into `>= 0`,
                // a min and a compare on AVX2): the complement folds into the depth test's AND.
                simd::M32 cover;
                std::uint32_t mask = 0;
                if constexpr (kLaneCounts && kSmallCountCovered) {
                    cover = (e0 | e1 | e2) > simd::load_i32(minus1_p);
                    uncovered_v = uncovered_v - simd::as_i32(cover);   // the covered lanes
                } else if constexpr (kLaneCounts) {
                    const simd::M32 out = (e0 | e1 | e2) < zero;
                    cover = ~out;
                    uncovered_v = uncovered_v - simd::as_i32(out);
                } else {
                    cover = (e0 | e1 | e2) > minus1;
                    mask = simd::movemask(cover);
                }
                e0 = e0 + s0;
                e1 = e1 + s1;
                e2 = e2 + s2;
                const simd::F32 z = simd::max(simd::min(zrow + zx[b], zmax), zmin);
                simd::M32 pass = cover;
                if constexpr (DK != DepthKind::none) {
                    const std::uint32_t before = mask;
                    mask = depth_block<DK, F, true, kMaskedDepth>(depth + b * kN * kDepthBytes, cover, mask, z, depth_write,
                                                                  0, kN, func, pass);
                    if constexpr (kLaneCounts) (void)before;
                    else if constexpr (kCountCovered) covered += count_bits(before);
                    else if (before != mask) failed += count_bits(before & ~mask);
                }
                if constexpr (Paint) {
                    std::uint8_t* cp = color + static_cast<std::ptrdiff_t>(b) * kN * 4;
                    if constexpr (kMaskedColor) simd::store_masked(reinterpret_cast<std::int32_t*>(cp), pass, paint_v);
                    else simd::store_bytes(cp, simd::select(pass, paint_v, simd::load_bytes(cp)));
                    if constexpr (kLaneCounts) passed_v = passed_v - simd::as_i32(pass);
                    else if (kFastPopcount || mask != 0) painted += count_bits(mask);
                } else {
                    const std::int32_t m = row * nbk + b;
                    out_cover[m] = simd::movemask(cover);
                    out_pass[m] = mask;
                    simd::store(out_z + m * kN, z);
                    if constexpr (kCountCovered) passed += count_bits(mask);
                }
            }
            r0 = r0 + t0;
            r1 = r1 + t1;
            r2 = r2 + t2;
            if constexpr (DK != DepthKind::none && !SameRows) depth += depth_stride;
            if constexpr (Paint) color += color_stride;
            if constexpr (kCountdown) --rows_left;
        }
    };
    if (OneRow || nb == 1) run(OneBlock{});
    else run(nb);
    (void)depth_stride;
    (void)color_stride;
    (void)depth_write;
    (void)func;
    (void)paint_v;
    (void)out_cover;
    (void)out_pass;
    (void)out_z;
    (void)zero;
    (void)minus1_p;
    if constexpr (kLaneCounts) {
        counts.uncovered = uncovered_v;
        counts.passed = passed_v;
        if constexpr (!kSmallCountCovered)
            counts.lanes += static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(nb) * static_cast<std::uint64_t>(kN);
    } else {
        (void)uncovered_v;
        (void)passed_v;
        if constexpr (kCountCovered) failed = covered - (Paint ? painted : passed);
        counts.failed += failed;
        counts.painted += painted;
    }
}

template <DepthKind DK, int F, bool Paint>
inline std::uint64_t small_rows(SmallJob& sj, const pr::TriangleRecord& tri, std::int32_t bx_begin, std::int32_t nb,
                                std::int32_t ry0, std::int32_t rows) {
    const SmallCtx<DK> c = small_ctx<DK, Paint>(sj);
    SmallCounts n;
    small_box<DK, F, Paint>(c, tri, bx_begin, nb, ry0, rows, n);
    if constexpr (kSmallLaneCounts<DK, Paint>) reduce_small_counts(n);
    sj.painted += n.painted;
    return n.failed;
}

// Record ti of a job.
PIXLIT_RASTER_INLINE const pr::TriangleRecord* job_record(const pr::TileJob& job, std::int32_t ti) {
    return reinterpret_cast<const pr::TriangleRecord*>(job.records + static_cast<std::size_t>(job.triangles[ti]) *
                                                                         static_cast<std::size_t>(job.record_stride));
}

// Paint passes: the triangles of the job from ti on, as long as each is a small box or has an
// empty box (skipped, as rasterize_tile skips it), all in this one loop: no call per
// triangle, and the job's values formed once. Returns the index of the first other triangle
// (job.triangle_count if none), which rasterize_tile's general path takes; the same
// triangles in the same order get the same operations as through small_rows.
// (Write: the job's depth write flag, compiled apart where the lanes are vector registers:
// no test of it and fewer values live across the row loop per triangle, AVX2 -4 and SSE2 -17
// instructions a small triangle; the scalar lanes' registers were allocated worse, +121.
// Not forced inline: forced, the scalar lanes' run cost +150 a triangle even with Write -1.)
template <DepthKind DK, int F, int Write, bool SameRows = false>
inline std::int32_t small_paint_boxes(SmallJob& sj, std::int32_t ti) {
    const pr::TileJob& job = *sj.job;
    const SmallCtx<DK> c = small_ctx<DK, true>(sj);
    const std::int32_t count = job.triangle_count;
    const std::uint8_t* const records = job.records;
    const std::uint32_t* const bins = job.triangles;
    const std::size_t stride = static_cast<std::size_t>(job.record_stride);
    const std::int32_t x0 = job.x0, y0 = job.y0, x1 = job.x1, y1 = job.y1;
    const std::int32_t x1_one = x1 - kN;   // the last start of a one-block box (AVX2)
    (void)x1_one;
    SmallCounts n;
    // Bin entries by pointer (no index kept beside it): the loop's end, the last entry that
    // fetches ahead (ti + kPrefetchRecords < count) and the next lane-count reduction (every
    // kLaneCountBoxes triangles, their bound, and at the end). On the vector ISAs a call takes
    // at most kLaneCountBoxes entries (the lane counters' bound) and reduces once, at its end:
    // rasterize_tile takes the entry there through its general path (small_rows, the same
    // operations) and calls again, where a second bound was tested every box (-2 instructions
    // a box). The scalar lanes keep that test (with the chunks of one call, +145 a small triangle).
    constexpr bool kCallBound = kSmallLaneCounts<DK, true> && simd::kIsa != ::pixlit::Isa::scalar;
    const std::uint32_t* bin = bins + ti;
    const std::uint32_t* const bin_end = bins + (kCallBound && count - ti > kLaneCountBoxes ? ti + kLaneCountBoxes : count);
    const std::uint32_t* const prefetch_end = count - ti > kPrefetchRecords ? (kCallBound ? bins + count : bin_end) - kPrefetchRecords : bin;
    const std::uint32_t* reduce_at = count - ti > kLaneCountBoxes ? bin + kLaneCountBoxes : bin_end;
    (void)prefetch_end;
    (void)reduce_at;
    for (; bin != bin_end; ++bin) {
        if constexpr (kSmallLaneCounts<DK, true> && !kCallBound) {
            if (bin == reduce_at) {
                reduce_small_counts(n);
                reduce_at = bin_end - bin > kLaneCountBoxes ? bin + kLaneCountBoxes : bin_end;
            }
        }
        const auto* tri = reinterpret_cast<const pr::TriangleRecord*>(records + *bin * stride);
#if defined(__GNUC__)
        // Records are visited in bin order, scattered over the arena: fetch ahead (the first
        // line only: a painting kernel reads no plane).
        if (bin < prefetch_end) __builtin_prefetch(records + bin[kPrefetchRecords] * stride);
#endif
        const std::int32_t rx0 = tri->min_x > x0 ? tri->min_x : x0;
        const std::int32_t ry0 = tri->min_y > y0 ? tri->min_y : y0;
        const std::int32_t rx1 = tri->max_x + 1 < x1 ? tri->max_x + 1 : x1;
        const std::int32_t ry1 = tri->max_y + 1 < y1 ? tri->max_y + 1 : y1;
        if (rx0 >= rx1 || ry0 >= ry1) continue;
        // The record's small flag tested once (AVX2: both box forms; -1.3 instructions a
        // small triangle, where the one-block test stored the flag to the stack; on SSE2 +0.1
        // and on the scalar lanes +1.7, GCC's allocation, so they test it with the bounds).
        if (kAvx2Lanes && !tri->small) break;
        // Blocks start at the box (not at a multiple of kN in the tile: fewer blocks, e.g. one
        // for a box of at most kN columns), moved left as far as needed to end inside the job
        // rectangle. Same bytes: every lane of [bx_begin, bx_begin + nb kN) is inside the job
        // rectangle (written by this thread only: whole-vector blends) and in the tile, where
        // the int32 edge values are exact (raster.h), and z is (t + dy j) + dx fl(o + i) with
        // o + i the lane's offset in the tile, as for aligned blocks.
        // (rx0 + nb kN <= x1 as rx0 <= x1 - nb kN: a minimum. No chunk bound: a painting pass
        // writes no RowMasks.) On AVX2 a box of at most kN columns (one block, the common case)
        // is tested first, without forming nb (-9.5 instructions a small triangle; on SSE2
        // +2.7 and on the scalar lanes +115, GCC's allocation, so they keep the one test).
        if constexpr (kAvx2Lanes) {
            if (rx1 - rx0 <= kN) {
                const std::int32_t bx_begin = rx0 < x1_one ? rx0 : x1_one;
                if (bx_begin < x0) break;
                small_box<DK, F, true, true, Write, SameRows>(c, *tri, bx_begin, 1, ry0, ry1 - ry0, n);
                continue;
            }
        }
        const std::int32_t nb = static_cast<std::int32_t>(static_cast<std::uint32_t>(rx1 - rx0 + kN - 1) / kN);
        const std::int32_t bx_last = x1 - nb * kN;
        const std::int32_t bx_begin = rx0 < bx_last ? rx0 : bx_last;
        if ((!kAvx2Lanes && !tri->small) || nb > kSmallBlocks || bx_begin < x0) break;
        if (!kAvx2Lanes && nb == 1) small_box<DK, F, true, true, Write, SameRows>(c, *tri, bx_begin, 1, ry0, ry1 - ry0, n);
        else small_box<DK, F, true, false, Write, SameRows>(c, *tri, bx_begin, nb, ry0, ry1 - ry0, n);
    }
    if constexpr (kSmallLaneCounts<DK, true>) reduce_small_counts(n);
    sj.failed += n.failed;
    sj.painted += n.painted;
    return static_cast<std::int32_t>(bin - bins);
}

template <DepthKind DK, int F>
inline std::int32_t small_paint_run(SmallJob& sj, std::int32_t ti) {
    if constexpr (DK == DepthKind::none || simd::kIsa == ::pixlit::Isa::scalar) {
        return small_paint_boxes<DK, F, -1>(sj, ti);
    } else {
        constexpr bool kSame = DK != DepthKind::d16;   // 4-byte depth
        if (kSame && sj.job->depth.stride_bytes == sj.job->color.stride_bytes) {
            if (sj.job->depth_write) return small_paint_boxes<DK, F, 1, kSame>(sj, ti);
            return small_paint_boxes<DK, F, 0, kSame>(sj, ti);
        }
        if (sj.job->depth_write) return small_paint_boxes<DK, F, 1>(sj, ti);
        return small_paint_boxes<DK, F, 0>(sj, ti);
    }
}

using DepthRowsFn = std::uint64_t (*)(RowBlocks&, RowMasks&);
using SmallRowsFn = std::uint64_t (*)(SmallJob&, const pr::TriangleRecord&, std::int32_t, std::int32_t, std::int32_t,
                                      std::int32_t);
using SmallRunFn = std::int32_t (*)(SmallJob&, std::int32_t);

// [0]: no live edge, [1]: 1..3 live edges; small: small_rows (null: none, bare metal);
// small_run: small_paint_run (paint passes only, else null).
struct DepthRowsFns {
    DepthRowsFn fn[2];
    SmallRowsFn small;
    SmallRunFn small_run;
};

// PIXLIT_RASTER_SMALL_BOXES 0 turns the small-box path off (tests/raster/small_box_test.cpp
// compares the two paths); it is on wherever PIXLIT_RASTER_SPECIALIZE is.
#ifndef PIXLIT_RASTER_SMALL_BOXES
#define PIXLIT_RASTER_SMALL_BOXES 1
#endif

// StoreZ false: the shader reads no fragment z (kReadsDepthW false), so depth_rows stores
// none to RowMasks::z (two stores a 16-lane block), which pass 2 then never reads. The small
// boxes' pass stores it either way.
template <DepthKind DK, int F, bool Paint, bool StoreZ = true>
inline DepthRowsFns depth_rows_fns() {
#if PIXLIT_RASTER_SPECIALIZE && PIXLIT_RASTER_SMALL_BOXES
    SmallRunFn run = nullptr;
    if constexpr (Paint) run = &small_paint_run<DK, F>;
    return DepthRowsFns{{&depth_rows<DK, F, false, Paint, StoreZ>, &depth_rows<DK, F, true, Paint, StoreZ>},
                        &small_rows<DK, F, Paint>, run};
#elif PIXLIT_RASTER_SPECIALIZE
    return DepthRowsFns{{&depth_rows<DK, F, false, Paint, StoreZ>, &depth_rows<DK, F, true, Paint, StoreZ>}, nullptr,
                        nullptr};
#else
    // One copy: the edge-testing pass also serves triangles with no live edge and small ones.
    return DepthRowsFns{{&depth_rows<DK, F, true, Paint, StoreZ>, &depth_rows<DK, F, true, Paint, StoreZ>}, nullptr,
                        nullptr};
#endif
}

template <DepthKind DK, bool Paint, bool StoreZ = true>
inline DepthRowsFns depth_rows_for(pr::DepthFunc f) {
#if !PIXLIT_RASTER_SPECIALIZE
    (void)f;
#else
    switch (f) {
        case pr::DepthFunc::less: return depth_rows_fns<DK, static_cast<int>(pr::DepthFunc::less), Paint, StoreZ>();
        case pr::DepthFunc::lequal: return depth_rows_fns<DK, static_cast<int>(pr::DepthFunc::lequal), Paint, StoreZ>();
        default: break;
    }
#endif
    return depth_rows_fns<DK, kDynamicFunc, Paint, StoreZ>();
}

// The pass-1 functions of a job (chosen once per tile: no format or function switch in
// any loop).
template <bool Paint = false, bool StoreZ = true>
inline DepthRowsFns depth_rows_for(const pr::TileJob& job) {
    if (!job.has_depth) return depth_rows_fns<DepthKind::none, kDynamicFunc, Paint, StoreZ>();
    switch (job.depth.format) {
        case ::pixlit::DepthFormat::d16: return depth_rows_for<DepthKind::d16, Paint, StoreZ>(job.depth_func);
        case ::pixlit::DepthFormat::d32: return depth_rows_for<DepthKind::d32, Paint, StoreZ>(job.depth_func);
        case ::pixlit::DepthFormat::f32: return depth_rows_for<DepthKind::f32, Paint, StoreZ>(job.depth_func);
    }
    return depth_rows_fns<DepthKind::none, kDynamicFunc, Paint, StoreZ>();
}

// Shaders whose every covered lane gets one colour may say so (an optional, additive part of
// the seam; shaders without it are unaffected):
//     static constexpr bool kUniformColor = true;
//     std::uint32_t uniform_rgba8() const;   // the colour as ColorBlock::rgba8 would hold it
// They must then not depend on their inputs at all (the traversal may skip shade() and the
// interpolation and store the colour itself, in the same lanes, with the same bytes).
template <class Shader, class = void>
struct UniformColor {
    static constexpr bool value = false;
};
template <class Shader>
struct UniformColor<Shader, decltype(void(Shader::kUniformColor))> {
    static constexpr bool value = Shader::kUniformColor;
};

// Products dx * fl(o) of one plane for the tile x offsets o in [o_begin, o_end) (block
// aligned), stored at out[o - o_begin]: the same float product eval_plane forms per block.
inline void plane_products(float dx, std::int32_t o_begin, std::int32_t o_end, float* out) {
    alignas(32) float tmp[kN];
    for (int i = 0; i < kN; ++i) tmp[i] = static_cast<float>(i);
    const simd::F32 lane_f = simd::load_f32(tmp);
    const simd::F32 d = simd::set1_f32(dx);
    for (std::int32_t o = o_begin; o < o_end; o += kN)
        simd::store(out + (o - o_begin), d * (simd::set1_f32(static_cast<float>(o)) + lane_f));
}

// Pass-2 inputs for the rows of a triangle inside a tile (copied to locals in shade_rows).
struct ShadeRows {
    std::int32_t bx_begin = 0, nb = 0, full_b0 = 0, full_b1 = 0;
    std::int32_t py = 0, rows = 0, tile_y = 0;
    std::uint8_t* crow = nullptr;       // colour row py of the view (advanced per call)
    std::ptrdiff_t color_stride = 0;
    std::int32_t vx_begin = 0;          // view x of block 0
    ::pixlit::PixelFormat format = ::pixlit::PixelFormat::rgba8888;
    std::int32_t nvary = 0;
    const float* qx = nullptr;          // plane products from x = bx_begin
    const float (*vx)[pr::kTileSize] = nullptr;
    const TilePlane* qp = nullptr;
    const TilePlane* vp = nullptr;
    float w_min = 1.0f;
    const pr::TriangleRecord* tri = nullptr;
    const std::int32_t* fixed = nullptr;
    std::int32_t fixed_count = 0;
    // kHotFacts shaders: the row facts of all the triangle's rows in the tile, for every
    // chunk of it (prove_triangle_facts; 0 where not proved).
    std::uint32_t facts = 0;
};

// How many leading varyings get screen-space derivatives: Shader::kDerivativeVaryings when
// the shader declares it (a texture lookup needs only its uv slots), else all of them. The
// dvdx/dvdy rows past it are left unwritten.
template <class Shader, class = void>
struct DerivativeVaryings {
    static constexpr std::int32_t value = pr::kMaxVaryings;
};
template <class Shader>
struct DerivativeVaryings<Shader, decltype(void(Shader::kDerivativeVaryings))> {
    static constexpr std::int32_t value = Shader::kDerivativeVaryings;
};
template <class Shader>
constexpr std::int32_t derivative_varyings() {
    return DerivativeVaryings<Shader>::value;
}

// Optional compile-time facts a shader may declare about its inputs (pass 2 then does less):
//     static constexpr std::int32_t kVaryingCount = 11;   // every draw has exactly 11 varyings
//     static constexpr bool kReadsDepthW = false;         // shade() reads neither fb.z nor fb.w
//     static constexpr std::int32_t kFixedCount = 0;      // every draw has no fixed varyings
// With kVaryingCount, pass 2's per-varying loop has a constant trip count (unrolled: no loop
// control per varying and constant offsets); a job with another varying count is not drawn
// (a programming error of the shader's caller, which lighting's draw_variant checks). With
// kReadsDepthW false, fb.z and fb.w are not written. With kVaryingCount and kFixedCount 0
// (jobs with fixed varyings are then not drawn either), the FragmentBlock and ColorBlock are
// locals of each block, which GCC keeps in registers once shade() is inlined (no store and
// reload of every varying); their fields the traversal does not write (v past
// kVaryingCount, dvdx/dvdy past kDerivativeVaryings, vfixed, and z, w without kReadsDepthW)
// are then indeterminate, and shade() must not read them.
template <class Shader, class = void>
struct VaryingCount {
    static constexpr std::int32_t value = -1;
};
template <class Shader>
struct VaryingCount<Shader, decltype(void(Shader::kVaryingCount))> {
    // A count the raster cannot draw (draw() refuses it) keeps the run-time loop.
    static constexpr std::int32_t value =
        Shader::kVaryingCount >= 0 && Shader::kVaryingCount <= pr::kMaxVaryings ? Shader::kVaryingCount : -1;
};
template <class Shader, class = void>
struct FixedCount {
    static constexpr std::int32_t value = -1;
};
template <class Shader>
struct FixedCount<Shader, decltype(void(Shader::kFixedCount))> {
    static constexpr std::int32_t value = Shader::kFixedCount;
};
template <class Shader>
constexpr bool local_blocks() {
    return VaryingCount<Shader>::value >= 0 && FixedCount<Shader>::value == 0;
}
// Optional, with local_blocks(): static constexpr bool kLazyVaryings = true; and a shade()
// template that also takes a LazyBlock: the varyings are then formed where shade() reads
// them (LazyBlock::v: the operations pass 2 would run, in the same order, so the same bits)
// instead of all of them before it, where they were live across the shader's texture fetch
// (spilled to the stack and reloaded, on x86). With kWantsDerivatives, LazyBlock::dvdx and
// dvdy form the derivatives of the varyings below kDerivativeVaryings the same way (pass 2's
// operations on the same v, so the same bits); shade() must not ask for others.
template <class Shader, class = void>
struct LazyVaryings {
    static constexpr bool value = false;
};
template <class Shader>
struct LazyVaryings<Shader, decltype(void(Shader::kLazyVaryings))> {
    static constexpr bool value = Shader::kLazyVaryings && local_blocks<Shader>();
};
// Pass 2's per-pixel forms, shared by its loop and LazyBlock (same operations in the same
// order, hence the same bits whichever a shader reads): varying k = (row term + column
// product) * w, and its screen-space derivative (plane step - v * 1/w step) * w.
PIXLIT_RASTER_INLINE simd::F32 varying_value(float row, const float* col, simd::F32 w) {
    return (simd::set1_f32(row) + simd::load_f32(col)) * w;
}
PIXLIT_RASTER_INLINE simd::F32 varying_derivative(float step, simd::F32 v, float q_step, simd::F32 w) {
    return (simd::set1_f32(step) - v * simd::set1_f32(q_step)) * w;
}
struct LazyBlock {
    static constexpr int kLanes = kN;
    std::int32_t x0 = 0, y = 0;
    std::uint32_t mask = 0;
    bool front_facing = true;
    simd::F32 w;                                      // 1 / q (the clip w over w_min)
    const float* vrow = nullptr;                      // the row terms t + dy fl(j)
    const float (*vx)[pr::kTileSize] = nullptr;       // the column products, block at ox
    std::int32_t ox = 0;
    std::uint32_t facts = 0;                          // Shader::row_facts of the chunk (kRowFacts)
    const TilePlane* vp = nullptr;                    // the varyings' planes (derivatives)
    float qdx = 0.0f, qdy = 0.0f;                     // the 1/w plane's steps (derivatives)
    PIXLIT_RASTER_INLINE simd::F32 v(std::int32_t k) const {
        return varying_value(vrow[k], vx[k] + ox, w);
    }
    PIXLIT_RASTER_INLINE simd::F32 dvdx(std::int32_t k) const {
        return varying_derivative(vp[k].dx, v(k), qdx, w);
    }
    PIXLIT_RASTER_INLINE simd::F32 dvdy(std::int32_t k) const {
        return varying_derivative(vp[k].dy, v(k), qdy, w);
    }
};
// Optional, with kLazyVaryings: static constexpr bool kRowFacts = true; and
//     std::uint32_t row_facts(const RowBox& box) const;
// pass 2 calls it before a chunk of rows of a triangle (only with varyings) and hands the
// result to each of the chunk's blocks in LazyBlock::facts: what a shader can prove for
// every pixel of the box from the planes alone (such as a bound on the uv derivatives).
// The box holds every lane of the chunk's blocks, covered or not; the planes are those
// LazyBlock::v evaluates. With kHotFacts (below) a triangle of several chunks is first
// proved on all its rows in the tile (prove_triangle_facts: a fact of every pixel of that
// box is one of every chunk's); its chunks are proved one by one only where that box did
// not give all of kHotFacts.
template <class Shader, class = void>
struct RowFacts {
    static constexpr bool value = false;
};
template <class Shader>
struct RowFacts<Shader, decltype(void(Shader::kRowFacts))> {
    static constexpr bool value = Shader::kRowFacts && LazyVaryings<Shader>::value;
};
// Optional, with kRowFacts: static constexpr std::uint32_t kHotFacts = ...; a chunk whose
// row_facts are exactly kHotFacts runs its own copy of the row loop, in which
// LazyBlock::facts is that constant, so the shader's tests of the facts fold (no test and
// branch per block); every other chunk runs the loop with the facts as a value. The price is
// a second copy of the row loop and of the shader inlined into it: compiled only where
// PIXLIT_RASTER_SPECIALIZE is on (speed over code size; off on bare metal: one row loop).
template <class Shader, class = void>
struct HotFacts {
    static constexpr std::uint32_t value = 0;
};
template <class Shader>
struct HotFacts<Shader, decltype(void(Shader::kHotFacts))> {
    static constexpr std::uint32_t value = RowFacts<Shader>::value ? Shader::kHotFacts : 0u;
};
struct RowBox {
    const TilePlane* vp = nullptr;   // the varyings' planes (tile-relative, before the 1/q)
    TilePlane qp{0.0f, 0.0f, 0.0f};  // the 1/w plane
    std::int32_t j0 = 0, j1 = 0;     // tile rows j0..j1 (inclusive): fl(j) is the row term's j
    std::int32_t o1 = 0;             // tile columns 0..o1 (inclusive)
};
// The box of rows r.py .. py_end - 1 of r's triangle, every column of the tile.
PIXLIT_RASTER_INLINE RowBox rows_box(const ShadeRows& r, std::int32_t py_end) {
    RowBox box;
    box.vp = r.vp;
    box.qp = *r.qp;
    box.j0 = r.py - r.tile_y;
    box.j1 = py_end - 1 - r.tile_y;
    box.o1 = pr::kTileSize - 1;
    return box;
}
template <class Shader, class = void>
struct ReadsDepthW {
    static constexpr bool value = true;
};
template <class Shader>
struct ReadsDepthW<Shader, decltype(void(Shader::kReadsDepthW))> {
    static constexpr bool value = Shader::kReadsDepthW;
};

// Pass 2 for the rows of one chunk: varyings, shader, colour for every block with a passing
// lane. fb.front_facing is set by the caller. Returns the lanes shaded.
template <class Shader>
PIXLIT_RASTER_INLINE std::uint64_t shade_rows_body(const Shader& shader_ref, ShadeRows& r, const RowMasks& rm,
                                                pr::FragmentBlock<kN>& fb_shared, pr::ColorBlock<kN>& cb_shared) {
    constexpr bool kLocal = local_blocks<Shader>();
    constexpr bool kLazy = LazyVaryings<Shader>::value;
    // Lazy-varying shaders (the per-pixel kernels: a pointer to their uniforms) work on a
    // local copy, which the colour stores cannot alias: its members stay in registers
    // instead of being reloaded through shader_ref on every block.
    constexpr bool kCopy = kLazy && std::is_trivially_copyable<Shader>::value && sizeof(Shader) <= 16;
    std::conditional_t<kCopy, const Shader, const Shader&> shader = shader_ref;
    const std::int32_t bx_begin = r.bx_begin, nb = r.nb, full_b0 = r.full_b0, full_b1 = r.full_b1;
    const std::int32_t py0 = r.py, rows = r.rows, tile_y = r.tile_y;
    std::uint8_t* crow = r.crow;
    const std::ptrdiff_t color_stride = r.color_stride;
    const std::int32_t vx_begin = r.vx_begin;
    const ::pixlit::PixelFormat format = r.format;
    // Blocks b with (unsigned)(b - full_b0) < full_n take the colour store's whole-vector
    // path: inside the job rect and a whole-vector format, tested here once, not per block.
    const std::uint32_t full_n =
        whole_vector_format(format) && full_b1 > full_b0 ? static_cast<std::uint32_t>(full_b1 - full_b0) : 0u;
    constexpr bool kUA = UniformAlpha<Shader>::value;
    std::uint32_t alpha_w = 0;
    if constexpr (kUA) alpha_w = alpha_word(shader.uniform_alpha());
    constexpr std::int32_t kNV = VaryingCount<Shader>::value;
    constexpr bool kZW = ReadsDepthW<Shader>::value;
    const std::int32_t nvary = kNV >= 0 ? kNV : r.nvary, fixed_count = r.fixed_count;
    std::uint64_t shaded = 0;
    // The row terms t + dy fl(j) of every varying: with vector lanes, formed a whole vector
    // of varyings at a time from copies of the planes' t and dy (once per chunk; a chunk
    // holds up to 16 rows), the same float operations lane by lane as the per-varying loop
    // (11 varyings: 3 lane operations a row instead of 33 scalar ones). Lazy-varying shaders
    // only (the raster's own shaders' small triangles have few rows a chunk: vary16 +0.02 %
    // with it); bare metal (one row a chunk) and scalar lanes keep the loop.
    constexpr bool kRowVectors = kLazy && kN > 1 && kChunkFloats > pr::kTileSize;
    constexpr std::int32_t kRowFloats = (pr::kMaxVaryings + kN - 1) / kN * kN;
    alignas(32) float vrow[kRowFloats];
    alignas(32) float vrow_t[kRowVectors ? kRowFloats : 1];
    alignas(32) float vrow_dy[kRowVectors ? kRowFloats : 1];
    if constexpr (kRowVectors) {
        if (nvary > 0) {
            const std::int32_t nv = (nvary + kN - 1) / kN * kN;
            for (std::int32_t k = 0; k < nv; ++k) {
                vrow_t[k] = k < nvary ? r.vp[k].t : 0.0f;
                vrow_dy[k] = k < nvary ? r.vp[k].dy : 0.0f;
            }
        }
    }
    float qrow = 0.0f;
    std::uint32_t facts = 0;
    constexpr std::uint32_t kHot = HotFacts<Shader>::value;
    if constexpr (RowFacts<Shader>::value) {
        if (nvary > 0 && rows > 0) {
            if constexpr (kHot != 0) facts = r.facts == kHot ? kHot : shader.row_facts(rows_box(r, py0 + rows));
            else facts = shader.row_facts(rows_box(r, py0 + rows));
        }
    }
    (void)facts;
    // Hot: this chunk's facts are kHot (a compile-time constant in lb.facts).
    const auto row_loop = [&](auto hot) PIXLIT_RASTER_LAMBDA_INLINE {
        (void)hot;
        for (std::int32_t row = 0; row < rows; ++row) {
            const std::int32_t py = py0 + row;
            fb_shared.y = py;
            if (nvary > 0) {
                const float fj = static_cast<float>(py - tile_y);
                qrow = r.qp->t + r.qp->dy * fj;
                if constexpr (kRowVectors) {
                    const simd::F32 vj = simd::set1_f32(fj);
                    for (std::int32_t k = 0; k < nvary; k += kN)
                        simd::store(vrow + k, simd::load_f32(vrow_t + k) + simd::load_f32(vrow_dy + k) * vj);
#if defined(__GNUC__)
                    // Opaque to GCC: it forwarded the stored vectors to the blocks' broadcasts as
                    // two shuffles each instead of one broadcast load (+8 instructions a block).
                    __asm__("" : "+m"(vrow));
#endif
                } else {
                    for (std::int32_t k = 0; k < nvary; ++k) vrow[k] = r.vp[k].t + r.vp[k].dy * fj;
                }
            }
            for (std::int32_t b = 0; b < nb; ++b) {
                const std::int32_t m = row * nb + b;
                const std::uint32_t mask = rm.pass[m];
                if (mask == 0) continue;
                const std::int32_t bx = bx_begin + b * kN;
                // local_blocks(): this block's own FragmentBlock and ColorBlock (see VaryingCount).
                alignas(32) pr::FragmentBlock<kN> lfb;
                alignas(32) pr::ColorBlock<kN> lcb;
                pr::FragmentBlock<kN>& fb = kLocal ? lfb : fb_shared;
                pr::ColorBlock<kN>& cb = kLocal ? lcb : cb_shared;
                (void)lfb;
                (void)lcb;
                if constexpr (kLocal) {
                    fb.y = py;
                    fb.front_facing = fb_shared.front_facing;
                    fb.varying_count = fb_shared.varying_count;
                    fb.fixed_count = 0;
                }
                fb.x0 = bx;
                fb.mask = mask;
                if constexpr (kZW) simd::store(fb.z, simd::load_f32(rm.z + m * kN));
                if constexpr (kLazy) {
                    LazyBlock lb;
                    lb.x0 = bx;
                    lb.y = py;
                    lb.mask = mask;
                    lb.front_facing = fb_shared.front_facing;
                    lb.w = simd::set1_f32(1.0f);
                    lb.vrow = vrow;
                    lb.vx = r.vx;
                    lb.ox = b * kN;
                    lb.facts = decltype(hot)::value ? kHot : facts;
                    if constexpr (Shader::kWantsDerivatives) {
                        lb.vp = r.vp;
                        lb.qdx = r.qp->dx;
                        lb.qdy = r.qp->dy;
                    }
                    if (nvary > 0) {
                        // As the general path below; a fully covered block needs no select.
                        const simd::F32 q = simd::set1_f32(qrow) + simd::load_f32(r.qx + lb.ox);
                        const std::uint32_t cover = rm.cover[m];
                        const simd::F32 qs = cover == (1u << kN) - 1u
                                                 ? q
                                                 : simd::select(simd::mask_from_bits(cover), q, simd::set1_f32(1.0f));
                        lb.w = simd::set1_f32(1.0f) / qs;
                    }
                    shader.shade(lb, cb);
                    write_color_row<Shader, kLocal, true, kUA>(format, crow, vx_begin + b * kN, mask,
                                                              static_cast<std::uint32_t>(b - full_b0) < full_n, cb, alpha_w);
                    shaded += count_bits(mask);
                    continue;
                }
                if (nvary > 0) {
                    const std::int32_t ox = b * kN;
                    const simd::F32 q = simd::set1_f32(qrow) + simd::load_f32(r.qx + ox);
                    // Uncovered lanes may hold any q (even 0 or negative): force 1 there so that
                    // every lane stays finite.
                    const simd::F32 qs = simd::select(simd::mask_from_bits(rm.cover[m]), q, simd::set1_f32(1.0f));
                    const simd::F32 w = simd::set1_f32(1.0f) / qs;
                    // The 1/w planes are scaled by 1/w_min (so their values stay <= 1 for any
                    // clip w); the true clip w is w * w_min.
                    if constexpr (kZW) simd::store(fb.w, w * simd::set1_f32(r.w_min));
                    const auto varying = [&](std::int32_t k) PIXLIT_RASTER_LAMBDA_INLINE {
                        const simd::F32 v = varying_value(vrow[k], r.vx[k] + ox, w);
                        simd::store(fb.v[k], v);
                        if constexpr (Shader::kWantsDerivatives) {
                            if (k >= derivative_varyings<Shader>()) return;
                            const simd::F32 ddx = varying_derivative(r.vp[k].dx, v, r.qp->dx, w);
                            const simd::F32 ddy = varying_derivative(r.vp[k].dy, v, r.qp->dy, w);
                            simd::store(fb.dvdx[k], ddx);
                            simd::store(fb.dvdy[k], ddy);
                        }
                    };
                    // Unrolled only for a compile-time count: GCC also unrolls a run-time count
                    // by 16 under the pragma, which made the raster's own shaders' pass 2 twice
                    // as large on bare metal (shade_rows<VaryingColorShader> 4,384 -> 8,646
                    // bytes at -Os on Cortex-M4F).
                    if constexpr (kNV >= 0) {
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC unroll 16
#endif
                        for (std::int32_t k = 0; k < kNV; ++k) varying(k);
                    } else {
                        for (std::int32_t k = 0; k < nvary; ++k) varying(k);
                    }
                }
                (void)fixed_count;
                if constexpr (!kLocal) {
                    if (fixed_count > 0) interpolate_fixed(*r.tri, r.fixed, fixed_count, bx, py, mask, fb);
                }

                shader.shade(fb, cb);
                write_color_row<Shader, kLocal, true, kUA>(format, crow, vx_begin + b * kN, mask,
                                                              static_cast<std::uint32_t>(b - full_b0) < full_n, cb, alpha_w);
                shaded += count_bits(mask);
            }
            crow += color_stride;
        }
    };
    // (if constexpr: without the hot copy its instantiation is not compiled at all.)
    if constexpr (kHot != 0 && PIXLIT_RASTER_SPECIALIZE) {
        if (facts == kHot) row_loop(std::true_type{});
        else row_loop(std::false_type{});
    } else {
        row_loop(std::false_type{});
    }
    r.crow = crow;
    r.py = py0 + rows;
    return shaded;
}

// kHotFacts shaders: ShadeRows::facts for a triangle of more than one chunk (of chunk_rows
// rows), once per triangle and tile: row_facts of the box of all its rows in the tile
// (py .. py1 - 1), which holds every chunk's box. shade_rows_body proves a chunk on its own
// only where this did not give all of kHotFacts. Called after the triangle's ShadeRows
// fields are set.
template <class Shader>
PIXLIT_RASTER_INLINE void prove_triangle_facts(const Shader& shader, ShadeRows& r, std::int32_t py1,
                                               std::int32_t chunk_rows) {
    (void)shader;
    (void)r;
    (void)py1;
    (void)chunk_rows;
    if constexpr (HotFacts<Shader>::value != 0) {   // (HotFacts implies RowFacts)
        constexpr std::int32_t kNV = VaryingCount<Shader>::value;
        const std::int32_t nvary = kNV >= 0 ? kNV : r.nvary;
        r.facts = nvary > 0 && py1 - r.py > chunk_rows ? shader.row_facts(rows_box(r, py1)) : 0u;
    }
}

// Lazy-varying shaders (the per-pixel kernels) get pass 2 inlined into rasterize_tile
// whatever GCC's inlining budget says (one call site: no code growth). GCC had left it out
// of line for the AVX2 trilinear texel-matrix float_exact kernel: 767.3 instructions a
// 16-lane block in pass 2 (752.8 of them in shade_rows) against 740.4 inlined. Other
// shaders: GCC decides, as before.
template <class Shader, std::enable_if_t<LazyVaryings<Shader>::value, int> = 0>
PIXLIT_RASTER_INLINE std::uint64_t shade_rows(const Shader& shader, ShadeRows& r, const RowMasks& rm,
                                              pr::FragmentBlock<kN>& fb, pr::ColorBlock<kN>& cb) {
    return shade_rows_body(shader, r, rm, fb, cb);
}
template <class Shader, std::enable_if_t<!LazyVaryings<Shader>::value, int> = 0>
inline std::uint64_t shade_rows(const Shader& shader, ShadeRows& r, const RowMasks& rm, pr::FragmentBlock<kN>& fb,
                                pr::ColorBlock<kN>& cb) {
    return shade_rows_body(shader, r, rm, fb, cb);
}

#if defined(__GNUC__)
// rasterize_tile's whole-tile prefetch, out of line: its loops get registers of their own
// (inline, their allocation moved with every change of rasterize_tile's loop: 24 to 32
// instructions a row). GCC's noipa: with noinline alone GCC found the function free of side
// effects and dropped the call (prefetches are hints).
#ifndef PIXLIT_RASTER_OUT_OF_LINE
#if defined(__clang__)
#define PIXLIT_RASTER_OUT_OF_LINE __attribute__((noinline))
#else
#define PIXLIT_RASTER_OUT_OF_LINE __attribute__((noipa))
#endif
#endif
PIXLIT_RASTER_INLINE void prefetch_job_rows(const pr::TileJob& job, std::ptrdiff_t cbpp, std::ptrdiff_t dbpp) {
    const std::ptrdiff_t cbytes = static_cast<std::ptrdiff_t>(job.x1 - job.x0) * cbpp;
    const std::ptrdiff_t dbytes = static_cast<std::ptrdiff_t>(job.x1 - job.x0) * dbpp;
    const std::uint8_t* crow = job.color.row(job.y0 - job.color.origin_y) +
                               static_cast<std::ptrdiff_t>(job.x0 - job.color.origin_x) * cbpp;
    const std::uint8_t* drow = job.has_depth ? job.depth.row(job.y0 - job.depth.origin_y) +
                                                   static_cast<std::ptrdiff_t>(job.x0 - job.depth.origin_x) * dbpp
                                             : nullptr;
    // (Five fixed offsets per row instead of the inner loops: 57 fewer instructions per
    // small triangle, but 6 % slower while other jobs loaded the memory system; reverted.)
    // (One loop over the colour and depth lines of same-width rows: 5.8 fewer instructions
    // a small triangle, the same lines, but 5.7-6.1 % slower on the benchmark's mesh, where
    // consecutive triangles share tiles, and no faster on its scattered triangles; reverted.)
    for (std::int32_t y = job.y0; y < job.y1; ++y) {
        for (std::ptrdiff_t o = 0; o < cbytes; o += 64) __builtin_prefetch(crow + o, 1);
        __builtin_prefetch(crow + cbytes - 1, 1);
        crow += job.color.stride_bytes;
        if (drow != nullptr) {
            for (std::ptrdiff_t o = 0; o < dbytes; o += 64) __builtin_prefetch(drow + o, 1);
            __builtin_prefetch(drow + dbytes - 1, 1);
            drow += job.depth.stride_bytes;
        }
    }
}
PIXLIT_RASTER_OUT_OF_LINE inline void prefetch_job(const pr::TileJob& job, std::ptrdiff_t cbpp, std::ptrdiff_t dbpp) {
    prefetch_job_rows(job, cbpp, dbpp);
}
#endif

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
        fb.z[i] = 0.0f;
        fb.w[i] = 1.0f;
        cb.r[i] = cb.g[i] = cb.b[i] = 0.0f;
        cb.a[i] = 1.0f;
        cb.rgba8[i] = 0xFF000000u;
    }

    std::uint64_t shaded = 0, depth_failed = 0;
    const simd::I32 lane_i = simd::iota_i32(0);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    constexpr bool kCanPaint = false;   // the paint passes store lanes as they sit in memory
#else
    // The paint passes are extra depth-pass instantiations: only where the build asks for
    // speed over size (PIXLIT_RASTER_SPECIALIZE). Same bytes either way (paint_test).
    constexpr bool kCanPaint = PIXLIT_RASTER_SPECIALIZE && UniformColor<Shader>::value;
#endif
    bool paint = false;
    std::uint32_t paint_color = 0;
    if constexpr (kCanPaint) {
        if (job.color.format == ::pixlit::PixelFormat::rgba8888 || job.color.format == ::pixlit::PixelFormat::bgra8888) {
            paint = true;
            paint_color = shader.uniform_rgba8();
            if (job.color.format == ::pixlit::PixelFormat::bgra8888)
                paint_color = (paint_color & 0xFF00FF00u) | ((paint_color & 0xFFu) << 16) | ((paint_color >> 16) & 0xFFu);
        }
    }
    // A painting kernel reads no varying.
    const std::int32_t nvary = paint ? 0 : job.varying_count;
    if constexpr (VaryingCount<Shader>::value >= 0) {
        if (!paint && nvary != VaryingCount<Shader>::value) return;   // see VaryingCount
    }
    if constexpr (FixedCount<Shader>::value >= 0) {
        if (!paint && job.fixed_count != FixedCount<Shader>::value) return;
    }
    DepthRowsFns depth_fns;
    constexpr bool kStoreZ = ReadsDepthW<Shader>::value;
    if constexpr (kCanPaint) depth_fns = paint ? depth_rows_for<true>(job) : depth_rows_for<false, kStoreZ>(job);
    else depth_fns = depth_rows_for<false, kStoreZ>(job);
    const SmallRowsFn small_pass = depth_fns.small;
    const SmallRunFn small_run = depth_fns.small_run;
    (void)small_run;
    const std::ptrdiff_t cbpp = ::pixlit::bytes_per_pixel(job.color.format);
    const std::ptrdiff_t dbpp = job.has_depth ? ::pixlit::bytes_per_depth(job.depth.format) : 0;

    // Per triangle: plane products for the blocks of its box (z, then 1/w, then v/w).
    alignas(32) float zx[pr::kTileSize];
    alignas(32) float qx[pr::kTileSize];
    alignas(32) float vx[pr::kMaxVaryings][pr::kTileSize];
    RowMasks rm;
    RowBlocks rb;
    rb.tile_y = job.tile_y;
    rb.zmin = job.depth_min;
    rb.zmax = job.depth_max;
    rb.depth_write = job.depth_write;
    rb.depth_func = job.depth_func;
    rb.zx = zx;
    rb.color_stride = job.color.stride_bytes;
    rb.depth_stride = job.has_depth ? job.depth.stride_bytes : 0;
    rb.paint = paint_color;
    rb.painted = 0;
    SmallJob sj;
    sj.job = &job;
    sj.out = &rm;
    sj.cbpp = cbpp;
    sj.dbpp = dbpp;
    sj.paint = paint_color;
    ShadeRows sr;
    sr.tile_y = job.tile_y;
    sr.color_stride = job.color.stride_bytes;
    sr.format = job.color.format;
    sr.nvary = nvary;
    sr.qx = qx;
    sr.vx = vx;
    sr.fixed_count = job.fixed_count;

#if defined(__GNUC__)
    // Many (small) triangles in a tile touch its colour and depth lines in random order, each
    // first touch a miss that the row prefetch of small boxes cannot hide: fetch the whole
    // job rectangle up front (32 KiB at most for 32-bit colour and depth; a few hundred
    // instructions against thousands per tile).
    // (Out of line where the kernel can paint, i.e. runs small_paint_run; inline in the others,
    // whose pass-2 registers GCC allocated worse with the call: +0.45 % vary16 instructions.)
    if (job.triangle_count >= kPrefetchTileTriangles) {
        if constexpr (kCanPaint) prefetch_job(job, cbpp, dbpp);
        else prefetch_job_rows(job, cbpp, dbpp);
    }
#endif
    // Planes (and fixed data) are read per triangle only with varyings.
    const bool prefetch_whole_records = nvary > 0 || job.fixed_count > 0;
    for (std::int32_t ti = 0; ti < job.triangle_count; ++ti) {
        // Paint passes: the small boxes from ti on in one loop; it stops at the first triangle
        // that is not one, which the code below takes.
        // (Compiled only for shaders that can paint: the call in the loop made GCC allocate the
        // registers of the other shaders' pass 2 worse, +1.6 % vary16 instructions.)
        if constexpr (kCanPaint) {
            if (small_run != nullptr && job_record(job, ti)->small) {
                ti = small_run(sj, ti);
                if (ti >= job.triangle_count) break;
            }
        }
        const pr::TriangleRecord* tri = job_record(job, ti);
#if defined(__GNUC__)
        // Records are visited in bin order, scattered over the arena: fetch ahead.
        if (ti + kPrefetchRecords < job.triangle_count) {
            const std::uint8_t* next = job.records + static_cast<std::size_t>(job.triangles[ti + kPrefetchRecords]) *
                                                         static_cast<std::size_t>(job.record_stride);
            __builtin_prefetch(next);   // the small-box path reads this line only
            if (prefetch_whole_records) {
                __builtin_prefetch(next + 64);
                __builtin_prefetch(next + 128);
            }
        }
#endif
        const std::int32_t rx0 = tri->min_x > job.x0 ? tri->min_x : job.x0;
        const std::int32_t ry0 = tri->min_y > job.y0 ? tri->min_y : job.y0;
        const std::int32_t rx1 = tri->max_x + 1 < job.x1 ? tri->max_x + 1 : job.x1;
        const std::int32_t ry1 = tri->max_y + 1 < job.y1 ? tri->max_y + 1 : job.y1;
        if (rx0 >= rx1 || ry0 >= ry1) continue;

        // Blocks are aligned to kN inside the tile, so every lane is inside the tile. (Both
        // quotients are of non-negative values: unsigned, so that they compile to shifts.)
        const auto div_lanes = [](std::int32_t v) {
            return static_cast<std::int32_t>(static_cast<std::uint32_t>(v) / static_cast<std::uint32_t>(kN));
        };
        const std::int32_t bx_begin = job.tile_x + div_lanes(rx0 - job.tile_x) * kN;
        const std::int32_t nb = div_lanes(rx1 - bx_begin + kN - 1);
        const std::int32_t o_begin = bx_begin - job.tile_x, o_end = o_begin + nb * kN;
        const std::int32_t vy0 = ry0 - job.color.origin_y;   // view row of the first row
        const pr::PlaneSetup* planes = pr::record_planes(tri);
        const bool small = small_pass != nullptr && tri->small && nb <= kSmallBlocks && bx_begin >= job.x0 &&
                           bx_begin + nb * kN <= job.x1 && (ry1 - ry0) * nb <= kChunkFloats / kN;
        if (small) {
            depth_failed += small_pass(sj, *tri, bx_begin, nb, ry0, ry1 - ry0);
            if (paint) continue;
        } else {
            // Trivial reject / accept per edge over the rectangle [rx0, rx1) x [ry0, ry1).
            int live = 0;
            std::int64_t ec[3];
            bool rejected = false;
            for (int k = 0; k < 3; ++k) {
                const pr::EdgeSetup e = tri->edge(k);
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
                rb.ea[live] = e.a;
                rb.eb[live] = e.b;
                ec[live] = e.c;
                ++live;
            }
            if (rejected) continue;
            rb.py = ry0;
            rb.nb = nb;
            rb.live = live;
            rb.bx_begin = bx_begin;
            rb.rx0 = rx0;
            rb.rx1 = rx1;
            // Blocks wholly inside [rx0, rx1) need no range compare; blocks wholly inside the
            // job's rectangle (inside the view and viewport, written by no other thread) may be
            // loaded and stored as whole vectors.
            rb.inner_b0 = (rx0 - bx_begin + kN - 1) / kN;
            rb.inner_b1 = (rx1 - bx_begin) / kN;
            rb.full_b0 = job.x0 > bx_begin ? (job.x0 - bx_begin + kN - 1) / kN : 0;
            rb.full_b1 = job.x1 > bx_begin ? (job.x1 - bx_begin) / kN : 0;
            for (int k = 0; k < live; ++k)
                rb.erow[k] = simd::set1_i32(wrap_i32(ec[k] + static_cast<std::int64_t>(rb.ea[k]) * bx_begin +
                                                     static_cast<std::int64_t>(rb.eb[k]) * ry0)) +
                             simd::mullo(simd::set1_i32(rb.ea[k]), lane_i);
            const TilePlane zp = tile_plane(tri->z, *tri, job.tile_x, job.tile_y);
            rb.zt = zp.t;
            rb.zdy = zp.dy;
            plane_products(zp.dx, o_begin, o_end, zx);
            // Row prefetch pays for tall boxes (a tile's first touch); a small triangle's rows
            // are mostly cached already (its tile was touched by earlier triangles).
            rb.pf_end = ry1 - ry0 > kPrefetchMinRows ? ry1 : ry0;
            rb.color_pf = job.color.row(vy0) + static_cast<std::ptrdiff_t>(rx0 - job.color.origin_x) * cbpp;
            rb.color_bytes = static_cast<std::ptrdiff_t>(rx1 - rx0) * cbpp;
            rb.color = job.color.row(vy0) + static_cast<std::ptrdiff_t>(bx_begin - job.color.origin_x) * cbpp;
            rb.depth = nullptr;
            rb.depth_pf = nullptr;
            rb.depth_bytes = 0;
            if (job.has_depth) {
                std::uint8_t* drow = job.depth.row(vy0);
                rb.depth = drow + static_cast<std::ptrdiff_t>(bx_begin - job.depth.origin_x) * dbpp;
                rb.depth_pf = drow + static_cast<std::ptrdiff_t>(rx0 - job.depth.origin_x) * dbpp;
                rb.depth_bytes = static_cast<std::ptrdiff_t>(rx1 - rx0) * dbpp;
            }
        }

        TilePlane qp{0.0f, 0.0f, 0.0f};
        TilePlane vp[pr::kMaxVaryings];
        if (nvary > 0) {
            qp = tile_plane(planes[0], *tri, job.tile_x, job.tile_y);
            plane_products(qp.dx, o_begin, o_end, qx);
            for (std::int32_t k = 0; k < nvary; ++k) {
                vp[k] = tile_plane(planes[1 + k], *tri, job.tile_x, job.tile_y);
                plane_products(vp[k].dx, o_begin, o_end, vx[k]);
            }
        }
        fb.front_facing = tri->front_facing;

        // Painting keeps nothing per chunk: all rows in one call. A small box is one chunk
        // whose pass 1 ran above. (One call site of shade_rows, so that it stays inlined.)
        const std::int32_t chunk_rows = paint || small ? ry1 - ry0 : kChunkFloats / (nb * kN);
        if (!paint) {
            sr.bx_begin = bx_begin;
            sr.nb = nb;
            sr.full_b0 = small ? 0 : rb.full_b0;
            sr.full_b1 = small ? nb : rb.full_b1;
            sr.py = ry0;
            sr.crow = job.color.row(vy0);
            sr.vx_begin = bx_begin - job.color.origin_x;
            sr.qp = &qp;
            sr.vp = vp;
            sr.w_min = tri->w_min;
            sr.tri = tri;
            sr.fixed = reinterpret_cast<const std::int32_t*>(planes + 1 + nvary);
            prove_triangle_facts(shader, sr, ry1, chunk_rows);
        }
        const DepthRowsFn depth_pass = depth_fns.fn[rb.live > 0 ? 1 : 0];
        for (std::int32_t py = ry0; py < ry1; py += chunk_rows) {
            const std::int32_t rows = ry1 - py < chunk_rows ? ry1 - py : chunk_rows;
            rb.rows = rows;
            sr.rows = rows;
            if (!small) depth_failed += depth_pass(rb, rm);
            if (!paint) shaded += shade_rows(shader, sr, rm, fb, cb);
        }
    }
    shaded += rb.painted + sj.painted;
    if constexpr (kCanPaint) depth_failed += sj.failed;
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
