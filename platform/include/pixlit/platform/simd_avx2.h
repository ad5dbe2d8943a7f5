// pixlit lane API, AVX2 backend (8 lanes). Include only in a translation unit compiled with
// -mavx2 -mpopcnt (pixlit_isa_source(<target> avx2 <file>)). Semantics: see simd_scalar.h.
//
// Lane order is the scalar order, lane 0 first, across the whole 256-bit register. AVX2's
// packs (packs_epi32, packus_epi16) work inside each 128-bit half and interleave the two
// operands per half; pack_i16 and pack_u8 fix that with one vpermq so that the result is
// a[0..8) then b[0..8) exactly as documented. widen_*/unpack_u8_* take whole halves.
// mulhrs corrects pmulhrsw's -32768 * -32768 = -32768 to the API's saturated 32767.
#ifndef PIXLIT_PLATFORM_SIMD_AVX2_H
#define PIXLIT_PLATFORM_SIMD_AVX2_H

#include <immintrin.h>

#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_scalar.h"  // PIXLIT_SIMD_TU_NS, PIXLIT_SIMD_INLINE

#if !defined(__AVX2__)
#error "simd_avx2.h needs a translation unit compiled with -mavx2 (use pixlit_isa_source)"
#endif

namespace pixlit::simd::avx2 {

inline constexpr Isa kIsa = Isa::avx2;
inline constexpr int kLanes = 8;
inline constexpr bool kFlushesDenormals = false;

struct F32 { __m256 v; };
struct I32 { __m256i v; };
struct M32 { __m256i v; };
struct I16 { __m256i v; };

inline namespace PIXLIT_SIMD_TU_NS {

namespace detail {
PIXLIT_SIMD_INLINE __m256i lane_index() { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }
PIXLIT_SIMD_INLINE __m256i first_n(int n) { return _mm256_cmpgt_epi32(_mm256_set1_epi32(n), lane_index()); }
// 64-bit chunk order 0, 2, 1, 3: undoes the per-128-bit-half interleave of the packs.
constexpr int kPackFix = _MM_SHUFFLE(3, 1, 2, 0);
}  // namespace detail

// ---- memory ----
PIXLIT_SIMD_INLINE F32 load_f32(const float* p) { return {_mm256_loadu_ps(p)}; }
PIXLIT_SIMD_INLINE I32 load_i32(const std::int32_t* p) { return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))}; }
PIXLIT_SIMD_INLINE I16 load_i16(const std::int16_t* p) { return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))}; }
PIXLIT_SIMD_INLINE I32 load_bytes(const void* p) { return {_mm256_loadu_si256(static_cast<const __m256i*>(p))}; }
PIXLIT_SIMD_INLINE void store(float* p, F32 a) { _mm256_storeu_ps(p, a.v); }
PIXLIT_SIMD_INLINE void store(std::int32_t* p, I32 a) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), a.v); }
PIXLIT_SIMD_INLINE void store(std::int16_t* p, I16 a) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), a.v); }
PIXLIT_SIMD_INLINE void store_bytes(void* p, I32 a) { _mm256_storeu_si256(static_cast<__m256i*>(p), a.v); }

// vmaskmov neither faults on nor writes masked-off elements.
PIXLIT_SIMD_INLINE F32 load_partial_f32(const float* p, int n) { return {_mm256_maskload_ps(p, detail::first_n(n))}; }
PIXLIT_SIMD_INLINE I32 load_partial_i32(const std::int32_t* p, int n) {
    return {_mm256_maskload_epi32(reinterpret_cast<const int*>(p), detail::first_n(n))};
}
PIXLIT_SIMD_INLINE void store_partial(float* p, F32 a, int n) { _mm256_maskstore_ps(p, detail::first_n(n), a.v); }
PIXLIT_SIMD_INLINE void store_partial(std::int32_t* p, I32 a, int n) {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), detail::first_n(n), a.v);
}
PIXLIT_SIMD_INLINE void store_masked(float* p, M32 m, F32 a) { _mm256_maskstore_ps(p, m.v, a.v); }
PIXLIT_SIMD_INLINE void store_masked(std::int32_t* p, M32 m, I32 a) {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), m.v, a.v);
}
PIXLIT_SIMD_INLINE I32 load_u8(const std::uint8_t* p) {
    return {_mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)))};
}
PIXLIT_SIMD_INLINE I32 load_u16(const std::uint16_t* p) {
    return {_mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)))};
}
PIXLIT_SIMD_INLINE void store_u8(std::uint8_t* p, I32 a) {
    // Per 128-bit half: the low byte of each dword into bytes 0..3 of that half.
    const __m256i pick = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                                          0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
    const __m256i b = _mm256_shuffle_epi8(a.v, pick);
    const int lo = _mm_cvtsi128_si32(_mm256_castsi256_si128(b));
    const int hi = _mm_cvtsi128_si32(_mm256_extracti128_si256(b, 1));
    std::memcpy(p, &lo, sizeof lo);
    std::memcpy(p + 4, &hi, sizeof hi);
}
PIXLIT_SIMD_INLINE void store_u16(std::uint16_t* p, I32 a) {
    const __m256i pick = _mm256_setr_epi8(0, 1, 4, 5, 8, 9, 12, 13, -1, -1, -1, -1, -1, -1, -1, -1,
                                          0, 1, 4, 5, 8, 9, 12, 13, -1, -1, -1, -1, -1, -1, -1, -1);
    const __m256i h = _mm256_permute4x64_epi64(_mm256_shuffle_epi8(a.v, pick), _MM_SHUFFLE(3, 1, 2, 0));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm256_castsi256_si128(h));
}

// ---- construction ----
PIXLIT_SIMD_INLINE F32 set1_f32(float x) { return {_mm256_set1_ps(x)}; }
PIXLIT_SIMD_INLINE I32 set1_i32(std::int32_t x) { return {_mm256_set1_epi32(x)}; }
PIXLIT_SIMD_INLINE I16 set1_i16(std::int16_t x) { return {_mm256_set1_epi16(x)}; }
PIXLIT_SIMD_INLINE I32 iota_i32(std::int32_t base) { return {_mm256_add_epi32(_mm256_set1_epi32(base), detail::lane_index())}; }
PIXLIT_SIMD_INLINE F32 iota_f32(float base) {
    return {_mm256_add_ps(_mm256_set1_ps(base), _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f))};
}
PIXLIT_SIMD_INLINE M32 mask_true() { return {_mm256_set1_epi32(-1)}; }
PIXLIT_SIMD_INLINE M32 mask_false() { return {_mm256_setzero_si256()}; }
PIXLIT_SIMD_INLINE M32 mask_first_n(int n) { return {detail::first_n(n)}; }
PIXLIT_SIMD_INLINE M32 mask_from_bits(unsigned bits) {
    const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    const __m256i b = _mm256_set1_epi32(static_cast<int>(bits & 0xFFu));
    return {_mm256_cmpeq_epi32(_mm256_and_si256(b, lane_bit), lane_bit)};
}

// ---- F32 arithmetic ----
PIXLIT_SIMD_INLINE F32 operator+(F32 a, F32 b) { return {_mm256_add_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a, F32 b) { return {_mm256_sub_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator*(F32 a, F32 b) { return {_mm256_mul_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator/(F32 a, F32 b) { return {_mm256_div_ps(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 min(F32 a, F32 b) { return {_mm256_min_ps(a.v, b.v)}; }  // a < b ? a : b
PIXLIT_SIMD_INLINE F32 max(F32 a, F32 b) { return {_mm256_max_ps(a.v, b.v)}; }  // a > b ? a : b
PIXLIT_SIMD_INLINE F32 abs(F32 a) { return {_mm256_and_ps(a.v, _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFFFFFF)))}; }
PIXLIT_SIMD_INLINE F32 neg(F32 a) { return {_mm256_xor_ps(a.v, _mm256_castsi256_ps(_mm256_set1_epi32(INT32_MIN)))}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a) { return neg(a); }
PIXLIT_SIMD_INLINE F32 sqrt(F32 a) { return {_mm256_sqrt_ps(a.v)}; }
PIXLIT_SIMD_INLINE F32 floor(F32 a) { return {_mm256_floor_ps(a.v)}; }
PIXLIT_SIMD_INLINE F32 ceil(F32 a) { return {_mm256_ceil_ps(a.v)}; }

// ---- comparisons ----
PIXLIT_SIMD_INLINE M32 operator==(F32 a, F32 b) { return {_mm256_castps_si256(_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ))}; }
PIXLIT_SIMD_INLINE M32 operator!=(F32 a, F32 b) { return {_mm256_castps_si256(_mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ))}; }
PIXLIT_SIMD_INLINE M32 operator<(F32 a, F32 b) { return {_mm256_castps_si256(_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ))}; }
PIXLIT_SIMD_INLINE M32 operator<=(F32 a, F32 b) { return {_mm256_castps_si256(_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ))}; }
PIXLIT_SIMD_INLINE M32 operator>(F32 a, F32 b) { return {_mm256_castps_si256(_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ))}; }
PIXLIT_SIMD_INLINE M32 operator>=(F32 a, F32 b) { return {_mm256_castps_si256(_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ))}; }

PIXLIT_SIMD_INLINE M32 operator~(M32 a) { return {_mm256_xor_si256(a.v, _mm256_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE M32 operator&(M32 a, M32 b) { return {_mm256_and_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator|(M32 a, M32 b) { return {_mm256_or_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator^(M32 a, M32 b) { return {_mm256_xor_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 andnot(M32 a, M32 b) { return {_mm256_andnot_si256(a.v, b.v)}; }

PIXLIT_SIMD_INLINE M32 operator==(I32 a, I32 b) { return {_mm256_cmpeq_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator!=(I32 a, I32 b) { return ~(a == b); }
PIXLIT_SIMD_INLINE M32 operator>(I32 a, I32 b) { return {_mm256_cmpgt_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator<(I32 a, I32 b) { return {_mm256_cmpgt_epi32(b.v, a.v)}; }
PIXLIT_SIMD_INLINE M32 operator<=(I32 a, I32 b) { return ~(a > b); }
PIXLIT_SIMD_INLINE M32 operator>=(I32 a, I32 b) { return ~(a < b); }

// ---- masks (canonical, so blendv's sign-bit test is the whole lane) ----
PIXLIT_SIMD_INLINE F32 select(M32 m, F32 a, F32 b) { return {_mm256_blendv_ps(b.v, a.v, _mm256_castsi256_ps(m.v))}; }
PIXLIT_SIMD_INLINE I32 select(M32 m, I32 a, I32 b) { return {_mm256_blendv_epi8(b.v, a.v, m.v)}; }
PIXLIT_SIMD_INLINE unsigned movemask(M32 m) {
    return static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(m.v)));
}
PIXLIT_SIMD_INLINE bool any(M32 m) { return movemask(m) != 0; }
PIXLIT_SIMD_INLINE bool all(M32 m) { return movemask(m) == 0xFFu; }
PIXLIT_SIMD_INLINE bool none(M32 m) { return movemask(m) == 0; }

// ---- I32 arithmetic ----
PIXLIT_SIMD_INLINE I32 operator+(I32 a, I32 b) { return {_mm256_add_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a, I32 b) { return {_mm256_sub_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a) { return {_mm256_sub_epi32(_mm256_setzero_si256(), a.v)}; }
PIXLIT_SIMD_INLINE I32 mullo(I32 a, I32 b) { return {_mm256_mullo_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 min(I32 a, I32 b) { return {_mm256_min_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 max(I32 a, I32 b) { return {_mm256_max_epi32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 abs(I32 a) { return {_mm256_abs_epi32(a.v)}; }  // INT_MIN stays INT_MIN

// ---- bitwise ----
PIXLIT_SIMD_INLINE I32 operator&(I32 a, I32 b) { return {_mm256_and_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator|(I32 a, I32 b) { return {_mm256_or_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator^(I32 a, I32 b) { return {_mm256_xor_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator~(I32 a) { return {_mm256_xor_si256(a.v, _mm256_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE I32 andnot(I32 a, I32 b) { return {_mm256_andnot_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator&(I16 a, I16 b) { return {_mm256_and_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator|(I16 a, I16 b) { return {_mm256_or_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator^(I16 a, I16 b) { return {_mm256_xor_si256(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator~(I16 a) { return {_mm256_xor_si256(a.v, _mm256_set1_epi32(-1))}; }
PIXLIT_SIMD_INLINE I16 andnot(I16 a, I16 b) { return {_mm256_andnot_si256(a.v, b.v)}; }

// ---- shifts by immediate ----
template <int N>
PIXLIT_SIMD_INLINE I32 sll(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm256_slli_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I32 srl(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm256_srli_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I32 sra(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {_mm256_srai_epi32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 sll(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm256_slli_epi16(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 srl(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm256_srli_epi16(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 sra(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {_mm256_srai_epi16(a.v, N)};
}

// ---- conversions and bit casts ----
PIXLIT_SIMD_INLINE F32 to_f32(I32 a) { return {_mm256_cvtepi32_ps(a.v)}; }
PIXLIT_SIMD_INLINE I32 trunc_i32(F32 a) { return {_mm256_cvttps_epi32(a.v)}; }
PIXLIT_SIMD_INLINE I32 round_i32(F32 a) { return {_mm256_cvtps_epi32(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(F32 a) { return {_mm256_castps_si256(a.v)}; }
PIXLIT_SIMD_INLINE F32 as_f32(I32 a) { return {_mm256_castsi256_ps(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(M32 a) { return {a.v}; }
PIXLIT_SIMD_INLINE I16 as_i16(I32 a) { return {a.v}; }
PIXLIT_SIMD_INLINE I32 as_i32(I16 a) { return {a.v}; }

// ---- I16 ----
PIXLIT_SIMD_INLINE I16 operator+(I16 a, I16 b) { return {_mm256_add_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator-(I16 a, I16 b) { return {_mm256_sub_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 adds(I16 a, I16 b) { return {_mm256_adds_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 subs(I16 a, I16 b) { return {_mm256_subs_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 min(I16 a, I16 b) { return {_mm256_min_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 max(I16 a, I16 b) { return {_mm256_max_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mullo(I16 a, I16 b) { return {_mm256_mullo_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mulhi(I16 a, I16 b) { return {_mm256_mulhi_epi16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mulhrs(I16 a, I16 b) {
    // pmulhrsw returns 0x8000 only for -32768 * -32768 (every other result is > -32768);
    // xor with the all-ones lane of that comparison turns it into 0x7FFF.
    const __m256i r = _mm256_mulhrs_epi16(a.v, b.v);
    return {_mm256_xor_si256(r, _mm256_cmpeq_epi16(r, _mm256_set1_epi16(INT16_MIN)))};
}

PIXLIT_SIMD_INLINE I16 abs(I16 a) { return {_mm256_abs_epi16(a.v)}; }
PIXLIT_SIMD_INLINE I16 swap_halves(I16 a) { return {_mm256_permute4x64_epi64(a.v, _MM_SHUFFLE(1, 0, 3, 2))}; }

// ---- packing ----
PIXLIT_SIMD_INLINE I16 pack_i16(I32 a, I32 b) {
    return {_mm256_permute4x64_epi64(_mm256_packs_epi32(a.v, b.v), detail::kPackFix)};
}
PIXLIT_SIMD_INLINE I32 widen_lo(I16 a) { return {_mm256_cvtepi16_epi32(_mm256_castsi256_si128(a.v))}; }
PIXLIT_SIMD_INLINE I32 widen_hi(I16 a) { return {_mm256_cvtepi16_epi32(_mm256_extracti128_si256(a.v, 1))}; }
PIXLIT_SIMD_INLINE I32 pack_u8(I16 a, I16 b) {
    return {_mm256_permute4x64_epi64(_mm256_packus_epi16(a.v, b.v), detail::kPackFix)};
}
PIXLIT_SIMD_INLINE I16 unpack_u8_lo(I32 a) { return {_mm256_cvtepu8_epi16(_mm256_castsi256_si128(a.v))}; }
PIXLIT_SIMD_INLINE I16 unpack_u8_hi(I32 a) { return {_mm256_cvtepu8_epi16(_mm256_extracti128_si256(a.v, 1))}; }

// ---- gather ----
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index) {
    return {_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), index.v, 4)};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index) { return {_mm256_i32gather_ps(base, index.v, 4)}; }
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index, M32 m) {
    return {_mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(base), index.v, m.v, 4)};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index, M32 m) {
    return {_mm256_mask_i32gather_ps(_mm256_setzero_ps(), base, index.v, _mm256_castsi256_ps(m.v), 4)};
}

PIXLIT_SIMD_INLINE I32 gather_u8x4(const std::uint8_t* base, I32 offset) {
    return {_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), offset.v, 1)};
}

}  // inline namespace PIXLIT_SIMD_TU_NS
}  // namespace pixlit::simd::avx2

#endif
