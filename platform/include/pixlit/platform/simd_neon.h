// pixlit lane API, NEON backend (4 lanes): aarch64 (Advanced SIMD), or armv7-a compiled with
// NEON enabled (-mfpu=neon...). Semantics: see simd_scalar.h.
//
// Where NEON's native behaviour differs from the API (SSE semantics), this backend adds the
// fix-up, so integer and float results equal the scalar backend's bits:
//   - min/max: vminq/vmaxq return NaN for a NaN operand and order -0 < +0; the API wants
//     a < b ? a : b, so they are a compare and a bit select.
//   - trunc_i32/round_i32: vcvtq saturates (and gives 0 for NaN); the API wants INT_MIN for
//     NaN and out of range, patched in with a range compare.
//   - sra/srl by 0 are not encodable (vshrq_n needs 1..32): N == 0 returns the input.
//   - mulhrs is vqrdmulhq: sat((2ab + 2^15) >> 16), which equals the API's
//     sat((ab + 2^14) >> 15) for every input, including -32768 * -32768 = 32767.
//
// armv7 only (kFlushesDenormals == true): the NEON float unit always runs in flush-to-zero
// mode. Denormal inputs of float arithmetic, comparisons, min/max and conversions are read as
// zero of the same sign and denormal results become zero, so float results differ from the
// scalar backend exactly where a denormal occurs; integer, bitwise, select, abs/neg and
// memory operations are unaffected and exact. armv7 also lacks vector division, square root,
// vrndm and vcvtn: division and sqrt run per lane on VFP (IEEE, so they keep denormals),
// floor/ceil/round_i32 use the SSE2 backend's exact emulation.
#ifndef PIXLIT_PLATFORM_SIMD_NEON_H
#define PIXLIT_PLATFORM_SIMD_NEON_H

#include <arm_neon.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_scalar.h"  // PIXLIT_SIMD_TU_NS, PIXLIT_SIMD_INLINE

#if !defined(__ARM_NEON) && !defined(__ARM_NEON__)
#error "simd_neon.h needs a translation unit compiled with NEON enabled"
#endif

#if defined(__aarch64__)
#define PIXLIT_NEON_A64 1
#else
#define PIXLIT_NEON_A64 0
#endif

namespace pixlit::simd::neon {

inline constexpr Isa kIsa = Isa::neon;
inline constexpr int kLanes = 4;
inline constexpr bool kFlushesDenormals = PIXLIT_NEON_A64 == 0;

struct F32 { float32x4_t v; };
struct I32 { int32x4_t v; };
struct M32 { uint32x4_t v; };
struct I16 { int16x8_t v; };

inline namespace PIXLIT_SIMD_TU_NS {

namespace detail {
PIXLIT_SIMD_INLINE int clamp_lanes(int n) { return n < 0 ? 0 : (n > kLanes ? kLanes : n); }
PIXLIT_SIMD_INLINE int32x4_t lane_index() {
    const std::int32_t k[kLanes] = {0, 1, 2, 3};
    return vld1q_s32(k);
}
// Lanes where float -> int32 is in range: -2^31 <= x < 2^31 (false for NaN).
PIXLIT_SIMD_INLINE uint32x4_t cvt_in_range(float32x4_t x) {
    return vandq_u32(vcgeq_f32(x, vdupq_n_f32(-2147483648.0f)), vcltq_f32(x, vdupq_n_f32(2147483648.0f)));
}
PIXLIT_SIMD_INLINE int32x4_t fix_cvt(float32x4_t x, int32x4_t converted) {
    return vbslq_s32(cvt_in_range(x), converted, vdupq_n_s32(INT32_MIN));
}
}  // namespace detail

// ---- memory ----
PIXLIT_SIMD_INLINE F32 load_f32(const float* p) { return {vld1q_f32(p)}; }
PIXLIT_SIMD_INLINE I32 load_i32(const std::int32_t* p) { return {vld1q_s32(p)}; }
PIXLIT_SIMD_INLINE I16 load_i16(const std::int16_t* p) { return {vld1q_s16(p)}; }
PIXLIT_SIMD_INLINE I32 load_bytes(const void* p) {
    return {vreinterpretq_s32_u8(vld1q_u8(static_cast<const std::uint8_t*>(p)))};
}
PIXLIT_SIMD_INLINE void store(float* p, F32 a) { vst1q_f32(p, a.v); }
PIXLIT_SIMD_INLINE void store(std::int32_t* p, I32 a) { vst1q_s32(p, a.v); }
PIXLIT_SIMD_INLINE void store(std::int16_t* p, I16 a) { vst1q_s16(p, a.v); }
PIXLIT_SIMD_INLINE void store_bytes(void* p, I32 a) {
    vst1q_u8(static_cast<std::uint8_t*>(p), vreinterpretq_u8_s32(a.v));
}

PIXLIT_SIMD_INLINE F32 load_partial_f32(const float* p, int n) {
    float t[kLanes] = {0.0f, 0.0f, 0.0f, 0.0f};
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) t[i] = p[i];
    return {vld1q_f32(t)};
}
PIXLIT_SIMD_INLINE I32 load_partial_i32(const std::int32_t* p, int n) {
    std::int32_t t[kLanes] = {0, 0, 0, 0};
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) t[i] = p[i];
    return {vld1q_s32(t)};
}
PIXLIT_SIMD_INLINE void store_partial(float* p, F32 a, int n) {
    float t[kLanes];
    vst1q_f32(t, a.v);
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) p[i] = t[i];
}
PIXLIT_SIMD_INLINE void store_partial(std::int32_t* p, I32 a, int n) {
    std::int32_t t[kLanes];
    vst1q_s32(t, a.v);
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) p[i] = t[i];
}

// ---- masks (needed by the masked stores) ----
PIXLIT_SIMD_INLINE unsigned movemask(M32 m) {
    const std::uint32_t k[kLanes] = {1u, 2u, 4u, 8u};
    const uint32x4_t t = vandq_u32(m.v, vld1q_u32(k));
    const uint32x2_t s = vadd_u32(vget_low_u32(t), vget_high_u32(t));
    return static_cast<unsigned>(vget_lane_u32(vpadd_u32(s, s), 0));
}
PIXLIT_SIMD_INLINE bool any(M32 m) { return movemask(m) != 0; }
PIXLIT_SIMD_INLINE bool all(M32 m) { return movemask(m) == 0xFu; }
PIXLIT_SIMD_INLINE bool none(M32 m) { return movemask(m) == 0; }

PIXLIT_SIMD_INLINE void store_masked(float* p, M32 m, F32 a) {
    float t[kLanes];
    vst1q_f32(t, a.v);
    const unsigned bits = movemask(m);
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1u) p[i] = t[i];
}
PIXLIT_SIMD_INLINE void store_masked(std::int32_t* p, M32 m, I32 a) {
    std::int32_t t[kLanes];
    vst1q_s32(t, a.v);
    const unsigned bits = movemask(m);
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1u) p[i] = t[i];
}
PIXLIT_SIMD_INLINE I32 load_u8(const std::uint8_t* p) {
    std::uint32_t w;
    std::memcpy(&w, p, sizeof w);
    const uint16x8_t h = vmovl_u8(vreinterpret_u8_u32(vdup_n_u32(w)));
    return {vreinterpretq_s32_u32(vmovl_u16(vget_low_u16(h)))};
}
PIXLIT_SIMD_INLINE I32 load_u16(const std::uint16_t* p) {
    return {vreinterpretq_s32_u32(vmovl_u16(vld1_u16(p)))};
}
PIXLIT_SIMD_INLINE void store_u8(std::uint8_t* p, I32 a) {
    const int16x4_t h = vmovn_s32(a.v);                    // truncating narrows
    const int8x8_t b = vmovn_s16(vcombine_s16(h, h));
    const std::uint32_t w = vget_lane_u32(vreinterpret_u32_s8(b), 0);
    std::memcpy(p, &w, sizeof w);
}
PIXLIT_SIMD_INLINE void store_u16(std::uint16_t* p, I32 a) {
    vst1_u16(p, vreinterpret_u16_s16(vmovn_s32(a.v)));
}

// ---- construction ----
PIXLIT_SIMD_INLINE F32 set1_f32(float x) { return {vdupq_n_f32(x)}; }
PIXLIT_SIMD_INLINE I32 set1_i32(std::int32_t x) { return {vdupq_n_s32(x)}; }
PIXLIT_SIMD_INLINE I16 set1_i16(std::int16_t x) { return {vdupq_n_s16(x)}; }
PIXLIT_SIMD_INLINE I32 iota_i32(std::int32_t base) { return {vaddq_s32(vdupq_n_s32(base), detail::lane_index())}; }
PIXLIT_SIMD_INLINE F32 iota_f32(float base) {
    const float k[kLanes] = {0.0f, 1.0f, 2.0f, 3.0f};
    return {vaddq_f32(vdupq_n_f32(base), vld1q_f32(k))};
}
PIXLIT_SIMD_INLINE M32 mask_true() { return {vdupq_n_u32(0xFFFFFFFFu)}; }
PIXLIT_SIMD_INLINE M32 mask_false() { return {vdupq_n_u32(0u)}; }
PIXLIT_SIMD_INLINE M32 mask_first_n(int n) { return {vcgtq_s32(vdupq_n_s32(n), detail::lane_index())}; }
PIXLIT_SIMD_INLINE M32 mask_from_bits(unsigned bits) {
    const std::uint32_t k[kLanes] = {1u, 2u, 4u, 8u};
    const uint32x4_t lane_bit = vld1q_u32(k);
    return {vtstq_u32(vdupq_n_u32(bits), lane_bit)};
}

// ---- F32 arithmetic ----
PIXLIT_SIMD_INLINE F32 operator+(F32 a, F32 b) { return {vaddq_f32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator-(F32 a, F32 b) { return {vsubq_f32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator*(F32 a, F32 b) { return {vmulq_f32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 operator/(F32 a, F32 b) {
#if PIXLIT_NEON_A64
    return {vdivq_f32(a.v, b.v)};
#else
    float x[kLanes], y[kLanes];
    vst1q_f32(x, a.v);
    vst1q_f32(y, b.v);
    for (int i = 0; i < kLanes; ++i) x[i] = x[i] / y[i];
    return {vld1q_f32(x)};
#endif
}
PIXLIT_SIMD_INLINE F32 min(F32 a, F32 b) { return {vbslq_f32(vcltq_f32(a.v, b.v), a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 max(F32 a, F32 b) { return {vbslq_f32(vcgtq_f32(a.v, b.v), a.v, b.v)}; }
PIXLIT_SIMD_INLINE F32 abs(F32 a) {
    return {vreinterpretq_f32_u32(vandq_u32(vreinterpretq_u32_f32(a.v), vdupq_n_u32(0x7FFFFFFFu)))};
}
PIXLIT_SIMD_INLINE F32 neg(F32 a) {
    return {vreinterpretq_f32_u32(veorq_u32(vreinterpretq_u32_f32(a.v), vdupq_n_u32(0x80000000u)))};
}
PIXLIT_SIMD_INLINE F32 operator-(F32 a) { return neg(a); }
PIXLIT_SIMD_INLINE F32 sqrt(F32 a) {
#if PIXLIT_NEON_A64
    return {vsqrtq_f32(a.v)};
#else
    float x[kLanes];
    vst1q_f32(x, a.v);
    for (int i = 0; i < kLanes; ++i) x[i] = std::sqrt(x[i]);
    return {vld1q_f32(x)};
#endif
}
PIXLIT_SIMD_INLINE F32 floor(F32 a) {
#if PIXLIT_NEON_A64
    return {vrndmq_f32(a.v)};
#else
    // As in the SSE2 backend: truncate through int32 for |a| < 2^23, step down where that
    // rounded up, restore the sign of -0; larger values, Inf and NaN are returned unchanged.
    const uint32x4_t sign = vdupq_n_u32(0x80000000u);
    const uint32x4_t au = vreinterpretq_u32_f32(a.v);
    const float32x4_t t = vcvtq_f32_s32(vcvtq_s32_f32(a.v));
    const float32x4_t down = vreinterpretq_f32_u32(vandq_u32(vcgtq_f32(t, a.v), vreinterpretq_u32_f32(vdupq_n_f32(1.0f))));
    const uint32x4_t f = vorrq_u32(vreinterpretq_u32_f32(vsubq_f32(t, down)), vandq_u32(au, sign));
    const uint32x4_t small = vcltq_f32(vreinterpretq_f32_u32(vbicq_u32(au, sign)), vdupq_n_f32(8388608.0f));
    return {vreinterpretq_f32_u32(vbslq_u32(small, f, au))};
#endif
}
PIXLIT_SIMD_INLINE F32 ceil(F32 a) {
#if PIXLIT_NEON_A64
    return {vrndpq_f32(a.v)};
#else
    return neg(floor(neg(a)));
#endif
}

// ---- comparisons ----
PIXLIT_SIMD_INLINE M32 operator==(F32 a, F32 b) { return {vceqq_f32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator!=(F32 a, F32 b) { return {vmvnq_u32(vceqq_f32(a.v, b.v))}; }
PIXLIT_SIMD_INLINE M32 operator<(F32 a, F32 b) { return {vcltq_f32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator<=(F32 a, F32 b) { return {vcleq_f32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator>(F32 a, F32 b) { return {vcgtq_f32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator>=(F32 a, F32 b) { return {vcgeq_f32(a.v, b.v)}; }

PIXLIT_SIMD_INLINE M32 operator~(M32 a) { return {vmvnq_u32(a.v)}; }
PIXLIT_SIMD_INLINE M32 operator&(M32 a, M32 b) { return {vandq_u32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator|(M32 a, M32 b) { return {vorrq_u32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator^(M32 a, M32 b) { return {veorq_u32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 andnot(M32 a, M32 b) { return {vbicq_u32(b.v, a.v)}; }

PIXLIT_SIMD_INLINE M32 operator==(I32 a, I32 b) { return {vceqq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator!=(I32 a, I32 b) { return {vmvnq_u32(vceqq_s32(a.v, b.v))}; }
PIXLIT_SIMD_INLINE M32 operator<(I32 a, I32 b) { return {vcltq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator<=(I32 a, I32 b) { return {vcleq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator>(I32 a, I32 b) { return {vcgtq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE M32 operator>=(I32 a, I32 b) { return {vcgeq_s32(a.v, b.v)}; }

PIXLIT_SIMD_INLINE F32 select(M32 m, F32 a, F32 b) { return {vbslq_f32(m.v, a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 select(M32 m, I32 a, I32 b) { return {vbslq_s32(m.v, a.v, b.v)}; }

// ---- I32 arithmetic (all wrapping: vabsq/vnegq, not the saturating vqabsq/vqnegq) ----
PIXLIT_SIMD_INLINE I32 operator+(I32 a, I32 b) { return {vaddq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a, I32 b) { return {vsubq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator-(I32 a) { return {vnegq_s32(a.v)}; }
PIXLIT_SIMD_INLINE I32 mullo(I32 a, I32 b) { return {vmulq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 min(I32 a, I32 b) { return {vminq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 max(I32 a, I32 b) { return {vmaxq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 abs(I32 a) { return {vabsq_s32(a.v)}; }

// ---- bitwise ----
PIXLIT_SIMD_INLINE I32 operator&(I32 a, I32 b) { return {vandq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator|(I32 a, I32 b) { return {vorrq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator^(I32 a, I32 b) { return {veorq_s32(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I32 operator~(I32 a) { return {vmvnq_s32(a.v)}; }
PIXLIT_SIMD_INLINE I32 andnot(I32 a, I32 b) { return {vbicq_s32(b.v, a.v)}; }
PIXLIT_SIMD_INLINE I16 operator&(I16 a, I16 b) { return {vandq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator|(I16 a, I16 b) { return {vorrq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator^(I16 a, I16 b) { return {veorq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator~(I16 a) { return {vmvnq_s16(a.v)}; }
PIXLIT_SIMD_INLINE I16 andnot(I16 a, I16 b) { return {vbicq_s16(b.v, a.v)}; }

// ---- shifts by immediate ----
template <int N>
PIXLIT_SIMD_INLINE I32 sll(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    return {vshlq_n_s32(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I32 srl(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    if constexpr (N == 0) {
        return a;
    } else {
        return {vreinterpretq_s32_u32(vshrq_n_u32(vreinterpretq_u32_s32(a.v), N))};
    }
}
template <int N>
PIXLIT_SIMD_INLINE I32 sra(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    if constexpr (N == 0) {
        return a;
    } else {
        return {vshrq_n_s32(a.v, N)};
    }
}
template <int N>
PIXLIT_SIMD_INLINE I16 sll(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    return {vshlq_n_s16(a.v, N)};
}
template <int N>
PIXLIT_SIMD_INLINE I16 srl(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    if constexpr (N == 0) {
        return a;
    } else {
        return {vreinterpretq_s16_u16(vshrq_n_u16(vreinterpretq_u16_s16(a.v), N))};
    }
}
template <int N>
PIXLIT_SIMD_INLINE I16 sra(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    if constexpr (N == 0) {
        return a;
    } else {
        return {vshrq_n_s16(a.v, N)};
    }
}

// ---- conversions and bit casts ----
PIXLIT_SIMD_INLINE F32 to_f32(I32 a) { return {vcvtq_f32_s32(a.v)}; }  // round to nearest even
PIXLIT_SIMD_INLINE I32 trunc_i32(F32 a) { return {detail::fix_cvt(a.v, vcvtq_s32_f32(a.v))}; }
PIXLIT_SIMD_INLINE I32 round_i32(F32 a) {
#if PIXLIT_NEON_A64
    return {detail::fix_cvt(a.v, vcvtnq_s32_f32(a.v))};
#else
    // |a| < 2^23: adding and subtracting copysign(2^23, a) rounds to an integer, ties to even.
    const uint32x4_t sign = vdupq_n_u32(0x80000000u);
    const uint32x4_t au = vreinterpretq_u32_f32(a.v);
    const float32x4_t magic = vreinterpretq_f32_u32(vorrq_u32(vreinterpretq_u32_f32(vdupq_n_f32(8388608.0f)), vandq_u32(au, sign)));
    const float32x4_t r = vsubq_f32(vaddq_f32(a.v, magic), magic);
    const uint32x4_t small = vcltq_f32(vreinterpretq_f32_u32(vbicq_u32(au, sign)), vdupq_n_f32(8388608.0f));
    const float32x4_t x = vbslq_f32(small, r, a.v);
    return {detail::fix_cvt(x, vcvtq_s32_f32(x))};
#endif
}
PIXLIT_SIMD_INLINE I32 as_i32(F32 a) { return {vreinterpretq_s32_f32(a.v)}; }
PIXLIT_SIMD_INLINE F32 as_f32(I32 a) { return {vreinterpretq_f32_s32(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(M32 a) { return {vreinterpretq_s32_u32(a.v)}; }
PIXLIT_SIMD_INLINE I16 as_i16(I32 a) { return {vreinterpretq_s16_s32(a.v)}; }
PIXLIT_SIMD_INLINE I32 as_i32(I16 a) { return {vreinterpretq_s32_s16(a.v)}; }

// ---- I16 ----
PIXLIT_SIMD_INLINE I16 operator+(I16 a, I16 b) { return {vaddq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 operator-(I16 a, I16 b) { return {vsubq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 adds(I16 a, I16 b) { return {vqaddq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 subs(I16 a, I16 b) { return {vqsubq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 min(I16 a, I16 b) { return {vminq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 max(I16 a, I16 b) { return {vmaxq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mullo(I16 a, I16 b) { return {vmulq_s16(a.v, b.v)}; }
PIXLIT_SIMD_INLINE I16 mulhi(I16 a, I16 b) {
    const int32x4_t lo = vmull_s16(vget_low_s16(a.v), vget_low_s16(b.v));
    const int32x4_t hi = vmull_s16(vget_high_s16(a.v), vget_high_s16(b.v));
    return {vcombine_s16(vshrn_n_s32(lo, 16), vshrn_n_s32(hi, 16))};
}
PIXLIT_SIMD_INLINE I16 mulhrs(I16 a, I16 b) { return {vqrdmulhq_s16(a.v, b.v)}; }

PIXLIT_SIMD_INLINE I16 abs(I16 a) { return {vabsq_s16(a.v)}; }
PIXLIT_SIMD_INLINE I16 swap_halves(I16 a) { return {vextq_s16(a.v, a.v, 4)}; }

// ---- packing ----
PIXLIT_SIMD_INLINE I16 pack_i16(I32 a, I32 b) { return {vcombine_s16(vqmovn_s32(a.v), vqmovn_s32(b.v))}; }
PIXLIT_SIMD_INLINE I32 widen_lo(I16 a) { return {vmovl_s16(vget_low_s16(a.v))}; }
PIXLIT_SIMD_INLINE I32 widen_hi(I16 a) { return {vmovl_s16(vget_high_s16(a.v))}; }
PIXLIT_SIMD_INLINE I32 pack_u8(I16 a, I16 b) {
    return {vreinterpretq_s32_u8(vcombine_u8(vqmovun_s16(a.v), vqmovun_s16(b.v)))};
}
PIXLIT_SIMD_INLINE I16 unpack_u8_lo(I32 a) {
    return {vreinterpretq_s16_u16(vmovl_u8(vget_low_u8(vreinterpretq_u8_s32(a.v))))};
}
PIXLIT_SIMD_INLINE I16 unpack_u8_hi(I32 a) {
    return {vreinterpretq_s16_u16(vmovl_u8(vget_high_u8(vreinterpretq_u8_s32(a.v))))};
}

// ---- gather (per lane; NEON has no gather) ----
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index) {
    std::int32_t ix[kLanes], r[kLanes];
    vst1q_s32(ix, index.v);
    for (int i = 0; i < kLanes; ++i) r[i] = base[ix[i]];
    return {vld1q_s32(r)};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index) {
    std::int32_t ix[kLanes];
    float r[kLanes];
    vst1q_s32(ix, index.v);
    for (int i = 0; i < kLanes; ++i) r[i] = base[ix[i]];
    return {vld1q_f32(r)};
}
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index, M32 m) {
    std::int32_t ix[kLanes];
    std::int32_t r[kLanes] = {0, 0, 0, 0};
    vst1q_s32(ix, index.v);
    const unsigned bits = movemask(m);
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1u) r[i] = base[ix[i]];
    return {vld1q_s32(r)};
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index, M32 m) {
    std::int32_t ix[kLanes];
    float r[kLanes] = {0.0f, 0.0f, 0.0f, 0.0f};
    vst1q_s32(ix, index.v);
    const unsigned bits = movemask(m);
    for (int i = 0; i < kLanes; ++i)
        if ((bits >> i) & 1u) r[i] = base[ix[i]];
    return {vld1q_f32(r)};
}

PIXLIT_SIMD_INLINE I32 gather_u8x4(const std::uint8_t* base, I32 offset) {
    std::int32_t ix[kLanes], r[kLanes];
    vst1q_s32(ix, offset.v);
    for (int i = 0; i < kLanes; ++i) std::memcpy(&r[i], base + ix[i], sizeof r[i]);   // little-endian targets
    return {vld1q_s32(r)};
}

}  // inline namespace PIXLIT_SIMD_TU_NS
}  // namespace pixlit::simd::neon

#undef PIXLIT_NEON_A64

#endif
