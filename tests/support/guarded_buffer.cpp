#include "guarded_buffer.h"

#include <cstring>

namespace pixlit::test {

GuardedBuffer::GuardedBuffer(std::int32_t width, std::int32_t height, int elem_bytes,
                             std::int32_t stride_bytes, std::size_t alignment,
                             std::size_t misalign, std::size_t guard_bytes,
                             std::uint8_t pixel_fill)
    : width_(width > 0 ? width : 0),
      height_(height > 0 ? height : 0),
      stride_(stride_bytes > 0 ? stride_bytes : (width > 0 ? width : 0) * elem_bytes),
      elem_(elem_bytes) {
    if (alignment == 0) alignment = 1;
    const std::size_t body = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height_);
    storage_.resize(guard_bytes + alignment + misalign + body + guard_bytes);
    const std::uintptr_t base = reinterpret_cast<std::uintptr_t>(storage_.data()) + guard_bytes;
    const std::uintptr_t aligned = (base + alignment - 1) & ~(static_cast<std::uintptr_t>(alignment) - 1);
    data_offset_ = static_cast<std::size_t>(aligned - reinterpret_cast<std::uintptr_t>(storage_.data())) + misalign;
    data_ = storage_.data() + data_offset_;
    reset_guards();
    fill_pixels(pixel_fill);
}

std::size_t GuardedBuffer::span_bytes() const noexcept {
    if (height_ == 0) return 0;
    return static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height_ - 1) +
           static_cast<std::size_t>(width_) * static_cast<std::size_t>(elem_);
}

int GuardedBuffer::region_of(std::size_t i) const noexcept {
    if (i < data_offset_) return 1;
    const std::size_t off = i - data_offset_;
    if (off >= span_bytes()) return 3;
    const std::size_t col = off % static_cast<std::size_t>(stride_);
    return col < static_cast<std::size_t>(width_) * static_cast<std::size_t>(elem_) ? 0 : 2;
}

ColorView GuardedBuffer::color_view(PixelFormat f) noexcept {
    return make_color_view(data_, width_, height_, stride_, f);
}

DepthView GuardedBuffer::depth_view(DepthFormat f) noexcept {
    return make_depth_view(data_, width_, height_, stride_, f);
}

GuardReport GuardedBuffer::check_guards() const noexcept {
    static const char* const names[4] = {"pixels", "before", "row padding", "after"};
    GuardReport r;
    for (std::size_t i = 0; i < storage_.size(); ++i) {
        const int reg = region_of(i);
        if (reg == 0 || storage_[i] == sentinel(i)) continue;
        if (r.bad_bytes == 0) {
            r.first_bad_offset = static_cast<std::ptrdiff_t>(i) - static_cast<std::ptrdiff_t>(data_offset_);
            r.first_bad_region = names[reg];
        }
        ++r.bad_bytes;
    }
    return r;
}

void GuardedBuffer::reset_guards() noexcept {
    for (std::size_t i = 0; i < storage_.size(); ++i)
        if (region_of(i) != 0) storage_[i] = sentinel(i);
}

void GuardedBuffer::fill_pixels(std::uint8_t v) noexcept {
    const std::size_t row = static_cast<std::size_t>(width_) * static_cast<std::size_t>(elem_);
    for (std::int32_t y = 0; y < height_; ++y)
        std::memset(data_ + static_cast<std::size_t>(y) * static_cast<std::size_t>(stride_), v, row);
}

std::size_t GuardedBuffer::count_pixel_bytes_equal(std::uint8_t v) const noexcept {
    std::size_t n = 0;
    const std::size_t row = static_cast<std::size_t>(width_) * static_cast<std::size_t>(elem_);
    for (std::int32_t y = 0; y < height_; ++y) {
        const std::uint8_t* p = data_ + static_cast<std::size_t>(y) * static_cast<std::size_t>(stride_);
        for (std::size_t i = 0; i < row; ++i) n += p[i] == v ? 1u : 0u;
    }
    return n;
}

}  // namespace pixlit::test
