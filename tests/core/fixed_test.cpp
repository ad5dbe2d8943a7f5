// Fixed-point formats against double-precision references: exhaustive where the domain is
// 16 bits or less, seeded random elsewhere, plus the extremes.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

#include "pixlit/core/fixed.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;
using pixlit::test::Rng;

namespace {

const std::int64_t kRandomCases = pixlit::test::scaled_count(1000000, 20000);

template <class T>
constexpr double raw_min_d() { return static_cast<double>(T::raw_min); }
template <class T>
constexpr double raw_max_d() { return static_cast<double>(T::raw_max); }

// Reference conversion: nearest-even by std::nearbyint (default rounding mode), then clamp.
template <class T>
std::int64_t ref_from_double(double v) {
    if (std::isnan(v)) return 0;
    const double s = std::ldexp(v, T::frac_bits);
    if (s <= raw_min_d<T>()) return static_cast<std::int64_t>(T::raw_min);
    if (s >= raw_max_d<T>()) return static_cast<std::int64_t>(T::raw_max);
    const double r = std::nearbyint(s);
    if (r > raw_max_d<T>()) return static_cast<std::int64_t>(T::raw_max);
    return static_cast<std::int64_t>(r);
}

// Reference for floor(p / 2^s + 1/2) of an exact integer p given as a double.
std::int64_t ref_round_half_up(double p, int s) { return static_cast<std::int64_t>(std::floor(std::ldexp(p, -s) + 0.5)); }

template <class T>
std::int64_t clamp_raw(std::int64_t v) {
    if (v < static_cast<std::int64_t>(T::raw_min)) return static_cast<std::int64_t>(T::raw_min);
    if (v > static_cast<std::int64_t>(T::raw_max)) return static_cast<std::int64_t>(T::raw_max);
    return v;
}

template <class T>
T random_fixed(Rng& rng) {
    return T::from_raw(static_cast<typename T::storage_type>(
        rng.uniform_int(static_cast<std::int64_t>(T::raw_min), static_cast<std::int64_t>(T::raw_max))));
}

}  // namespace

#define PIXLIT_FIXED_FORMATS Q1_15, Q2_14, Q4_12, Q8_8, Q16_16, Fx28_4, Fx24_8, UQ0_8, UQ0_16, UQ8_8

TEST_CASE("Q1_15: every value converts exactly to double and float and back") {
    std::int64_t bad = 0;
    for (std::int32_t raw = -32768; raw <= 32767; ++raw) {
        const Q1_15 q = Q1_15::from_raw(static_cast<std::int16_t>(raw));
        const double d = raw / 32768.0;
        if (!(q.to_double() == d)) ++bad;
        if (!(static_cast<double>(q.to_float()) == d)) ++bad;
        if (!(Q1_15::from_double(d).raw == raw)) ++bad;
        if (!(Q1_15::from_float(static_cast<float>(d)).raw == raw)) ++bad;
    }
    CHECK(bad == 0);
}

TEST_CASE("Q1_15: every midpoint rounds to even, every near-midpoint to nearest") {
    std::int64_t bad = 0;
    for (std::int32_t raw = -32768; raw <= 32767; ++raw) {
        const double mid = (raw + 0.5) / 32768.0;
        const std::int32_t even = (raw & 1) == 0 ? raw : raw + 1;
        if (!(Q1_15::from_double(mid).raw == (even > 32767 ? 32767 : even))) ++bad;
        const double below = std::nextafter(mid, -10.0), above = std::nextafter(mid, 10.0);
        if (!(Q1_15::from_double(below).raw == raw)) ++bad;
        if (!(Q1_15::from_double(above).raw == (raw + 1 > 32767 ? 32767 : raw + 1))) ++bad;
    }
    CHECK(bad == 0);
}

TEST_CASE_TEMPLATE("from_double/from_float match nearest-even with saturation", T, PIXLIT_FIXED_FORMATS) {
    Rng rng(0x5EED0001u + T::frac_bits * 131u + T::total_bits);
    const double lo = T::min().to_double(), hi = T::max().to_double();
    const double span = hi - lo;
    std::int64_t bad = 0;
    for (std::int64_t i = 0; i < kRandomCases; ++i) {
        // 25% beyond the range to exercise saturation.
        const double v = rng.uniform(lo - 0.25 * span, hi + 0.25 * span);
        if (T::from_double(v).raw != ref_from_double<T>(v)) ++bad;
        const float f = static_cast<float>(v);
        if (T::from_float(f).raw != ref_from_double<T>(static_cast<double>(f))) ++bad;
    }
    CHECK(bad == 0);
}

TEST_CASE_TEMPLATE("conversion extremes: NaN, Inf, huge, -0, tiny", T, PIXLIT_FIXED_FORMATS) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(T::from_double(nan).raw == 0);
    CHECK(T::from_float(std::numeric_limits<float>::quiet_NaN()).raw == 0);
    CHECK(T::from_double(inf) == T::max());
    CHECK(T::from_double(-inf) == T::min());
    CHECK(T::from_float(std::numeric_limits<float>::infinity()) == T::max());
    CHECK(T::from_float(-std::numeric_limits<float>::infinity()) == T::min());
    CHECK(T::from_double(1e300) == T::max());
    CHECK(T::from_double(-1e300) == T::min());
    CHECK(T::from_float(std::numeric_limits<float>::max()) == T::max());
    CHECK(T::from_double(-0.0).raw == 0);
    CHECK(T::from_double(std::numeric_limits<double>::denorm_min()).raw == 0);
    CHECK(T::from_double(T::max().to_double()) == T::max());
    CHECK(T::from_double(T::min().to_double()) == T::min());
    CHECK(T::from_double(T::max().to_double() + T::epsilon().to_double()) == T::max());
    CHECK(T::from_double(T::min().to_double() - T::epsilon().to_double()) == T::min());
    CHECK(T::epsilon().to_double() == std::ldexp(1.0, -T::frac_bits));
    if (T::is_signed) CHECK(T::from_double(-1.0).to_double() == (T::int_bits >= 1 ? -1.0 : 0.0));
}

TEST_CASE_TEMPLATE("from_int saturates, floor_int and round_int match std::floor", T, PIXLIT_FIXED_FORMATS) {
    const std::int32_t ints[] = {0, 1, -1, 2, -2, 127, -128, 128, 32767, -32768, 1 << 20, -(1 << 20),
                                 std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::min()};
    for (std::int32_t v : ints) {
        CHECK(T::from_int(v).raw == ref_from_double<T>(static_cast<double>(v)));
    }
    Rng rng(0xF100Fu + T::total_bits);
    std::int64_t bad = 0;
    for (std::int64_t i = 0; i < kRandomCases / 4; ++i) {
        const T q = random_fixed<T>(rng);
        const double d = q.to_double();
        if (q.floor_int() != static_cast<std::int64_t>(std::floor(d))) ++bad;
        if (q.round_int() != static_cast<std::int64_t>(std::floor(d + 0.5))) ++bad;
        if (q.frac_raw() != static_cast<std::uint32_t>(std::ldexp(d - std::floor(d), T::frac_bits))) ++bad;
    }
    CHECK(bad == 0);
    CHECK(T::min().floor_int() == static_cast<std::int64_t>(std::floor(T::min().to_double())));
    CHECK(T::max().round_int() == static_cast<std::int64_t>(std::floor(T::max().to_double() + 0.5)));
}

TEST_CASE_TEMPLATE("add_sat/sub_sat/neg_sat saturate, add_wrap/sub_wrap wrap", T, PIXLIT_FIXED_FORMATS) {
    Rng rng(0xADD5u + T::total_bits * 7u + T::frac_bits);
    const std::int64_t modulus = std::int64_t(1) << T::total_bits;
    auto wrap = [&](std::int64_t v) {
        std::int64_t m = ((v - static_cast<std::int64_t>(T::raw_min)) % modulus + modulus) % modulus;
        return m + static_cast<std::int64_t>(T::raw_min);
    };
    std::int64_t bad = 0;
    for (std::int64_t i = 0; i < kRandomCases / 2; ++i) {
        const T a = random_fixed<T>(rng), b = random_fixed<T>(rng);
        const std::int64_t s = static_cast<std::int64_t>(a.raw) + b.raw;
        const std::int64_t d = static_cast<std::int64_t>(a.raw) - b.raw;
        if (add_sat(a, b).raw != clamp_raw<T>(s)) ++bad;
        if (sub_sat(a, b).raw != clamp_raw<T>(d)) ++bad;
        if (add_wrap(a, b).raw != wrap(s)) ++bad;
        if (sub_wrap(a, b).raw != wrap(d)) ++bad;
        if (neg_sat(a).raw != clamp_raw<T>(-static_cast<std::int64_t>(a.raw))) ++bad;
    }
    CHECK(bad == 0);
    CHECK(add_sat(T::max(), T::epsilon()) == T::max());
    CHECK(sub_sat(T::min(), T::epsilon()) == T::min());
    CHECK(add_wrap(T::max(), T::epsilon()) == T::min());
    CHECK(sub_wrap(T::min(), T::epsilon()) == T::max());
    CHECK(neg_sat(T::min()) == (T::is_signed ? T::max() : T::zero()));
}

TEST_CASE("UQ0_8: every pair multiplies exactly (wide), rounded and floored") {
    std::int64_t bad = 0;
    for (int a = 0; a < 256; ++a) {
        for (int b = 0; b < 256; ++b) {
            const UQ0_8 x = UQ0_8::from_raw(static_cast<std::uint8_t>(a));
            const UQ0_8 y = UQ0_8::from_raw(static_cast<std::uint8_t>(b));
            const double p = static_cast<double>(a * b);
            if (!(mul_wide(x, y).to_double() == x.to_double() * y.to_double())) ++bad;
            if (!(mul_round(x, y).raw == clamp_raw<UQ0_8>(ref_round_half_up(p, 8)))) ++bad;
            if (!(mul_floor(x, y).raw == static_cast<std::int64_t>(std::floor(p / 256.0)))) ++bad;
        }
    }
    CHECK(bad == 0);
}

TEST_CASE("Q1_15: products of all pairs of 8-bit-significant values, and random pairs") {
    std::int64_t bad = 0;
    auto check = [&](std::int32_t a, std::int32_t b) {
        const Q1_15 x = Q1_15::from_raw(static_cast<std::int16_t>(a));
        const Q1_15 y = Q1_15::from_raw(static_cast<std::int16_t>(b));
        const double p = static_cast<double>(a) * b;  // exact: |p| <= 2^30
        if (static_cast<double>(mul_wide(x, y).raw) != p) ++bad;
        if (mul_round(x, y).raw != clamp_raw<Q1_15>(ref_round_half_up(p, 15))) ++bad;
        if (mul_floor(x, y).raw != clamp_raw<Q1_15>(static_cast<std::int64_t>(std::floor(p / 32768.0)))) ++bad;
        if (mul<Q2_14>(x, y).raw != clamp_raw<Q2_14>(ref_round_half_up(p, 16))) ++bad;
        if (mul<Q16_16>(x, y).raw != ref_round_half_up(p, 14)) ++bad;
    };
    // All pairs of the 256 values with the low 8 bits a fixed pattern (covers signs, -1, max).
    for (int hi_a = -128; hi_a < 128; ++hi_a)
        for (int hi_b = -128; hi_b < 128; ++hi_b)
            check(hi_a * 256 + (hi_a & 0xFF), hi_b * 256 + 0xFF - (hi_b & 0xFF));
    Rng rng(0x0515u);
    for (std::int64_t i = 0; i < kRandomCases; ++i)
        check(rng.uniform_i32(-32768, 32767), rng.uniform_i32(-32768, 32767));
    CHECK(bad == 0);
    CHECK(mul_round(Q1_15::min(), Q1_15::min()) == Q1_15::max());  // (-1)(-1) = 1 saturates
    CHECK(mul_round(Q1_15::min(), Q1_15::max()).raw == -32767);
    CHECK(mul_wide(Q1_15::min(), Q1_15::min()).to_double() == 1.0);
    // Ties go toward +inf: 2^-15 * 0.5 = 2^-16 -> 2^-15; -2^-16 -> 0.
    CHECK(mul_round(Q1_15::epsilon(), Q1_15::from_double(0.5)).raw == 1);
    CHECK(mul_round(neg_sat(Q1_15::epsilon()), Q1_15::from_double(0.5)).raw == 0);
}

TEST_CASE("Q16_16 and Fx28_4: random products against double") {
    Rng rng(0x1616u);
    std::int64_t bad = 0, inexact_checked = 0;
    for (std::int64_t i = 0; i < kRandomCases; ++i) {
        const Q16_16 a = random_fixed<Q16_16>(rng);
        // Small b keeps |a*b| < 2^53, where the double product and so the reference is exact.
        const Q16_16 b = Q16_16::from_raw(rng.uniform_i32(-(1 << 20), 1 << 20));
        const double p = static_cast<double>(a.raw) * b.raw;
        if (static_cast<double>(mul_wide(a, b).raw) != p) ++bad;
        if (mul_round(a, b).raw != clamp_raw<Q16_16>(ref_round_half_up(p, 16))) ++bad;
        if (mul_floor(a, b).raw != clamp_raw<Q16_16>(static_cast<std::int64_t>(std::floor(std::ldexp(p, -16))))) ++bad;
        // Full range: the exact 64-bit product must agree with double to its precision.
        const Q16_16 c = random_fixed<Q16_16>(rng);
        const double pc = static_cast<double>(a.raw) * c.raw;
        const double got = static_cast<double>(mul_wide(a, c).raw);
        if (std::fabs(got - pc) > std::ldexp(std::fabs(pc), -52)) ++bad;
        ++inexact_checked;
        // Fx28_4 x Q1_15 -> Fx28_4: a position scaled by a weight.
        const Fx28_4 px = Fx28_4::from_raw(rng.uniform_i32(-(1 << 26), 1 << 26));
        const Q1_15 w = random_fixed<Q1_15>(rng);
        const double pw = static_cast<double>(px.raw) * w.raw;
        if (mul<Fx28_4>(px, w).raw != clamp_raw<Fx28_4>(ref_round_half_up(pw, 15))) ++bad;
    }
    CHECK(bad == 0);
    CHECK(inexact_checked == kRandomCases);
    CHECK(mul_round(Q16_16::max(), Q16_16::max()) == Q16_16::max());
    CHECK(mul_round(Q16_16::min(), Q16_16::max()) == Q16_16::min());
    CHECK(mul_round(Q16_16::min(), Q16_16::min()) == Q16_16::max());
    CHECK(mul_wide(Q16_16::min(), Q16_16::min()).to_double() == 1073741824.0);
}

TEST_CASE("convert between formats rounds half up and saturates") {
    Rng rng(0xC0417u);
    std::int64_t bad = 0;
    for (std::int64_t i = 0; i < kRandomCases / 2; ++i) {
        const Fx24_8 a = Fx24_8::from_raw(rng.uniform_i32(-(1 << 30), 1 << 30));
        if (convert<Fx28_4>(a).raw != ref_round_half_up(static_cast<double>(a.raw), 4)) ++bad;
        const Fx28_4 b = random_fixed<Fx28_4>(rng);
        if (convert<Fx24_8>(b).raw != clamp_raw<Fx24_8>(static_cast<std::int64_t>(b.raw) * 16)) ++bad;
        const Q16_16 c = random_fixed<Q16_16>(rng);
        if (convert<Q1_15>(c).raw != clamp_raw<Q1_15>(ref_round_half_up(static_cast<double>(c.raw), 1))) ++bad;
        if (convert<Q8_8>(c).raw != clamp_raw<Q8_8>(ref_round_half_up(static_cast<double>(c.raw), 8))) ++bad;
        const Q1_15 d = random_fixed<Q1_15>(rng);
        if (convert<Q2_14>(d).raw != ref_round_half_up(static_cast<double>(d.raw), 1)) ++bad;
        if (convert<Q16_16>(d).to_double() != d.to_double()) ++bad;
        if (convert<UQ0_16>(d).raw != (d.raw < 0 ? 0 : d.raw * 2)) ++bad;
    }
    CHECK(bad == 0);
    CHECK(convert<Q1_15>(Q16_16::from_int(5)) == Q1_15::max());
    CHECK(convert<Q1_15>(Q16_16::from_int(-5)) == Q1_15::min());
    CHECK(convert<Fx24_8>(Fx28_4::max()) == Fx24_8::max());
}

TEST_CASE("div255_round and div255_floor are exact over their stated domains") {
    std::int64_t bad = 0;
    for (std::uint32_t x = 0; x <= 65534u + 127u; ++x)
        if (!(div255_round(x) == static_cast<std::uint32_t>(std::floor(x / 255.0 + 0.5)))) ++bad;
    for (std::uint32_t x = 0; x <= 65534u; ++x) if (!(div255_floor(x) == x / 255u)) ++bad;
    CHECK(bad == 0);
}

TEST_CASE("Unorm8: every pair multiplies to the nearest a*b/255; saturating add/sub") {
    std::int64_t bad = 0;
    for (int a = 0; a < 256; ++a) {
        for (int b = 0; b < 256; ++b) {
            const Unorm8 x = Unorm8::from_raw(static_cast<std::uint8_t>(a));
            const Unorm8 y = Unorm8::from_raw(static_cast<std::uint8_t>(b));
            const double exact = a * b / 255.0;
            const int got = mul(x, y).raw;
            if (!(std::fabs(got - exact) < 0.5)) ++bad;  // strictly: a*b/255 is never a tie
            if (!(add_sat(x, y).raw == (a + b > 255 ? 255 : a + b))) ++bad;
            if (!(sub_sat(x, y).raw == (a - b < 0 ? 0 : a - b))) ++bad;
        }
    }
    CHECK(bad == 0);
}

TEST_CASE("Unorm8 from_float is round(clamp(v,0,1)*255) for every float near a step") {
    // Each 8-bit value, its midpoints and the floats on either side of them.
    for (int k = 0; k <= 255; ++k) {
        CHECK(Unorm8::from_float(static_cast<float>(k / 255.0)).raw == k);
        CHECK(static_cast<int>(std::lround(static_cast<double>(Unorm8::from_raw(static_cast<std::uint8_t>(k)).to_float()) * 255.0)) == k);
        const float mid = static_cast<float>((k + 0.5) / 255.0);
        for (float f : {std::nextafter(mid, -1.0f), mid, std::nextafter(mid, 2.0f)}) {
            const double ref = std::floor(static_cast<double>(f) * 255.0 + 0.5);
            CHECK(Unorm8::from_float(f).raw == static_cast<int>(ref > 255.0 ? 255.0 : ref));
        }
    }
    Rng rng(0x0D8u);
    std::int64_t bad = 0;
    for (std::int64_t i = 0; i < kRandomCases; ++i) {
        const float f = rng.uniformf(-0.5f, 1.5f);
        const double c = f < 0.0f ? 0.0 : f > 1.0f ? 1.0 : static_cast<double>(f);
        if (Unorm8::from_float(f).raw != static_cast<int>(std::floor(c * 255.0 + 0.5))) ++bad;
    }
    CHECK(bad == 0);
    CHECK(Unorm8::from_float(std::numeric_limits<float>::quiet_NaN()).raw == 0);
    CHECK(Unorm8::from_float(std::numeric_limits<float>::infinity()).raw == 255);
    CHECK(Unorm8::from_float(-std::numeric_limits<float>::infinity()).raw == 0);
    CHECK(Unorm8::from_float(0.5f).raw == 128);
    CHECK(Unorm8::from_double(0.5).raw == 128);
    CHECK(Unorm8::from_double(-1e-300).raw == 0);
}
