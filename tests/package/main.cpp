// An application's view of pixlit: its own frame buffer with guard bytes around it, a frame
// rendered into it through the public API, and pixel checks. Exit status 0 = every check held.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <pixlit/config.h>
#include <pixlit/core/color.h>
#include <pixlit/core/status.h>
#include <pixlit/core/view.h>
#include <pixlit/platform/cpu.h>

namespace {

constexpr std::int32_t kWidth = 64;
constexpr std::int32_t kHeight = 48;
constexpr std::int32_t kStride = kWidth * 4 + 16;   // padded rows: pixlit must honour stride
constexpr std::size_t kGuard = 64;
constexpr std::uint8_t kSentinel = 0xA5;

int g_failures = 0;

void check(bool ok, const char* what) {
    if (!ok) {
        std::printf("FAIL: %s\n", what);
        ++g_failures;
    }
}

}  // namespace

int main() {
    static std::array<std::uint8_t, kGuard + static_cast<std::size_t>(kStride * kHeight) + kGuard> memory;
    memory.fill(kSentinel);
    std::uint8_t* frame = memory.data() + kGuard;

    const pixlit::ColorView view =
        pixlit::make_color_view(frame, kWidth, kHeight, kStride, pixlit::PixelFormat::rgba8888);
    check(pixlit::validate(view) == pixlit::Status::ok, "validate(view)");

    // The frame: a background, then a second colour in a sub-view (a strip, as an MCU
    // application renders it).
    const pixlit::Rgba8 background{10, 20, 30, 255};
    const pixlit::Rgba8 strip_colour{200, 100, 50, 255};
    check(pixlit::clear(view, background) == pixlit::Status::ok, "clear(view)");
    pixlit::ColorView strip;
    check(pixlit::sub_view(view, pixlit::Rect{8, 16, 32, 16}, &strip) == pixlit::Status::ok,
          "sub_view");
    check(pixlit::clear(strip, strip_colour) == pixlit::Status::ok, "clear(strip)");

    pixlit::Rgba8 got;
    check(pixlit::read_pixel(view, 0, 0, &got) == pixlit::Status::ok && got == background,
          "pixel (0, 0) is the background");
    check(pixlit::read_pixel(view, 20, 20, &got) == pixlit::Status::ok && got == strip_colour,
          "pixel (20, 20) is the strip colour");
    check(pixlit::read_pixel(view, 7, 20, &got) == pixlit::Status::ok && got == background,
          "pixel (7, 20) left of the strip is the background");
    // Bytes in memory, independent of pixlit's own read-back: rgba8888 is R, G, B, A.
    const std::uint8_t* p = frame + 20 * kStride + 20 * 4;
    check(p[0] == 200 && p[1] == 100 && p[2] == 50 && p[3] == 255, "rgba8888 byte order");

    // Row padding and the guard bytes around the buffer are untouched.
    bool guards = true;
    for (std::size_t i = 0; i < kGuard; ++i) {
        guards = guards && memory[i] == kSentinel && memory[memory.size() - 1 - i] == kSentinel;
    }
    for (std::int32_t y = 0; y < kHeight; ++y) {
        for (std::int32_t b = kWidth * 4; b < kStride; ++b) guards = guards && frame[y * kStride + b] == kSentinel;
    }
    check(guards, "guard bytes and row padding untouched");

    // Bad input is a status, not a crash.
    check(pixlit::validate(pixlit::make_color_view(nullptr, kWidth, kHeight, kStride,
                                                   pixlit::PixelFormat::rgba8888)) != pixlit::Status::ok,
          "null view rejected");

    std::printf("pixlit %d.%d.%d consumer: best ISA %s, %s\n", PIXLIT_VERSION_MAJOR,
                PIXLIT_VERSION_MINOR, PIXLIT_VERSION_PATCH, pixlit::isa_name(pixlit::best_isa()),
                g_failures == 0 ? "all checks passed" : "FAILED");
    return g_failures == 0 ? 0 : 1;
}
