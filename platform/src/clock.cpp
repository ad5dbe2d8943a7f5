#include "pixlit/platform/clock.h"

#if PIXLIT_BARE_METAL
#include <ctime>

extern "C" __attribute__((weak)) double pixlit_board_now_seconds(void) {
    return static_cast<double>(std::clock()) / static_cast<double>(CLOCKS_PER_SEC);
}

namespace pixlit {
double now_seconds() noexcept { return pixlit_board_now_seconds(); }
}  // namespace pixlit

#else
#include <chrono>

namespace pixlit {
double now_seconds() noexcept {
    const auto t = std::chrono::steady_clock::now().time_since_epoch();
    return std::chrono::duration<double>(t).count();
}
}  // namespace pixlit
#endif
