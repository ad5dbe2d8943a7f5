// Reads typed values from fuzz bytes. Past the end every read returns zero, so any input
// (empty included) is a complete description; harnesses never index the raw bytes.
#ifndef PIXLIT_FUZZ_INPUT_H
#define PIXLIT_FUZZ_INPUT_H

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace pixlit::fuzz {

class Input {
public:
    Input(const std::uint8_t* data, std::size_t size) noexcept : p_(data), n_(data ? size : 0) {}

    std::size_t remaining() const noexcept { return n_ - i_; }
    const std::uint8_t* rest() const noexcept { return p_ + i_; }

    std::uint8_t u8() noexcept { return i_ < n_ ? p_[i_++] : 0; }
    std::uint16_t u16() noexcept {
        return static_cast<std::uint16_t>(u8() | (static_cast<unsigned>(u8()) << 8));
    }
    std::uint32_t u32() noexcept { return u16() | (static_cast<std::uint32_t>(u16()) << 16); }
    std::int32_t i32() noexcept {
        const std::uint32_t u = u32();
        std::int32_t v;
        std::memcpy(&v, &u, sizeof v);
        return v;
    }
    bool flag() noexcept { return (u8() & 1u) != 0; }
    // An integer in [lo, hi] (inclusive).
    std::int32_t range(std::int32_t lo, std::int32_t hi) noexcept {
        const std::uint32_t span = static_cast<std::uint32_t>(static_cast<std::int64_t>(hi) - lo) + 1u;
        return static_cast<std::int32_t>(static_cast<std::int64_t>(lo) + (span ? u32() % span : u32()));
    }

    // A float biased towards the values that break code: NaN, +-Inf, huge, tiny, zero,
    // negative zero, denormals, values near 1, and plain small ones.
    float nasty_float(float scale = 1.0f) noexcept {
        const std::uint8_t kind = u8();
        switch (kind % 16u) {
            case 0: return std::numeric_limits<float>::quiet_NaN();
            case 1: return std::numeric_limits<float>::infinity();
            case 2: return -std::numeric_limits<float>::infinity();
            case 3: return (kind & 0x10u) ? 1e30f : -1e30f;
            case 4: return 0.0f;
            case 5: return -0.0f;
            case 6: return std::numeric_limits<float>::denorm_min();
            case 7: return std::numeric_limits<float>::max();
            case 8: {   // raw bits: anything
                const std::uint32_t b = u32();
                float f;
                std::memcpy(&f, &b, sizeof f);
                return f;
            }
            default: {   // a "sane" value in [-scale, scale]
                const float t = static_cast<float>(u16()) / 65535.0f;
                return (2.0f * t - 1.0f) * scale;
            }
        }
    }

private:
    const std::uint8_t* p_;
    std::size_t n_;
    std::size_t i_ = 0;
};

// A violated property: print why, then abort (libFuzzer records the input as a crash).
[[noreturn]] inline void fail(const char* what, const char* detail = "") {
    std::fprintf(stderr, "pixlit fuzz: PROPERTY VIOLATED: %s %s\n", what, detail);
    std::abort();
}

// Known bugs (reproducers in tests/fuzz/crashers/, described in docs/fuzzing.md) that a
// harness steps around when PIXLIT_FUZZ_SKIP_KNOWN=1 is set, so that fuzzing can look for new
// ones; the replay tests run without it and keep failing until the bug is fixed.
inline bool skip_known() noexcept {
    static const bool skip = [] {
        const char* e = std::getenv("PIXLIT_FUZZ_SKIP_KNOWN");
        return e != nullptr && e[0] == '1';
    }();
    return skip;
}

inline bool finite4(const float* v) noexcept {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]);
}

}  // namespace pixlit::fuzz

#endif
