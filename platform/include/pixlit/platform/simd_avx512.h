// pixlit lane API, AVX-512 backend (16 lanes). Include only in a translation unit compiled
// with the avx512 flags (pixlit_isa_source(<target> avx512 <file>): AVX-512 F, BW, DQ, VL).
// Semantics: see simd_scalar.h; every operation gives the bits of the scalar backend.
//
// M32 is an opmask (__mmask16, bit i = lane i): compares write it, select blends with it,
// movemask is the mask itself, as_i32 expands it (vpmovm2d). Masked loads and stores
// suppress faults on the lanes they do not touch, as vmaskmov does on AVX2.
// Lane order is the scalar order across the whole register. The 128-bit-lane packs
// (packs_epi32, packus_epi16) are put in API order by one qword permute.
#ifndef PIXLIT_PLATFORM_SIMD_AVX512_H
#define PIXLIT_PLATFORM_SIMD_AVX512_H

// GCC 12 warns -W(maybe-)uninitialized inside its own AVX-512 intrinsics (their
// _mm512_undefined_* operands, GCC bug 105593) in every function they inline into; the
// warning is off for the rest of a TU that includes this header (only avx512 TUs do).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <immintrin.h>

#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_scalar.h"  // PIXLIT_SIMD_TU_NS, PIXLIT_SIMD_INLINE

#if !defined(__AVX512F__) || !defined(__AVX512BW__) || !defined(__AVX512DQ__) || !defined(__AVX512VL__)
#error "simd_avx512.h needs a translation unit compiled with -mavx512f -mavx512bw -mavx512dq -mavx512vl"
#endif

namespace pixlit::simd::avx512 {

inline constexpr Isa kIsa = Isa::avx512;
inline constexpr int kLanes = 16;
inline constexpr bool kFlushesDenormals = false;

struct F32 { __m512 v; };
struct I32 { __m512i v; };
struct M32 { __mmask16 v; };
struct I16 { __m512i v; };

inline namespace PIXLIT_SIMD_TU_NS {

namespace detail {
PIXLIT_SIMD_INLINE __m512i lane_index() {
    return _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
}
PIXLIT_SIMD_INLINE __mmask16 first_n(int n) {
    return n <= 0 ? __mmask16(0) : (n >= 16 ? __mmask16(0xFFFF) : static_cast<__mmask16>((1u << n) - 1u));
}
// Qwords 0, 2, 4, 6, 1, 3, 5, 7: undoes the per-128-bit-lane interleave of the packs.
PIXLIT_SIMD_INLINE __m512i pack_fix(__m512i x) {
    return _mm512_permutexvar_epi64(_mm512_set_epi64(7, 5, 3, 1, 6, 4, 2, 0), x);
}
}  // namespace detail

// ---- memory ----
PIXLIT_SIMD_INLINE F32 load_f32(const float* p) { return {_mm512_loadu_ps(p)}; }
PIXLIT_SIMD_INLINE I32 load_i32(const std::int32_t* p) { return {_mm512_loadu_si512(p)}; }
PIXLIT_SIMD_INLINE I16 load_i16(const std::int16_t* p) { return {_mm512_loadu_si512(p)}; }
PIXLIT_SIMD_INLINE I32 load_bytes(const void* p) { return {_mm512_loadu_si512(p)}; }
PIXLIT_SIMD_INLINE void store(float* p, F32 a) { _mm512_storeu_ps(p, a.v); }
PIXLIT_SIMD_INLINE void store(std::int32_t* p, I32 a) { _mm512_storeu_si512(p, a.v); }
PIXLIT_SIMD_INLINE void store(std::int16_t* p, I16 a) { _mm512_storeu_si512(p, a.v); }
PIXLIT_SIMD_INLINE void store_bytes(void* p, I32 a) { _mm512_storeu_si512(p, a.v); }

PIXLIT_SIMD_INLINE F32 load_partial_f32(const float* p, int n) { return {_mm512_maskz_loadu_ps(detail::first_n(n), p)}; }
PIXLIT_SIMD_INLINE I32 load_partial_i32(const std::int32_t* p, int n) {
    return {_mm512_maskz_loadu_epi32(detail::first_n(n), p)};
}
PIXLIT_SIMD_INLINE void store_partial(float* p, F32 a, int n) { _mm512_mask_storeu_ps(p, detail::first_n(n), a.v); }
PIXLIT_SIMD_INLINE void store_partial(std::int32_t* p, I32 a, int n) {
    _mm512_mask_storeu_epi32(p, detail::first_n(n), a.v);
}
PIXLIT_SIMD_INLINE void store_masked(float* p, M32 m, F32 a) { _mm512_mask_storeu_ps(p, m.v, a.v); }
PIXLIT_SIMD_INLINE void store_masked(std::int32_t* p, M32 m, I32 a) { _mm512_mask_storeu_epi32(p, m.v, a.v); }
PIXLIT_SIMD_INLINE I32 load_u8(const std::uint8_t* p) {
    return {_mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)))};
}
PIXLIT_SIMD_INLINE I32 load_u16(const std::uint16_t* p) {
    return {_mm512_cvtepu16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)))};
}
// vpmovdb / vpmovdw truncate (the API's store_u8 / store_u16).
PIXLIT_SIMD_INLINE void store_u8(std::uint8_t* p, I32 a) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm512_cvtepi32_epi8(a.v));
}
PIXLIT_SIMD_INLINE void store_u16(std::uint16_t* p, I32 a) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), _mm512_cvtepi32_epi16(a.v));
}

// ---- construction ----
PIXLIT_SIMD_INLINE F32 set1_f32(float x) { return {_mm512_set1_ps(x)}; }
PIXLIT_SIMD_INLINE I32 set1_i32(std::int32_t x) { return {_mm512_set1_epi32(x)}; }
PIXLIT_SIMD_INLINE I16 set1_i16(std::int16_t x) { return {_mm512_set1_epi16(x)}; }
PIXLIT_SIMD_INLINE I32 iota_i32(std::int32_t base) { return {_mm512_add_epi32(_mm512_set1_epi32(base), detail::lane_index())}; }
PIXLIT_SIMD_INLINE F32 iota_f32(float base) {
    return {_mm512_add_ps(_mm512_set1_ps(base), _mm512_cvtepi32_ps(detail::lane_index()))};
}
PIXLIT_SIMD_INLINE M32 mask_true() { return {__mmask16(0xFFFF)}; }
PIXLIT_SIMD_INLINE M32 mask_false() { return {__mmask16(0)}; }
PIXLIT_SIMD_INLINE M32 mask_first_n(int n) { return {detail::first_n(n)}; }
PIXLIT_SIMD_INLINE M32 mask_from_bits(unsigned bits) { return {static_cast<__mmask16>(bits & 0xFFFFu)}; }

// ---- F32 arithmetic ----
PIXLIT_SIMD_INLINE F32 operator+(F32 a, F32 b) { return {_mm512_add_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a, F32 b) { return {_mm512_sub_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator*(F32 a, F32 b) { return {_mm512_mul_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator/(F32 a, F32 b) { return {_mm512_div_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 min(F32 a, F32 b) { return {_mm512_min_ps(a.v, b.v)}; }  // a < b ? a : b
PIXLIT_SIMD_INLINE F32 max(F32 a, F32 b) { return {_mm512_max_ps(a.v, b.v)}; }  // a > b ? a : b
PIXLIT_SIMD_INLINE F32 abs(F32 a) {
    return {_mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(a.v), _mm512_set1_epi32(0x7FFFFFFF)))};
}
PIXLIT_SIMD_INLINE F32 neg(F32 a) {
    return {_mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(a.v), _mm512_set1_epi32(INT32_MIN)))};
}
PIXLIT_SIMD_INLINE F32 operator-(F32 a) { return neg(a); }
PIXLIT_SIMD_INLINE F32 sqrt(F32 a) { return {_mm512_sqrt_ps(a.v)}; }
// vrndscaleps with scale 0: floor / ceil exactly, -0, Inf, NaN and |x| >= 2^23 kept.
PIXLIT_SIMD_INLINE F32 floor(F32 a) { return {_mm512_roundscale_ps(a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)}; }
PIXLIT_SIMD_INLINE F32 ceil(F32 a) { return {_mm512_roundscale_ps(a.v, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC)}; }

// ---- comparisons ----
PIXLIT_SIMD_INLINE M32 operator==(F32 a, F32 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_EQ_OQ)}; }
PIXLIT_SIMD_INLINE M32 operator!=(F32 a, F32 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_NEQ_UQ)}; }
PIXLIT_SIMD_INLINE M32 operator<(F32 a, F32 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ)}; }
PIXLIT_SIMD_INLINE M32 operator<=(F32 a, F32 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LE_OQ)}; }
PIXLIT_SIMD_INLINE M32 operator>(F32 a, F32 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_GT_OQ)}; }
PIXLIT_SIMD_INLINE M32 operator>=(F32 a, F32 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_GE_OQ)}; }

PIXLIT_SIMD_INLINE M32 operator~(M32 a) { return {static_cast<__mmask16>(~a.v)}; }
PIXLIT_SIMD_INLINE M32 operator&(M32 a, M32 b) { return {static_cast<__mmask16>(a.v & b.v)}; }
PIXLIT_SIMD_INLINE M32 operator|(M32 a, M32 b) { return {static_cast<__mmask16>(a.v | b.v)}; }
PIXLIT_SIMD_INLINE M32 operator^(M32 a, M32 b) { return {static_cast<__mmask16>(a.v ^ b.v)}; }
PIXLIT_SIMD_INLINE M32 andnot(M32 a, M32 b) { return {static_cast<__mmask16>(~a.v & b.v)}; }

PIXLIT_SIMD_INLINE M32 operator==(I32 a, I32 b) { return {_mm512_cmpeq_epi32_mask(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator!=(I32 a, I32 b) { return {_mm512_cmpneq_epi32_mask(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator>(I32 a, I32 b) { return {_mm512_cmpgt_epi32_mask(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator<(I32 a, I32 b) { return {_mm512_cmplt_epi32_mask(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator<=(I32 a, I32 b) { return {_mm512_cmple_epi32_mask(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator>=(I32 a, I32 b) { return {_mm512_cmpge_epi32_mask(a.v, b.v)}; }

// ---- masks ----
PIXLIT_SIMD_INLINE F32 select(M32 m, F32 a, F32 b) { return {_mm512_mask_blend_ps(m.v, b.v, a.v)}; }
PIXLIT_SIMD_INLINE I32 select(M32 m, I32 a, I32 b) { return {_mm512_mask_blend_epi32(m.v, b.v, a.v)}; }
PIXLIT_SIMD_INLINE unsigned movemask(M32 m) { return static_cast<unsigned>(m.v); }
PIXLIT_SIMD_INLINE bool any(M32 m) { return m.v != 0; }
PIXLIT_SIMD_INLINE bool all(M32 m) { return m.v == 0xFFFFu; }
PIXLIT_SIMD_INLINE bool none(M32 m) { return m.v == 0; }

// ---- I32 arithmetic ----
PIXLIT_SIMD_INLINE I32 operator+(I32 a, I32 b) { return {_mm512_add_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a, I32 b) { return {_mm512_sub_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a) { return {_mm512_sub_epi32(_mm512_setzero_si512(), a.v)}; }
PIXLIT_SIMD_INLINE I32 mullo(I32 a, I32 b) { return {_mm512_mullo_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 min(I32 a, I32 b) { return {_mm512_min_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 max(I32 a, I32 b) { return {_mm512_max_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 abs(I32 a) { return {_mm512_abs_epi32(a.v)}; }  // INT_MIN stays INT_MIN

// ---- bitwise ----
PIXLIT_SIMD_INLINE I32 operator&(I32 a, I32 b) { return {_mm512_and_si512(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator|(I32 a, I32 b) { return {_mm512_or_si512(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator^(I32 a, I32 b) { return {_mm512_xor_si512(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator~(I32 a) { return {_mm512_xor_si512(a.v, _mm512_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE I32 andnot(I32 a, I32 b) { return {_mm512_andnot_si512(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator&(I16 a, I16 b) { return {_mm512_and_si512(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator|(I16 a, I16 b) { return {_mm512_or_si512(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator^(I16 a, I16 b) { return {_mm512_xor_si512(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator~(I16 a) { return {_mm512_xor_si512(a.v, _mm512_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE I16 andnot(I16 a, I16 b) { return {_mm512_andnot_si512(a.v, b.v)}; }

// ---- shifts by immediate ----
template <int N>
PIXLIT_SIMD_INLINE I32 sll(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm512_slli_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I32 srl(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm512_srli_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I32 sra(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm512_srai_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 sll(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm512_slli_epi16(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 srl(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm512_srli_epi16(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 sra(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm512_srai_epi16(a.v, N)};
}

// ---- conversions and bit casts ----
PIXLIT_SIMD_INLINE F32 to_f32(I32 a) { return {_mm512_cvtepi32_ps(a.v)}; }
PIXLIT_SIMD_INLINE I32 trunc_i32(F32 a) { return {_mm512_cvttps_epi32(a.v)}; }
PIXLIT_SIMD_INLINE I32 round_i32(F32 a) { return {_mm512_cvtps_epi32(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(F32 a) { return {_mm512_castps_si512(a.v)}; }
PIXLIT_SIMD_INLINE F32 as_f32(I32 a) { return {_mm512_castsi512_ps(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(M32 a) { return {_mm512_movm_epi32(a.v)}; }
PIXLIT_SIMD_INLINE I16 as_i16(I32 a) { return {a.v}; }
PIXLIT_SIMD_INLINE I32 as_i32(I16 a) { return {a.v}; }

// ---- I16 ----
PIXLIT_SIMD_INLINE I16 operator+(I16 a, I16 b) { return {_mm512_add_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator-(I16 a, I16 b) { return {_mm512_sub_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 adds(I16 a, I16 b) { return {_mm512_adds_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 subs(I16 a, I16 b) { return {_mm512_subs_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 min(I16 a, I16 b) { return {_mm512_min_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 max(I16 a, I16 b) { return {_mm512_max_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mullo(I16 a, I16 b) { return {_mm512_mullo_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mulhi(I16 a, I16 b) { return {_mm512_mulhi_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mulhrs(I16 a, I16 b) {
    // pmulhrsw gives 0x8000 only for -32768 * -32768; the API saturates that to 0x7FFF.
    const __m512i r = _mm512_mulhrs_epi16(a.v, b.v);
    return {_mm512_mask_mov_epi16(r, _mm512_cmpeq_epi16_mask(r, _mm512_set1_epi16(INT16_MIN)), _mm512_set1_epi16(INT16_MAX))};
}

PIXLIT_SIMD_INLINE I16 abs(I16 a) { return {_mm512_abs_epi16(a.v)}; }
PIXLIT_SIMD_INLINE I16 swap_halves(I16 a) { return {_mm512_shuffle_i64x2(a.v, a.v, _MM_SHUFFLE(1, 0, 3, 2))}; }

// ---- packing ----
PIXLIT_SIMD_INLINE I16 pack_i16(I32 a, I32 b) { return {detail::pack_fix(_mm512_packs_epi32(a.v, b.v))}; }
PIXLIT_SIMD_INLINE I32 widen_lo(I16 a) { return {_mm512_cvtepi16_epi32(_mm512_castsi512_si256(a.v))}; }
PIXLIT_SIMD_INLINE I32 widen_hi(I16 a) { return {_mm512_cvtepi16_epi32(_mm512_extracti64x4_epi64(a.v, 1))}; }
PIXLIT_SIMD_INLINE I32 pack_u8(I16 a, I16 b) { return {detail::pack_fix(_mm512_packus_epi16(a.v, b.v))}; }
PIXLIT_SIMD_INLINE I16 unpack_u8_lo(I32 a) { return {_mm512_cvtepu8_epi16(_mm512_castsi512_si256(a.v))}; }
PIXLIT_SIMD_INLINE I16 unpack_u8_hi(I32 a) { return {_mm512_cvtepu8_epi16(_mm512_extracti64x4_epi64(a.v, 1))}; }

// ---- gather ----
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index) { return {_mm512_i32gather_epi32(index.v, base, 4)}; }
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index) { return {_mm512_i32gather_ps(index.v, base, 4)}; }
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index, M32 m) {
    return {_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), m.v, index.v, base, 4)};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index, M32 m) {
    return {_mm512_mask_i32gather_ps(_mm512_setzero_ps(), m.v, index.v, base, 4)};
}
PIXLIT_SIMD_INLINE I32 gather_u8x4(const std::uint8_t* base, I32 offset) {
    return {_mm512_i32gather_epi32(offset.v, base, 1)};
}

}  // inline namespace PIXLIT_SIMD_TU_NS
}  // namespace pixlit::simd::avx512

#endif
