// A seeded random generator for tests: xoshiro256** seeded by splitmix64. Every value it
// returns is defined by integer arithmetic only, so a seed gives the same sequence on every
// compiler, standard library, word size and byte order (std:: distributions do not).
#ifndef PIXLIT_TESTS_RNG_H
#define PIXLIT_TESTS_RNG_H

#include <cstdint>

namespace pixlit::test {

class Rng {
public:
    explicit Rng(std::uint64_t seed) noexcept {
        std::uint64_t x = seed;
        for (std::uint64_t& w : s_) w = splitmix64(x);
    }

    std::uint64_t next_u64() noexcept {
        const std::uint64_t result = rotl(s_[1] * 5u, 7) * 9u;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    std::uint32_t next_u32() noexcept { return static_cast<std::uint32_t>(next_u64() >> 32); }

    // Uniform in [0, 1): 53 (double) or 24 (float) random bits, every value exact.
    double uniform01() noexcept {
        return static_cast<double>(next_u64() >> 11) * (1.0 / 9007199254740992.0);
    }
    float uniform01f() noexcept {
        return static_cast<float>(next_u64() >> 40) * (1.0f / 16777216.0f);
    }
    // Uniform in [lo, hi) (hi may be reached by rounding when the range is huge).
    double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform01(); }
    float uniformf(float lo, float hi) noexcept { return lo + (hi - lo) * uniform01f(); }

    // Uniform integer in [lo, hi], inclusive, unbiased (rejection of the short last bucket).
    std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) noexcept {
        if (hi <= lo) return lo;
        const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
        if (span == ~std::uint64_t(0)) return static_cast<std::int64_t>(next_u64());
        const std::uint64_t n = span + 1u;
        const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
        std::uint64_t v = next_u64();
        while (v >= limit) v = next_u64();
        return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + v % n);
    }
    std::int32_t uniform_i32(std::int32_t lo, std::int32_t hi) noexcept {
        return static_cast<std::int32_t>(uniform_int(lo, hi));
    }
    std::uint8_t byte() noexcept { return static_cast<std::uint8_t>(next_u64() >> 56); }
    bool coin() noexcept { return (next_u64() >> 63) != 0; }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) noexcept {
        return (x << k) | (x >> (64 - k));
    }
    static std::uint64_t splitmix64(std::uint64_t& x) noexcept {
        std::uint64_t z = (x += 0x9E3779B97F4A7C15u);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
        return z ^ (z >> 31);
    }

    std::uint64_t s_[4];
};

}  // namespace pixlit::test

#endif
