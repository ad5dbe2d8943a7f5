#include "pixlit/core/view.h"

#include <cstdint>
#include <limits>

namespace pixlit {

const char* format_name(PixelFormat f) noexcept {
    switch (f) {
        case PixelFormat::rgba8888: return "rgba8888";
        case PixelFormat::bgra8888: return "bgra8888";
        case PixelFormat::rgb565: return "rgb565";
        case PixelFormat::l8: return "l8";
        case PixelFormat::rgba_f32: return "rgba_f32";
    }
    return "unknown";
}

const char* format_name(DepthFormat f) noexcept {
    switch (f) {
        case DepthFormat::d16: return "d16";
        case DepthFormat::d32: return "d32";
        case DepthFormat::f32: return "f32";
    }
    return "unknown";
}

ColorView make_color_view(void* data, std::int32_t width, std::int32_t height,
                          std::int32_t stride_bytes, PixelFormat format) noexcept {
    ColorView v;
    v.data = data;
    v.width = width;
    v.height = height;
    v.stride_bytes = stride_bytes;
    v.format = format;
    return v;
}

DepthView make_depth_view(void* data, std::int32_t width, std::int32_t height,
                          std::int32_t stride_bytes, DepthFormat format) noexcept {
    DepthView v;
    v.data = data;
    v.width = width;
    v.height = height;
    v.stride_bytes = stride_bytes;
    v.format = format;
    return v;
}

namespace {

// Shared checks; bpp == 0 marks an unknown format value (a cast from a bad integer).
Status validate_common(const void* data, std::int32_t w, std::int32_t h, std::int32_t stride,
                       int bpp, int align) noexcept {
    if (bpp == 0) return Status::unsupported_format;
    if (data == nullptr) return Status::null_pointer;
    if (w <= 0 || h <= 0 || w > kMaxViewDimension || h > kMaxViewDimension)
        return Status::invalid_size;
    // w * bpp <= 8192 * 16 fits in int32 by the kMaxViewDimension limit.
    if (stride < w * bpp || stride % align != 0) return Status::invalid_stride;
    if (reinterpret_cast<std::uintptr_t>(data) % static_cast<std::uintptr_t>(align) != 0)
        return Status::misaligned;
    // Every byte offset row(y) + x * bpp must be a valid ptrdiff_t and must not wrap the
    // address space (stride * height can exceed 2^31 on a 32-bit target).
    const std::uint64_t span = static_cast<std::uint64_t>(stride) * static_cast<std::uint64_t>(h - 1) +
                               static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(bpp);
    if (span > static_cast<std::uint64_t>(std::numeric_limits<std::ptrdiff_t>::max()))
        return Status::invalid_stride;
    const std::uint64_t room = static_cast<std::uint64_t>(
        std::numeric_limits<std::uintptr_t>::max() - reinterpret_cast<std::uintptr_t>(data));
    if (span > room) return Status::buffer_too_small;
    return Status::ok;
}

}  // namespace

Status validate(const ColorView& v) noexcept {
    return validate_common(v.data, v.width, v.height, v.stride_bytes, bytes_per_pixel(v.format),
                           alignment_of(v.format));
}

Status validate(const DepthView& v) noexcept {
    return validate_common(v.data, v.width, v.height, v.stride_bytes, bytes_per_depth(v.format),
                           alignment_of(v.format));
}

namespace {

template <class View>
Status sub_view_impl(const View& v, Rect r, View* out, int bpp) noexcept {
    if (out == nullptr) return Status::null_pointer;
    if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0 || r.x > v.width - r.width ||
        r.y > v.height - r.height)
        return Status::invalid_size;
    // The new origin must stay an int32 (frame coordinates are int32 everywhere).
    const std::int64_t ox = static_cast<std::int64_t>(v.origin_x) + r.x;
    const std::int64_t oy = static_cast<std::int64_t>(v.origin_y) + r.y;
    if (ox > std::numeric_limits<std::int32_t>::max() || oy > std::numeric_limits<std::int32_t>::max())
        return Status::invalid_value;
    View s = v;
    s.data = v.row(r.y) + static_cast<std::ptrdiff_t>(r.x) * bpp;
    s.width = r.width;
    s.height = r.height;
    s.origin_x = static_cast<std::int32_t>(ox);
    s.origin_y = static_cast<std::int32_t>(oy);
    *out = s;
    return Status::ok;
}

}  // namespace

Status sub_view(const ColorView& v, Rect r, ColorView* out) noexcept {
    const Status s = validate(v);
    if (s != Status::ok) return s;
    return sub_view_impl(v, r, out, bytes_per_pixel(v.format));
}

Status sub_view(const DepthView& v, Rect r, DepthView* out) noexcept {
    const Status s = validate(v);
    if (s != Status::ok) return s;
    return sub_view_impl(v, r, out, bytes_per_depth(v.format));
}

}  // namespace pixlit
