// Pixel and depth formats of caller-owned buffers. Byte order is defined per format (not per
// host), so an RGBA8888 buffer holds the same bytes on little- and big-endian targets.
#ifndef PIXLIT_CORE_PIXEL_FORMAT_H
#define PIXLIT_CORE_PIXEL_FORMAT_H

#include <cstdint>

namespace pixlit {

enum class PixelFormat : std::uint8_t {
    rgba8888,   // bytes R, G, B, A
    bgra8888,   // bytes B, G, R, A
    rgb565,     // one uint16 in host order: R in bits 15..11, G 10..5, B 4..0
    l8,         // one byte of luminance
    rgba_f32,   // four host-order floats, linear, unclamped: the reference format
};

enum class DepthFormat : std::uint8_t {
    d16,   // uint16, 0 = near, 65535 = far (window z * 65535, rounded)
    d32,   // uint32 fixed point, window z * (2^32 - 1)
    f32,   // float window z in [0, 1]
};

constexpr int bytes_per_pixel(PixelFormat f) noexcept {
    switch (f) {
        case PixelFormat::rgba8888: return 4;
        case PixelFormat::bgra8888: return 4;
        case PixelFormat::rgb565: return 2;
        case PixelFormat::l8: return 1;
        case PixelFormat::rgba_f32: return 16;
    }
    return 0;
}

constexpr int bytes_per_depth(DepthFormat f) noexcept {
    switch (f) {
        case DepthFormat::d16: return 2;
        case DepthFormat::d32: return 4;
        case DepthFormat::f32: return 4;
    }
    return 0;
}

// Element alignment a buffer of this format needs (the size of its scalar component).
constexpr int alignment_of(PixelFormat f) noexcept {
    switch (f) {
        case PixelFormat::rgba8888: return 1;
        case PixelFormat::bgra8888: return 1;
        case PixelFormat::rgb565: return 2;
        case PixelFormat::l8: return 1;
        case PixelFormat::rgba_f32: return 4;
    }
    return 1;
}

constexpr int alignment_of(DepthFormat f) noexcept { return bytes_per_depth(f); }

const char* format_name(PixelFormat f) noexcept;
const char* format_name(DepthFormat f) noexcept;

}  // namespace pixlit

#endif
