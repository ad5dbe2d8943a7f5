// Views over memory that the caller owns: a pointer, a size and a stride in bytes. pixlit
// never allocates or frees what a view points at. A view also carries the position of its
// first pixel in the whole frame (origin_x, origin_y), so that a strip or tile renders
// exactly the pixels that a whole-frame render puts there.
#ifndef PIXLIT_CORE_VIEW_H
#define PIXLIT_CORE_VIEW_H

#include <cstddef>
#include <cstdint>

#include "pixlit/core/pixel_format.h"
#include "pixlit/core/status.h"

namespace pixlit {

// Largest width or height of any view. Raster limits (sub-pixel grid, edge functions) are
// derived from and static_asserted against this value.
inline constexpr std::int32_t kMaxViewDimension = 8192;

struct Rect {
    std::int32_t x = 0, y = 0, width = 0, height = 0;
};

struct ColorView {
    void* data = nullptr;
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t stride_bytes = 0;   // from one row to the next; >= width * bytes per pixel
    PixelFormat format = PixelFormat::rgba8888;
    std::int32_t origin_x = 0;       // frame coordinates of pixel (0, 0) of this view
    std::int32_t origin_y = 0;

    std::uint8_t* row(std::int32_t y) const noexcept {
        return static_cast<std::uint8_t*>(data) + static_cast<std::ptrdiff_t>(y) * stride_bytes;
    }
};

struct DepthView {
    void* data = nullptr;
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t stride_bytes = 0;
    DepthFormat format = DepthFormat::d16;
    std::int32_t origin_x = 0;
    std::int32_t origin_y = 0;

    std::uint8_t* row(std::int32_t y) const noexcept {
        return static_cast<std::uint8_t*>(data) + static_cast<std::ptrdiff_t>(y) * stride_bytes;
    }
};

// Make a view over a tightly or loosely packed buffer. The result is not validated: call
// validate() (every pixlit entry point does).
ColorView make_color_view(void* data, std::int32_t width, std::int32_t height,
                          std::int32_t stride_bytes, PixelFormat format) noexcept;
DepthView make_depth_view(void* data, std::int32_t width, std::int32_t height,
                          std::int32_t stride_bytes, DepthFormat format) noexcept;

// ok, or the first problem, checked in this order: unsupported_format (a format value outside
// the enum), null_pointer, invalid_size (<= 0 or > kMaxViewDimension), invalid_stride (< row
// bytes, not a multiple of the element alignment, or a byte span above PTRDIFF_MAX),
// misaligned (data not aligned to alignment_of(format)), buffer_too_small (the span would
// wrap the address space). Origins are not checked: any int32 is a frame position.
Status validate(const ColorView& v) noexcept;
Status validate(const DepthView& v) noexcept;

// A view of rectangle r of v (in v's own pixel coordinates); origin moves with it. Fails with
// validate(v)'s status, null_pointer for a null out, invalid_size if r is empty or not inside
// v, invalid_value if the new origin would overflow int32. *out is untouched on failure.
Status sub_view(const ColorView& v, Rect r, ColorView* out) noexcept;
Status sub_view(const DepthView& v, Rect r, DepthView* out) noexcept;

// The rectangle of all of v, in v's own coordinates.
constexpr Rect full_rect(const ColorView& v) noexcept { return Rect{0, 0, v.width, v.height}; }
constexpr Rect full_rect(const DepthView& v) noexcept { return Rect{0, 0, v.width, v.height}; }

}  // namespace pixlit

#endif
