// How much work a randomised test may do on this target. Bare-metal targets run under
// qemu-system-arm at a small fraction of host speed, so heavy loops shrink there.
#ifndef PIXLIT_TESTS_TEST_SCALE_H
#define PIXLIT_TESTS_TEST_SCALE_H

#include <cstdint>

#include "pixlit/config.h"

namespace pixlit::test {

inline constexpr bool kBareMetal = PIXLIT_BARE_METAL != 0;

// host_count on hosted builds, target_count on bare metal.
constexpr std::int64_t scaled_count(std::int64_t host_count, std::int64_t target_count) noexcept {
    return kBareMetal ? target_count : host_count;
}

}  // namespace pixlit::test

#endif
