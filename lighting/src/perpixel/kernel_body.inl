// The per-pixel lighting kernel, written once against the platform lane API and compiled
// per ISA (kernel_<isa>.cpp) and per compiled variant (variant_sets.inl). Include inside an
// ISA namespace that defines `simd`, after pixlit/raster/traverse.inl. No #include here.
//
// The kernel is a pure function of the fragment block (interpolated varyings, coverage
// mask) and the const KernelUniforms: no globals, no I/O, no allocation.
//
// Determinism: every float operation is an IEEE lane operation in a fixed order (no FMA,
// -ffp-contract=off), texture and cube-map addressing convert with exact float->int lane
// conversions, and the register-combiner rungs are integer-only after the conversion of
// the interpolated varyings: the same input gives the same bytes on every ISA. The
// reference path runs per lane in double.

namespace pp_kernel {

namespace pl = ::pixlit::lighting;
namespace pr = ::pixlit::raster;
using F = simd::F32;
using I = simd::I32;
using M = simd::M32;
inline constexpr int kN = simd::kLanes;
using Block = pr::FragmentBlock<kN>;
using Out = pr::ColorBlock<kN>;

// Paired lanes (kernel_<isa>.cpp, platform simd_pair.h): simd's vectors are then {lo, hi}
// halves of simd1's (one block of the ISA). The few helpers written with ISA intrinsics take
// simd1's types; per_block applies them to each half (or to the whole vector when unpaired).
inline constexpr bool kPaired = simd::kLanes != simd1::kLanes;
static_assert(simd::kLanes == simd1::kLanes || simd::kLanes == 2 * simd1::kLanes, "simd is simd1 or its pair");
template <class V, class Fn>
PIXLIT_SIMD_INLINE V per_block(V a, Fn f) {
    if constexpr (kPaired) return {f(a.lo), f(a.hi)};
    else return f(a);
}
template <class V, class Fn>
PIXLIT_SIMD_INLINE V per_block(V a, V b, Fn f) {
    if constexpr (kPaired) return {f(a.lo, b.lo), f(a.hi, b.hi)};
    else return f(a, b);
}

struct V3 {
    F x, y, z;
};

inline F splat(float f) { return simd::set1_f32(f); }
inline I splat_i(std::int32_t v) { return simd::set1_i32(v); }
inline F dot(const V3& a, const V3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
inline V3 add(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 scale(const V3& a, F s) { return {a.x * s, a.y * s, a.z * s}; }
inline F clamp01(F x) { return simd::min(simd::max(x, splat(0.0f)), splat(1.0f)); }
// select(m, x, 0) as the bits of x and the mask: the same floats, since masks are canonical
// (every lane all-ones or all-zeros). GCC turns the blend with zero into a sign test of the
// mask (vpcmpgtd) and an and: one lane operation less per vector.
inline F zero_unless(M m, F x) { return simd::as_f32(simd::as_i32(x) & simd::as_i32(m)); }
inline V3 load_v3(const Block& in, std::int32_t slot) {
    const std::size_t s = static_cast<std::size_t>(slot);
    return {simd::load_f32(in.v[s]), simd::load_f32(in.v[s + 1]), simd::load_f32(in.v[s + 2])};
}
inline F load_v(const Block& in, std::int32_t slot) {
    return simd::load_f32(in.v[static_cast<std::size_t>(slot)]);
}
// The raster's LazyBlock (traverse.inl): each varying formed where it is read.
using Lazy = raster_traverse::LazyBlock;
PIXLIT_SIMD_INLINE V3 load_v3(const Lazy& in, std::int32_t slot) { return {in.v(slot), in.v(slot + 1), in.v(slot + 2)}; }
PIXLIT_SIMD_INLINE F load_v(const Lazy& in, std::int32_t slot) { return in.v(slot); }
// Screen-space derivatives of a varying (trilinear kernels, slots below kDerivativeVaryings).
inline F load_dvdx(const Block& in, std::int32_t slot) { return simd::load_f32(in.dvdx[static_cast<std::size_t>(slot)]); }
inline F load_dvdy(const Block& in, std::int32_t slot) { return simd::load_f32(in.dvdy[static_cast<std::size_t>(slot)]); }
PIXLIT_SIMD_INLINE F load_dvdx(const Lazy& in, std::int32_t slot) { return in.dvdx(slot); }
PIXLIT_SIMD_INLINE F load_dvdy(const Lazy& in, std::int32_t slot) { return in.dvdy(slot); }

// ---- renormalisation rungs (float) -------------------------------------------------------

// Smallest squared length renormalised: below it a vector is treated as 1e-30 long (its
// direction is then meaningless, but no Inf or NaN reaches the colour).
inline constexpr float kMinLength2 = 1e-30f;

// float_fast: the lane twin of rsqrt.h's rsqrt_fast<1> (same operations, same order, so the
// same bits): max relative error 1.752e-3 over normal floats.
inline F rsqrt_fast1(F x) {
    const I i = splat_i(static_cast<std::int32_t>(pl::kRsqrtMagic)) - simd::srl<1>(simd::as_i32(x));
    const F y = simd::as_f32(i);
    const F half_x = splat(0.5f) * x;
    return y * (splat(1.5f) - half_x * y * y);
}

template <pl::Rung R>
inline V3 normalize_float(const V3& v) {
    const F len2 = simd::max(dot(v, v), splat(kMinLength2));
    if constexpr (R == pl::Rung::float_fast) return scale(v, rsqrt_fast1(len2));
    else return scale(v, splat(1.0f) / simd::sqrt(len2));
}

// 1 / |v| of normalize_float (the factor it scales by).
template <pl::Rung R>
inline F inv_length(const V3& v) {
    const F len2 = simd::max(dot(v, v), splat(kMinLength2));
    if constexpr (R == pl::Rung::float_fast) return rsqrt_fast1(len2);
    else return splat(1.0f) / simd::sqrt(len2);
}

#include "kernel_cube.inl"

// The shader's entry points are forced inline into the raster's row loop (shade_rows) in the
// SIMD kernels: as a call, every block's varyings go through the FragmentBlock in memory and
// the colours through the ColorBlock. The scalar kernel (bare metal) keeps the call: code size.
#ifndef PIXLIT_PP_SHADE_INLINE
#if defined(__GNUC__) && PIXLIT_PP_SIMD_TU
#define PIXLIT_PP_SHADE_INLINE __attribute__((always_inline))
#else
#define PIXLIT_PP_SHADE_INLINE
#endif
#endif

template <pl::Rung R>
inline V3 renorm(const pl::KernelUniforms& u, const V3& v) {
    if constexpr (R == pl::Rung::float_exact || R == pl::Rung::float_fast) return normalize_float<R>(v);
    else if constexpr (R == pl::Rung::cube_map) return normalize_cube(u, v);
    else return v;
}

// ---- pow in lanes --------------------------------------------------------------------------

// pow(x, e) = exp2(e * log2(x)) for x in [0, 1], e in [0, 128].
// log2: exponent + 2/ln2 atanh series in t = (m-1)/(m+1), m in [1, 2): |t| < 1/3, 5 terms,
// truncation < 2e-7 absolute. exp2: 2^floor * Taylor(7) of 2^f, f in [0, 1): relative
// truncation < 1.4e-6. Relative error of the power: < 2e-6 * (1 + e), measured by
// perpixel_kernel_test (kPowMaxRelError); 0 for x <= 2^-126 (and 1 for e == 0).
inline F log2_lanes(F x) {
    const I bits = simd::as_i32(x);
    const F expo = simd::to_f32(simd::srl<23>(bits) - splat_i(127));
    const F m = simd::as_f32((bits & splat_i(0x007FFFFF)) | splat_i(0x3F800000));
    const F t = (m - splat(1.0f)) / (m + splat(1.0f));
    const F t2 = t * t;
    F p = splat(1.0f / 9.0f);
    p = p * t2 + splat(1.0f / 7.0f);
    p = p * t2 + splat(1.0f / 5.0f);
    p = p * t2 + splat(1.0f / 3.0f);
    p = p * t2 + splat(1.0f);
    return expo + p * t * splat(2.8853900817779268f);   // 2 / ln 2
}

inline F exp2_lanes(F y) {   // y in [-126, 0]
    y = simd::max(y, splat(-126.0f));
    const F fl = simd::floor(y);
    const F f = (y - fl) * splat(0.6931471805599453f);
    F p = splat(1.0f / 5040.0f);
    p = p * f + splat(1.0f / 720.0f);
    p = p * f + splat(1.0f / 120.0f);
    p = p * f + splat(1.0f / 24.0f);
    p = p * f + splat(1.0f / 6.0f);
    p = p * f + splat(0.5f);
    p = p * f + splat(1.0f);
    p = p * f + splat(1.0f);
    const I e = simd::sll<23>(simd::trunc_i32(fl) + splat_i(127));
    return p * simd::as_f32(e);
}

inline F pow_lanes(F x, float e) {
    if (e == 0.0f) return splat(1.0f);
    const M tiny = x <= splat(1.17549435e-38f);
    const F r = exp2_lanes(splat(e) * log2_lanes(simd::max(x, splat(1.17549435e-38f))));
    return simd::select(tiny, splat(0.0f), r);
}

// x^n for an integer n in [1, 128] by repeated squaring, x in [0, 1]: n - 1 + popcount(n) - 1
// multiplies at most (24: 5, 128: 7). Each rounding is <= u = 2^-24 relative, squaring doubles
// an operand's error, so the result's relative error is <= (n - 1) u (1 + n u), i.e.
// <= 7.6e-6 for n = 128, 1.4e-6 for n = 24; results below 2^-126 may flush to 0 (absolute
// error <= 2^-126). Measured by perpixel_kernels_test against double.
// The squarings below the lowest set bit (at most 7 for n <= 128) run first, entered by one
// jump into a chain of them (their loop tested a bit and shifted per squaring: about 11
// scalar instructions a call for n = 24 on AVX2); then the bits above it. The same multiplies
// in the same order as one loop over every bit, so the same bits (n = 24: 3 squarings, then
// one squaring and one product).
PIXLIT_SIMD_INLINE F pow_int_lanes(F x, std::int32_t n) {
    if (n <= 0) return splat(1.0f);
    const auto un = static_cast<std::uint32_t>(n);
#if defined(__GNUC__)
    const int tz = __builtin_ctz(un);
#else
    int tz = 0;
    while (((un >> tz) & 1u) == 0) ++tz;
#endif
    F b = x;
    if (tz > 7) {
        for (int k = 0; k < tz; ++k) b = b * b;
    } else {
        switch (tz) {
            case 7: b = b * b; [[fallthrough]];
            case 6: b = b * b; [[fallthrough]];
            case 5: b = b * b; [[fallthrough]];
            case 4: b = b * b; [[fallthrough]];
            case 3: b = b * b; [[fallthrough]];
            case 2: b = b * b; [[fallthrough]];
            case 1: b = b * b; [[fallthrough]];
            default: break;
        }
    }
    F r = b;
    for (std::uint32_t m = un >> (tz + 1); m != 0; m >>= 1) {
        b = b * b;
        if ((m & 1u) != 0) r = r * b;
    }
    return r;
}

// e's integer value when pow_int_lanes can take it (1..128), else 0 (exp2/log2 path; e == 0
// gives 1 there).
inline std::int32_t integer_exponent(float e) {
    if (!(e >= 1.0f && e <= 128.0f)) return 0;
    const auto n = static_cast<std::int32_t>(e);
    return static_cast<float>(n) == e ? n : 0;
}

// pow for the exponents of a draw: the integer path when prepare() found one.
PIXLIT_SIMD_INLINE F pow_uniform(F x, float e, std::int32_t n) { return n > 0 ? pow_int_lanes(x, n) : pow_lanes(x, e); }

// ---- textures ------------------------------------------------------------------------------

inline const std::int32_t* texel_base(const pl::KernelTexture& t) {
    return reinterpret_cast<const std::int32_t*>(t.texels);
}
// Gathered RGBA8 texels as words with R in bits 0-7 on every host: TextureFormat::rgba8 is the
// bytes R, G, B, A, which a 32-bit load reverses on a big-endian host; there the lane API's
// byte-order-free gather_u8x4 reads them (at byte offset 4 idx).
inline I texel_gather(const std::int32_t* base, I idx) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    return simd::gather_u8x4(reinterpret_cast<const std::uint8_t*>(base), simd::sll<2>(idx));
#else
    return simd::gather_i32(base, idx);
#endif
}
// Nearest sampling's texels where all of a block's indices lie in one run of kNearRun
// consecutive texels: the run by vector loads and a permute in place of a gather (on this
// Zen 4 host a microbenchmark's 16-lane vpgatherdd took about 20 cycles and an 8-lane one
// about 8; a run is one or two loads and one permute). A screen row reads such runs where the
// texture is magnified or near 1:1 and its rows lie nearly along the screen's: quad-dir's
// texels are 2.6 pixels wide, so 16 pixels read about 7. The run starts at the smaller index
// of the block's first and last lanes (a row's indices are monotonic between the wraps); a
// block that is not within one run (a wrap, a rotated or minified texture), or whose run
// would read past texel end - 1 (the last one the caller's buffer holds), takes the gather.
// The same texels either way, hence the same bytes downstream. The bilinear taps take runs
// by the same test, a run per row of taps, on likely-magnified levels (gather_taps' kRuns).
#if defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
inline constexpr std::int32_t kNearRun = 32;   // two 16-lane loads, one two-source permute
inline I texel_gather_near(const std::int32_t* base, std::int32_t end, I idx) {
    const __m512i first = _mm512_broadcastd_epi32(_mm512_castsi512_si128(idx.v));
    const __m512i last = _mm512_permutexvar_epi32(_mm512_set1_epi32(15), idx.v);
    const __m512i start = _mm512_min_epi32(first, last);
    const __m512i rel = _mm512_sub_epi32(idx.v, start);
    const std::int32_t s = _mm_cvtsi128_si32(_mm512_castsi512_si128(start));
    if (_mm512_test_epi32_mask(rel, _mm512_set1_epi32(~(kNearRun - 1))) == 0 && s <= end - kNearRun) {
        const std::int32_t* p = base + s;
        return {_mm512_permutex2var_epi32(_mm512_loadu_si512(p), rel, _mm512_loadu_si512(p + 16))};
    }
    return simd::gather_i32(base, idx);
}
#elif defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
inline constexpr std::int32_t kNearRun = 8;   // per 8-lane block: one load, one permute
inline simd1::I32 texel_gather_near1(const std::int32_t* base, std::int32_t end, simd1::I32 idx) {
    const __m256i first = _mm256_broadcastd_epi32(_mm256_castsi256_si128(idx.v));
    const __m256i last = _mm256_permutevar8x32_epi32(idx.v, _mm256_set1_epi32(7));
    const __m256i start = _mm256_min_epi32(first, last);
    const __m256i rel = _mm256_sub_epi32(idx.v, start);
    const std::int32_t s = _mm_cvtsi128_si32(_mm256_castsi256_si128(start));
    if (_mm256_testz_si256(rel, _mm256_set1_epi32(~(kNearRun - 1))) != 0 && s <= end - kNearRun)
        return {_mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(base + s)), rel)};
    return simd1::gather_i32(base, idx);
}
#endif
inline I channel(I texel, int c) {
    I r = texel;
    if (c == 1) r = simd::srl<8>(texel);
    if (c == 2) r = simd::srl<16>(texel);
    if (c == 3) r = simd::srl<24>(texel);
    return r & splat_i(255);
}

// A texture's KernelTexDims, formed from its fields (prepare() stores those of the draw's
// textures in the uniforms; mip levels and the integer rungs form theirs where they fetch).
// width_f is the conversion that to_f32(splat_i(width)) makes per lane: the same float.
inline pl::KernelTexDims tex_dims(const pl::KernelTexture& t) {
    pl::KernelTexDims d;
    d.width_f = static_cast<float>(t.width);
    d.height_f = static_cast<float>(t.height);
    d.width = t.width;
    d.height = t.height;
    d.stride_texels = t.stride_texels;
    d.last_x = t.width - 1;
    d.last_y = t.height - 1;
    d.row_end = static_cast<std::int32_t>(static_cast<std::uint32_t>(t.height) * static_cast<std::uint32_t>(t.stride_texels));
    d.texel_end = static_cast<std::int32_t>(static_cast<std::uint32_t>(d.row_end) - static_cast<std::uint32_t>(t.stride_texels) +
                                            static_cast<std::uint32_t>(t.width));
    return d;
}
// The fetch helpers read a texture's dims as vectors through one of two views: DimsSplat
// broadcasts a KernelTexDims (mip levels, the integer rungs, the scalar kernel), DimsLanes
// (below) loads prepare()'s per-lane copies of the level-0 dims. The same integers and floats
// either way. `copy` (0 or 1) names the operand's copy where a helper reads a size twice
// (DimsLanes: one load with two uses would stay an instruction, as with lane_uniform).
struct DimsSplat {
    pl::KernelTexDims d;
    F width_f() const { return splat(d.width_f); }
    F height_f() const { return splat(d.height_f); }
    I width(int = 0) const { return splat_i(d.width); }
    I height(int = 0) const { return splat_i(d.height); }
    I stride(int = 0) const { return splat_i(d.stride_texels); }
    I last_x(int = 0) const { return splat_i(d.last_x); }
    I last_y() const { return splat_i(d.last_y); }
    I row_end() const { return splat_i(d.row_end); }
    std::int32_t texel_end() const { return d.texel_end; }
};

// Wrapped integer texel coordinates for nearest (x0) or bilinear (x0, x1, frac in [0, 1)).
inline I wrap_nearest(F u, F size_f, I last) {
    const F fu = u - simd::floor(u);
    return simd::min(simd::trunc_i32(fu * size_f), last);
}
// The wrap of i0 = trunc(floor(x)) in [-1, size - 1] to [0, size - 1] and of i1 = i0 + 1
// from size to 0.
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
// AVX2: as unsigned minima, 5 lane operations instead of the selects' 7: i0 is
// min_u(i0, i0 + size) (-1 is the largest unsigned value), i1 in [1, size] is
// min_u(i1, i1 - size) (i1 - size wraps above i1 unless it is 0); the same integers as the
// selects for 1 <= size <= 2^30.
// size and size2 hold the same integer (two copies: see DimsSplat).
inline void wrap_index1(simd1::I32& i0, simd1::I32& i1, simd1::I32 size, simd1::I32 size2) {
    i0.v = _mm256_min_epu32(i0.v, _mm256_add_epi32(i0.v, size.v));
    i1.v = _mm256_add_epi32(i0.v, _mm256_set1_epi32(1));
    i1.v = _mm256_min_epu32(i1.v, _mm256_sub_epi32(i1.v, size2.v));
}
template <class IV>
inline void wrap_index(IV& i0, IV& i1, IV size, IV size2) {
    if constexpr (kPaired) {
        wrap_index1(i0.lo, i1.lo, size.lo, size2.lo);
        wrap_index1(i0.hi, i1.hi, size.hi, size2.hi);
    } else {
        wrap_index1(i0, i1, size, size2);
    }
}
#elif defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
// AVX-512: the unsigned minima of the AVX2 form above (vpminud), the same integers.
inline void wrap_index(I& i0, I& i1, I size, I size2) {
    i0.v = _mm512_min_epu32(i0.v, _mm512_add_epi32(i0.v, size.v));
    i1.v = _mm512_add_epi32(i0.v, _mm512_set1_epi32(1));
    i1.v = _mm512_min_epu32(i1.v, _mm512_sub_epi32(i1.v, size2.v));
}
#else
inline void wrap_index(I& i0, I& i1, I size, I) {
    i0 = simd::select(i0 < splat_i(0), i0 + size, i0);
    i1 = i0 + splat_i(1);
    i1 = simd::select(i1 >= size, i1 - size, i1);
}
#endif
inline void wrap_bilinear(F u, F size_f, I size, I size2, I& i0, I& i1, F& frac) {
    const F x = (u - simd::floor(u)) * size_f - splat(0.5f);
    const F xf = simd::floor(x);
    frac = x - xf;
    i0 = simd::trunc_i32(xf);
    wrap_index(i0, i1, size, size2);
}

// The four bilinear taps (texels at rows r0/r1, columns x0/x1): four lane gathers. The AVX2
// and AVX-512 versions below read the same texels as runs (texel_gather_near's loads and
// permutes) where each row's taps lie in one, else with fewer gathers; the texel values, and
// so every byte downstream, are the same on every ISA.
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
// AVX2, per 8-lane block: where every lane's x1 is x0 + 1 (all but the wrapping column; then
// width >= 2 and both texels lie in one row), one 64-bit gather fetches a lane's (x0, x1)
// pair, halving the gathered elements (perf: the 8-wide 32-bit gathers were about half of
// bilinear_float's time). Other blocks take the four 32-bit gathers.
// x1 (the wrap of x0 + 1) is x0 + 1 unless x0 is width - 1, so the test reads x0 alone and
// x1 is formed (wrap_index1's integers) only on the blocks that fall back.
template <bool kRuns>
inline void gather_taps1(const std::int32_t* base, std::int32_t end, simd1::I32 r0, simd1::I32 r1, simd1::I32 x0,
                         simd1::I32 width, simd1::I32 last_x, simd1::I32& t00, simd1::I32& t10, simd1::I32& t01,
                         simd1::I32& t11) {
    const __m256i last = _mm256_cmpeq_epi32(x0.v, last_x.v);
    if (_mm256_movemask_epi8(last) != 0) {
        simd1::I32 x1;
        x1.v = _mm256_add_epi32(x0.v, _mm256_set1_epi32(1));
        x1.v = _mm256_min_epu32(x1.v, _mm256_sub_epi32(x1.v, width.v));
        // Little-endian only (AVX2): texel_gather is the plain 32-bit gather.
        t00 = simd1::gather_i32(base, r0 + x0);
        t10 = simd1::gather_i32(base, r0 + x1);
        t01 = simd1::gather_i32(base, r1 + x0);
        t11 = simd1::gather_i32(base, r1 + x1);
        return;
    }
    if constexpr (kRuns) {
        // Where each row's (x0, x1) pairs lie in one run of 8 texels (texel_gather_near1's
        // test, with x1 = x0 + 1 inside the run), its taps are two permutes of one load.
        // Row 1 is tested only where row 0 holds (a miss costs row 0's test alone).
        const __m256i one = _mm256_set1_epi32(1), last_lane = _mm256_set1_epi32(7), outside = _mm256_set1_epi32(~(kNearRun - 1));
        const __m256i i0 = _mm256_add_epi32(r0.v, x0.v);
        const __m256i s0 = _mm256_min_epi32(_mm256_broadcastd_epi32(_mm256_castsi256_si128(i0)), _mm256_permutevar8x32_epi32(i0, last_lane));
        const __m256i rel0 = _mm256_sub_epi32(i0, s0), rel0n = _mm256_add_epi32(rel0, one);
        const std::int32_t p0 = _mm_cvtsi128_si32(_mm256_castsi256_si128(s0));
        if (_mm256_testz_si256(_mm256_or_si256(rel0, rel0n), outside) != 0 && p0 <= end - kNearRun) {
            const __m256i i1 = _mm256_add_epi32(r1.v, x0.v);
            const __m256i s1 = _mm256_min_epi32(_mm256_broadcastd_epi32(_mm256_castsi256_si128(i1)), _mm256_permutevar8x32_epi32(i1, last_lane));
            const __m256i rel1 = _mm256_sub_epi32(i1, s1), rel1n = _mm256_add_epi32(rel1, one);
            const std::int32_t p1 = _mm_cvtsi128_si32(_mm256_castsi256_si128(s1));
            if (_mm256_testz_si256(_mm256_or_si256(rel1, rel1n), outside) != 0 && p1 <= end - kNearRun) {
                const __m256i a0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(base + p0));
                const __m256i a1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(base + p1));
                t00.v = _mm256_permutevar8x32_epi32(a0, rel0);
                t10.v = _mm256_permutevar8x32_epi32(a0, rel0n);
                t01.v = _mm256_permutevar8x32_epi32(a1, rel1);
                t11.v = _mm256_permutevar8x32_epi32(a1, rel1n);
                return;
            }
        }
    }
    const auto* b = reinterpret_cast<const long long*>(base);
    // The indices in lane order 0 1 4 5 2 3 6 7 (qword permute 0 2 1 3), so that the first
    // gather of a row fetches lanes 0 1 4 5 and the second lanes 2 3 6 7: qword k of each
    // holds (texel x0, texel x1) of its k-th lane.
    constexpr int kOrder = _MM_SHUFFLE(3, 1, 2, 0);
    const __m256i i0 = _mm256_permute4x64_epi64(_mm256_add_epi32(r0.v, x0.v), kOrder);
    const __m256i i1 = _mm256_permute4x64_epi64(_mm256_add_epi32(r1.v, x0.v), kOrder);
    const __m256 a = _mm256_castsi256_ps(_mm256_i32gather_epi64(b, _mm256_castsi256_si128(i0), 4));
    const __m256 bb = _mm256_castsi256_ps(_mm256_i32gather_epi64(b, _mm256_extracti128_si256(i0, 1), 4));
    const __m256 c = _mm256_castsi256_ps(_mm256_i32gather_epi64(b, _mm256_castsi256_si128(i1), 4));
    const __m256 d = _mm256_castsi256_ps(_mm256_i32gather_epi64(b, _mm256_extracti128_si256(i1, 1), 4));
    // Even dwords are the x0 texels, odd ones the x1 texels: shuffle_ps takes dwords 0 2 of
    // a and of bb in each 128-bit half, i.e. lanes 0 1 2 3 | 4 5 6 7, in order.
    t00.v = _mm256_castps_si256(_mm256_shuffle_ps(a, bb, _MM_SHUFFLE(2, 0, 2, 0)));
    t10.v = _mm256_castps_si256(_mm256_shuffle_ps(a, bb, _MM_SHUFFLE(3, 1, 3, 1)));
    t01.v = _mm256_castps_si256(_mm256_shuffle_ps(c, d, _MM_SHUFFLE(2, 0, 2, 0)));
    t11.v = _mm256_castps_si256(_mm256_shuffle_ps(c, d, _MM_SHUFFLE(3, 1, 3, 1)));
}
// x1 is not read (gather_taps1 forms it where needed; GCC drops the caller's).
template <bool kRuns, class IV>
inline void gather_taps(const std::int32_t* base, std::int32_t end, IV r0, IV r1, IV x0, IV, IV width, IV last_x,
                        IV& t00, IV& t10, IV& t01, IV& t11) {
    if constexpr (kPaired) {
        gather_taps1<kRuns>(base, end, r0.lo, r1.lo, x0.lo, width.lo, last_x.lo, t00.lo, t10.lo, t01.lo, t11.lo);
        gather_taps1<kRuns>(base, end, r0.hi, r1.hi, x0.hi, width.hi, last_x.hi, t00.hi, t10.hi, t01.hi, t11.hi);
    } else {
        gather_taps1<kRuns>(base, end, r0, r1, x0, width, last_x, t00, t10, t01, t11);
    }
}
// Row offsets r0 = y0 stride and r1 = y1 stride (stride2: stride's second copy), y1 the wrap
// of y0 + 1: r1 is r0 + stride unless that is height stride (y0 = height - 1; end = row_end), then 0,
// formed as an unsigned minimum as in wrap_index1 (one multiply instead of two; y1 is not
// read). Exact for height stride < 2^32, which holds wherever the gathers' int32 texel
// indices do.
template <class IV>
inline void row_offsets(IV y0, IV, IV stride, IV stride2, IV end, IV& r0, IV& r1) {
    r0 = simd::mullo(y0, stride);
    const IV n = r0 + stride2;
    if constexpr (kPaired) {
        r1.lo.v = _mm256_min_epu32(n.lo.v, _mm256_sub_epi32(n.lo.v, end.lo.v));
        r1.hi.v = _mm256_min_epu32(n.hi.v, _mm256_sub_epi32(n.hi.v, end.hi.v));
    } else {
        r1.v = _mm256_min_epu32(n.v, _mm256_sub_epi32(n.v, end.v));
    }
}
#elif defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
// AVX-512, per 16-lane block: the AVX2 form above. Where no lane's x0 is the last column,
// two 64-bit gathers of 8 lanes each fetch a row's (x0, x1) pairs and one two-source dword
// permute per tap takes the even (x0) or odd (x1) dwords of both: the same texels.
template <bool kRuns, class IV>
inline void gather_taps(const std::int32_t* base, std::int32_t end, IV r0, IV r1, IV x0, IV, IV width, IV last_x,
                        IV& t00, IV& t10, IV& t01, IV& t11) {
    if (_mm512_cmpeq_epi32_mask(x0.v, last_x.v) != 0) {
        IV x1;
        x1.v = _mm512_add_epi32(x0.v, _mm512_set1_epi32(1));
        x1.v = _mm512_min_epu32(x1.v, _mm512_sub_epi32(x1.v, width.v));
        t00 = simd::gather_i32(base, r0 + x0);
        t10 = simd::gather_i32(base, r0 + x1);
        t01 = simd::gather_i32(base, r1 + x0);
        t11 = simd::gather_i32(base, r1 + x1);
        return;
    }
    const __m512i i0 = _mm512_add_epi32(r0.v, x0.v), i1 = _mm512_add_epi32(r1.v, x0.v);
    if constexpr (kRuns) {
        // Where each row's (x0, x1) pairs lie in one run of 32 texels (texel_gather_near's
        // test, with x1 = x0 + 1 inside the run), its taps are two permutes of the run's two
        // loads. Row 1 is tested only where row 0 holds (a miss costs row 0's test alone).
        const __m512i last_lane = _mm512_set1_epi32(15), pair_end = _mm512_set1_epi32(kNearRun - 1);
        const __m512i s0 = _mm512_min_epi32(_mm512_broadcastd_epi32(_mm512_castsi512_si128(i0)), _mm512_permutexvar_epi32(last_lane, i0));
        const __m512i rel0 = _mm512_sub_epi32(i0, s0);
        const std::int32_t p0 = _mm_cvtsi128_si32(_mm512_castsi512_si128(s0));
        if (_mm512_cmplt_epu32_mask(rel0, pair_end) == 0xFFFFu && p0 <= end - kNearRun) {
            const __m512i s1 = _mm512_min_epi32(_mm512_broadcastd_epi32(_mm512_castsi512_si128(i1)), _mm512_permutexvar_epi32(last_lane, i1));
            const __m512i rel1 = _mm512_sub_epi32(i1, s1);
            const std::int32_t p1 = _mm_cvtsi128_si32(_mm512_castsi512_si128(s1));
            if (_mm512_cmplt_epu32_mask(rel1, pair_end) == 0xFFFFu && p1 <= end - kNearRun) {
                const __m512i one = _mm512_set1_epi32(1);
                const __m512i a0 = _mm512_loadu_si512(base + p0), b0 = _mm512_loadu_si512(base + p0 + 16);
                const __m512i a1 = _mm512_loadu_si512(base + p1), b1 = _mm512_loadu_si512(base + p1 + 16);
                t00.v = _mm512_permutex2var_epi32(a0, rel0, b0);
                t10.v = _mm512_permutex2var_epi32(a0, _mm512_add_epi32(rel0, one), b0);
                t01.v = _mm512_permutex2var_epi32(a1, rel1, b1);
                t11.v = _mm512_permutex2var_epi32(a1, _mm512_add_epi32(rel1, one), b1);
                return;
            }
        }
    }
    const __m512i a = _mm512_i32gather_epi64(_mm512_castsi512_si256(i0), base, 4);
    const __m512i bb = _mm512_i32gather_epi64(_mm512_extracti64x4_epi64(i0, 1), base, 4);
    const __m512i c = _mm512_i32gather_epi64(_mm512_castsi512_si256(i1), base, 4);
    const __m512i d = _mm512_i32gather_epi64(_mm512_extracti64x4_epi64(i1, 1), base, 4);
    // Lane j's pair is dwords 2j, 2j + 1 of (a, bb) as one 32-dword table.
    const __m512i even = _mm512_set_epi32(30, 28, 26, 24, 22, 20, 18, 16, 14, 12, 10, 8, 6, 4, 2, 0);
    const __m512i odd = _mm512_add_epi32(even, _mm512_set1_epi32(1));
    t00.v = _mm512_permutex2var_epi32(a, even, bb);
    t10.v = _mm512_permutex2var_epi32(a, odd, bb);
    t01.v = _mm512_permutex2var_epi32(c, even, d);
    t11.v = _mm512_permutex2var_epi32(c, odd, d);
}
template <class IV>
inline void row_offsets(IV y0, IV, IV stride, IV stride2, IV end, IV& r0, IV& r1) {
    r0 = simd::mullo(y0, stride);
    const IV n = r0 + stride2;
    r1.v = _mm512_min_epu32(n.v, _mm512_sub_epi32(n.v, end.v));
}
#else
template <class IV>
inline void row_offsets(IV y0, IV y1, IV stride, IV, IV, IV& r0, IV& r1) {
    r0 = simd::mullo(y0, stride);
    r1 = simd::mullo(y1, stride);
}
template <bool, class IV>
inline void gather_taps(const std::int32_t* base, std::int32_t, IV r0, IV r1, IV x0, IV x1, IV, IV, IV& t00, IV& t10,
                        IV& t01, IV& t11) {
    t00 = texel_gather(base, r0 + x0);
    t10 = texel_gather(base, r0 + x1);
    t01 = texel_gather(base, r1 + x0);
    t11 = texel_gather(base, r1 + x1);
}
#endif

// channel() of one block of the ISA, as a float.
#if defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
// AVX2: byte c of each word moved to its low byte, the others zeroed, by one byte shuffle
// (instead of a shift and a mask; channel 0 too: its mask was rebuilt in a register on every
// block, 3 instructions, where the shuffle reads a constant): the same integer.
PIXLIT_SIMD_INLINE simd1::F32 channel_f1(simd1::I32 texel, int c) {
    const std::int32_t z = static_cast<std::int32_t>(0x80808000u);   // 0x80: a zero byte
    const __m256i pick = _mm256_add_epi32(_mm256_set1_epi32(z), _mm256_setr_epi32(0, 4, 8, 12, 0, 4, 8, 12));
    const __m256i lane = _mm256_add_epi32(pick, _mm256_set1_epi32(c));
    simd1::I32 r;
    r.v = _mm256_shuffle_epi8(texel.v, lane);
    return simd1::to_f32(r);
}
#elif defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
// AVX-512: the AVX2 byte shuffle above, per 128-bit lane (vpshufb zmm).
PIXLIT_SIMD_INLINE simd1::F32 channel_f1(simd1::I32 texel, int c) {
    const std::int32_t z = static_cast<std::int32_t>(0x80808000u);   // 0x80: a zero byte
    const __m512i pick = _mm512_add_epi32(_mm512_set1_epi32(z), _mm512_set4_epi32(12, 8, 4, 0));
    const __m512i lane = _mm512_add_epi32(pick, _mm512_set1_epi32(c));
    simd1::I32 r;
    r.v = _mm512_shuffle_epi8(texel.v, lane);
    return simd1::to_f32(r);
}
#else
PIXLIT_SIMD_INLINE simd1::F32 channel_f1(simd1::I32 texel, int c) {
    simd1::I32 r = texel;
    if (c == 1) r = simd1::srl<8>(texel);
    if (c == 2) r = simd1::srl<16>(texel);
    if (c == 3) r = simd1::srl<24>(texel);
    return simd1::to_f32(r & simd1::set1_i32(255));
}
#endif
// channel() as a float, per block of the ISA.
template <class IV>
PIXLIT_SIMD_INLINE F channel_f(IV texel, int c) {
    if constexpr (kPaired) return {channel_f1(texel.lo, c), channel_f1(texel.hi, c)};
    else return channel_f1(texel, c);
}
// The texel index of nearest sampling at (u, v), wrapped (repeat). Its stride and last_x are
// copies that the bilinear fetch does not read (DimsLanes: stride's third, last_x's second):
// where a kernel takes either branch per block, GCC hoisted the loads the two share above the
// filter test, and the hoisted ones stayed instructions of their own instead of memory
// operands (4 a block in the nearest texel-matrix kernels).
template <class D>
PIXLIT_SIMD_INLINE I nearest_index(const D& d, F u, F v) {
    return simd::mullo(wrap_nearest(v, d.height_f(), d.last_y()), d.stride(2)) + wrap_nearest(u, d.width_f(), d.last_x(1));
}
// The nearest texels at (u, v), as texel_gather reads them.
template <class D>
PIXLIT_SIMD_INLINE I nearest_texels(const pl::KernelTexture& t, const D& d, F u, F v) {
    const I idx = nearest_index(d, u, v);
#if defined(PIXLIT_PLATFORM_SIMD_AVX512_H)
    return texel_gather_near(texel_base(t), d.texel_end(), idx);
#elif defined(PIXLIT_PLATFORM_SIMD_AVX2_H)
    const std::int32_t* base = texel_base(t);
    const std::int32_t end = d.texel_end();
    return per_block(idx, [&](simd1::I32 x) PIXLIT_RASTER_LAMBDA_INLINE { return texel_gather_near1(base, end, x); });
#else
    (void)d;
    return texel_gather(texel_base(t), idx);
#endif
}
// The first NC channels (RGBA order) in [0, 255] as floats, from one level.
template <int NC, class D>
PIXLIT_SIMD_INLINE void nearest_float(const pl::KernelTexture& t, const D& d, F u, F v, F* out) {
    const I tx = nearest_texels(t, d, u, v);
    for (int c = 0; c < NC; ++c) out[c] = channel_f(tx, c);
}
// Weights first (they are ready long before the gathered texels), then one product per tap
// and two adds: 3 dependent operations after the texels instead of the 6 of two nested
// lerps. The weights (1 - fx)(1 - fy) etc. carry <= 1.5 ulp each (fx, fy and 1 - fx are
// exact or one rounding): the filtered value moves by < 3e-5 of a channel step against the
// exact bilinear (255 * 4 * 2^-23 * 1.5 + the sum's 2 roundings). On one block of the ISA.
template <int NC>
PIXLIT_SIMD_INLINE void bilinear_taps1(simd1::I32 t00, simd1::I32 t10, simd1::I32 t01, simd1::I32 t11, simd1::F32 fx,
                                       simd1::F32 fy, simd1::F32* out) {
    const simd1::F32 one = simd1::set1_f32(1.0f);
    const simd1::F32 gx = one - fx, gy = one - fy;
    const simd1::F32 w00 = gx * gy, w10 = fx * gy, w01 = gx * fy, w11 = fx * fy;
    for (int c = 0; c < NC; ++c) {
        const simd1::F32 a = channel_f1(t00, c), b = channel_f1(t10, c);
        const simd1::F32 cc = channel_f1(t01, c), d = channel_f1(t11, c);
        out[c] = (a * w00 + b * w10) + (cc * w01 + d * w11);
    }
}
// Paired lanes: one half after the other, so that the other half's weights are not live
// beside the eight tap vectors (GCC spilled them on every block).
template <int NC, class IV, class FV>
PIXLIT_SIMD_INLINE void bilinear_taps(IV t00, IV t10, IV t01, IV t11, FV fx, FV fy, FV* out) {
    if constexpr (kPaired) {
        simd1::F32 lo[static_cast<std::size_t>(NC)], hi[static_cast<std::size_t>(NC)];
        bilinear_taps1<NC>(t00.lo, t10.lo, t01.lo, t11.lo, fx.lo, fy.lo, lo);
        bilinear_taps1<NC>(t00.hi, t10.hi, t01.hi, t11.hi, fx.hi, fy.hi, hi);
        for (int c = 0; c < NC; ++c) out[c] = {lo[c], hi[c]};
    } else {
        bilinear_taps1<NC>(t00, t10, t01, t11, fx, fy, out);
    }
}
// The four bilinear taps of (u, v) on one level and their weights' fractions: the wrap, the
// row offsets and the gathers that every bilinear fetch (float, blended, bytes) shares.
struct BilinearTaps {
    I t00, t10, t01, t11;
    F fx, fy;
};
// kRuns: the fetch of a level that is likely magnified (level 0 where a chunk or block
// magnifies, or where there are no mip levels), which tries the taps as runs (gather_taps);
// a minifying level's taps are rarely a run, and its blocks skip the test.
template <bool kRuns = false, class D>
PIXLIT_SIMD_INLINE BilinearTaps bilinear_gather(const pl::KernelTexture& t, const D& d, F u, F v) {
    BilinearTaps b;
    I x0, x1, y0, y1;
    wrap_bilinear(u, d.width_f(), d.width(), d.width(1), x0, x1, b.fx);
    wrap_bilinear(v, d.height_f(), d.height(), d.height(1), y0, y1, b.fy);
    I r0, r1;
    row_offsets(y0, y1, d.stride(), d.stride(1), d.row_end(), r0, r1);
    gather_taps<kRuns>(texel_base(t), d.texel_end(), r0, r1, x0, x1, d.width(), d.last_x(), b.t00, b.t10, b.t01, b.t11);
    return b;
}
template <int NC, bool kRuns = false, class D>
PIXLIT_SIMD_INLINE void bilinear_float(const pl::KernelTexture& t, const D& d, F u, F v, F* out) {
    const BilinearTaps b = bilinear_gather<kRuns>(t, d, u, v);
    bilinear_taps<NC>(b.t00, b.t10, b.t01, b.t11, b.fx, b.fy, out);
}
template <int NC, bool kRuns = false>
PIXLIT_SIMD_INLINE void bilinear_float(const pl::KernelTexture& t, F u, F v, F* out) {
    bilinear_float<NC, kRuns>(t, DimsSplat{tex_dims(t)}, u, v, out);
}
// Trilinear's second level: its bilinear value s of each channel blended into io as
// io + (s - io) * frac, the blend of each half right after that half's taps, so that the
// first level's values (io) and this level's eight tap vectors are not all live at once
// (GCC spilled the weights of both halves). The same lane operations as bilinear_float then
// the blend: the same bits.
template <int NC, class IV, class FV>
PIXLIT_SIMD_INLINE void blend_taps(IV t00, IV t10, IV t01, IV t11, FV fx, FV fy, const FV& frac, FV* io) {
    if constexpr (kPaired) {
        simd1::F32 s[static_cast<std::size_t>(NC)];
        bilinear_taps1<NC>(t00.lo, t10.lo, t01.lo, t11.lo, fx.lo, fy.lo, s);
        for (int c = 0; c < NC; ++c) io[c].lo = io[c].lo + (s[c] - io[c].lo) * frac.lo;
        bilinear_taps1<NC>(t00.hi, t10.hi, t01.hi, t11.hi, fx.hi, fy.hi, s);
        for (int c = 0; c < NC; ++c) io[c].hi = io[c].hi + (s[c] - io[c].hi) * frac.hi;
    } else {
        FV s[static_cast<std::size_t>(NC)];
        bilinear_taps1<NC>(t00, t10, t01, t11, fx, fy, s);
        for (int c = 0; c < NC; ++c) io[c] = io[c] + (s[c] - io[c]) * frac;
    }
}
template <int NC>
PIXLIT_SIMD_INLINE void bilinear_blend_float(const pl::KernelTexture& t, F u, F v, const F& frac, F* io) {
    const BilinearTaps b = bilinear_gather(t, DimsSplat{tex_dims(t)}, u, v);
    blend_taps<NC>(b.t00, b.t10, b.t01, b.t11, b.fx, b.fy, frac, io);
}

// RGBA in [0, 255] as floats (nearest or bilinear on level 0; trilinear without
// derivatives reads as bilinear). Forced inline: GCC kept it inline at 8 lanes but not with
// paired lanes, whose 64-byte vectors then went through memory per block (nearest float
// rungs 5-9 % slower).
template <int NC = 4, class D>
PIXLIT_SIMD_INLINE void fetch_float(const pl::KernelTexture& t, const D& d, pl::TexFilter filter, F u, F v, F* out) {
    if (filter == pl::TexFilter::nearest) nearest_float<NC>(t, d, u, v, out);
    else bilinear_float<NC, true>(t, d, u, v, out);
}

// ---- mipmaps (trilinear) -------------------------------------------------------------------

// rho^2 of sampling.h's mip_lod per lane: max(|(du/dx, dv/dx) size|^2, |(du/dy, dv/dy) size|^2)
// with size = level 0's (width, height); lod = log2(rho^2) / 2.
template <class B>
PIXLIT_SIMD_INLINE F mip_rho2(const pl::KernelTexture& t, const B& in, std::int32_t uv_slot) {
    const F w = splat(static_cast<float>(t.width)), h = splat(static_cast<float>(t.height));
    const F ax = load_dvdx(in, uv_slot) * w, bx = load_dvdx(in, uv_slot + 1) * h;
    const F ay = load_dvdy(in, uv_slot) * w, by = load_dvdy(in, uv_slot + 1) * h;
    return simd::max(ax * ax + bx * bx, ay * ay + by * by);
}

// Trilinear (GL LINEAR_MIPMAP_LINEAR with LINEAR magnification): level d = floor(lod) and
// d + 1 blended by lod - d; lod <= 0 (also non-finite or zero derivatives, as mip_lod) reads
// level 0 bilinearly, lod >= the last level reads the last level. The lod is
// log2_lanes(rho^2) / 2: absolute error < 3e-7 (log2_lanes), which moves the blend weight by
// as much, i.e. < 1e-4 of a channel step. Lanes of one block may sit on different levels:
// every level from the block's lowest d to its highest d + 1 is sampled for all lanes and
// each lane keeps its two, so a lane's value never depends on its neighbours (same bytes
// for any lane count).
// `mask`: the block's covered lanes (the others take any level).
template <int NC>
struct Texels {
    F c[static_cast<std::size_t>(NC)];
};
template <int NC>
Texels<NC> fetch_float_blend(const pl::KernelMips& m, std::uint32_t mask, const F& rho2, const M& minify, const F& u,
                             const F& v);

// The magnifying case (every covered lane reads level 0) is inlined into the shader, so its
// filtered texels stay in registers; blocks that minify take the out-of-line blend. The
// blend takes the mask rather than the block, its inputs by reference and returns the
// texels, so that the shader's values do not go through memory on the magnifying path
// (by value, GCC copied u, v, rho2 and the mask to the stack before the branch, and the
// texels came back through memory on both paths).
template <int NC, class B>
PIXLIT_SIMD_INLINE void fetch_float_mip(const pl::KernelMips& m, const B& in, std::int32_t uv_slot, F u, F v,
                                        F* out) {
    const F rho2 = mip_rho2(m.level[0], in, uv_slot);
    const M minify = (rho2 > splat(1.0f)) & (rho2 <= splat(3.40282347e38f));
    const std::uint32_t live = simd::movemask(minify) & in.mask;
    if (live == 0 || m.count <= 1) {
        bilinear_float<NC, true>(m.level[0], u, v, out);
        return;
    }
    const Texels<NC> t = fetch_float_blend<NC>(m, in.mask, rho2, minify, u, v);
    for (int c = 0; c < NC; ++c) out[c] = t.c[c];
}

template <int NC>
Texels<NC> fetch_float_blend(const pl::KernelMips& m, std::uint32_t mask, const F& rho2, const M& minify, const F& u,
                             const F& v) {
    const std::int32_t top = m.count - 1;
    F lod = splat(0.5f) * log2_lanes(simd::select(minify, rho2, splat(1.0f)));
    lod = simd::min(lod, splat(static_cast<float>(top)));
    const F fl = simd::floor(lod);
    const F frac = lod - fl;
    const I d = simd::trunc_i32(fl);   // 0 on lanes that do not minify (lod = 0 there)
    alignas(32) std::int32_t dl[kN];
    simd::store(dl, d);
    constexpr std::size_t kNc = static_cast<std::size_t>(NC);
    // Every covered lane on one level d0 (the common case: the level changes along a few
    // lines of the screen): the general loop below would sample d0 and d0 + 1 and select
    // them for every covered lane, so the two samples are its lo and hi on those lanes, the
    // same bits without the selects (uncovered lanes take any level). mask != 0 here.
    const std::int32_t d0 = dl[__builtin_ctz(mask)];
    // One Texels for both paths (returned in place: a second one went through the stack).
    Texels<NC> out;
    if ((simd::movemask(d == splat_i(d0)) & mask) == mask) {
        bilinear_float<NC>(m.level[static_cast<std::size_t>(d0)], u, v, out.c);
        // On the last level the general loop's blend is lo + (0 - lo) * frac with frac = 0 on
        // every covered lane (lod is clamped to top): lo itself, since lo >= +0 is finite.
        if (d0 < top) bilinear_blend_float<NC>(m.level[static_cast<std::size_t>(d0 + 1)], u, v, frac, out.c);
        return out;
    }
    std::int32_t dmin = top, dmax = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(kN); ++i) {
        if (((mask >> i) & 1u) == 0) continue;
        dmin = dl[i] < dmin ? dl[i] : dmin;
        dmax = dl[i] > dmax ? dl[i] : dmax;
    }
    if (dmin > dmax) dmin = dmax;
    const std::int32_t last = dmax + 1 < top ? dmax + 1 : top;
    F lo[kNc], hi[kNc];
    for (int c = 0; c < NC; ++c) lo[c] = hi[c] = splat(0.0f);
    for (std::int32_t level = dmin; level <= last; ++level) {
        F smp[kNc];
        bilinear_float<NC>(m.level[static_cast<std::size_t>(level)], u, v, smp);
        const M is_lo = d == splat_i(level), is_hi = (d + splat_i(1)) == splat_i(level);
        for (int c = 0; c < NC; ++c) {
            lo[c] = simd::select(is_lo, smp[c], lo[c]);
            hi[c] = simd::select(is_hi, smp[c], hi[c]);
        }
    }
    // frac is 0 where d is the last level or the lane magnifies: lo + (hi - lo) * 0 = lo.
    for (int c = 0; c < NC; ++c) out.c[c] = lo[c] + (hi[c] - lo[c]) * frac;
    return out;
}

// RGBA bytes with 8-bit bilinear weights, rounded once: integers after the address
// conversion, as the texture units of the GeForce2 did.
// kRuns: as bilinear_gather's (false for the minifying levels of fetch_bytes_mip).
template <bool kRuns = true>
PIXLIT_PP_HOT void fetch_bytes(const pl::KernelTexture& t, pl::TexFilter filter, F u, F v, I rgba[4]) {
    const DimsSplat d{tex_dims(t)};
    if (filter == pl::TexFilter::nearest) {
        const I tx = nearest_texels(t, d, u, v);
        for (int c = 0; c < 4; ++c) rgba[c] = channel(tx, c);
        return;
    }
    const BilinearTaps b = bilinear_gather<kRuns>(t, d, u, v);
    const I wx = simd::trunc_i32(b.fx * splat(256.0f)), wy = simd::trunc_i32(b.fy * splat(256.0f));
    const I iwx = splat_i(256) - wx, iwy = splat_i(256) - wy;
    const I w00 = simd::mullo(iwx, iwy), w10 = simd::mullo(wx, iwy);
    const I w01 = simd::mullo(iwx, wy), w11 = simd::mullo(wx, wy);
    for (int c = 0; c < 4; ++c) {
        const I s = simd::mullo(channel(b.t00, c), w00) + simd::mullo(channel(b.t10, c), w10) +
                    simd::mullo(channel(b.t01, c), w01) + simd::mullo(channel(b.t11, c), w11);
        rgba[c] = simd::sra<16>(s + splat_i(32768));
    }
}

#include "kernel_combiners.inl"

// ---- magnification proved per chunk of rows (trilinear) ------------------------------------

#if PIXLIT_PP_SIMD_TU
inline constexpr bool kSimdTu = true;
#else
inline constexpr bool kSimdTu = false;
#endif

// Per-draw floats that the float shader reads on every block (the base colour, each light's
// direction, colour products and constant half vector), stored by prepare() as kN copies: a
// block reads each with a plain vector load per half, which GCC folds into the arithmetic as
// a memory operand, where splat() costs a broadcast instruction of its own (the colour stores
// may alias the uniforms, so nothing stays in a register across blocks). The two halves of a
// pair read separate copies: one load with two uses would stay an instruction. The same
// floats as splat(), so the same bits. SIMD TUs only: the scalar kernel (bare metal) splats
// and keeps no copies.
struct LaneUniform {
    alignas(32) float v[kSimdTu ? kN : 1];
};
// Rows: base_directional[0..2], then per light i at kLaneLight + kLaneLightRows i:
// position_eye[0..2], ambient, diffuse, specular, half_eye[i] (3 each).
inline constexpr int kLaneLight = 3, kLaneLightRows = 15;
inline constexpr int kLaneRows = kLaneLight + kLaneLightRows * pl::kMaxPerPixelLights;
// The level-0 dims of the normal map (0) and base texture (1) as kN copies per field, for the
// same reason (the wrap, row-offset and gather helpers broadcast each per block otherwise).
struct LaneDims {
    alignas(32) float f[2][kSimdTu ? kN : 1];   // width_f, height_f
    // Each field's copies in consecutive rows (DimsLanes's copy index): width 2, height 2,
    // stride 3 (the third is nearest_index's), last_x 2 (the second is nearest_index's),
    // last_y, row_end.
    alignas(32) std::int32_t i[11][kSimdTu ? kN : 1];
    std::int32_t texel_end = 0;   // a scalar: the nearest fetch's bound (texel_gather_near)
};
struct PreparedUniforms : pl::KernelUniforms {
    // base plus the ambient terms of the directional lights, in light order (set by the float
    // shader's prepare(); lane rows 0..2): a directional light's att is exactly 1, so its
    // ambient term is the same per pixel and the shader adds only its diffuse per pixel.
    float base_directional[3] = {0.0f, 0.0f, 0.0f};
    LaneUniform lane[kSimdTu ? kLaneRows : 1];
    LaneDims dims[kSimdTu ? 2 : 1];
};
#if PIXLIT_PP_SIMD_TU
struct DimsLanes {
    const LaneDims& l;
    F width_f() const { return simd::load_f32(l.f[0]); }
    F height_f() const { return simd::load_f32(l.f[1]); }
    I width(int copy = 0) const { return simd::load_i32(l.i[copy]); }
    I height(int copy = 0) const { return simd::load_i32(l.i[2 + copy]); }
    I stride(int copy = 0) const { return simd::load_i32(l.i[4 + copy]); }
    I last_x(int copy = 0) const { return simd::load_i32(l.i[7 + copy]); }
    I last_y() const { return simd::load_i32(l.i[9]); }
    I row_end() const { return simd::load_i32(l.i[10]); }
    std::int32_t texel_end() const { return l.texel_end; }
};
// The shader's view of texture tex's level-0 dims (0: normal map, 1: base texture).
inline DimsLanes shader_dims(const PreparedUniforms& pu, int tex) { return {pu.dims[tex]}; }
#else
inline DimsSplat shader_dims(const PreparedUniforms& pu, int tex) {
    return {tex == 0 ? pu.normal_map_dims : pu.base_texture_dims};
}
#endif
// Row r of the copies (SIMD TUs), else scalar as splat().
PIXLIT_SIMD_INLINE F lane_uniform(const PreparedUniforms& pu, int row, float scalar) {
    if constexpr (kSimdTu) return simd::load_f32(pu.lane[row].v);
    else return splat(scalar);
}
inline void prepare_lanes(PreparedUniforms& pu) {
    if constexpr (kSimdTu) {
        const auto fill = [&](int row, float x) {
            for (float& e : pu.lane[row].v) e = x;
        };
        for (int c = 0; c < 3; ++c) fill(c, pu.base_directional[c]);
        for (int i = 0; i < pl::kMaxPerPixelLights; ++i) {
            const pl::KernelLight& lt = pu.light[i];
            const int r = kLaneLight + kLaneLightRows * i;
            for (int c = 0; c < 3; ++c) {
                fill(r + c, lt.position_eye[c]);
                fill(r + 3 + c, lt.ambient[c]);
                fill(r + 6 + c, lt.diffuse[c]);
                fill(r + 9 + c, lt.specular[c]);
                fill(r + 12 + c, pu.half_eye[i][c]);
            }
        }
        for (int tex = 0; tex < 2; ++tex) {
            const pl::KernelTexDims& d = tex == 0 ? pu.normal_map_dims : pu.base_texture_dims;
            LaneDims& l = pu.dims[tex];
            const float fv[2] = {d.width_f, d.height_f};
            const std::int32_t iv[11] = {d.width,         d.width,         d.height,         d.height,
                                         d.stride_texels, d.stride_texels, d.stride_texels,  d.last_x,
                                         d.last_x,        d.last_y,        d.row_end};
            for (int k = 0; k < 2; ++k)
                for (float& e : l.f[k]) e = fv[k];
            for (int k = 0; k < 11; ++k)
                for (std::int32_t& e : l.i[k]) e = iv[k];
            l.texel_end = d.texel_end;
        }
    }
}

// row_facts' bit for a texture whose covered lanes all read level 0 on the box.
inline constexpr std::uint32_t kMagnifiesNormalMap = 1u, kMagnifiesBaseTexture = 2u;
// row_facts' bit for directional light i (texel matrix) whose self-shadow test saturates on
// the box: kSelfShadowSaturated << i.
inline constexpr std::uint32_t kSelfShadowSaturated = 4u;

// Bounds over the box of a plane as pass 2 evaluates it, fl(fl(t + fl(dy fl(j))) + fl(dx fl(o))):
// lo / hi of the exact value at the corners (it is affine), and mag = |t| + |dx| o1 +
// |dy| max|j|, which bounds every intermediate, so the float value is within 4 u mag of the
// exact one (u = 2^-24; the doubles here are exact up to 2^-50 relative).
struct PlaneRange {
    double lo, hi, mag;
};
inline PlaneRange plane_range(const raster_traverse::TilePlane& p, const raster_traverse::RowBox& b) {
    const double t = static_cast<double>(p.t), dx = static_cast<double>(p.dx), dy = static_cast<double>(p.dy);
    const double x1 = b.o1, ja = b.j0, jb = b.j1;
    const double c[4] = {t + dy * ja, t + dy * jb, t + dx * x1 + dy * ja, t + dx * x1 + dy * jb};
    PlaneRange r{c[0], c[0], 0.0};
    for (double v : c) {
        r.lo = v < r.lo ? v : r.lo;
        r.hi = v > r.hi ? v : r.hi;
    }
    const double jm = std::fabs(ja) > std::fabs(jb) ? std::fabs(ja) : std::fabs(jb);
    r.mag = std::fabs(t) + std::fabs(dx) * x1 + std::fabs(dy) * jm;
    return r;
}

// True when every lane of the box reads level 0 of a texture of level-0 size (w, h) from
// uv slots (s, s + 1): an upper bound of mip_rho2's float value, from the planes, is below
// 1 (fetch_float_mip then takes its bilinear branch for every lane, so skipping the
// per-lane lod gives the same bits). Bound: q >= q_lo = min(q) - 8 u mag_q > 0 (else no
// proof), w = fl(1 / q) <= (1 + u) / q_lo, |v| <= (max|P| + 8 u mag_P) w (1 + u),
// |dv/dx| <= (|P.dx| + |v| |q.dx|) w (1 + u)^3, and rho^2 from those; every float rounding
// on the way is a factor <= (1 + u), at most 16 of them (< 1 + 2^-19): the bound must be
// <= 1 - 2^-10 to decide.
inline bool magnifies(const raster_traverse::RowBox& b, std::int32_t s, std::int32_t w, std::int32_t h) {
    constexpr double u = 1.0 / 16777216.0, slack = 1.0 + 1.0 / 65536.0;
    const PlaneRange q = plane_range(b.qp, b);
    const double q_lo = q.lo - 8.0 * u * q.mag;
    if (!(q_lo > 0.0)) return false;
    const double wmax = slack / q_lo;
    const double qdx = std::fabs(static_cast<double>(b.qp.dx)), qdy = std::fabs(static_cast<double>(b.qp.dy));
    double gx[2], gy[2];
    for (int k = 0; k < 2; ++k) {
        const raster_traverse::TilePlane& p = b.vp[s + k];
        const PlaneRange r = plane_range(p, b);
        const double pmax = (std::fabs(r.lo) > std::fabs(r.hi) ? std::fabs(r.lo) : std::fabs(r.hi)) + 8.0 * u * r.mag;
        const double v = pmax * wmax * slack;
        const double size = k == 0 ? w : h;
        gx[k] = (std::fabs(static_cast<double>(p.dx)) + v * qdx) * wmax * slack * size;
        gy[k] = (std::fabs(static_cast<double>(p.dy)) + v * qdy) * wmax * slack * size;
    }
    const double rx = gx[0] * gx[0] + gx[1] * gx[1], ry = gy[0] * gy[0] + gy[1] * gy[1];
    const double rho2 = (rx > ry ? rx : ry) * slack;
    return rho2 <= 1.0 - 1.0 / 1024.0;
}

// What both self-shadow proofs bound on the box, for light l and the N row's planes at slots
// s..s + 2 (derived at self_shadow_saturates, below): lower <= A - 4.0001 u B, a_lo <= A,
// len2 >= sum a_k^2, l2 = |l|^2, q_hi >= 1/w. ok is false where 1/w's lower bound is not > 0.
struct ShadowBound {
    bool ok;
    double lower, a_lo, len2, l2, q_hi;
};
inline ShadowBound shadow_bound(const raster_traverse::RowBox& b, std::int32_t s, const float l[3]) {
    constexpr double u = 1.0 / 16777216.0;
    const PlaneRange q = plane_range(b.qp, b);
    const double q_lo = q.lo - 8.0 * u * q.mag, q_hi = q.hi + 8.0 * u * q.mag;
    if (!(q_lo > 0.0)) return {false, 0.0, 0.0, 0.0, 0.0, 0.0};
    double ct = 0.0, cdx = 0.0, cdy = 0.0, dl = 0.0, bmax = 0.0, len2 = 0.0, l2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        const raster_traverse::TilePlane& p = b.vp[s + k];
        const PlaneRange r = plane_range(p, b);
        const double d = 8.0 * u * r.mag;
        const double pmax = (std::fabs(r.lo) > std::fabs(r.hi) ? std::fabs(r.lo) : std::fabs(r.hi)) + d;
        const double lk = static_cast<double>(l[k]);
        ct += lk * static_cast<double>(p.t);
        cdx += lk * static_cast<double>(p.dx);
        cdy += lk * static_cast<double>(p.dy);
        dl += std::fabs(lk) * d;
        bmax += std::fabs(lk) * pmax;
        len2 += pmax * pmax;
        l2 += lk * lk;
    }
    // L . P at the box's corners (affine: its minimum is at one of them).
    const double x1 = b.o1, ja = b.j0, jb = b.j1;
    const double c[4] = {ct + cdy * ja, ct + cdy * jb, ct + cdx * x1 + cdy * ja, ct + cdx * x1 + cdy * jb};
    double lp_lo = c[0];
    for (double v : c) lp_lo = v < lp_lo ? v : lp_lo;
    const double a_lo = lp_lo - dl;
    return {true, a_lo - 4.0001 * u * bmax, a_lo, len2, l2, q_hi};
}

// True when shade_float's self-shadow saturation test (texel matrix, directional light l,
// 0 < scale <= 64) holds on every lane of the box, for the N row's planes at slots
// s..s + 2. Per lane the test forms v_k = fl(a_k w) with a_k = P_k + d_k (P_k the plane's
// exact value, |d_k| <= 4 u mag_k by plane_range), the same w > 0 for the three, then
// dr = dot(v, l), len2 = dot(v, v) and passes when dr > 0, fl(fl(scale dr)^2) >=
// fl(len2 (1 + 2^-10)) and len2 >= 1e-20. With A = sum l_k a_k, B = sum |l_k a_k|:
// dr >= w (A - 4.0001 u B) (the products' rounding u, the dot's gamma_3) and len2 <=
// (1 + 6 u) w^2 sum a_k^2; so scale^2 (A - 4.0001 u B)^2 >= (1 + 2^-10) (1 + 10 u) sum a_k^2
// suffices (w^2 cancels), with A bounded below by the corners of the affine L . P less
// sum |l_k| 8 u mag_k (the 4 u mag_k of d_k and the doubles' own rounding), B and sum a_k^2
// above by max|P_k| + 8 u mag_k. len2 >= (1 - 5 u) w^2 A^2 / |l|^2 with w >= (1 - u) / q_hi.
// The factor (1 + 2^-16) covers every (1 + k u) here.
inline bool self_shadow_saturates(const raster_traverse::RowBox& b, std::int32_t s, const float l[3], float scale) {
    constexpr double u = 1.0 / 16777216.0, slack = 1.0 + 1.0 / 65536.0;
    if (!(scale > 0.0f && scale <= 64.0f)) return false;
    const ShadowBound sb = shadow_bound(b, s, l);
    if (!sb.ok || !(sb.lower > 0.0)) return false;
    const double sc = static_cast<double>(scale);
    if (!(sc * sc * sb.lower * sb.lower >= (1.0 + 1.0 / 1024.0) * slack * sb.len2)) return false;
    const double w_lo = (1.0 - u) / sb.q_hi;
    return w_lo * w_lo * (sb.a_lo * sb.a_lo / sb.l2) >= 1e-20 * slack;
}

// Rung none: the texel-matrix shader's self-shadow term is clamp01(fl(scale fl(dot(N_row,
// l)))) with N_row unnormalised, exactly 1 where the product is >= 1. True when that holds on
// every lane of the box: as above dr >= w (A - 4.0001 u B), w >= (1 - u) / q_hi, and one more
// rounding (the product); the factor (1 + 2^-16) covers the (1 - u)^-2.
inline bool self_shadow_unit(const raster_traverse::RowBox& b, std::int32_t s, const float l[3], float scale) {
    constexpr double slack = 1.0 + 1.0 / 65536.0;
    if (!(scale > 0.0f)) return false;
    const ShadowBound sb = shadow_bound(b, s, l);
    return sb.ok && sb.lower > 0.0 && static_cast<double>(scale) * sb.lower >= slack * sb.q_hi;
}

// ---- the shader ----------------------------------------------------------------------------

// Deriv: compiled for trilinear draws (the raster delivers uv derivatives); the bilinear /
// nearest kernel does not pay for them.
template <pl::VariantCode Code, bool Deriv = false>
struct PerPixelShader {
    static constexpr pl::VariantKey K = pl::decode(Code);
    static constexpr bool kInt = pl::is_integer_rung(K.rung);
    static constexpr bool kWantsDerivatives = Deriv;
    // Only uv needs derivatives (mip level selection).
    static constexpr std::int32_t kDerivativeVaryings = pl::uv_slot(K.path) + 2;
    static constexpr pr::ColorOutput kOutput = kInt ? pr::ColorOutput::rgba8 : pr::ColorOutput::float_rgba;
    // The variant's varying slots, as render.cpp lays them out (draw_variant checks that the
    // draw's uniforms carry this layout): constant offsets into the FragmentBlock, and the
    // count lets the raster unroll its per-varying loop. No kernel reads fb.z or fb.w.
    static constexpr pl::VaryingLayout kLay = pl::detail::layout_for(K);
    static constexpr std::int32_t kVaryingCount = kLay.count;
    static constexpr bool kReadsDepthW = false;
    static constexpr std::int32_t kFixedCount = 0;
    // finish_float stores clamp01 of every channel (to_u8's clamp: the raster skips its own).
    static constexpr bool kOutputClamped = !kInt && K.path != pl::Path::reference;
    // Without a base texture finish_float stores alpha_clamped in every lane of out.a.
    static constexpr bool kUniformAlpha = kOutputClamped && (K.features & pl::kFeatBaseTexture) == 0;
    float uniform_alpha() const { return u->alpha_clamped; }
    // The float paths read their varyings from a LazyBlock (formed where read: not live
    // across the normal-map fetch), the trilinear kernels their uv derivatives too.
    static constexpr bool kLazyVaryings =
        !kInt && (K.path == pl::Path::texel_matrix || K.path == pl::Path::surface_local);
    // Trilinear: each chunk of rows first tries to prove that it magnifies (row_facts; the
    // SIMD kernels only: the scalar one is the bare-metal kernel, whose cores may lack a
    // double FPU, and its bits are the same without the proof).
    static constexpr bool has(std::uint16_t f) { return (K.features & f) != 0; }
    // Texel matrix, float rungs with self-shadowing: each chunk also tries to prove the
    // self-shadow test saturated for its directional lights (row_facts).
    static constexpr bool kProvesSelfShadow =
        K.path == pl::Path::texel_matrix && !pl::is_integer_rung(K.rung) && (K.features & pl::kFeatSelfShadow) != 0;
    static constexpr bool kRowFacts = (Deriv || kProvesSelfShadow) && kLazyVaryings && kSimdTu;
    static constexpr bool positional(int i) { return ((K.positional_mask >> i) & 1) != 0; }
    // Every fact row_facts can prove for this kernel: pass 2 runs chunks that have all of
    // them in a copy of the row loop where the tests fold (traverse.inl's kHotFacts).
    static constexpr std::uint32_t hot_facts() {
        std::uint32_t f = 0;
        if (kProvesSelfShadow)
            for (int i = 0; i < K.light_count; ++i)
                if (!positional(i)) f |= kSelfShadowSaturated << i;
        if (Deriv && has(pl::kFeatNormalMap)) f |= kMagnifiesNormalMap;
        if (Deriv && has(pl::kFeatBaseTexture)) f |= kMagnifiesBaseTexture;
        return f;
    }
    static constexpr std::uint32_t kHotFacts = hot_facts();
    // p_eye is a varying only where a light is positional or the viewer is local.
    static constexpr bool kNeedsPosition = K.positional_mask != 0 || (K.features & pl::kFeatLocalViewer) != 0;
    // Texel matrix, rung none: the rows' dots with L and H are the varyings (texel_dots).
    static constexpr bool kDots = pl::detail::texel_dots(K);

    const PreparedUniforms* u;

    // The eye-space half vector of light i is a per-draw constant for a directional light and
    // an infinite viewer (texel matrix): formed once here, by the same lane operations the
    // shader would run per pixel, so the bits are those of the per-pixel computation.
    static constexpr bool constant_half(int i) {
        return K.path == pl::Path::texel_matrix && !kDots && !positional(i) && (K.features & pl::kFeatLocalViewer) == 0;
    }
    static V3 half_vector(const pl::KernelUniforms& uu, const V3& l, const V3& view) {
        return K.rung == pl::Rung::none ? normalize_float<pl::Rung::float_exact>(add(l, view))
                                        : renorm<K.rung>(uu, add(l, view));
    }
    // Per-draw constants of the uniforms (draw_variant runs it on its copy).
    static void prepare(PreparedUniforms& uu) {
        uu.shininess_int = integer_exponent(uu.shininess);
        uu.normal_map_dims = tex_dims(uu.normal_map);
        uu.base_texture_dims = tex_dims(uu.base_texture);
        {
            alignas(32) float tmp[kN];
            simd::store(tmp, clamp01(splat(uu.alpha)));
            uu.alpha_clamped = tmp[0];
        }
        for (int c = 0; c < 3; ++c) {
            float b = uu.base[c];
            for (int i = 0; i < K.light_count; ++i)
                if (!positional(i)) b = b + uu.light[i].ambient[c];
            uu.base_directional[c] = b;
        }
        for (int i = 0; i < K.light_count; ++i) {
            pl::KernelLight& lt = uu.light[i];
            lt.spot_exponent_int = integer_exponent(lt.spot_exponent);
            if (constant_half(i)) {
                const V3 l{splat(lt.position_eye[0]), splat(lt.position_eye[1]), splat(lt.position_eye[2])};
                const V3 h = half_vector(uu, l, {splat(0.0f), splat(0.0f), splat(1.0f)});
                alignas(32) float tmp[3][kN];
                simd::store(tmp[0], h.x);
                simd::store(tmp[1], h.y);
                simd::store(tmp[2], h.z);
                for (int c = 0; c < 3; ++c) uu.half_eye[i][c] = tmp[c][0];
            }
        }
        prepare_lanes(uu);
    }

    // kSelfShadowSaturated bits of the lights whose self-shadow test passes on the whole box,
    // and kMagnifies* bits of the textures whose every lane on the box reads level 0
    // (trilinear mipped draws; a texture without mips reads level 0 anyway). Pass 2 asks
    // first for a triangle's rows in a tile, then per chunk only where that fails: the proofs
    // are monotone in the box, so one that passes on the larger box would pass on each chunk
    // (and a fact of every pixel of a box is one of every pixel of a box inside it). On a
    // larger box an affine plane's min (lo) is lower, its max (hi) and max|P| higher, and
    // mag = |t| + |dx| o1 + |dy| max|j| higher; every later step is monotone the safe way
    // (q_lo, lp_lo, a_lo and lower fall; wmax, pmax, bmax, len2, q_hi and rho2 rise), and
    // so are the doubles' roundings (round to nearest is monotone).
    std::uint32_t row_facts(const raster_traverse::RowBox& b) const {
        const pl::KernelUniforms& uu = *u;
        std::uint32_t f = 0;
        if constexpr (kProvesSelfShadow) {
            for (int i = 0; i < K.light_count; ++i) {
                if (positional(i)) continue;
                // Texel dots: the shader's term is clamp01(fl(scale v)) for v the third varying
                // at the light's slots (N . L, interpolated), which is self_shadow_unit's dot
                // with l = (0, 0, 1) without that dot's rounding (which its bound allows for).
                constexpr float kUnitZ[3] = {0.0f, 0.0f, 1.0f};
                const bool sat = kDots ? self_shadow_unit(b, kLay.light[i], kUnitZ, uu.self_shadow_scale)
                                 : K.rung == pl::Rung::none
                                     ? self_shadow_unit(b, kLay.frame + 6, uu.light[i].position_eye, uu.self_shadow_scale)
                                     : self_shadow_saturates(b, kLay.frame + 6, uu.light[i].position_eye, uu.self_shadow_scale);
                if (sat) f |= kSelfShadowSaturated << i;
            }
        }
        if (!Deriv || uu.filter != pl::TexFilter::trilinear) return f;
        const auto proves = [&](const pl::KernelMips& m) {
            return m.count > 1 && magnifies(b, kLay.uv, m.level[0].width, m.level[0].height);
        };
        if (has(pl::kFeatNormalMap) && proves(uu.normal_map_mips)) f |= kMagnifiesNormalMap;
        if (has(pl::kFeatBaseTexture) && proves(uu.base_texture_mips)) f |= kMagnifiesBaseTexture;
        return f;
    }
    static bool proved_fact(const Block&, std::uint32_t) { return false; }
    static bool proved_fact(const Lazy& in, std::uint32_t bit) { return (in.facts & bit) != 0; }

    // Forced inline into the shader: GCC left the trilinear texel-matrix fetch out of line
    // once it had two branches (the texels then came back through memory).
    // d: prepare()'s dims of t, which is m.level[0] too (render.cpp's kernel_mips).
    template <int NC, class B, class D>
    PIXLIT_PP_SHADE_INLINE static void fetch(const pl::KernelUniforms& uu, const pl::KernelTexture& t, const D& d,
                                             const pl::KernelMips& m, const B& in, F* out, std::uint32_t magnify_bit) {
        if constexpr (Deriv) {
            // Proved for the chunk (row_facts sets the bit for trilinear draws only):
            // fetch_float_mip's level-0 branch without the lod, and without reloading the
            // filter on every block. u and v are formed in each branch: formed before it, GCC
            // stored them on every block for the mip branch's by-reference call.
            if (proved_fact(in, magnify_bit)) {
                bilinear_float<NC, true>(m.level[0], d, load_v(in, kLay.uv), load_v(in, kLay.uv + 1), out);
                return;
            }
        }
        const F tu = load_v(in, kLay.uv), tv = load_v(in, kLay.uv + 1);
        if constexpr (Deriv) {
            if (uu.filter == pl::TexFilter::trilinear) {
                fetch_float_mip<NC>(m, in, kLay.uv, tu, tv, out);
                return;
            }
        }
        fetch_float<NC>(t, d, uu.filter, tu, tv, out);
    }

    // A LazyBlock reaches only the float texel-matrix and surface-local paths (kLazyVaryings).
    PIXLIT_PP_SHADE_INLINE void shade(const Lazy& in, Out& out) const {
        if constexpr (kLazyVaryings) shade_float(in, out);
    }
    PIXLIT_PP_SHADE_INLINE void shade(const Block& in, Out& out) const {
        if constexpr (K.path == pl::Path::per_vertex) shade_per_vertex(in, out);
        else if constexpr (K.path == pl::Path::reference) shade_reference(in, out);
        else if constexpr (kInt) shade_combiners<Code>(*u, in, out);
        else shade_float(in, out);
    }

    template <class B>
    void finish_float(const B& in, F pri[3], F sec[3], Out& out) const {
        if constexpr (has(pl::kFeatBaseTexture)) {
            for (int c = 0; c < 3; ++c) {
                pri[c] = clamp01(pri[c]);
                sec[c] = clamp01(sec[c]);
            }
            F tex[4];
            fetch<4>(*u, u->base_texture, shader_dims(*u, 1), u->base_texture_mips, in, tex, kMagnifiesBaseTexture);
            const F k = splat(1.0f / 255.0f);
            for (int c = 0; c < 3; ++c) {
                if constexpr (has(pl::kFeatSeparateSpecular)) pri[c] = pri[c] * (tex[c] * k) + sec[c];
                else pri[c] = clamp01(pri[c] + sec[c]) * (tex[c] * k);
            }
            const F alpha = splat(u->alpha) * (tex[3] * k);
            simd::store(out.r, clamp01(pri[0]));
            simd::store(out.g, clamp01(pri[1]));
            simd::store(out.b, clamp01(pri[2]));
            simd::store(out.a, clamp01(alpha));
        } else {
            // The stored value is min(clamp01(p) + clamp01(s), 1), formed as
            // min(max(p, 0) + max(s, 0), 1): the same float. max(x, 0) is +0..+inf, never NaN
            // or -0 (max(a, b) is a > b ? a : b on every ISA), so the sum is never NaN and a
            // max of the sum is not needed. Where both maxima are <= 1 their minima with 1
            // return them unchanged; where one is > 1 the original sum is >= 1 and the new one
            // > 1 (round to nearest is monotone, the other term >= +0), and both give 1.
            // alpha's clamp is prepare()'s (alpha_clamped): the same lane operations on the
            // same uniform.
            for (int c = 0; c < 3; ++c)
                pri[c] = simd::min(simd::max(pri[c], splat(0.0f)) + simd::max(sec[c], splat(0.0f)), splat(1.0f));
            simd::store(out.r, pri[0]);
            simd::store(out.g, pri[1]);
            simd::store(out.b, pri[2]);
            simd::store(out.a, splat(u->alpha_clamped));
        }
    }

    void shade_per_vertex(const Block& in, Out& out) const {
        F pri[3], sec[3];
        for (int c = 0; c < 3; ++c) {
            pri[c] = load_v(in, kLay.primary + c);
            sec[c] = kLay.secondary >= 0 ? load_v(in, kLay.secondary + c) : splat(0.0f);
        }
        finish_float(in, pri, sec, out);
    }

    template <class B>
    PIXLIT_PP_SHADE_INLINE void shade_float(const B& in, Out& out) const {
        // Texel dots take the surface-local forms: n the decoded texel, l and h the texel-space
        // vectors (not renormalised: rung none), the self-shadow term l.z.
        constexpr bool kTm = K.path == pl::Path::texel_matrix && !kDots;
        constexpr bool kDeferN = (K.rung == pl::Rung::float_exact || K.rung == pl::Rung::float_fast) &&
                                 (kTm || has(pl::kFeatNormalMap));
        const PreparedUniforms& uu = *u;
        // Normal, geometric normal (self-shadowing), view vector, in the path's space.
        V3 n, n_geom, view;
        // Texel matrix: the interpolated N row, normalised (n_geom) only when a light's
        // self-shadow term is not saturated on the whole block.
        V3 n_row{splat(0.0f), splat(0.0f), splat(0.0f)};
        bool have_n_geom = !kTm;
        V3 p_eye{splat(0.0f), splat(0.0f), splat(0.0f)};
        // The float rungs keep n unnormalised and scale its dot products by n_inv = 1 / |n|:
        // the square root and divide then run beside the dot products instead of before them
        // (the kernel is bound by this dependency chain, not by its operation count). Against
        // dot(n / |n|, l) this is one rounding moved: <= 2 ulp of the product.
        F n_inv = splat(1.0f);
        if constexpr (kTm) {
            // Texels first in program order: the frame rows, T', B', N' and S below do not
            // depend on them, so the core still forms them while the gather is in flight,
            // but they are not live across it (with paired lanes they were 24 ymm values,
            // spilled and reloaded on every block).
            F tx[3];
            if constexpr (has(pl::kFeatNormalMap))
                fetch<3>(uu, uu.normal_map, shader_dims(uu, 0), uu.normal_map_mips, in, tx, kMagnifiesNormalMap);
            const V3 t_row = load_v3(in, kLay.frame);
            const V3 b_row = load_v3(in, kLay.frame + 3);
            n_row = load_v3(in, kLay.frame + 6);
            if constexpr (kNeedsPosition) p_eye = load_v3(in, kLay.position);
            n_geom = n_row;
            have_n_geom = K.rung == pl::Rung::none;
            if constexpr (has(pl::kFeatNormalMap)) {
                // n = T (2 tx - 255) / 255 + B (..) + N (..) as (T' tx0 + B' tx1) + (N' tx2 - S),
                // T' = T 2/255, S = T + B + N: T', B', N' and S do not depend on the texels,
                // leaving 3 dependent operations after them (6 in the decode-then-transform
                // form). Terms are <= 2 |row|: 4 more roundings of <= 2^-23 |row| each, < 1e-6
                // relative on a normal of length ~1 (0.0003 of an 8-bit step even after the
                // specular exponent's amplification by 128).
                const F k2 = splat(2.0f / 255.0f);
                const V3 tp = scale(t_row, k2), bp = scale(b_row, k2), np = scale(n_row, k2);
                const V3 sum = add(add(t_row, b_row), n_row);
                n = {(tp.x * tx[0] + bp.x * tx[1]) + (np.x * tx[2] - sum.x),
                     (tp.y * tx[0] + bp.y * tx[1]) + (np.y * tx[2] - sum.y),
                     (tp.z * tx[0] + bp.z * tx[1]) + (np.z * tx[2] - sum.z)};
            } else {
                n = n_row;
            }
            if constexpr (kDeferN) n_inv = inv_length<K.rung>(n);
            else n = renorm<K.rung>(uu, n);
            if constexpr (has(pl::kFeatLocalViewer))
                view = normalize_float<pl::Rung::float_exact>({-p_eye.x, -p_eye.y, -p_eye.z});
            else
                view = {splat(0.0f), splat(0.0f), splat(1.0f)};
        } else {
            n_geom = {splat(0.0f), splat(0.0f), splat(1.0f)};
            if constexpr (has(pl::kFeatNormalMap)) {
                F tx[3];
                fetch<3>(uu, uu.normal_map, shader_dims(uu, 0), uu.normal_map_mips, in, tx, kMagnifiesNormalMap);
                // (2 t - 255) / 255 as t (2 / 255) - 1, one operation fewer a channel: within
                // 3e-7 of the exact decode (2/255's and the product's roundings on a value
                // <= 2, the subtraction's on one <= 1).
                const F k2 = splat(2.0f / 255.0f), one = splat(1.0f);
                n = {tx[0] * k2 - one, tx[1] * k2 - one, tx[2] * k2 - one};
                // The map's normals are unit up to 8-bit rounding and filtering: the exact
                // rungs renormalise them, the hardware rungs use them as fetched.
                if constexpr (kDeferN) n_inv = inv_length<K.rung>(n);
            } else {
                n = n_geom;
            }
            if constexpr (kDots) view = {splat(0.0f), splat(0.0f), splat(1.0f)};   // not read
            else view = renorm<K.rung>(uu, load_v3(in, kLay.view));
        }

        F pri[3] = {lane_uniform(uu, 0, uu.base_directional[0]), lane_uniform(uu, 1, uu.base_directional[1]),
                    lane_uniform(uu, 2, uu.base_directional[2])};
        F sec[3] = {splat(0.0f), splat(0.0f), splat(0.0f)};
        for (int i = 0; i < K.light_count; ++i) {
            const pl::KernelLight& lt = uu.light[i];
            const int lr = kLaneLight + kLaneLightRows * i;
            V3 l;
            F att = splat(1.0f);
            if constexpr (kTm) {
                if (positional(i)) {
                    const V3 d{splat(lt.position_eye[0]) - p_eye.x, splat(lt.position_eye[1]) - p_eye.y,
                               splat(lt.position_eye[2]) - p_eye.z};
                    const F d2 = simd::max(dot(d, d), splat(kMinLength2));
                    const F inv_len = splat(1.0f) / simd::sqrt(d2);
                    l = K.rung == pl::Rung::float_fast ? scale(d, rsqrt_fast1(d2))
                        : K.rung == pl::Rung::cube_map ? normalize_cube(uu, d)
                                                       : scale(d, inv_len);
                    if constexpr (has(pl::kFeatPerPixelAttenuation)) {
                        if constexpr (has(pl::kFeatAttenuation)) {
                            const F dist = d2 * inv_len;
                            att = splat(1.0f) / (splat(lt.k0) + splat(lt.k1) * dist + splat(lt.k2) * d2);
                        }
                        if constexpr (has(pl::kFeatSpot)) {
                            if (lt.cos_cutoff > -1.0f) {
                                const V3 s{splat(lt.spot_direction_eye[0]), splat(lt.spot_direction_eye[1]),
                                           splat(lt.spot_direction_eye[2])};
                                const V3 le = scale(d, inv_len);
                                const F c = -dot(le, s);
                                const F sp = pow_uniform(simd::max(c, splat(0.0f)), lt.spot_exponent, lt.spot_exponent_int);
                                att = att * simd::select(c >= splat(lt.cos_cutoff), sp, splat(0.0f));
                            }
                        }
                    } else if (kLay.atten[i] >= 0) {
                        att = load_v(in, kLay.atten[i]);
                    }
                } else {
                    l = {lane_uniform(uu, lr, lt.position_eye[0]), lane_uniform(uu, lr + 1, lt.position_eye[1]),
                         lane_uniform(uu, lr + 2, lt.position_eye[2])};
                }
            } else {
                l = renorm<K.rung>(uu, load_v3(in, kLay.light[i]));
                if (positional(i) && kLay.atten[i] >= 0) att = load_v(in, kLay.atten[i]);
            }
            const F ndl = kDeferN ? dot(n, l) * n_inv : dot(n, l);
            F lit = simd::max(ndl, splat(0.0f));
            F ss = splat(1.0f);
            // ss is exactly 1 (no self-shadowing, or saturated): its products are skipped
            // (x 1 is x, NaNs included), which GCC cannot see once ss is a phi of 1 and the
            // computed term (2 multiplies a block less).
            bool ss_one = true;
            if constexpr (has(pl::kFeatSelfShadow)) {
                // s = clamp(scale * L . N / |N|, 0, 1) is exactly 1 on every covered lane when
                // scale^2 (L . N)^2 >= |N|^2 (1 + 2^-10) and L . N > 0: the rounding of the
                // normalised form (a few ulp, amplified by cancellation at most
                // |N| / (L . N) <= scale <= 64 times: < 2e-5) is far below the 2^-11 margin,
                // so the block skips N's normalisation and gets the bits it would have computed.
                // The chunk's proof first: self_shadow_saturates holds only for 0 < scale <= 64,
                // so a block with the fact set skips the per-block tests of the scale (the
                // uniforms are reloaded on every block: the colour stores may alias them).
                bool saturated = false;
                if ((kTm || kDots) && K.rung == pl::Rung::none && proved_fact(in, kSelfShadowSaturated << i)) {
                    saturated = true;   // clamp01 of a product >= 1 (self_shadow_unit)
                } else if (!have_n_geom && proved_fact(in, kSelfShadowSaturated << i)) {
                    saturated = true;   // proved for the chunk (self_shadow_saturates)
                } else if (!have_n_geom && uu.self_shadow_scale > 0.0f && uu.self_shadow_scale <= 64.0f) {
                    const F scl = splat(uu.self_shadow_scale);
                    // Formed here, not with the rows: it is not live across the fetch.
                    const F n_row_len2 = dot(n_row, n_row);
                    const F dr = dot(n_row, l);
                    const F t = scl * dr;
                    const M sat = (dr > splat(0.0f)) & (t * t >= n_row_len2 * splat(1.0f + 1.0f / 1024.0f)) &
                                  (n_row_len2 >= splat(1e-20f));
                    saturated = (simd::movemask(sat) & in.mask) == in.mask;
                }
                ss_one = saturated;
                if (!saturated) {
                    if (!have_n_geom) {
                        n_geom = normalize_float<pl::Rung::float_exact>(n_row);
                        have_n_geom = true;
                    }
                    // Surface-local n_geom is (0, 0, 1): its dot is (0 l.x + 0 l.y) + l.z,
                    // which is l.z for finite l.x, l.y except that -0 may become +0, and
                    // clamp01's max(x, 0) gives +0 for either zero on every ISA.
                    ss = clamp01(splat(uu.self_shadow_scale) * (kTm ? dot(n_geom, l) : l.z));
                }
            }
            if (!ss_one) lit = lit * ss;
            for (int c = 0; c < 3; ++c) {
                const F diffuse = lit * lane_uniform(uu, lr + 6 + c, lt.diffuse[c]);
                if (positional(i)) pri[c] = pri[c] + att * (lane_uniform(uu, lr + 3 + c, lt.ambient[c]) + diffuse);
                else pri[c] = pri[c] + diffuse;   // its ambient is in base_directional
            }
            if constexpr (has(pl::kFeatSpecular)) {
                // H is formed per pixel from the (renormalised) L and V; with rung none it is
                // normalised exactly, since it is not an interpolated vector here. Texel dots
                // read the rows' dots with the per-draw H (render.cpp, normalised there).
                V3 h;
                if constexpr (kDots) h = load_v3(in, kLay.half[i]);
                else if (constant_half(i))
                    h = {lane_uniform(uu, lr + 12, uu.half_eye[i][0]), lane_uniform(uu, lr + 13, uu.half_eye[i][1]),
                         lane_uniform(uu, lr + 14, uu.half_eye[i][2])};
                else h = half_vector(uu, l, view);
                const F ndh = simd::max(kDeferN ? dot(n, h) * n_inv : dot(n, h), splat(0.0f));
                F sp = pow_uniform(ndh, uu.shininess, uu.shininess_int);
                sp = zero_unless(ndl > splat(0.0f), (ss_one ? sp : sp * ss) * att);
                // The first light's term is sec's value: 0 + x differs from x only for
                // x = -0, which finish_float's clamp (max(x, 0)) turns into +0 either way,
                // so the bytes and the clamped floats are the same.
                for (int c = 0; c < 3; ++c) {
                    const F spec = lane_uniform(uu, lr + 9 + c, lt.specular[c]);
                    sec[c] = i == 0 ? sp * spec : sec[c] + sp * spec;
                }
            }
        }
        finish_float(in, pri, sec, out);
    }

    // ---- reference: double, per lane --------------------------------------------------------
    static double fetch_channel_ref(const pl::KernelTexture& t, pl::TexFilter filter, double uu,
                                    double vv, int c) {
        const auto texel = [&](std::int32_t x, std::int32_t y) {
            // Byte c of the texel: rgba8 is the bytes R, G, B, A on every host.
            const auto* p = reinterpret_cast<const std::uint8_t*>(
                t.texels + static_cast<std::size_t>(y) * static_cast<std::size_t>(t.stride_texels) + static_cast<std::size_t>(x));
            return static_cast<double>(p[c]);
        };
        const double fu = uu - std::floor(uu), fv = vv - std::floor(vv);
        if (filter == pl::TexFilter::nearest) {
            std::int32_t x = static_cast<std::int32_t>(fu * t.width), y = static_cast<std::int32_t>(fv * t.height);
            x = x > t.width - 1 ? t.width - 1 : x;
            y = y > t.height - 1 ? t.height - 1 : y;
            return texel(x, y);
        }
        const double x = fu * t.width - 0.5, y = fv * t.height - 0.5;
        const double xf = std::floor(x), yf = std::floor(y);
        const double ax = x - xf, ay = y - yf;
        std::int32_t x0 = static_cast<std::int32_t>(xf), y0 = static_cast<std::int32_t>(yf);
        x0 = x0 < 0 ? x0 + t.width : x0;
        y0 = y0 < 0 ? y0 + t.height : y0;
        const std::int32_t x1 = x0 + 1 >= t.width ? 0 : x0 + 1, y1 = y0 + 1 >= t.height ? 0 : y0 + 1;
        const double top = texel(x0, y0) * (1 - ax) + texel(x1, y0) * ax;
        const double bot = texel(x0, y1) * (1 - ax) + texel(x1, y1) * ax;
        return top * (1 - ay) + bot * ay;
    }

    // Channel c of the filtered texture at lane `lane`: fetch_channel_ref, or for trilinear
    // draws fetch_float_mip's levels and weights in double (lod from the same derivatives).
    static double fetch_ref(const pl::KernelUniforms& uu, const pl::KernelTexture& t, const pl::KernelMips& m,
                            const Block& in, int lane, int c) {
        const std::size_t li = static_cast<std::size_t>(lane);
        const std::size_t s = static_cast<std::size_t>(kLay.uv);
        const double tu = static_cast<double>(in.v[s][li]), tv = static_cast<double>(in.v[s + 1][li]);
        if (!Deriv || uu.filter != pl::TexFilter::trilinear || m.count <= 1)
            return fetch_channel_ref(t, uu.filter == pl::TexFilter::nearest ? pl::TexFilter::nearest : pl::TexFilter::bilinear,
                                     tu, tv, c);
        const double w = t.width, h = t.height;
        const double ax = static_cast<double>(in.dvdx[s][li]) * w, bx = static_cast<double>(in.dvdx[s + 1][li]) * h;
        const double ay = static_cast<double>(in.dvdy[s][li]) * w, by = static_cast<double>(in.dvdy[s + 1][li]) * h;
        const double rx = ax * ax + bx * bx, ry = ay * ay + by * by;
        const double rho2 = rx > ry ? rx : ry;
        if (!(rho2 > 1.0) || !(rho2 <= 3.4028234663852886e38))
            return fetch_channel_ref(m.level[0], pl::TexFilter::bilinear, tu, tv, c);
        const double top = m.count - 1;
        double lod = 0.5 * std::log2(rho2);
        lod = lod < top ? lod : top;
        const double fl = std::floor(lod);
        const auto d = static_cast<std::int32_t>(fl);
        const double lo = fetch_channel_ref(m.level[static_cast<std::size_t>(d)], pl::TexFilter::bilinear, tu, tv, c);
        if (d + 1 > m.count - 1 || lod == fl) return lo;
        const double hi = fetch_channel_ref(m.level[static_cast<std::size_t>(d) + 1], pl::TexFilter::bilinear, tu, tv, c);
        return lo + (hi - lo) * (lod - fl);
    }

    void shade_reference(const Block& in, Out& out) const {
        const pl::KernelUniforms& uu = *u;
        const auto V = [&](std::int32_t slot, int lane) {
            return static_cast<double>(in.v[static_cast<std::size_t>(slot)][static_cast<std::size_t>(lane)]);
        };
        const auto norm = [](double v[3]) {
            const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            if (l > 0) for (int k = 0; k < 3; ++k) v[k] /= l;
        };
        const auto clampd = [](double x) { return x < 0 ? 0.0 : (x > 1 ? 1.0 : x); };
        for (int i = 0; i < kN; ++i) {
            double p[3], tr[3], br[3], nr[3], n[3], ng[3];
            for (int k = 0; k < 3; ++k) {
                p[k] = kNeedsPosition ? V(uu.layout.position + k, i) : 0.0;
                tr[k] = V(uu.layout.frame + k, i);
                br[k] = V(uu.layout.frame + 3 + k, i);
                nr[k] = V(uu.layout.frame + 6 + k, i);
                ng[k] = nr[k];
            }
            norm(ng);
            if (has(pl::kFeatNormalMap)) {
                double m[3];
                for (int c = 0; c < 3; ++c) m[c] = (2.0 * fetch_ref(uu, uu.normal_map, uu.normal_map_mips, in, i, c) - 255.0) / 255.0;
                for (int k = 0; k < 3; ++k) n[k] = tr[k] * m[0] + br[k] * m[1] + nr[k] * m[2];
            } else {
                for (int k = 0; k < 3; ++k) n[k] = nr[k];
            }
            norm(n);
            double view[3] = {0, 0, 1};
            if (has(pl::kFeatLocalViewer)) {
                for (int k = 0; k < 3; ++k) view[k] = -p[k];
                norm(view);
            }
            double pri[3], sec[3] = {0, 0, 0};
            for (int c = 0; c < 3; ++c) pri[c] = static_cast<double>(uu.base[c]);
            for (int li = 0; li < K.light_count; ++li) {
                const pl::KernelLight& lt = uu.light[li];
                double l[3], att = 1.0;
                if (positional(li)) {
                    for (int k = 0; k < 3; ++k) l[k] = static_cast<double>(lt.position_eye[k]) - p[k];
                    const double d = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
                    norm(l);
                    if (has(pl::kFeatAttenuation))
                        att = 1.0 / (static_cast<double>(lt.k0) + static_cast<double>(lt.k1) * d +
                                     static_cast<double>(lt.k2) * d * d);
                    if (has(pl::kFeatSpot) && lt.cos_cutoff > -1.0f) {
                        const double c = -(l[0] * static_cast<double>(lt.spot_direction_eye[0]) +
                                           l[1] * static_cast<double>(lt.spot_direction_eye[1]) +
                                           l[2] * static_cast<double>(lt.spot_direction_eye[2]));
                        att *= c >= static_cast<double>(lt.cos_cutoff)
                                   ? std::pow(c > 0 ? c : 0.0, static_cast<double>(lt.spot_exponent))
                                   : 0.0;
                    }
                } else {
                    for (int k = 0; k < 3; ++k) l[k] = static_cast<double>(lt.position_eye[k]);
                }
                const double ndl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
                double ss = 1.0;
                if (has(pl::kFeatSelfShadow))
                    ss = clampd(static_cast<double>(uu.self_shadow_scale) * (ng[0] * l[0] + ng[1] * l[1] + ng[2] * l[2]));
                const double lit = (ndl > 0 ? ndl : 0.0) * ss;
                for (int c = 0; c < 3; ++c)
                    pri[c] += att * (static_cast<double>(lt.ambient[c]) + lit * static_cast<double>(lt.diffuse[c]));
                if (has(pl::kFeatSpecular) && ndl > 0) {
                    double h[3] = {l[0] + view[0], l[1] + view[1], l[2] + view[2]};
                    norm(h);
                    const double ndh = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
                    const double sp = (uu.shininess == 0.0f ? 1.0 : std::pow(ndh > 0 ? ndh : 0.0, static_cast<double>(uu.shininess))) * ss * att;
                    for (int c = 0; c < 3; ++c) sec[c] += sp * static_cast<double>(lt.specular[c]);
                }
            }
            double alpha = static_cast<double>(uu.alpha);
            double rgb[3];
            for (int c = 0; c < 3; ++c) {
                pri[c] = clampd(pri[c]);
                sec[c] = clampd(sec[c]);
            }
            if (has(pl::kFeatBaseTexture)) {
                double tex[4];
                for (int c = 0; c < 4; ++c) tex[c] = fetch_ref(uu, uu.base_texture, uu.base_texture_mips, in, i, c) / 255.0;
                for (int c = 0; c < 3; ++c)
                    rgb[c] = has(pl::kFeatSeparateSpecular) ? clampd(pri[c] * tex[c] + sec[c]) : clampd(pri[c] + sec[c]) * tex[c];
                alpha *= tex[3];
            } else {
                for (int c = 0; c < 3; ++c) rgb[c] = clampd(pri[c] + sec[c]);
            }
            out.r[i] = static_cast<float>(rgb[0]);
            out.g[i] = static_cast<float>(rgb[1]);
            out.b[i] = static_cast<float>(rgb[2]);
            out.a[i] = static_cast<float>(clampd(alpha));
        }
    }
};

}  // namespace pp_kernel
