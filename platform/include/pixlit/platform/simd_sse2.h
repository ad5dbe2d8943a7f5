// pixlit lane API, SSE2 backend (4 lanes, x86-64 baseline; no SSE3/SSSE3/SSE4.1 instruction).
// Semantics: see simd_scalar.h; every function gives the scalar backend's bits.
// Emulated because SSE2 lacks them (cost in brackets): I32 mullo (2 pmuludq + 3 shuffles),
// I32 min/max/abs, floor/ceil (convert round trip + fix-up), mulhrs (widen to 32 bits),
// partial/masked stores and gathers (per lane).
// round_i32 and to_f32 use MXCSR rounding, which must be the default round-to-nearest-even
// (it is unless the application changes it); the scalar backend makes the same assumption.
#ifndef PIXLIT_PLATFORM_SIMD_SSE2_H
#define PIXLIT_PLATFORM_SIMD_SSE2_H

#include <emmintrin.h>

#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_scalar.h"  // PIXLIT_SIMD_TU_NS, PIXLIT_SIMD_INLINE

#if !defined(__SSE2__)
#error "simd_sse2.h needs a translation unit compiled for SSE2"
#endif

namespace pixlit::simd::sse2 {

inline constexpr Isa kIsa = Isa::sse2;
inline constexpr int kLanes = 4;
inline constexpr bool kFlushesDenormals = false;

struct F32 { __m128 v; };
struct I32 { __m128i v; };
struct M32 { __m128i v; };
struct I16 { __m128i v; };

inline namespace PIXLIT_SIMD_TU_NS {

// ---- memory ----
PIXLIT_SIMD_INLINE F32 load_f32(const float* p) { return {_mm_loadu_ps(p)}; }
PIXLIT_SIMD_INLINE I32 load_i32(const std::int32_t* p) { return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))}; }
PIXLIT_SIMD_INLINE I16 load_i16(const std::int16_t* p) { return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))}; }
PIXLIT_SIMD_INLINE I32 load_bytes(const void* p) { return {_mm_loadu_si128(static_cast<const __m128i*>(p))}; }
PIXLIT_SIMD_INLINE void store(float* p, F32 a) { _mm_storeu_ps(p, a.v); }
PIXLIT_SIMD_INLINE void store(std::int32_t* p, I32 a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a.v); }
PIXLIT_SIMD_INLINE void store(std::int16_t* p, I16 a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a.v); }
PIXLIT_SIMD_INLINE void store_bytes(void* p, I32 a) { _mm_storeu_si128(static_cast<__m128i*>(p), a.v); }

namespace detail {
PIXLIT_SIMD_INLINE int clamp_lanes(int n) { return n < 0 ? 0 : (n > kLanes ? kLanes : n); }
}  // namespace detail

PIXLIT_SIMD_INLINE F32 load_partial_f32(const float* p, int n) {
    float t[kLanes] = {0.0f, 0.0f, 0.0f, 0.0f};
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) t[i] = p[i];
    return {_mm_loadu_ps(t)};
}
PIXLIT_SIMD_INLINE I32 load_partial_i32(const std::int32_t* p, int n) {
    std::int32_t t[kLanes] = {0, 0, 0, 0};
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) t[i] = p[i];
    return load_i32(t);
}
PIXLIT_SIMD_INLINE void store_partial(float* p, F32 a, int n) {
    float t[kLanes];
    _mm_storeu_ps(t, a.v);
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) p[i] = t[i];
}
PIXLIT_SIMD_INLINE void store_partial(std::int32_t* p, I32 a, int n) {
    std::int32_t t[kLanes];
    store(t, a);
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) p[i] = t[i];
}
PIXLIT_SIMD_INLINE void store_masked(float* p, M32 m, F32 a) {
    // Per lane: maskmovdqu would be a non-temporal byte-masked store (slow, weakly ordered).
    float t[kLanes];
    _mm_storeu_ps(t, a.v);
    const int bits = _mm_movemask_ps(_mm_castsi128_ps(m.v));
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1) p[i] = t[i];
}
PIXLIT_SIMD_INLINE void store_masked(std::int32_t* p, M32 m, I32 a) {
    std::int32_t t[kLanes];
    store(t, a);
    const int bits = _mm_movemask_ps(_mm_castsi128_ps(m.v));
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1) p[i] = t[i];
}
PIXLIT_SIMD_INLINE I32 load_u8(const std::uint8_t* p) {
    int w;
    std::memcpy(&w, p, sizeof w);
    const __m128i z = _mm_setzero_si128();
    return {_mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(w), z), z)};
}
PIXLIT_SIMD_INLINE I32 load_u16(const std::uint16_t* p) {
    return {_mm_unpacklo_epi16(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)), _mm_setzero_si128())};
}
PIXLIT_SIMD_INLINE void store_u8(std::uint8_t* p, I32 a) {
    // After the mask every lane is in [0, 255], so the saturating packs change nothing.
    const __m128i b = _mm_and_si128(a.v, _mm_set1_epi32(0xFF));
    const __m128i w = _mm_packus_epi16(_mm_packs_epi32(b, b), _mm_setzero_si128());
    const int x = _mm_cvtsi128_si32(w);
    std::memcpy(p, &x, sizeof x);
}
PIXLIT_SIMD_INLINE void store_u16(std::uint16_t* p, I32 a) {
    // Sign-extending the low half first makes the saturating pack an exact truncation.
    const __m128i s = _mm_srai_epi32(_mm_slli_epi32(a.v, 16), 16);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(p), _mm_packs_epi32(s, s));
}

// ---- construction ----
PIXLIT_SIMD_INLINE F32 set1_f32(float x) { return {_mm_set1_ps(x)}; }
PIXLIT_SIMD_INLINE I32 set1_i32(std::int32_t x) { return {_mm_set1_epi32(x)}; }
PIXLIT_SIMD_INLINE I16 set1_i16(std::int16_t x) { return {_mm_set1_epi16(x)}; }
PIXLIT_SIMD_INLINE I32 iota_i32(std::int32_t base) {
    return {_mm_add_epi32(_mm_set1_epi32(base), _mm_setr_epi32(0, 1, 2, 3))};
}
PIXLIT_SIMD_INLINE F32 iota_f32(float base) {
    return {_mm_add_ps(_mm_set1_ps(base), _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f))};
}
PIXLIT_SIMD_INLINE M32 mask_true() { return {_mm_set1_epi32(-1)}; }
PIXLIT_SIMD_INLINE M32 mask_false() { return {_mm_setzero_si128()}; }
PIXLIT_SIMD_INLINE M32 mask_first_n(int n) {
    return {_mm_cmpgt_epi32(_mm_set1_epi32(n), _mm_setr_epi32(0, 1, 2, 3))};
}
PIXLIT_SIMD_INLINE M32 mask_from_bits(unsigned bits) {
    const __m128i lane_bit = _mm_setr_epi32(1, 2, 4, 8);
    const __m128i b = _mm_set1_epi32(static_cast<int>(bits & 0xFu));
    return {_mm_cmpeq_epi32(_mm_and_si128(b, lane_bit), lane_bit)};
}

// ---- F32 arithmetic ----
PIXLIT_SIMD_INLINE F32 operator+(F32 a, F32 b) { return {_mm_add_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a, F32 b) { return {_mm_sub_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator*(F32 a, F32 b) { return {_mm_mul_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator/(F32 a, F32 b) { return {_mm_div_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 min(F32 a, F32 b) { return {_mm_min_ps(a.v, b.v)}; }  // a < b ? a : b
PIXLIT_SIMD_INLINE F32 max(F32 a, F32 b) { return {_mm_max_ps(a.v, b.v)}; }  // a > b ? a : b
PIXLIT_SIMD_INLINE F32 abs(F32 a) { return {_mm_and_ps(a.v, _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF)))}; }
PIXLIT_SIMD_INLINE F32 neg(F32 a) { return {_mm_xor_ps(a.v, _mm_castsi128_ps(_mm_set1_epi32(INT32_MIN)))}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a) { return neg(a); }
PIXLIT_SIMD_INLINE F32 sqrt(F32 a) { return {_mm_sqrt_ps(a.v)}; }
PIXLIT_SIMD_INLINE F32 floor(F32 a) {
    // |a| < 2^23: truncate through int32 and step down where that rounded up. OR-ing a's sign
    // back in only matters for -0 (every other negative result is already negative).
    // Otherwise (large, Inf, NaN) a is already integral and is returned as is.
    const __m128 sign = _mm_castsi128_ps(_mm_set1_epi32(INT32_MIN));
    const __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(a.v));
    const __m128 down = _mm_and_ps(_mm_cmpgt_ps(t, a.v), _mm_set1_ps(1.0f));
    const __m128 f = _mm_or_ps(_mm_sub_ps(t, down), _mm_and_ps(a.v, sign));
    const __m128 small = _mm_cmplt_ps(_mm_andnot_ps(sign, a.v), _mm_set1_ps(8388608.0f));
    return {_mm_or_ps(_mm_and_ps(small, f), _mm_andnot_ps(small, a.v))};
}
PIXLIT_SIMD_INLINE F32 ceil(F32 a) { return neg(floor(neg(a))); }

// ---- comparisons ----
PIXLIT_SIMD_INLINE M32 operator==(F32 a, F32 b) { return {_mm_castps_si128(_mm_cmpeq_ps(a.v, b.v))}; }
PIXLIT_SIMD_INLINE M32 operator!=(F32 a, F32 b) { return {_mm_castps_si128(_mm_cmpneq_ps(a.v, b.v))}; }
PIXLIT_SIMD_INLINE M32 operator<(F32 a, F32 b) { return {_mm_castps_si128(_mm_cmplt_ps(a.v, b.v))}; }
PIXLIT_SIMD_INLINE M32 operator<=(F32 a, F32 b) { return {_mm_castps_si128(_mm_cmple_ps(a.v, b.v))}; }
PIXLIT_SIMD_INLINE M32 operator>(F32 a, F32 b) { return {_mm_castps_si128(_mm_cmpgt_ps(a.v, b.v))}; }
PIXLIT_SIMD_INLINE M32 operator>=(F32 a, F32 b) { return {_mm_castps_si128(_mm_cmpge_ps(a.v, b.v))}; }

PIXLIT_SIMD_INLINE M32 operator~(M32 a) { return {_mm_xor_si128(a.v, _mm_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE M32 operator&(M32 a, M32 b) { return {_mm_and_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator|(M32 a, M32 b) { return {_mm_or_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator^(M32 a, M32 b) { return {_mm_xor_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 andnot(M32 a, M32 b) { return {_mm_andnot_si128(a.v, b.v)}; }

PIXLIT_SIMD_INLINE M32 operator==(I32 a, I32 b) { return {_mm_cmpeq_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator!=(I32 a, I32 b) { return ~(a == b); }
PIXLIT_SIMD_INLINE M32 operator<(I32 a, I32 b) { return {_mm_cmplt_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator>(I32 a, I32 b) { return {_mm_cmpgt_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator<=(I32 a, I32 b) { return ~(a > b); }
PIXLIT_SIMD_INLINE M32 operator>=(I32 a, I32 b) { return ~(a < b); }

// ---- masks ----
PIXLIT_SIMD_INLINE F32 select(M32 m, F32 a, F32 b) {
    const __m128 mf = _mm_castsi128_ps(m.v);
    return {_mm_or_ps(_mm_and_ps(mf, a.v), _mm_andnot_ps(mf, b.v))};
}
PIXLIT_SIMD_INLINE I32 select(M32 m, I32 a, I32 b) {
    return {_mm_or_si128(_mm_and_si128(m.v, a.v), _mm_andnot_si128(m.v, b.v))};
}
PIXLIT_SIMD_INLINE unsigned movemask(M32 m) {
    return static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(m.v)));
}
PIXLIT_SIMD_INLINE bool any(M32 m) { return movemask(m) != 0; }
PIXLIT_SIMD_INLINE bool all(M32 m) { return movemask(m) == 0xFu; }
PIXLIT_SIMD_INLINE bool none(M32 m) { return movemask(m) == 0; }

// ---- I32 arithmetic ----
PIXLIT_SIMD_INLINE I32 operator+(I32 a, I32 b) { return {_mm_add_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a, I32 b) { return {_mm_sub_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a) { return {_mm_sub_epi32(_mm_setzero_si128(), a.v)}; }
PIXLIT_SIMD_INLINE I32 mullo(I32 a, I32 b) {
    // The low 32 bits of the unsigned and the signed product are the same.
    const __m128i even = _mm_mul_epu32(a.v, b.v);
    const __m128i odd = _mm_mul_epu32(_mm_srli_si128(a.v, 4), _mm_srli_si128(b.v, 4));
    return {_mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                               _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)))};
}
PIXLIT_SIMD_INLINE I32 min(I32 a, I32 b) { return select(a > b, b, a); }
PIXLIT_SIMD_INLINE I32 max(I32 a, I32 b) { return select(a > b, a, b); }
PIXLIT_SIMD_INLINE I32 abs(I32 a) {
    const __m128i s = _mm_srai_epi32(a.v, 31);
    return {_mm_sub_epi32(_mm_xor_si128(a.v, s), s)};
}

// ---- bitwise ----
PIXLIT_SIMD_INLINE I32 operator&(I32 a, I32 b) { return {_mm_and_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator|(I32 a, I32 b) { return {_mm_or_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator^(I32 a, I32 b) { return {_mm_xor_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator~(I32 a) { return {_mm_xor_si128(a.v, _mm_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE I32 andnot(I32 a, I32 b) { return {_mm_andnot_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator&(I16 a, I16 b) { return {_mm_and_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator|(I16 a, I16 b) { return {_mm_or_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator^(I16 a, I16 b) { return {_mm_xor_si128(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator~(I16 a) { return {_mm_xor_si128(a.v, _mm_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE I16 andnot(I16 a, I16 b) { return {_mm_andnot_si128(a.v, b.v)}; }

// ---- shifts by immediate ----
template <int N>
PIXLIT_SIMD_INLINE I32 sll(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm_slli_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I32 srl(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm_srli_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I32 sra(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm_srai_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 sll(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm_slli_epi16(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 srl(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm_srli_epi16(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 sra(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm_srai_epi16(a.v, N)};
}

// ---- conversions and bit casts ----
PIXLIT_SIMD_INLINE F32 to_f32(I32 a) { return {_mm_cvtepi32_ps(a.v)}; }
PIXLIT_SIMD_INLINE I32 trunc_i32(F32 a) { return {_mm_cvttps_epi32(a.v)}; }  // 0x80000000 if out of range
PIXLIT_SIMD_INLINE I32 round_i32(F32 a) { return {_mm_cvtps_epi32(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(F32 a) { return {_mm_castps_si128(a.v)}; }
PIXLIT_SIMD_INLINE F32 as_f32(I32 a) { return {_mm_castsi128_ps(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(M32 a) { return {a.v}; }
PIXLIT_SIMD_INLINE I16 as_i16(I32 a) { return {a.v}; }
PIXLIT_SIMD_INLINE I32 as_i32(I16 a) { return {a.v}; }

// ---- I16 ----
PIXLIT_SIMD_INLINE I16 operator+(I16 a, I16 b) { return {_mm_add_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator-(I16 a, I16 b) { return {_mm_sub_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 adds(I16 a, I16 b) { return {_mm_adds_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 subs(I16 a, I16 b) { return {_mm_subs_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 min(I16 a, I16 b) { return {_mm_min_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 max(I16 a, I16 b) { return {_mm_max_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mullo(I16 a, I16 b) { return {_mm_mullo_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mulhi(I16 a, I16 b) { return {_mm_mulhi_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mulhrs(I16 a, I16 b) {
    // Exact 32-bit products, round, shift; packs saturates the one overflow (-32768^2) to 32767.
    const __m128i lo = _mm_mullo_epi16(a.v, b.v);
    const __m128i hi = _mm_mulhi_epi16(a.v, b.v);
    const __m128i half = _mm_set1_epi32(0x4000);
    const __m128i p0 = _mm_srai_epi32(_mm_add_epi32(_mm_unpacklo_epi16(lo, hi), half), 15);
    const __m128i p1 = _mm_srai_epi32(_mm_add_epi32(_mm_unpackhi_epi16(lo, hi), half), 15);
    return {_mm_packs_epi32(p0, p1)};
}

PIXLIT_SIMD_INLINE I16 abs(I16 a) { return {_mm_max_epi16(a.v, _mm_sub_epi16(_mm_setzero_si128(), a.v))}; }
PIXLIT_SIMD_INLINE I16 swap_halves(I16 a) { return {_mm_shuffle_epi32(a.v, _MM_SHUFFLE(1, 0, 3, 2))}; }

// ---- packing ----
PIXLIT_SIMD_INLINE I16 pack_i16(I32 a, I32 b) { return {_mm_packs_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 widen_lo(I16 a) { return {_mm_srai_epi32(_mm_unpacklo_epi16(a.v, a.v), 16)}; }
PIXLIT_SIMD_INLINE I32 widen_hi(I16 a) { return {_mm_srai_epi32(_mm_unpackhi_epi16(a.v, a.v), 16)}; }
PIXLIT_SIMD_INLINE I32 pack_u8(I16 a, I16 b) { return {_mm_packus_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 unpack_u8_lo(I32 a) { return {_mm_unpacklo_epi8(a.v, _mm_setzero_si128())}; }
PIXLIT_SIMD_INLINE I16 unpack_u8_hi(I32 a) { return {_mm_unpackhi_epi8(a.v, _mm_setzero_si128())}; }

// ---- gather (no hardware gather before AVX2: per lane) ----
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index) {
    std::int32_t ix[kLanes];
    store(ix, index);
    return {_mm_setr_epi32(base[ix[0]], base[ix[1]], base[ix[2]], base[ix[3]])};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index) {
    std::int32_t ix[kLanes];
    store(ix, index);
    return {_mm_setr_ps(base[ix[0]], base[ix[1]], base[ix[2]], base[ix[3]])};
}
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index, M32 m) {
    std::int32_t ix[kLanes];
    std::int32_t r[kLanes] = {0, 0, 0, 0};
    store(ix, index);
    const unsigned bits = movemask(m);
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1u) r[i] = base[ix[i]];
    return load_i32(r);
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index, M32 m) {
    std::int32_t ix[kLanes];
    float r[kLanes] = {0.0f, 0.0f, 0.0f, 0.0f};
    store(ix, index);
    const unsigned bits = movemask(m);
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1u) r[i] = base[ix[i]];
    return {_mm_loadu_ps(r)};
}

PIXLIT_SIMD_INLINE I32 gather_u8x4(const std::uint8_t* base, I32 offset) {
    std::int32_t ix[kLanes], r[kLanes];
    store(ix, offset);
    for (int i = 0; i < kLanes; ++i) std::memcpy(&r[i], base + ix[i], sizeof r[i]);   // x86: little-endian
    return load_i32(r);
}

}  // inline namespace PIXLIT_SIMD_TU_NS
}  // namespace pixlit::simd::sse2

#endif
