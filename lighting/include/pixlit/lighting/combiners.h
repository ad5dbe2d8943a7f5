// Register-combiner arithmetic (NV_register_combiners, GeForce2/GeForce3), integers only.
//
// Every combiner value is the named format Rc9: a signed integer in units of 1/255 in
// [-255, 255], i.e. the hardware's 9-bit signed [-1, 1] range with 1.0 exact. Texture bytes
// enter as unsigned values 0..255 (= [0, 1]). All operations below:
// - fit 16-bit lanes: every intermediate is at most 65535 in magnitude and every product is
//   of two magnitudes <= 255 (so <= 65025, fitting an unsigned 16-bit lane), see the
//   static_asserts;
// - round to nearest (products are correctly rounded; ties cannot occur because 255 is odd),
//   symmetric in sign, and saturate to the Rc9 range where the hardware clamps.
// So the same input gives the same bits on every ISA, with or without an FPU.
#ifndef PIXLIT_LIGHTING_COMBINERS_H
#define PIXLIT_LIGHTING_COMBINERS_H

#include <cstdint>

namespace pixlit {
namespace lighting {
namespace rc {

// Rc9: the combiner register format. 1.0 is kOne; -1.0 is -kOne.
struct Rc9 {
    std::int16_t raw = 0;
};
inline constexpr std::int32_t kOne = 255;
inline constexpr std::int32_t kHalf = 128;   // 0.5 as the hardware's half bias: 128/255 (+0.5 LSB)
static_assert(kOne * kOne <= 65535, "a product of two Rc9 magnitudes fits an unsigned 16-bit lane");
static_assert(kOne * kOne + 128 + ((kOne * kOne + 128) >> 8) <= 65535,
              "the /255 rounding of a product stays inside an unsigned 16-bit lane");
static_assert(4 * 2 * kOne <= 32767, "ab+cd scaled by 4 fits a signed 16-bit lane");

constexpr std::int32_t clamp_signed(std::int32_t v) noexcept {
    return v < -kOne ? -kOne : (v > kOne ? kOne : v);
}
constexpr std::int32_t clamp_unsigned(std::int32_t v) noexcept {
    return v < 0 ? 0 : (v > kOne ? kOne : v);
}
constexpr Rc9 make(std::int32_t v) noexcept { return Rc9{static_cast<std::int16_t>(clamp_signed(v))}; }

// round(p / 255) for 0 <= p <= 65025, exact (no ties exist). Only shifts and adds, 16-bit.
constexpr std::int32_t div255_round(std::int32_t p) noexcept {
    const std::int32_t t = p + 128;
    return (t + (t >> 8)) >> 8;
}

// a * b, correctly rounded to Rc9 units (error <= 0.5 LSB), symmetric in sign.
constexpr std::int32_t mul(std::int32_t a, std::int32_t b) noexcept {
    const std::int32_t ma = a < 0 ? -a : a;
    const std::int32_t mb = b < 0 ? -b : b;
    const std::int32_t m = div255_round(ma * mb);
    return ((a < 0) != (b < 0)) ? -m : m;
}

// Input mappings of NV_register_combiners, applied to a register value x (Rc9).
enum class InputMap : std::uint8_t {
    unsigned_identity,   // max(0, x)
    unsigned_invert,     // 1 - clamp(x, 0, 1)
    expand_normal,       // 2 max(0, x) - 1           exact
    expand_negate,       // -2 max(0, x) + 1          exact
    half_bias_normal,    // max(0, x) - 0.5           0.5 is 128/255: +-0.5 LSB
    half_bias_negate,    // -max(0, x) + 0.5          likewise
    signed_identity,     // x
    signed_negate,       // -x
};

constexpr std::int32_t map_input(std::int32_t x, InputMap m) noexcept {
    const std::int32_t u = x < 0 ? 0 : x;
    switch (m) {
        case InputMap::unsigned_identity: return u;
        case InputMap::unsigned_invert: return kOne - clamp_unsigned(x);
        case InputMap::expand_normal: return 2 * u - kOne;
        case InputMap::expand_negate: return kOne - 2 * u;
        case InputMap::half_bias_normal: return u - kHalf;
        case InputMap::half_bias_negate: return kHalf - u;
        case InputMap::signed_identity: return x;
        case InputMap::signed_negate: return -x;
    }
    return x;
}

// Output scale and bias of a general combiner: (sum + bias) * scale, then clamp to [-1, 1].
enum class OutScale : std::uint8_t { one, two, four, half };
enum class OutBias : std::uint8_t { none, minus_half };

// x0.5 rounds half away from zero (symmetric). Error vs exact: <= 0.5 LSB for scale x0.5,
// exact for x1/x2/x4; the -0.5 bias adds the half-bias 0.5 LSB.
constexpr std::int32_t output(std::int32_t sum, OutScale s, OutBias b) noexcept {
    std::int32_t v = sum - (b == OutBias::minus_half ? kHalf : 0);
    switch (s) {
        case OutScale::one: break;
        case OutScale::two: v *= 2; break;
        case OutScale::four: v *= 4; break;
        case OutScale::half: v = v < 0 ? -((-v + 1) >> 1) : ((v + 1) >> 1); break;
    }
    return clamp_signed(v);
}

// Dot product of two 3-vectors as the combiner does it: three products, each correctly
// rounded, summed and clamped to [-1, 1]. Error vs exact before the clamp: <= 1.5 LSB.
constexpr std::int32_t dot3(const std::int32_t a[3], const std::int32_t b[3]) noexcept {
    return clamp_signed(mul(a[0], b[0]) + mul(a[1], b[1]) + mul(a[2], b[2]));
}

// Final combiner: A*B + (1-A)*C + D with A, B, C, D unsigned [0, 1] (inputs clamped as the
// hardware does). The lerp is rounded once (correctly: its numerator <= 255*255 fits 16 bits);
// the sum with D saturates at 1. Error vs exact: <= 0.5 LSB before saturation.
constexpr std::int32_t final_combiner(std::int32_t a, std::int32_t b, std::int32_t c,
                                      std::int32_t d) noexcept {
    a = clamp_unsigned(a);
    b = clamp_unsigned(b);
    c = clamp_unsigned(c);
    d = clamp_unsigned(d);
    const std::int32_t lerp = div255_round(a * b + (kOne - a) * c);
    const std::int32_t s = lerp + d;
    return s > kOne ? kOne : s;
}

// How many multiplies the combiner program has left for the specular power.
// - unlimited: square-and-multiply for any exponent 1..kMaxSpecExponent (GeForce3-like);
// - geforce2: the two general combiners carry N.L, N.H, the self-shadow term and the
//   decal, which leaves two multiplies for the power: exponents {1, 2, 3, 4} are exact in
//   structure; a larger requested exponent is evaluated as 4 (largest reachable <= s).
enum class CombinerBudget : std::uint8_t { unlimited, geforce2 };
inline constexpr std::int32_t kMaxSpecExponent = 128;

// Multiplies that square-and-multiply needs for exponent s >= 1: floor(log2 s) + popcount - 1.
constexpr std::int32_t spec_multiplies(std::int32_t s) noexcept {
    std::int32_t log2 = 0, pop = 0;
    for (std::int32_t v = s; v > 1; v >>= 1) ++log2;
    for (std::int32_t v = s; v > 0; v >>= 1) pop += v & 1;
    return log2 + pop - 1;
}

constexpr std::int32_t budget_multiplies(CombinerBudget b) noexcept {
    return b == CombinerBudget::geforce2 ? 2 : 1000;
}

// The exponent a budget actually evaluates for requested exponent s (clamped to
// [1, kMaxSpecExponent]): the largest e <= s whose chain fits the budget.
constexpr std::int32_t reachable_exponent(std::int32_t s, CombinerBudget b) noexcept {
    if (s < 1) s = 1;
    if (s > kMaxSpecExponent) s = kMaxSpecExponent;
    for (std::int32_t e = s; e > 1; --e)
        if (spec_multiplies(e) <= budget_multiplies(b)) return e;
    return 1;
}

// x^e for unsigned x (Rc9 in [0, 1]) by repeated squaring, every multiply rounded like the
// combiner (so the structure is exact, the value carries one rounding per multiply).
// Error vs round(255 * (x/255)^e), measured exhaustively over x in 0..255 and e in 1..128 by
// combiners_test: at most kSpecPowMaxErrorLsb.
inline constexpr std::int32_t kSpecPowMaxErrorLsb = 3;

constexpr std::int32_t spec_pow(std::int32_t x, std::int32_t exponent, CombinerBudget b) noexcept {
    x = clamp_unsigned(x);
    std::int32_t e = reachable_exponent(exponent, b);
    std::int32_t result = kOne;
    bool have = false;
    std::int32_t base = x;
    while (e > 0) {
        if (e & 1) {
            result = have ? mul(result, base) : base;
            have = true;
        }
        e >>= 1;
        if (e > 0) base = mul(base, base);
    }
    return result;
}

// Combiner Newton step for renormalising an interpolated unit vector v (Rc9 components):
//   v' = v * (3 - v.v) / 2 = v + (v * (1 - v.v)) * 0.5
// as two combiner stages: d = dot3(v, v) (unsigned, saturating at 1), e = v * (1 - d) with
// scale x0.5, v' = v + e clamped. Valid range: |v| in [0.8, 1.0] (interpolated unit vectors whose ends are at most 73 degrees apart;
// components of longer vectors saturate). Error bound measured by combiners_test over 1e6
// seeded directions with |v| in [0.8, 1]: see kNewtonMaxLengthError / kNewtonMaxAngleDeg.
inline constexpr double kNewtonMaxLengthError = 0.060;   // | |v'| - 1 |, includes 8-bit quantisation
inline constexpr double kNewtonMaxAngleDeg = 0.45;        // direction error of v' vs exact v/|v|

inline void newton_step(const std::int32_t v[3], std::int32_t out[3]) noexcept {
    const std::int32_t d = clamp_unsigned(dot3(v, v));
    const std::int32_t one_minus_d = kOne - d;
    for (int i = 0; i < 3; ++i) {
        const std::int32_t e = output(mul(v[i], one_minus_d), OutScale::half, OutBias::none);
        out[i] = clamp_signed(v[i] + e);
    }
}

}  // namespace rc
}  // namespace lighting
}  // namespace pixlit

#endif
