// The byte-for-byte comparison of two raster draw paths (paint_test, small_box_test): a guarded
// colour and depth buffer pair viewed at a frame offset, and their pixel bytes compared.
#ifndef PIXLIT_TESTS_RASTER_FRAME_COMPARE_H
#define PIXLIT_TESTS_RASTER_FRAME_COMPARE_H

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "guarded_buffer.h"
#include "pixlit/core/pixel_format.h"
#include "pixlit/core/view.h"

namespace pixlit::test::raster {

// Colour and depth with padded rows and guard bytes, not cleared: every depth byte is a mid
// value, so that depth tests pass in a random-looking pattern from the first triangle. The
// row strides differ, or (same_stride, where the pixel sizes allow) are equal: the painting
// kernels address 4-byte depth rows from the colour rows then (traverse.inl, SameRows).
struct Frame {
    GuardedBuffer color, depth;
    ColorView cv;
    DepthView dv;
    static std::int32_t depth_stride(std::int32_t w, PixelFormat cf, DepthFormat df, bool same_stride) {
        const std::int32_t c = w * bytes_per_pixel(cf) + 20, d = w * bytes_per_depth(df);
        return same_stride && c >= d ? c : d + 12;
    }
    Frame(std::int32_t w, std::int32_t h, PixelFormat cf, DepthFormat df, std::int32_t ox, std::int32_t oy,
          bool same_stride = false)
        : color(w, h, bytes_per_pixel(cf), w * bytes_per_pixel(cf) + 20),
          depth(w, h, bytes_per_depth(df), depth_stride(w, cf, df, same_stride)) {
        color.fill_pixels(0x5A);
        depth.fill_pixels(df == DepthFormat::f32 ? 0x3F : 0x9C);
        cv = color.color_view(cf);
        dv = depth.depth_view(df);
        cv.origin_x = dv.origin_x = ox;
        cv.origin_y = dv.origin_y = oy;
    }
};

// Same shape and the same pixel bytes (row padding ignored).
inline bool same_bytes(const GuardedBuffer& a, const GuardedBuffer& b) {
    if (a.width() != b.width() || a.height() != b.height() || a.elem_bytes() != b.elem_bytes()) return false;
    const std::size_t row = static_cast<std::size_t>(a.width()) * static_cast<std::size_t>(a.elem_bytes());
    for (std::int32_t y = 0; y < a.height(); ++y)
        if (std::memcmp(a.data() + static_cast<std::ptrdiff_t>(y) * a.stride_bytes(),
                        b.data() + static_cast<std::ptrdiff_t>(y) * b.stride_bytes(), row) != 0)
            return false;
    return true;
}

}  // namespace pixlit::test::raster

#endif
