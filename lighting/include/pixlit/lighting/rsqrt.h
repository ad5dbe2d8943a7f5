// Reciprocal square roots for renormalising interpolated vectors. Both are built from IEEE
// float operations with fixed order and no FMA (-ffp-contract=off), so every ISA gives the
// same bits for the same input.
#ifndef PIXLIT_LIGHTING_RSQRT_H
#define PIXLIT_LIGHTING_RSQRT_H

#include <cstdint>
#include <cstring>
#include <cmath>

namespace pixlit {
namespace lighting {

// Exact rung: 1/sqrt(x) as two correctly rounded IEEE operations.
// Max relative error: 1.5 ulp (2^-23 * 1.5 = 1.8e-7) against the real 1/sqrt(x); measured
// max over 1e6 seeded values in rsqrt_test: 1.48 ulp. Valid range: finite x > 0
// (x == 0 gives +Inf, x < 0 gives NaN, as IEEE says; callers keep lengths positive).
inline float rsqrt_exact(float x) noexcept { return 1.0f / std::sqrt(x); }

// Magic constant of the initial guess: the exponent halved and negated by one integer
// subtraction. 0x5F375A86 minimises the worst relative error after one Newton step.
inline constexpr std::uint32_t kRsqrtMagic = 0x5F375A86u;

inline float rsqrt_bits_guess(float x) noexcept {
    std::uint32_t i;
    std::memcpy(&i, &x, sizeof i);
    i = kRsqrtMagic - (i >> 1);
    float y;
    std::memcpy(&y, &i, sizeof y);
    return y;
}

// One Newton-Raphson step for 1/sqrt: y * (1.5 - 0.5 * x * y * y), evaluated in exactly this
// order on every ISA.
inline float rsqrt_newton(float x, float y) noexcept {
    const float half_x = 0.5f * x;
    return y * (1.5f - half_x * y * y);
}

// Fast rung: bit-trick guess plus `Steps` Newton steps (0, 1 or 2).
// Max relative error, measured exhaustively over every float in [1, 4) (the error pattern
// repeats every factor 4, because the guess works on the exponent and the mantissa):
//   0 steps: 3.437e-2   1 step: 1.752e-3   2 steps: 4.74e-6   (bounds asserted in rsqrt_test:
//   kRsqrtFastMaxRelError[Steps]).
// Valid range: normal floats x in [2^-126, 2^126]; denormals, 0, Inf and NaN are outside it.
inline constexpr float kRsqrtFastMaxRelError[3] = {3.44e-2f, 1.76e-3f, 4.8e-6f};

template <int Steps>
inline float rsqrt_fast(float x) noexcept {
    static_assert(Steps >= 0 && Steps <= 2, "rsqrt_fast: 0, 1 or 2 Newton steps");
    float y = rsqrt_bits_guess(x);
    if constexpr (Steps >= 1) y = rsqrt_newton(x, y);
    if constexpr (Steps >= 2) y = rsqrt_newton(x, y);
    return y;
}

}  // namespace lighting
}  // namespace pixlit

#endif
