// A monotonic clock for benchmarks, statistics and frame pacing (never used for results).
#ifndef PIXLIT_PLATFORM_CLOCK_H
#define PIXLIT_PLATFORM_CLOCK_H

#include "pixlit/config.h"

namespace pixlit {

// Seconds since an arbitrary, fixed origin; never decreases.
// Hosted builds: std::chrono::steady_clock (resolution of the OS clock, typically 1 ns).
// Bare metal: pixlit_board_now_seconds() below. Its default, weak definition returns
// std::clock() / CLOCKS_PER_SEC, which on newlib is only as good as the board's _times()
// (often 0 under an emulator without semihosting timing): a board with a cycle counter or a
// timer defines the strong version.
double now_seconds() noexcept;

}  // namespace pixlit

#if PIXLIT_BARE_METAL
// The board hook: define `extern "C" double pixlit_board_now_seconds(void)` in the
// application to replace the weak default (it must be monotonic).
extern "C" double pixlit_board_now_seconds(void);
#endif

#endif
