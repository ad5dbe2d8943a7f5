// Shared helpers of the per-pixel tests: a seeded generator and the loop scale, which is
// smaller on bare-metal targets (Cortex-M under qemu-system-arm is slow).
#ifndef PIXLIT_TESTS_PERPIXEL_TEST_UTIL_H
#define PIXLIT_TESTS_PERPIXEL_TEST_UTIL_H

#include <cstdint>

#include "pixlit/config.h"

namespace pixlit_test {

#if PIXLIT_BARE_METAL
inline constexpr std::uint32_t kScaleDiv = 256;   // heavy loops run 1/256 of their host count
#else
inline constexpr std::uint32_t kScaleDiv = 1;
#endif

// xorshift64*: deterministic across platforms, no <random> distribution differences.
struct Rng {
    std::uint64_t s;
    explicit Rng(std::uint64_t seed) : s(seed ? seed : 0x9E3779B97F4A7C15ull) {}
    std::uint64_t next() {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        return s * 0x2545F4914F6CDD1Dull;
    }
    // Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
    double range(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    std::int32_t int_range(std::int32_t lo, std::int32_t hi) {   // inclusive
        const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
        return static_cast<std::int32_t>(lo + static_cast<std::int64_t>(next() % span));
    }
};

}  // namespace pixlit_test

#endif
