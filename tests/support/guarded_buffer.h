// A pixel buffer with sentinel-filled guard bytes before it, after it and in every row's
// padding, so a test can prove that code wrote only inside the view it was given.
//
//   GuardedBuffer buf(w, h, bytes_per_pixel(PixelFormat::rgb565), /*stride=*/w * 2 + 6);
//   ColorView v = buf.color_view(PixelFormat::rgb565);
//   render(v);
//   CHECK(buf.check_guards().ok());
#ifndef PIXLIT_TESTS_GUARDED_BUFFER_H
#define PIXLIT_TESTS_GUARDED_BUFFER_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pixlit/core/view.h"

namespace pixlit::test {

struct GuardReport {
    std::size_t bad_bytes = 0;           // guard bytes that no longer hold their sentinel
    std::ptrdiff_t first_bad_offset = 0; // of the first one, from data() (negative: before)
    const char* first_bad_region = "";  // "before", "row padding" or "after"

    bool ok() const noexcept { return bad_bytes == 0; }
};

class GuardedBuffer {
public:
    static constexpr std::size_t kDefaultGuard = 64;

    // width x height elements of elem_bytes each; stride_bytes 0 means tight rows. data() is
    // aligned to `alignment` (a power of two) plus `misalign` bytes, so tests can also build
    // deliberately misaligned views. Pixels start filled with pixel_fill.
    GuardedBuffer(std::int32_t width, std::int32_t height, int elem_bytes,
                  std::int32_t stride_bytes = 0, std::size_t alignment = 16,
                  std::size_t misalign = 0, std::size_t guard_bytes = kDefaultGuard,
                  std::uint8_t pixel_fill = 0xCD);

    // Not copyable: data() points into the storage. Moving keeps it valid (the vector's
    // heap block moves with it).
    GuardedBuffer(const GuardedBuffer&) = delete;
    GuardedBuffer& operator=(const GuardedBuffer&) = delete;
    GuardedBuffer(GuardedBuffer&&) noexcept = default;
    GuardedBuffer& operator=(GuardedBuffer&&) noexcept = default;

    // Buffers sized for a format, with row_padding_bytes after each row (a multiple of the
    // format's alignment keeps the view valid).
    static GuardedBuffer for_color(PixelFormat f, std::int32_t width, std::int32_t height,
                                   std::int32_t row_padding_bytes = 0) {
        return GuardedBuffer(width, height, bytes_per_pixel(f),
                             width * bytes_per_pixel(f) + row_padding_bytes);
    }
    static GuardedBuffer for_depth(DepthFormat f, std::int32_t width, std::int32_t height,
                                   std::int32_t row_padding_bytes = 0) {
        return GuardedBuffer(width, height, bytes_per_depth(f),
                             width * bytes_per_depth(f) + row_padding_bytes);
    }

    std::uint8_t* data() noexcept { return data_; }
    const std::uint8_t* data() const noexcept { return data_; }
    std::int32_t width() const noexcept { return width_; }
    std::int32_t height() const noexcept { return height_; }
    std::int32_t stride_bytes() const noexcept { return stride_; }
    int elem_bytes() const noexcept { return elem_; }
    // Bytes from data() to the end of the last row's pixels (padding after it not included).
    std::size_t span_bytes() const noexcept;

    // Views over the buffer. The format's element size should equal elem_bytes.
    ColorView color_view(PixelFormat f) noexcept;
    DepthView depth_view(DepthFormat f) noexcept;

    // Every guard byte that changed since construction (or since reset_guards()).
    GuardReport check_guards() const noexcept;
    // Rewrite the sentinels (after a test corrupted them on purpose).
    void reset_guards() noexcept;
    void fill_pixels(std::uint8_t v) noexcept;
    // Pixel bytes (not padding) that still hold v: to check that nothing was written.
    std::size_t count_pixel_bytes_equal(std::uint8_t v) const noexcept;

    // The sentinel at a byte offset from the start of the allocation: position-dependent,
    // so a block copy or a memset of any one value changes it.
    static std::uint8_t sentinel(std::size_t index) noexcept {
        return static_cast<std::uint8_t>(0xA5u ^ ((index * 151u + (index >> 8)) & 0xFFu));
    }

private:
    // Which region byte i of storage_ belongs to: 0 pixel, 1 before, 2 row padding, 3 after.
    int region_of(std::size_t i) const noexcept;

    std::vector<std::uint8_t> storage_;
    std::uint8_t* data_ = nullptr;
    std::size_t data_offset_ = 0;
    std::int32_t width_ = 0, height_ = 0, stride_ = 0;
    int elem_ = 0;
};

}  // namespace pixlit::test

#endif
