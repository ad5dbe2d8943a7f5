#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "perpixel_test_util.h"
#include "pixlit/lighting/rsqrt.h"

namespace {

float from_bits(std::uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}
std::uint32_t to_bits(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

template <int Steps>
double max_rel_error_exhaustive_1_to_4(std::uint32_t stride) {
    double worst = 0.0;
    const std::uint32_t lo = to_bits(1.0f), hi = to_bits(4.0f);
    for (std::uint32_t u = lo; u < hi; u += stride) {
        const float x = from_bits(u);
        const double exact = 1.0 / std::sqrt(static_cast<double>(x));
        const double got = static_cast<double>(pixlit::lighting::rsqrt_fast<Steps>(x));
        const double rel = std::fabs(got - exact) / exact;
        if (rel > worst) worst = rel;
    }
    return worst;
}

}  // namespace

TEST_CASE("rsqrt_exact: within 1.5 ulp of double over 1e6 seeded values") {
    pixlit_test::Rng rng(0x1234);
    const int n = static_cast<int>(1000000u / pixlit_test::kScaleDiv);
    double worst_ulp = 0.0;
    for (int i = 0; i < n; ++i) {
        // log-uniform over [2^-60, 2^60]: the range of squared vector lengths in a kernel.
        const float x = static_cast<float>(std::exp2(rng.range(-60.0, 60.0)));
        const double exact = 1.0 / std::sqrt(static_cast<double>(x));
        const double got = static_cast<double>(pixlit::lighting::rsqrt_exact(x));
        int e = 0;
        std::frexp(exact, &e);
        const double ulp = std::ldexp(1.0, e - 24);
        const double err = std::fabs(got - exact) / ulp;
        if (err > worst_ulp) worst_ulp = err;
    }
    MESSAGE("rsqrt_exact worst error: " << worst_ulp << " ulp");
    CHECK(worst_ulp <= 1.5);
}

TEST_CASE("rsqrt_fast: max relative error exhaustive over [1,4) within the stated bound") {
    // Exhaustive on hosted targets (2^24 floats per step count); strided on bare metal.
    const std::uint32_t stride = pixlit_test::kScaleDiv > 1 ? 4097u : 1u;
    const double e0 = max_rel_error_exhaustive_1_to_4<0>(stride);
    const double e1 = max_rel_error_exhaustive_1_to_4<1>(stride);
    const double e2 = max_rel_error_exhaustive_1_to_4<2>(stride);
    MESSAGE("rsqrt_fast max rel error: 0 steps " << e0 << ", 1 step " << e1 << ", 2 steps " << e2);
    CHECK(e0 <= static_cast<double>(pixlit::lighting::kRsqrtFastMaxRelError[0]));
    CHECK(e1 <= static_cast<double>(pixlit::lighting::kRsqrtFastMaxRelError[1]));
    CHECK(e2 <= static_cast<double>(pixlit::lighting::kRsqrtFastMaxRelError[2]));
    // Each Newton step must actually help: a guard against a wrong magic constant.
    CHECK(e1 < e0 / 10.0);
    CHECK(e2 < e1 / 100.0);
}

TEST_CASE("rsqrt_fast: the error pattern repeats every factor 4 (scale invariance)") {
    pixlit_test::Rng rng(77);
    for (int i = 0; i < 10000; ++i) {
        const float x = static_cast<float>(rng.range(1.0, 4.0));
        for (int k = -20; k <= 20; ++k) {
            const float scale = std::ldexp(1.0f, 2 * k);
            const float y = pixlit::lighting::rsqrt_fast<1>(x * scale);
            const float y_ref = pixlit::lighting::rsqrt_fast<1>(x) / std::ldexp(1.0f, k);
            REQUIRE(y == y_ref);
        }
    }
}
