// finish_float (kernel_body.inl) without a base texture stores min(max(p, 0) + max(s, 0), 1)
// for min(clamp01(p) + clamp01(s), 1): the same float for every p and s, NaNs, zeros of
// either sign and infinities included, given the lane minimum and maximum of every ISA
// (a < b ? a : b, a > b ? a : b). Checked bit for bit with the scalar lanes, and with SSE2's
// on x86 (AVX2's and NEON's min / max are the same selects).
#include <doctest/doctest.h>

#include <cfloat>
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "pixlit/platform/simd_scalar.h"
#if defined(__SSE2__) || defined(_M_X64)
#include "pixlit/platform/simd_sse2.h"
#define PIXLIT_FINISH_TEST_SSE2 1
#endif
#include "rng.h"

namespace {

std::uint32_t bits(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

std::vector<float> finish_values() {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> v = {-inf, -FLT_MAX, -2.0f, -1.0f, -0.5f, -FLT_MIN, -FLT_TRUE_MIN, -0.0f, 0.0f, FLT_TRUE_MIN,
                            FLT_MIN, 1e-30f, 0.25f, 0.5f, std::nextafter(1.0f, 0.0f), 1.0f,
                            std::nextafter(1.0f, 2.0f), 1.5f, 2.0f, 255.0f, FLT_MAX, inf, nan, -nan};
    pixlit::test::Rng rng(16);
    for (int i = 0; i < 200; ++i) v.push_back(rng.uniformf(-3.0f, 3.0f));
    return v;
}

// One backend's lanes: its set1, min, max and store (overloads picked by the pointer types).
template <class F, std::size_t kLanes>
void check_finish_identity(const char* isa, F (*set1)(float), F (*min)(F, F), F (*max)(F, F), void (*store)(float*, F)) {
    const std::vector<float> v = finish_values();
    const F zero = set1(0.0f), one = set1(1.0f);
    const auto clamp01 = [&](F x) { return min(max(x, zero), one); };
    std::size_t mismatches = 0;
    for (float p : v)
        for (float s : v) {
            const F fp = set1(p), fs = set1(s);
            float was[kLanes], now[kLanes];
            store(was, min(clamp01(fp) + clamp01(fs), one));
            store(now, min(max(fp, zero) + max(fs, zero), one));
            if (bits(was[0]) != bits(now[0])) ++mismatches;
            CHECK(!std::isnan(now[0]));
        }
    INFO(isa);
    CHECK(mismatches == 0);
}

}  // namespace

TEST_CASE("perpixel: finish_float's sum without the inner minima stores the same float") {
    namespace sc = pixlit::simd::scalar;
    check_finish_identity<sc::F32, sc::kLanes>("scalar", &sc::set1_f32, &sc::min, &sc::max, &sc::store);
#if defined(PIXLIT_FINISH_TEST_SSE2)
    namespace s2 = pixlit::simd::sse2;
    check_finish_identity<s2::F32, s2::kLanes>("sse2", &s2::set1_f32, &s2::min, &s2::max, &s2::store);
#endif
}
