// Named fixed-point formats. A format is a type, Fixed<IntBits, FracBits, Storage>: the value
// is raw * 2^-FracBits. IntBits counts the sign bit of a signed storage type, so
// IntBits + FracBits is exactly the storage width (Q1_15 = 1 sign bit + 15 fraction bits, the
// CMSIS "1.15" convention; its range is [-1, 1)).
//
// Every operation below states how it rounds and whether it saturates or wraps:
//
//   operation               rounding                              overflow
//   from_float/from_double  nearest, ties to even (= SSE cvtps2dq,  saturates; NaN -> 0,
//                           NEON vcvtn, the default FP mode)        +-Inf -> max/min
//   from_int                exact                                 saturates
//   to_double               exact (every format here has <= 53 bits)
//   to_float                exact if raw has <= 24 significant bits, else nearest-even
//   add_sat/sub_sat/neg_sat exact                                 saturates
//   add_wrap/sub_wrap       exact                                 wraps modulo 2^bits
//   mul_wide                exact (wider result type)             cannot overflow
//   mul_round, mul<R>       nearest, ties toward +inf ("round      saturates
//                           half up": floor(x + 1/2), the rounding
//                           of pmulhrsw and NEON vqrdmulh)
//   mul_floor               toward -inf (arithmetic shift)        saturates
//   convert<R>              nearest, ties toward +inf if bits are  saturates
//                           dropped; exact otherwise
//   floor_int/round_int     toward -inf / nearest ties toward +inf exact (result is int32)
//
// Nothing here divides, so no helper needs a hardware divider (Cortex-M0+ has none).
// Multiplies of two formats of <= 16 bits use 32-bit integers; with a 32-bit operand they use
// 64-bit integers (a library call on Cortex-M0+/M3, cheap on M4+ and 64-bit hosts).
// Everything is constexpr and noexcept; nothing uses exceptions, RTTI, heap or I/O.
#ifndef PIXLIT_CORE_FIXED_H
#define PIXLIT_CORE_FIXED_H

#include <cstdint>
#include <limits>
#include <type_traits>

namespace pixlit {

namespace fixed_detail {

template <class T>
constexpr int bits_of() noexcept {
    return std::numeric_limits<T>::digits + (std::is_signed<T>::value ? 1 : 0);
}

// The integer type that holds the exact product of an A and a B.
template <class A, class B>
struct product {
    static constexpr bool is_signed = std::is_signed<A>::value || std::is_signed<B>::value;
    static constexpr bool narrow = bits_of<A>() <= 16 && bits_of<B>() <= 16;
    using type = std::conditional_t<
        narrow, std::conditional_t<is_signed, std::int32_t, std::uint32_t>,
        std::conditional_t<is_signed, std::int64_t, std::uint64_t>>;
};

// floor(v / 2^s) for any sign without relying on implementation-defined right shifts of
// negative values (C++17); compilers turn this into one arithmetic shift.
template <class T>
constexpr T shr_floor(T v, int s) noexcept {
    if constexpr (std::is_signed<T>::value) {
        return v >= 0 ? static_cast<T>(v >> s) : static_cast<T>(~((~v) >> s));
    } else {
        return static_cast<T>(v >> s);
    }
}

// floor(v / 2^s + 1/2) for s >= 1, without the overflow that v + 2^(s-1) could cause:
// floor(v / 2^(s-1)) = 2 floor(v / 2^s) + bit (s-1) of v.
template <class T>
constexpr T shr_round_half_up(T v, int s) noexcept {
    return static_cast<T>(shr_floor(v, s) + (shr_floor(v, s - 1) & 1));
}

// Clamp any integer to the range of storage type S. Compares in 32 bits whenever both
// ranges fit there (so 16-bit formats never need 64-bit arithmetic on a 32-bit core).
template <class S, class T>
constexpr S saturate_cast(T v) noexcept {
    using L = std::numeric_limits<S>;
    constexpr int s_value_bits = std::numeric_limits<S>::digits;  // excluding a sign bit
    if constexpr (std::is_signed<T>::value) {
        constexpr bool narrow = bits_of<T>() <= 32 && s_value_bits <= 31;
        using W = std::conditional_t<narrow, std::int32_t, std::int64_t>;
        const W w = static_cast<W>(v);
        if constexpr (std::is_signed<S>::value) {
            if constexpr (s_value_bits < std::numeric_limits<T>::digits) {
                if (w < static_cast<W>(L::min())) return L::min();
                if (w > static_cast<W>(L::max())) return L::max();
            }
        } else {
            if (w < 0) return S(0);
            if constexpr (s_value_bits < std::numeric_limits<T>::digits) {
                if (w > static_cast<W>(L::max())) return L::max();
            }
        }
        return static_cast<S>(w);
    } else {
        using W = std::conditional_t<(bits_of<T>() <= 32), std::uint32_t, std::uint64_t>;
        const W w = static_cast<W>(v);
        if constexpr (s_value_bits < std::numeric_limits<T>::digits) {
            if (w > static_cast<W>(L::max())) return L::max();
        }
        return static_cast<S>(w);
    }
}

// The integer type for a sum or difference of two S: 32 bits for <= 16-bit storage.
template <class S>
using sum_t = std::conditional_t<(bits_of<S>() <= 16), std::int32_t, std::int64_t>;

// 2^e as an exact floating-point value (|e| <= 64).
template <class F>
constexpr F pow2(int e) noexcept {
    F r = F(1);
    for (int i = 0; i < e; ++i) r *= F(2);
    for (int i = 0; i > e; --i) r /= F(2);
    return r;
}

// Round an already scaled value to storage S: nearest, ties to even; NaN -> 0; saturating.
// Scaling by 2^FracBits before the call is exact (a power of two), so this is the only
// rounding of a conversion.
template <class S, class F>
constexpr S round_scaled(F scaled) noexcept {
    using L = std::numeric_limits<S>;
    if (!(scaled == scaled)) return S(0);  // NaN
    // lo = min raw, hi = max raw + 1: both powers of two (or 0), exact in F.
    constexpr F lo = std::is_signed<S>::value ? -pow2<F>(bits_of<S>() - 1) : F(0);
    constexpr F hi = pow2<F>(std::is_signed<S>::value ? bits_of<S>() - 1 : bits_of<S>());
    if (scaled <= lo) return L::min();
    if (scaled >= hi) return L::max();
    // lo < scaled < hi here, so truncation fits I (int32 whenever the storage range fits it,
    // avoiding a float -> int64 library call on 32-bit cores) and scaled - t is exact.
    using I = std::conditional_t<(bits_of<S>() < 32 || (bits_of<S>() == 32 && std::is_signed<S>::value)),
                                 std::int32_t, std::int64_t>;
    const I t = static_cast<I>(scaled);
    const F frac = scaled - static_cast<F>(t);
    if (frac > F(0.5) || (frac == F(0.5) && (t & 1) != 0)) {
        if (t == std::numeric_limits<I>::max()) return L::max();
        return saturate_cast<S>(static_cast<I>(t + 1));
    }
    if (frac < F(-0.5) || (frac == F(-0.5) && (t & 1) != 0)) return saturate_cast<S>(static_cast<I>(t - 1));
    return saturate_cast<S>(t);
}

}  // namespace fixed_detail

template <int IntBits, int FracBits, class Storage>
struct Fixed {
    static_assert(std::is_integral<Storage>::value, "fixed-point storage must be an integer");
    static_assert(IntBits >= 0 && FracBits >= 0, "bit counts are non-negative");
    static_assert(IntBits + FracBits == fixed_detail::bits_of<Storage>(),
                  "IntBits (sign included) + FracBits must be the storage width");

    using storage_type = Storage;
    static constexpr int int_bits = IntBits;
    static constexpr int frac_bits = FracBits;
    static constexpr int total_bits = IntBits + FracBits;
    static constexpr bool is_signed = std::is_signed<Storage>::value;
    static constexpr Storage raw_max = std::numeric_limits<Storage>::max();
    static constexpr Storage raw_min = std::numeric_limits<Storage>::min();
    static constexpr Storage raw_one_or_max =
        FracBits < total_bits - (is_signed ? 1 : 0)
            ? static_cast<Storage>(static_cast<std::uint64_t>(1) << FracBits)
            : raw_max;  // the format cannot hold 1.0: nearest is max()

    Storage raw = 0;

    static constexpr Fixed from_raw(Storage r) noexcept {
        Fixed f;
        f.raw = r;
        return f;
    }
    static constexpr Fixed max() noexcept { return from_raw(raw_max); }
    static constexpr Fixed min() noexcept { return from_raw(raw_min); }
    static constexpr Fixed epsilon() noexcept { return from_raw(Storage(1)); }
    static constexpr Fixed zero() noexcept { return from_raw(Storage(0)); }
    // 1.0, or max() for formats whose range ends below 1 (Q1_15, UQ0_16).
    static constexpr Fixed one() noexcept { return from_raw(raw_one_or_max); }

    // Nearest, ties to even; NaN -> 0; out of range and +-Inf saturate to max()/min().
    static constexpr Fixed from_double(double v) noexcept {
        return from_raw(fixed_detail::round_scaled<Storage>(v * fixed_detail::pow2<double>(FracBits)));
    }
    static constexpr Fixed from_float(float v) noexcept {
        // The scaling by 2^FracBits is exact in float too (it may reach Inf, which saturates).
        return from_raw(fixed_detail::round_scaled<Storage>(v * fixed_detail::pow2<float>(FracBits)));
    }
    // Exact when the integer fits; saturates otherwise.
    static constexpr Fixed from_int(std::int32_t v) noexcept {
        static_assert(FracBits <= 32, "v * 2^FracBits must fit int64");
        const std::int64_t scaled = static_cast<std::int64_t>(v) * (std::int64_t(1) << FracBits);
        return from_raw(fixed_detail::saturate_cast<Storage>(scaled));
    }

    constexpr double to_double() const noexcept {
        return static_cast<double>(raw) * fixed_detail::pow2<double>(-FracBits);
    }
    constexpr float to_float() const noexcept {
        return static_cast<float>(raw) * fixed_detail::pow2<float>(-FracBits);
    }
    // floor(value), exact. For formats with more than 31 integer bits the result saturates.
    constexpr std::int32_t floor_int() const noexcept {
        return fixed_detail::saturate_cast<std::int32_t>(
            fixed_detail::shr_floor(static_cast<std::int64_t>(raw), FracBits));
    }
    // floor(value + 1/2): nearest, ties toward +inf.
    constexpr std::int32_t round_int() const noexcept {
        if constexpr (FracBits == 0) {
            return fixed_detail::saturate_cast<std::int32_t>(raw);
        } else {
            return fixed_detail::saturate_cast<std::int32_t>(
                fixed_detail::shr_round_half_up(static_cast<std::int64_t>(raw), FracBits));
        }
    }
    // The fraction bits alone, value - floor(value), as raw units of 2^-FracBits.
    constexpr std::uint32_t frac_raw() const noexcept {
        return static_cast<std::uint32_t>(static_cast<std::uint64_t>(raw) &
                                          ((std::uint64_t(1) << FracBits) - 1u));
    }

    friend constexpr bool operator==(Fixed a, Fixed b) noexcept { return a.raw == b.raw; }
    friend constexpr bool operator!=(Fixed a, Fixed b) noexcept { return a.raw != b.raw; }
    friend constexpr bool operator<(Fixed a, Fixed b) noexcept { return a.raw < b.raw; }
    friend constexpr bool operator<=(Fixed a, Fixed b) noexcept { return a.raw <= b.raw; }
    friend constexpr bool operator>(Fixed a, Fixed b) noexcept { return a.raw > b.raw; }
    friend constexpr bool operator>=(Fixed a, Fixed b) noexcept { return a.raw >= b.raw; }
};

template <class T>
struct is_fixed : std::false_type {};
template <int I, int F, class S>
struct is_fixed<Fixed<I, F, S>> : std::true_type {};

// ---- the named formats -------------------------------------------------------------------
using Q1_15 = Fixed<1, 15, std::int16_t>;     // [-1, 1), step 2^-15: unit vectors, combiner math
using Q2_14 = Fixed<2, 14, std::int16_t>;     // [-2, 2): dot products and sums of two units
using Q4_12 = Fixed<4, 12, std::int16_t>;     // [-8, 8): expand/bias/scale intermediates
using Q8_8 = Fixed<8, 8, std::int16_t>;       // [-128, 128)
using Q16_16 = Fixed<16, 16, std::int32_t>;   // [-32768, 32768): general setup values
using Q2_30 = Fixed<2, 30, std::int32_t>;     // [-2, 2): the exact product of two Q1_15
using Q32_32 = Fixed<32, 32, std::int64_t>;   // exact product of two Q16_16
using UQ0_8 = Fixed<0, 8, std::uint8_t>;      // [0, 1), step 1/256 (binary, not a colour)
using UQ0_16 = Fixed<0, 16, std::uint16_t>;   // [0, 1), step 2^-16: texture coordinates
using UQ8_8 = Fixed<8, 8, std::uint16_t>;     // [0, 256)
// Raster positions: window coordinates with 4 (Fx28_4, the GL/D3D grid) or 8 (Fx24_8)
// sub-pixel bits. Ranges +-2^27 and +-2^23 pixels, far beyond kMaxViewDimension.
using Fx28_4 = Fixed<28, 4, std::int32_t>;
using Fx24_8 = Fixed<24, 8, std::int32_t>;

// ---- arithmetic ---------------------------------------------------------------------------

// Saturating a + b, a - b, -a (exact unless the result leaves the format's range).
template <int I, int F, class S>
constexpr Fixed<I, F, S> add_sat(Fixed<I, F, S> a, Fixed<I, F, S> b) noexcept {
    return Fixed<I, F, S>::from_raw(fixed_detail::saturate_cast<S>(
        static_cast<fixed_detail::sum_t<S>>(static_cast<fixed_detail::sum_t<S>>(a.raw) +
                                           static_cast<fixed_detail::sum_t<S>>(b.raw))));
}
template <int I, int F, class S>
constexpr Fixed<I, F, S> sub_sat(Fixed<I, F, S> a, Fixed<I, F, S> b) noexcept {
    return Fixed<I, F, S>::from_raw(fixed_detail::saturate_cast<S>(
        static_cast<fixed_detail::sum_t<S>>(static_cast<fixed_detail::sum_t<S>>(a.raw) -
                                           static_cast<fixed_detail::sum_t<S>>(b.raw))));
}
template <int I, int F, class S>
constexpr Fixed<I, F, S> neg_sat(Fixed<I, F, S> a) noexcept {
    return Fixed<I, F, S>::from_raw(
        fixed_detail::saturate_cast<S>(-static_cast<fixed_detail::sum_t<S>>(a.raw)));
}

// Wrapping a + b, a - b: two's complement modulo 2^bits (computed unsigned, so no UB).
template <int I, int F, class S>
constexpr Fixed<I, F, S> add_wrap(Fixed<I, F, S> a, Fixed<I, F, S> b) noexcept {
    using U = std::make_unsigned_t<S>;
    return Fixed<I, F, S>::from_raw(
        static_cast<S>(static_cast<U>(static_cast<U>(a.raw) + static_cast<U>(b.raw))));
}
template <int I, int F, class S>
constexpr Fixed<I, F, S> sub_wrap(Fixed<I, F, S> a, Fixed<I, F, S> b) noexcept {
    using U = std::make_unsigned_t<S>;
    return Fixed<I, F, S>::from_raw(
        static_cast<S>(static_cast<U>(static_cast<U>(a.raw) - static_cast<U>(b.raw))));
}

// The exact product format of A * B: fraction bits add; the storage is 32 bits for two
// operands of <= 16 bits, else 64 bits, signed if either operand is; every product fits.
template <class A, class B>
struct wide_product {
    using storage = typename fixed_detail::product<typename A::storage_type,
                                                   typename B::storage_type>::type;
    static constexpr int frac = A::frac_bits + B::frac_bits;
    using type = Fixed<fixed_detail::bits_of<storage>() - frac, frac, storage>;
};
template <class A, class B>
using wide_product_t = typename wide_product<A, B>::type;

// Exact product in the wider format (Q1_15 * Q1_15 -> Q2_30, Q16_16 * Q16_16 -> Q32_32).
template <class A, class B>
constexpr wide_product_t<A, B> mul_wide(A a, B b) noexcept {
    static_assert(is_fixed<A>::value && is_fixed<B>::value, "fixed-point operands");
    static_assert(fixed_detail::bits_of<typename A::storage_type>() <= 32 &&
                      fixed_detail::bits_of<typename B::storage_type>() <= 32,
                  "mul_wide needs operands of at most 32 bits");
    using W = wide_product_t<A, B>;
    using P = typename W::storage_type;
    return W::from_raw(static_cast<P>(static_cast<P>(a.raw) * static_cast<P>(b.raw)));
}

// a * b in format R: the exact product rounded to nearest, ties toward +inf, then saturated.
// R may not have more fraction bits than the product (the shift must be a right shift).
template <class R, class A, class B>
constexpr R mul(A a, B b) noexcept {
    constexpr int shift = A::frac_bits + B::frac_bits - R::frac_bits;
    static_assert(shift >= 0, "result has more fraction bits than the exact product");
    const auto p = mul_wide(a, b).raw;
    if constexpr (shift == 0) {
        return R::from_raw(fixed_detail::saturate_cast<typename R::storage_type>(p));
    } else {
        return R::from_raw(fixed_detail::saturate_cast<typename R::storage_type>(
            fixed_detail::shr_round_half_up(p, shift)));
    }
}

// a * b in a's format, nearest, ties toward +inf, saturating. For Q1_15 this is
// (a*b + 2^14) >> 15 with (-1)*(-1) -> max(): NEON vqrdmulh's result; SSSE3 pmulhrsw agrees
// except that it wraps (-1)*(-1) to -1.
template <int I, int F, class S>
constexpr Fixed<I, F, S> mul_round(Fixed<I, F, S> a, Fixed<I, F, S> b) noexcept {
    return mul<Fixed<I, F, S>>(a, b);
}

// a * b in a's format, rounded toward -inf (the product's low bits dropped), saturating.
template <int I, int F, class S>
constexpr Fixed<I, F, S> mul_floor(Fixed<I, F, S> a, Fixed<I, F, S> b) noexcept {
    const auto p = mul_wide(a, b).raw;
    return Fixed<I, F, S>::from_raw(
        fixed_detail::saturate_cast<S>(fixed_detail::shr_floor(p, F)));
}

// Re-express a value in format R: dropping fraction bits rounds to nearest, ties toward
// +inf; adding fraction bits is exact; values outside R's range saturate.
template <class R, int I, int F, class S>
constexpr R convert(Fixed<I, F, S> v) noexcept {
    using RS = typename R::storage_type;
    constexpr int df = R::frac_bits - F;
    if constexpr (df == 0) {
        return R::from_raw(fixed_detail::saturate_cast<RS>(v.raw));
    } else if constexpr (df < 0) {
        return R::from_raw(fixed_detail::saturate_cast<RS>(
            fixed_detail::shr_round_half_up(static_cast<std::int64_t>(v.raw), -df)));
    } else {
        static_assert(fixed_detail::bits_of<S>() + df <= 63, "convert would overflow int64");
        return R::from_raw(fixed_detail::saturate_cast<RS>(
            static_cast<std::int64_t>(v.raw) * (std::int64_t(1) << df)));
    }
}

// ---- limits, derived and checked -----------------------------------------------------------
static_assert(Q1_15::max().to_double() == 1.0 - 1.0 / 32768.0, "Q1_15 max is 1 - 2^-15");
static_assert(Q1_15::min().to_double() == -1.0, "Q1_15 min is -1");
static_assert(Q1_15::epsilon().to_double() == 1.0 / 32768.0, "Q1_15 step is 2^-15");
static_assert(Q1_15::one() == Q1_15::max(), "Q1_15 cannot hold 1: one() is max()");
static_assert(Q2_14::one().raw == 16384 && Q2_14::min().to_double() == -2.0, "Q2_14 range");
static_assert(Q4_12::max().to_double() == 8.0 - 1.0 / 4096.0, "Q4_12 range");
static_assert(Q8_8::max().to_double() == 128.0 - 1.0 / 256.0, "Q8_8 range");
static_assert(Q16_16::min().to_double() == -32768.0, "Q16_16 range");
static_assert(UQ0_16::max().to_double() == 1.0 - 1.0 / 65536.0 && UQ0_16::min().raw == 0,
              "UQ0_16 range");
static_assert(Fx28_4::epsilon().to_double() == 1.0 / 16.0, "Fx28_4 is a 1/16-pixel grid");
static_assert(Fx24_8::epsilon().to_double() == 1.0 / 256.0, "Fx24_8 is a 1/256-pixel grid");
static_assert(std::is_same<wide_product_t<Q1_15, Q1_15>, Q2_30>::value, "Q15 x Q15 -> Q2.30");
static_assert(std::is_same<wide_product_t<Q16_16, Q16_16>, Q32_32>::value, "Q16 x Q16 -> Q32.32");
static_assert(Q1_15::from_double(1.0) == Q1_15::max(), "1.0 saturates in Q1_15");
static_assert(Q1_15::from_double(-2.0) == Q1_15::min(), "-2 saturates in Q1_15");
static_assert(Q1_15::from_double(0.5).raw == 16384, "0.5 is exact");
static_assert(Q1_15::from_double(0.5 / 32768.0).raw == 0, "tie to even (0)");
static_assert(Q1_15::from_double(1.5 / 32768.0).raw == 2, "tie to even (2)");
static_assert(mul_round(Q1_15::min(), Q1_15::min()) == Q1_15::max(), "(-1)*(-1) saturates");

// ---- unsigned normalised 8-bit (colour channels): value = raw / 255 ------------------------
// Not a binary fixed-point format: 255 means exactly 1.0. Every operation rounds exactly
// (to nearest, no ties can occur unless stated) and never divides at run time.
struct Unorm8 {
    std::uint8_t raw = 0;

    static constexpr Unorm8 from_raw(std::uint8_t r) noexcept {
        Unorm8 u;
        u.raw = r;
        return u;
    }
    // round(clamp(v, 0, 1) * 255), ties toward +inf; NaN -> 0. v * 255 is computed in double,
    // where it is exact for every float, so this is the correctly rounded result.
    static constexpr Unorm8 from_float(float v) noexcept {
        if (!(v > 0.0f)) return from_raw(0);  // also NaN and -Inf
        if (!(v < 1.0f)) return from_raw(255);
        const double s = static_cast<double>(v) * 255.0 + 0.5;
        return from_raw(static_cast<std::uint8_t>(static_cast<std::int32_t>(s)));
    }
    static constexpr Unorm8 from_double(double v) noexcept {
        if (!(v > 0.0)) return from_raw(0);
        if (!(v < 1.0)) return from_raw(255);
        return from_raw(static_cast<std::uint8_t>(static_cast<std::int32_t>(v * 255.0 + 0.5)));
    }
    // raw / 255: nearest float (the division is correctly rounded by IEEE arithmetic).
    constexpr float to_float() const noexcept { return static_cast<float>(raw) / 255.0f; }
    constexpr double to_double() const noexcept { return static_cast<double>(raw) / 255.0; }

    friend constexpr bool operator==(Unorm8 a, Unorm8 b) noexcept { return a.raw == b.raw; }
    friend constexpr bool operator!=(Unorm8 a, Unorm8 b) noexcept { return a.raw != b.raw; }
};
using UQ8 = Unorm8;

// round(x / 255) for 0 <= x <= 65534 + 127 (every sum of a 255*255 product and a bias),
// without a divide: t = x + 128, (t + (t >> 8)) >> 8. Exhaustively tested.
constexpr std::uint32_t div255_round(std::uint32_t x) noexcept {
    const std::uint32_t t = x + 128u;
    return (t + (t >> 8)) >> 8;
}
// floor(x / 255) for 0 <= x <= 65534, without a divide. Exhaustively tested.
constexpr std::uint32_t div255_floor(std::uint32_t x) noexcept {
    return (x + 1u + (x >> 8)) >> 8;
}

// a * b / 255 rounded to nearest (a product of two colours, exact: no ties exist).
constexpr Unorm8 mul(Unorm8 a, Unorm8 b) noexcept {
    return Unorm8::from_raw(static_cast<std::uint8_t>(
        div255_round(static_cast<std::uint32_t>(a.raw) * static_cast<std::uint32_t>(b.raw))));
}
// Saturating a + b, a - b.
constexpr Unorm8 add_sat(Unorm8 a, Unorm8 b) noexcept {
    const std::uint32_t s = static_cast<std::uint32_t>(a.raw) + static_cast<std::uint32_t>(b.raw);
    return Unorm8::from_raw(static_cast<std::uint8_t>(s > 255u ? 255u : s));
}
constexpr Unorm8 sub_sat(Unorm8 a, Unorm8 b) noexcept {
    return Unorm8::from_raw(static_cast<std::uint8_t>(a.raw > b.raw ? a.raw - b.raw : 0));
}

static_assert(Unorm8::from_float(1.0f).raw == 255 && Unorm8::from_float(0.5f).raw == 128,
              "Unorm8: 1.0 -> 255, 0.5 -> 127.5 rounds up to 128");
static_assert(mul(Unorm8::from_raw(255), Unorm8::from_raw(255)).raw == 255, "1 * 1 = 1");
static_assert(mul(Unorm8::from_raw(128), Unorm8::from_raw(255)).raw == 128, "x * 1 = x");

}  // namespace pixlit

#endif
