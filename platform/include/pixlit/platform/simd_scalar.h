// pixlit lane API, scalar backend: the reference every SIMD backend is tested against.
//
// Every backend (scalar, sse2, avx2, neon; namespaces pixlit::simd::<isa>) has exactly this
// API. A kernel is written once against it (see simd.h) and compiled per ISA. The scalar
// backend is 4 lanes of plain arrays, so the same kernel body fits every backend; it compiles
// anywhere (bare metal, no FPU: float ops become soft-float calls with the same IEEE results).
//
// Constants: kIsa (the pixlit::Isa of the namespace), kLanes, kFlushesDenormals (true only
// for armv7 NEON, see simd_neon.h).
// Types (kLanes = 4 here and for sse2/neon, 8 for avx2):
//   F32  kLanes floats          I32  kLanes int32_t
//   M32  kLanes lane masks; every lane is all-ones or all-zeros (canonical). A mask can only
//        be made by the functions below, so it is always canonical.
//   I16  2*kLanes int16_t. as_i16()/as_i32() reinterpret the vector's bytes in memory
//        order (storing one type and loading the other gives the same). On little-endian
//        targets, which every SIMD backend's target is, I16 lane 2i is the low half of I32
//        lane i; on a big-endian target (scalar backend only, e.g. s390x) it is the high half.
//
// Semantics, identical bit for bit on every backend (SSE semantics where ISAs differ):
//   Memory. load_*/store/store_bytes: unaligned, whole vector. load_partial_*/store_partial
//     (n lanes, n clamped to [0, kLanes]): touch only the first n elements, missing lanes
//     load as 0. store_masked: writes exactly the lanes whose mask is set and neither reads
//     nor writes the others (safe at buffer ends and for memory another thread owns).
//     load_u8/load_u16: kLanes elements zero-extended to I32. store_u8/store_u16: the low 8/16
//     bits of each lane (truncation, not saturation: clamp first if needed).
//   Construction. set1_*: broadcast. iota_i32(b): lane i = b + i (wrapping).
//     iota_f32(b): lane i = b + float(i) (one rounding). mask_true/false, mask_first_n(n): lanes
//     [0, n) set, n clamped. mask_from_bits(b): lane i set iff bit i of b is set.
//   F32 arithmetic. + - * / and sqrt: IEEE-754 single, round to nearest even, no FMA
//     contraction (the build passes -ffp-contract=off), denormals kept (see simd_neon.h for
//     armv7, which flushes them). A NaN result is a NaN on every backend, but which payload
//     and sign it carries is unspecified (ISAs propagate different operands); every other
//     result, including the sign of zero, is identical.
//     min(a, b) = a < b ? a : b,  max(a, b) = a > b ? a : b  (SSE minps/maxps): if either is
//     NaN the result is b; min(-0, +0) = +0, min(+0, -0) = -0. The result is always one of
//     the operands, bit for bit.
//     abs clears and neg (and unary -) flips the sign bit only: exact for NaN, Inf, -0.
//     floor, ceil: exact (std::floor/std::ceil), keep -0, Inf, NaN, |x| >= 2^23 unchanged.
//     No approximations (rcp, rsqrt) here: a kernel that wants one writes it, states its
//     error and tests it, so that it is the same on every ISA.
//   F32 comparisons == < <= > >= -> M32: ordered, false if either is NaN. != is true if
//     either is NaN (cmpneqps). Compare +0 == -0 true.
//   I32 arithmetic: + - unary- mullo (low 32 bits of the product) wrap modulo 2^32.
//     min/max signed. abs(INT_MIN) = INT_MIN (wraps, like pabsd).
//   I32 comparisons == != < <= > >= signed -> M32.
//   Bitwise & | ^ ~ on I32, I16 and M32; andnot(a, b) = ~a & b (SSE operand order).
//   Shifts by immediate: sll<N> (left), srl<N> (logical right), sra<N> (arithmetic right);
//     N in [0, 31] for I32, [0, 15] for I16, checked at compile time.
//   Conversions. to_f32(I32): round to nearest even (exact for |x| <= 2^24).
//     trunc_i32(F32): toward zero; round_i32(F32): to nearest, ties to even. Both return
//     INT_MIN (0x80000000, the SSE "integer indefinite") for NaN and for every value outside
//     [-2^31, 2^31) — never INT_MAX, never 0 for NaN.
//     Bit casts: as_i32(F32), as_f32(I32), as_i32(M32) (-1 or 0 per lane), as_i16(I32),
//     as_i32(I16): same bits.
//   Masks. select(m, a, b) = m ? a : b per lane (F32, I32). movemask(m): bit i = lane i.
//     any(m), all(m), none(m).
//   I16 (2*kLanes int16): + - wrap; adds/subs saturate to [-32768, 32767]; min/max signed;
//     mullo = low 16 bits of a*b; mulhi = high 16 bits of the signed 32-bit product
//     ((a*b) >> 16, arithmetic); mulhrs (Q15 multiply, round half up) =
//     (a*b + 0x4000) >> 15 saturated: the only input that overflows, -32768 * -32768, gives
//     32767 (NEON vqrdmulh; SSSE3 pmulhrsw would give -32768, this API does not).
//     abs(I16): |a|, abs(-32768) = -32768 (wraps, like pabsw). swap_halves(I16): lanes
//     [0, kLanes) and [kLanes, 2 kLanes) exchanged (two pixel groups packed by pack_i16 trade
//     places; the order inside each group is kept).
//   Packing. pack_i16(a, b): I32 -> I16 saturating, lanes a[0..kLanes) then b[0..kLanes).
//     widen_lo(I16)/widen_hi(I16): I16 lanes [0, kLanes) / [kLanes, 2 kLanes) sign-extended.
//     pack_u8(a, b): I16 -> uint8 saturating to [0, 255]; the 4*kLanes bytes a[..] then b[..]
//     are returned in an I32 in memory order (byte j is memory byte j%4 of lane j/4): store it
//     with store_bytes(). unpack_u8_lo/hi(I32): bytes [0, 2 kLanes) / [2 kLanes, 4 kLanes) of
//     the vector zero-extended to I16 (the inverse of pack_u8 for in-range values).
//   Gather. gather_i32(base, index), gather_f32(base, index): lane i = base[index[i]]; every
//     index must be valid. With a mask, inactive lanes are 0 and their index is never used.
//     gather_u8x4(base, offset): lane i = base[o] | base[o+1] << 8 | base[o+2] << 16 |
//     base[o+3] << 24 with o = offset[i], a byte offset (no alignment; bytes o..o+3 must be
//     valid): packed 3-byte texels, the same value on little- and big-endian targets.
//
// ODR note: the functions live in an inline namespace named after the compile flags of the
// translation unit (see PIXLIT_SIMD_TU_NS), so a scalar helper instantiated in an -mavx2
// translation unit can never be picked by the linker for a baseline one. Types are shared.
#ifndef PIXLIT_PLATFORM_SIMD_SCALAR_H
#define PIXLIT_PLATFORM_SIMD_SCALAR_H

#include <cmath>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/cpu.h"

#ifndef PIXLIT_SIMD_TU_NS
#if defined(__AVX512F__)
#define PIXLIT_SIMD_TU_NS tu_avx512
#elif defined(__AVX2__)
#define PIXLIT_SIMD_TU_NS tu_avx2
#elif defined(__AVX__)
#define PIXLIT_SIMD_TU_NS tu_avx
#else
#define PIXLIT_SIMD_TU_NS tu_base
#endif
#endif

#if defined(__GNUC__)
#define PIXLIT_SIMD_INLINE inline __attribute__((always_inline))
#else
#define PIXLIT_SIMD_INLINE inline
#endif

namespace pixlit::simd::scalar {

inline constexpr Isa kIsa = Isa::scalar;
inline constexpr int kLanes = 4;
// True only for armv7 NEON (simd_neon.h), whose float unit flushes denormals to zero.
inline constexpr bool kFlushesDenormals = false;

struct F32 { float v[kLanes]; };
struct I32 { std::int32_t v[kLanes]; };
struct M32 { std::uint32_t v[kLanes]; };
struct I16 { std::int16_t v[2 * kLanes]; };

inline namespace PIXLIT_SIMD_TU_NS {

namespace detail {
PIXLIT_SIMD_INLINE std::uint32_t bits(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
PIXLIT_SIMD_INLINE float from_bits(std::uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}
PIXLIT_SIMD_INLINE std::uint32_t lane_mask(bool b) { return b ? 0xFFFFFFFFu : 0u; }
PIXLIT_SIMD_INLINE int clamp_lanes(int n) { return n < 0 ? 0 : (n > kLanes ? kLanes : n); }
PIXLIT_SIMD_INLINE std::int16_t sat16(std::int32_t x) {
    return static_cast<std::int16_t>(x < -32768 ? -32768 : (x > 32767 ? 32767 : x));
}
PIXLIT_SIMD_INLINE std::int32_t wrap32(std::uint32_t u) {
    // Two's complement reinterpretation without implementation-defined conversion.
    std::int32_t s;
    std::memcpy(&s, &u, sizeof s);
    return s;
}
PIXLIT_SIMD_INLINE std::int16_t wrap16(std::uint32_t u) {
    const std::uint16_t lo = static_cast<std::uint16_t>(u & 0xFFFFu);
    std::int16_t s;
    std::memcpy(&s, &lo, sizeof s);
    return s;
}
// float -> int32 with the SSE out-of-range rule; x is already integral or gets truncated.
PIXLIT_SIMD_INLINE std::int32_t cvtt(float x) {
    if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT32_MIN;
    return static_cast<std::int32_t>(x);
}
// Round to nearest even in float: exact for |x| < 2^23 in the default rounding mode.
PIXLIT_SIMD_INLINE float rne(float x) {
    const float big = 8388608.0f;  // 2^23: above it every float is an integer
    if (!(std::fabs(x) < big)) return x;
    const float magic = x < 0.0f ? -big : big;
    return (x + magic) - magic;
}
}  // namespace detail

// ---- memory ----
PIXLIT_SIMD_INLINE F32 load_f32(const float* p) { F32 r; std::memcpy(r.v, p, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE I32 load_i32(const std::int32_t* p) { I32 r; std::memcpy(r.v, p, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE I16 load_i16(const std::int16_t* p) { I16 r; std::memcpy(r.v, p, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE I32 load_bytes(const void* p) { I32 r; std::memcpy(r.v, p, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE void store(float* p, F32 a) { std::memcpy(p, a.v, sizeof a.v); }
PIXLIT_SIMD_INLINE void store(std::int32_t* p, I32 a) { std::memcpy(p, a.v, sizeof a.v); }
PIXLIT_SIMD_INLINE void store(std::int16_t* p, I16 a) { std::memcpy(p, a.v, sizeof a.v); }
PIXLIT_SIMD_INLINE void store_bytes(void* p, I32 a) { std::memcpy(p, a.v, sizeof a.v); }

PIXLIT_SIMD_INLINE F32 load_partial_f32(const float* p, int n) {
    F32 r{};
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) r.v[i] = p[i];
    return r;
}
PIXLIT_SIMD_INLINE I32 load_partial_i32(const std::int32_t* p, int n) {
    I32 r{};
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) r.v[i] = p[i];
    return r;
}
PIXLIT_SIMD_INLINE void store_partial(float* p, F32 a, int n) {
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) p[i] = a.v[i];
}
PIXLIT_SIMD_INLINE void store_partial(std::int32_t* p, I32 a, int n) {
    const int k = detail::clamp_lanes(n);
    for (int i = 0; i < k; ++i) p[i] = a.v[i];
}
PIXLIT_SIMD_INLINE void store_masked(float* p, M32 m, F32 a) {
    for (int i = 0; i < kLanes; ++i)
        if (m.v[i]) p[i] = a.v[i];
}
PIXLIT_SIMD_INLINE void store_masked(std::int32_t* p, M32 m, I32 a) {
    for (int i = 0; i < kLanes; ++i)
        if (m.v[i]) p[i] = a.v[i];
}
PIXLIT_SIMD_INLINE I32 load_u8(const std::uint8_t* p) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = p[i];
    return r;
}
PIXLIT_SIMD_INLINE I32 load_u16(const std::uint16_t* p) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = p[i];
    return r;
}
PIXLIT_SIMD_INLINE void store_u8(std::uint8_t* p, I32 a) {
    for (int i = 0; i < kLanes; ++i) p[i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(a.v[i]) & 0xFFu);
}
PIXLIT_SIMD_INLINE void store_u16(std::uint16_t* p, I32 a) {
    for (int i = 0; i < kLanes; ++i) p[i] = static_cast<std::uint16_t>(static_cast<std::uint32_t>(a.v[i]) & 0xFFFFu);
}

// ---- construction ----
PIXLIT_SIMD_INLINE F32 set1_f32(float x) { F32 r; for (float& e : r.v) e = x; return r; }
PIXLIT_SIMD_INLINE I32 set1_i32(std::int32_t x) { I32 r; for (std::int32_t& e : r.v) e = x; return r; }
PIXLIT_SIMD_INLINE I16 set1_i16(std::int16_t x) { I16 r; for (std::int16_t& e : r.v) e = x; return r; }
PIXLIT_SIMD_INLINE I32 iota_i32(std::int32_t base) {
    I32 r;
    for (int i = 0; i < kLanes; ++i)
        r.v[i] = detail::wrap32(static_cast<std::uint32_t>(base) + static_cast<std::uint32_t>(i));
    return r;
}
PIXLIT_SIMD_INLINE F32 iota_f32(float base) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = base + static_cast<float>(i);
    return r;
}
PIXLIT_SIMD_INLINE M32 mask_true() { M32 r; for (std::uint32_t& e : r.v) e = 0xFFFFFFFFu; return r; }
PIXLIT_SIMD_INLINE M32 mask_false() { M32 r; for (std::uint32_t& e : r.v) e = 0u; return r; }
PIXLIT_SIMD_INLINE M32 mask_first_n(int n) {
    M32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::lane_mask(i < n);
    return r;
}
PIXLIT_SIMD_INLINE M32 mask_from_bits(unsigned bits) {
    M32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::lane_mask(((bits >> i) & 1u) != 0);
    return r;
}

// ---- F32 arithmetic ----
#define PIXLIT_SCALAR_F32_BINOP(op)                                            \
    PIXLIT_SIMD_INLINE F32 operator op(F32 a, F32 b) {                         \
        F32 r;                                                                 \
        for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[i] op b.v[i];            \
        return r;                                                              \
    }
PIXLIT_SCALAR_F32_BINOP(+)
PIXLIT_SCALAR_F32_BINOP(-)
PIXLIT_SCALAR_F32_BINOP(*)
PIXLIT_SCALAR_F32_BINOP(/)
#undef PIXLIT_SCALAR_F32_BINOP

PIXLIT_SIMD_INLINE F32 min(F32 a, F32 b) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE F32 max(F32 a, F32 b) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE F32 abs(F32 a) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::from_bits(detail::bits(a.v[i]) & 0x7FFFFFFFu);
    return r;
}
PIXLIT_SIMD_INLINE F32 neg(F32 a) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::from_bits(detail::bits(a.v[i]) ^ 0x80000000u);
    return r;
}
PIXLIT_SIMD_INLINE F32 operator-(F32 a) { return neg(a); }
PIXLIT_SIMD_INLINE F32 sqrt(F32 a) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = std::sqrt(a.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE F32 floor(F32 a) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = std::floor(a.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE F32 ceil(F32 a) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = std::ceil(a.v[i]);
    return r;
}

// ---- F32 comparisons ----
#define PIXLIT_SCALAR_CMP(T, op)                                                        \
    PIXLIT_SIMD_INLINE M32 operator op(T a, T b) {                                      \
        M32 r;                                                                          \
        for (int i = 0; i < kLanes; ++i) r.v[i] = detail::lane_mask(a.v[i] op b.v[i]);  \
        return r;                                                                       \
    }
PIXLIT_SCALAR_CMP(F32, ==)
PIXLIT_SCALAR_CMP(F32, !=)
PIXLIT_SCALAR_CMP(F32, <)
PIXLIT_SCALAR_CMP(F32, <=)
PIXLIT_SCALAR_CMP(F32, >)
PIXLIT_SCALAR_CMP(F32, >=)
PIXLIT_SCALAR_CMP(I32, ==)
PIXLIT_SCALAR_CMP(I32, !=)
PIXLIT_SCALAR_CMP(I32, <)
PIXLIT_SCALAR_CMP(I32, <=)
PIXLIT_SCALAR_CMP(I32, >)
PIXLIT_SCALAR_CMP(I32, >=)
#undef PIXLIT_SCALAR_CMP

// ---- I32 arithmetic ----
PIXLIT_SIMD_INLINE I32 operator+(I32 a, I32 b) {
    I32 r;
    for (int i = 0; i < kLanes; ++i)
        r.v[i] = detail::wrap32(static_cast<std::uint32_t>(a.v[i]) + static_cast<std::uint32_t>(b.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I32 operator-(I32 a, I32 b) {
    I32 r;
    for (int i = 0; i < kLanes; ++i)
        r.v[i] = detail::wrap32(static_cast<std::uint32_t>(a.v[i]) - static_cast<std::uint32_t>(b.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I32 operator-(I32 a) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::wrap32(0u - static_cast<std::uint32_t>(a.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I32 mullo(I32 a, I32 b) {
    I32 r;
    for (int i = 0; i < kLanes; ++i)
        r.v[i] = detail::wrap32(static_cast<std::uint32_t>(a.v[i]) * static_cast<std::uint32_t>(b.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I32 min(I32 a, I32 b) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE I32 max(I32 a, I32 b) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE I32 abs(I32 a) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) {
        const std::uint32_t u = static_cast<std::uint32_t>(a.v[i]);
        r.v[i] = detail::wrap32(a.v[i] < 0 ? 0u - u : u);
    }
    return r;
}

// ---- bitwise ----
#define PIXLIT_SCALAR_BITOP(T, op)                                             \
    PIXLIT_SIMD_INLINE T operator op(T a, T b) {                               \
        T r;                                                                   \
        for (unsigned i = 0; i < sizeof(a.v) / sizeof(a.v[0]); ++i)            \
            r.v[i] = static_cast<decltype(r.v[0] + 0)>(a.v[i] op b.v[i]);      \
        return r;                                                              \
    }
PIXLIT_SCALAR_BITOP(I32, &)
PIXLIT_SCALAR_BITOP(I32, |)
PIXLIT_SCALAR_BITOP(I32, ^)
PIXLIT_SCALAR_BITOP(M32, &)
PIXLIT_SCALAR_BITOP(M32, |)
PIXLIT_SCALAR_BITOP(M32, ^)
#undef PIXLIT_SCALAR_BITOP
PIXLIT_SIMD_INLINE I16 operator&(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = static_cast<std::int16_t>(a.v[i] & b.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I16 operator|(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = static_cast<std::int16_t>(a.v[i] | b.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I16 operator^(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = static_cast<std::int16_t>(a.v[i] ^ b.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I32 operator~(I32 a) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = ~a.v[i];
    return r;
}
PIXLIT_SIMD_INLINE M32 operator~(M32 a) {
    M32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = ~a.v[i];
    return r;
}
PIXLIT_SIMD_INLINE I16 operator~(I16 a) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = static_cast<std::int16_t>(~a.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I32 andnot(I32 a, I32 b) { return ~a & b; }
PIXLIT_SIMD_INLINE M32 andnot(M32 a, M32 b) { return ~a & b; }
PIXLIT_SIMD_INLINE I16 andnot(I16 a, I16 b) { return ~a & b; }

// ---- shifts by immediate ----
template <int N>
PIXLIT_SIMD_INLINE I32 sll(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::wrap32(static_cast<std::uint32_t>(a.v[i]) << N);
    return r;
}
template <int N>
PIXLIT_SIMD_INLINE I32 srl(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::wrap32(static_cast<std::uint32_t>(a.v[i]) >> N);
    return r;
}
template <int N>
PIXLIT_SIMD_INLINE I32 sra(I32 a) {
    static_assert(N >= 0 && N <= 31, "I32 shift count must be in [0, 31]");
    I32 r;
    // GCC and Clang define >> of a negative value as arithmetic (C++20 makes it standard).
    for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[i] >> N;
    return r;
}
template <int N>
PIXLIT_SIMD_INLINE I16 sll(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i)
        r.v[i] = detail::wrap16(static_cast<std::uint32_t>(static_cast<std::uint16_t>(a.v[i])) << N);
    return r;
}
template <int N>
PIXLIT_SIMD_INLINE I16 srl(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i)
        r.v[i] = detail::wrap16(static_cast<std::uint32_t>(static_cast<std::uint16_t>(a.v[i])) >> N);
    return r;
}
template <int N>
PIXLIT_SIMD_INLINE I16 sra(I16 a) {
    static_assert(N >= 0 && N <= 15, "I16 shift count must be in [0, 15]");
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = static_cast<std::int16_t>(a.v[i] >> N);
    return r;
}

// ---- conversions and bit casts ----
PIXLIT_SIMD_INLINE F32 to_f32(I32 a) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = static_cast<float>(a.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I32 trunc_i32(F32 a) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::cvtt(a.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I32 round_i32(F32 a) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = detail::cvtt(detail::rne(a.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I32 as_i32(F32 a) { I32 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE F32 as_f32(I32 a) { F32 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE I32 as_i32(M32 a) { I32 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE I16 as_i16(I32 a) { I16 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }
PIXLIT_SIMD_INLINE I32 as_i32(I16 a) { I32 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }

// ---- masks ----
PIXLIT_SIMD_INLINE F32 select(M32 m, F32 a, F32 b) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE I32 select(M32 m, I32 a, I32 b) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE unsigned movemask(M32 m) {
    unsigned bits = 0;
    for (int i = 0; i < kLanes; ++i) bits |= (m.v[i] & 1u) << i;
    return bits;
}
PIXLIT_SIMD_INLINE bool any(M32 m) { return movemask(m) != 0; }
PIXLIT_SIMD_INLINE bool all(M32 m) { return movemask(m) == (1u << kLanes) - 1u; }
PIXLIT_SIMD_INLINE bool none(M32 m) { return movemask(m) == 0; }

// ---- I16 ----
PIXLIT_SIMD_INLINE I16 operator+(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i)
        r.v[i] = detail::wrap16(static_cast<std::uint32_t>(static_cast<std::uint16_t>(a.v[i])) +
                                static_cast<std::uint16_t>(b.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I16 operator-(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i)
        r.v[i] = detail::wrap16(static_cast<std::uint32_t>(static_cast<std::uint16_t>(a.v[i])) -
                                static_cast<std::uint16_t>(b.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I16 adds(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = detail::sat16(a.v[i] + b.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I16 subs(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = detail::sat16(a.v[i] - b.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I16 min(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE I16 max(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i];
    return r;
}
PIXLIT_SIMD_INLINE I16 mullo(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i)
        r.v[i] = detail::wrap16(static_cast<std::uint32_t>(a.v[i] * b.v[i]));
    return r;
}
PIXLIT_SIMD_INLINE I16 mulhi(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = static_cast<std::int16_t>((a.v[i] * b.v[i]) >> 16);
    return r;
}
PIXLIT_SIMD_INLINE I16 mulhrs(I16 a, I16 b) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = detail::sat16((a.v[i] * b.v[i] + 0x4000) >> 15);
    return r;
}
PIXLIT_SIMD_INLINE I16 abs(I16 a) {
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i)
        r.v[i] = static_cast<std::int16_t>(a.v[i] < 0 ? static_cast<std::uint16_t>(0u - static_cast<std::uint16_t>(a.v[i])) : a.v[i]);
    return r;
}
PIXLIT_SIMD_INLINE I16 swap_halves(I16 a) {
    I16 r;
    for (int i = 0; i < kLanes; ++i) {
        r.v[i] = a.v[kLanes + i];
        r.v[kLanes + i] = a.v[i];
    }
    return r;
}

// ---- packing ----
PIXLIT_SIMD_INLINE I16 pack_i16(I32 a, I32 b) {
    I16 r;
    for (int i = 0; i < kLanes; ++i) {
        r.v[i] = detail::sat16(a.v[i]);
        r.v[kLanes + i] = detail::sat16(b.v[i]);
    }
    return r;
}
PIXLIT_SIMD_INLINE I32 widen_lo(I16 a) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[i];
    return r;
}
PIXLIT_SIMD_INLINE I32 widen_hi(I16 a) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = a.v[kLanes + i];
    return r;
}
PIXLIT_SIMD_INLINE I32 pack_u8(I16 a, I16 b) {
    std::uint8_t bytes[4 * kLanes];
    for (int i = 0; i < 2 * kLanes; ++i) {
        const int x = a.v[i], y = b.v[i];
        bytes[i] = static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
        bytes[2 * kLanes + i] = static_cast<std::uint8_t>(y < 0 ? 0 : (y > 255 ? 255 : y));
    }
    return load_bytes(bytes);
}
PIXLIT_SIMD_INLINE I16 unpack_u8_lo(I32 a) {
    std::uint8_t bytes[4 * kLanes];
    store_bytes(bytes, a);
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = bytes[i];
    return r;
}
PIXLIT_SIMD_INLINE I16 unpack_u8_hi(I32 a) {
    std::uint8_t bytes[4 * kLanes];
    store_bytes(bytes, a);
    I16 r;
    for (int i = 0; i < 2 * kLanes; ++i) r.v[i] = bytes[2 * kLanes + i];
    return r;
}

// ---- gather ----
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = base[index.v[i]];
    return r;
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = base[index.v[i]];
    return r;
}
PIXLIT_SIMD_INLINE I32 gather_i32(const std::int32_t* base, I32 index, M32 m) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = m.v[i] ? base[index.v[i]] : 0;
    return r;
}
PIXLIT_SIMD_INLINE F32 gather_f32(const float* base, I32 index, M32 m) {
    F32 r;
    for (int i = 0; i < kLanes; ++i) r.v[i] = m.v[i] ? base[index.v[i]] : 0.0f;
    return r;
}

PIXLIT_SIMD_INLINE I32 gather_u8x4(const std::uint8_t* base, I32 offset) {
    I32 r;
    for (int i = 0; i < kLanes; ++i) {
        const std::uint8_t* p = base + offset.v[i];
        r.v[i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                                           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24));
    }
    return r;
}

}  // inline namespace PIXLIT_SIMD_TU_NS
}  // namespace pixlit::simd::scalar

#endif
