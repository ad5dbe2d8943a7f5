// View validation and sub-views: every rejection path, strips and tiles including edges.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <string>

#include "guarded_buffer.h"
#include "pixlit/core/color.h"
#include "pixlit/core/view.h"

using namespace pixlit;
using pixlit::test::GuardedBuffer;

TEST_CASE("validate: null, sizes, strides, alignment and format values") {
    alignas(16) static std::uint8_t buf[64 * 64 * 16];
    const PixelFormat formats[] = {PixelFormat::rgba8888, PixelFormat::bgra8888, PixelFormat::rgb565,
                                   PixelFormat::l8, PixelFormat::rgba_f32};
    for (PixelFormat f : formats) {
        const int bpp = bytes_per_pixel(f), al = alignment_of(f);
        CAPTURE(format_name(f));
        ColorView v = make_color_view(buf, 8, 4, 8 * bpp, f);
        CHECK(validate(v) == Status::ok);
        CHECK(v.origin_x == 0);
        CHECK(v.origin_y == 0);
        v.data = nullptr;
        CHECK(validate(v) == Status::null_pointer);
        const std::int32_t bad_sizes[] = {0, -1, -100, kMaxViewDimension + 1, std::numeric_limits<std::int32_t>::min()};
        for (std::int32_t bad : bad_sizes) {
            CHECK(validate(make_color_view(buf, bad, 4, 8 * bpp, f)) == Status::invalid_size);
            CHECK(validate(make_color_view(buf, 8, bad, 8 * bpp, f)) == Status::invalid_size);
        }
        // kMaxViewDimension itself is allowed (size checks only, one row of it).
        CHECK(validate(make_color_view(buf, kMaxViewDimension, 1, kMaxViewDimension * bpp, f)) == Status::ok);
        CHECK(validate(make_color_view(buf, 8, 4, 8 * bpp - 1, f)) == Status::invalid_stride);
        CHECK(validate(make_color_view(buf, 8, 4, 0, f)) == Status::invalid_stride);
        CHECK(validate(make_color_view(buf, 8, 4, -8 * bpp, f)) == Status::invalid_stride);
        CHECK(validate(make_color_view(buf, 8, 4, 8 * bpp + al, f)) == Status::ok);
        if (al > 1) {
            CHECK(validate(make_color_view(buf, 8, 4, 8 * bpp + 1, f)) == Status::invalid_stride);
            CHECK(validate(make_color_view(buf + 1, 8, 4, 8 * bpp, f)) == Status::misaligned);
        } else {
            CHECK(validate(make_color_view(buf + 1, 8, 4, 8 * bpp + 1, f)) == Status::ok);
        }
    }
    for (int bad : {5, 17, 200, 255}) {
        CHECK(validate(make_color_view(buf, 8, 4, 64, static_cast<PixelFormat>(bad))) == Status::unsupported_format);
        CHECK(validate(make_depth_view(buf, 8, 4, 64, static_cast<DepthFormat>(bad))) == Status::unsupported_format);
    }
    CHECK(format_name(static_cast<PixelFormat>(99)) == std::string("unknown"));
    // A byte span above PTRDIFF_MAX is refused even though each field is in range.
    if (sizeof(std::ptrdiff_t) == 4) {
        CHECK(validate(make_color_view(buf, 8, 8192, std::numeric_limits<std::int32_t>::max() / 2 - 1, PixelFormat::l8)) == Status::invalid_stride);
    }
}

TEST_CASE("validate: depth views of every format") {
    alignas(16) static std::uint8_t buf[16 * 16 * 4];
    for (DepthFormat f : {DepthFormat::d16, DepthFormat::d32, DepthFormat::f32}) {
        const int bpd = bytes_per_depth(f);
        CAPTURE(format_name(f));
        CHECK(validate(make_depth_view(buf, 16, 16, 16 * bpd, f)) == Status::ok);
        CHECK(validate(make_depth_view(nullptr, 16, 16, 16 * bpd, f)) == Status::null_pointer);
        CHECK(validate(make_depth_view(buf, 0, 16, 16 * bpd, f)) == Status::invalid_size);
        CHECK(validate(make_depth_view(buf, 16, -3, 16 * bpd, f)) == Status::invalid_size);
        CHECK(validate(make_depth_view(buf, 16, 16, 16 * bpd - 1, f)) == Status::invalid_stride);
        CHECK(validate(make_depth_view(buf, 16, 16, 16 * bpd + 1, f)) == Status::invalid_stride);
        CHECK(validate(make_depth_view(buf + 1, 16, 16, 16 * bpd, f)) == Status::misaligned);
        if (bpd == 4) CHECK(validate(make_depth_view(buf + 2, 16, 16, 16 * bpd, f)) == Status::misaligned);
    }
}

TEST_CASE("GuardedBuffer views honour a chosen alignment and misalignment") {
    GuardedBuffer aligned(7, 3, 4, 32, 64);
    CHECK(reinterpret_cast<std::uintptr_t>(aligned.data()) % 64 == 0);
    CHECK(validate(aligned.color_view(PixelFormat::rgba_f32)) == Status::invalid_stride);  // 7*16 > 32
    GuardedBuffer odd(7, 3, 2, 14, 16, 1);
    CHECK(validate(odd.color_view(PixelFormat::rgb565)) == Status::misaligned);
    GuardedBuffer odd_stride(7, 3, 4, 30);
    CHECK(validate(odd_stride.depth_view(DepthFormat::f32)) == Status::invalid_stride);
}

TEST_CASE("sub_view: strips and tiles cover the frame, origins add up, edges allowed") {
    const std::int32_t w = 29, h = 19;
    GuardedBuffer buf(w, h, 4, w * 4 + 12);
    ColorView frame = buf.color_view(PixelFormat::rgba8888);
    frame.origin_x = 100;
    frame.origin_y = 200;
    // Strips of 4 rows (the last one 3): each strip's pixel (x, y) is frame pixel (x, y0 + y).
    for (std::int32_t y0 = 0; y0 < h; y0 += 4) {
        const std::int32_t sh = std::min<std::int32_t>(4, h - y0);
        ColorView s;
        REQUIRE(sub_view(frame, Rect{0, y0, w, sh}, &s) == Status::ok);
        CHECK(s.width == w);
        CHECK(s.height == sh);
        CHECK(s.origin_x == 100);
        CHECK(s.origin_y == 200 + y0);
        CHECK(s.stride_bytes == frame.stride_bytes);
        CHECK(s.data == frame.row(y0));
        CHECK(validate(s) == Status::ok);
    }
    // Tiles, including the 1-pixel edge column and row.
    for (const Rect r : {Rect{0, 0, 8, 8}, Rect{24, 16, 5, 3}, Rect{28, 0, 1, h}, Rect{0, 18, w, 1},
                         Rect{28, 18, 1, 1}, Rect{0, 0, w, h}}) {
        ColorView t;
        REQUIRE(sub_view(frame, r, &t) == Status::ok);
        CHECK(t.data == pixel_address(frame, r.x, r.y));
        CHECK(t.origin_x == 100 + r.x);
        CHECK(t.origin_y == 200 + r.y);
        // Sub-view of a sub-view composes.
        ColorView tt;
        REQUIRE(sub_view(t, Rect{r.width - 1, r.height - 1, 1, 1}, &tt) == Status::ok);
        CHECK(tt.data == pixel_address(frame, r.x + r.width - 1, r.y + r.height - 1));
        CHECK(tt.origin_x == 100 + r.x + r.width - 1);
        // Clearing the tile touches only the tile.
        REQUIRE(clear(t, Rgba8{1, 2, 3, 4}) == Status::ok);
        std::size_t inside = 0;
        for (std::int32_t y = 0; y < h; ++y) {
            for (std::int32_t x = 0; x < w; ++x) {
                Rgba8 p;
                REQUIRE(read_pixel(frame, x, y, &p) == Status::ok);
                const bool in = x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
                if (in) {
                    ++inside;
                    REQUIRE(p == Rgba8{1, 2, 3, 4});
                } else {
                    REQUIRE(p == Rgba8{0xCD, 0xCD, 0xCD, 0xCD});
                }
            }
        }
        CHECK(inside == static_cast<std::size_t>(r.width * r.height));
        CHECK(buf.check_guards().ok());
        buf.fill_pixels(0xCD);
    }
}

TEST_CASE("sub_view rejects rectangles outside or empty, bad views, null out, origin overflow") {
    GuardedBuffer buf(10, 6, 2);
    const DepthView v = buf.depth_view(DepthFormat::d16);
    DepthView out;
    out.width = 1234;
    for (const Rect r : {Rect{0, 0, 0, 1}, Rect{0, 0, 1, 0}, Rect{-1, 0, 2, 2}, Rect{0, -1, 2, 2},
                         Rect{9, 0, 2, 1}, Rect{0, 5, 1, 2}, Rect{0, 0, 11, 6}, Rect{0, 0, 10, 7},
                         Rect{std::numeric_limits<std::int32_t>::max(), 0, 1, 1},
                         Rect{1, 1, std::numeric_limits<std::int32_t>::max(), 1},
                         Rect{0, 0, -5, -5}}) {
        CHECK(sub_view(v, r, &out) == Status::invalid_size);
    }
    CHECK(out.width == 1234);  // untouched on failure
    CHECK(sub_view(v, Rect{0, 0, 1, 1}, nullptr) == Status::null_pointer);
    DepthView bad = v;
    bad.stride_bytes = 3;
    CHECK(sub_view(bad, Rect{0, 0, 1, 1}, &out) == Status::invalid_stride);
    DepthView far = v;
    far.origin_x = std::numeric_limits<std::int32_t>::max() - 3;
    CHECK(sub_view(far, Rect{3, 0, 1, 1}, &out) == Status::ok);
    CHECK(out.origin_x == std::numeric_limits<std::int32_t>::max());
    CHECK(sub_view(far, Rect{4, 0, 1, 1}, &out) == Status::invalid_value);
    far.origin_x = 0;
    far.origin_y = std::numeric_limits<std::int32_t>::max();
    CHECK(sub_view(far, Rect{0, 1, 1, 1}, &out) == Status::invalid_value);
    CHECK(full_rect(v).width == 10);
    CHECK(full_rect(v).height == 6);
    CHECK(buf.check_guards().ok());
}
