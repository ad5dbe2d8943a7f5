// Colour packing, RGB565 rounding and dither, clears and pixel helpers.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <vector>

#include "guarded_buffer.h"
#include "pixlit/core/color.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;
using pixlit::test::GuardedBuffer;
using pixlit::test::Rng;

namespace {

const PixelFormat kAllFormats[] = {PixelFormat::rgba8888, PixelFormat::bgra8888,
                                   PixelFormat::rgb565, PixelFormat::l8, PixelFormat::rgba_f32};
const DepthFormat kAllDepthFormats[] = {DepthFormat::d16, DepthFormat::d32, DepthFormat::f32};

int round_ref(double v) { return static_cast<int>(std::floor(v + 0.5)); }

Rgba8 random_rgba8(Rng& rng) { return Rgba8{rng.byte(), rng.byte(), rng.byte(), rng.byte()}; }

int absdiff(int a, int b) { return a > b ? a - b : b - a; }

}  // namespace

TEST_CASE("integer unorm8_from_float equals the double reference Unorm8::from_float") {
    std::int64_t bad = 0, checked = 0;
    auto check = [&](std::uint32_t bits) {
        float f;
        std::memcpy(&f, &bits, 4);
        if (unorm8_from_float(f) != Unorm8::from_float(f).raw) ++bad;
        ++checked;
    };
    // Every float within 2048 ulps of each k/255 and (k + 1/2)/255, where rounding turns.
    const std::uint32_t span = pixlit::test::kBareMetal ? 64u : 2048u;
    for (int k = 0; k <= 255; ++k) {
        for (double t : {k / 255.0, (k + 0.5) / 255.0}) {
            const float c = static_cast<float>(t);
            std::uint32_t cb;
            std::memcpy(&cb, &c, 4);
            for (std::uint32_t d = 0; d <= 2 * span; ++d) check(cb - span + d);
        }
    }
    // Denormals, tiny values, 1.0 and its neighbours, signed zeros, Inf and NaNs.
    for (std::uint32_t b = 0; b < 0x00800000u; b += 4099u) check(b);
    for (std::uint32_t b : {0x00000000u, 0x80000000u, 0x3F7FFFFFu, 0x3F800000u, 0x3F800001u,
                            0x7F800000u, 0xFF800000u, 0x7FC00000u, 0xFFC00000u, 0x7F800001u,
                            0x33000000u, 0x3B000000u, 0x3B008081u, 0x3AFFFFFFu})
        check(b);
    // Random bit patterns over the whole float range, and random values in [0, 1).
    Rng rng(0xB175u);
    const std::int64_t n = pixlit::test::scaled_count(1000000, 20000);
    for (std::int64_t i = 0; i < n; ++i) {
        check(rng.next_u32());
        const float u = rng.uniform01f();
        std::uint32_t ub;
        std::memcpy(&ub, &u, 4);
        check(ub);
    }
    CHECK(bad == 0);
    MESSAGE("unorm8_from_float: " << checked << " floats compared");
}

TEST_CASE("8-bit to 5/6-bit quantisation and back round exactly, every value") {
    for (std::uint32_t v = 0; v < 256; ++v) {
        REQUIRE(quantize8_to5(v) == static_cast<std::uint32_t>(round_ref(v * 31 / 255.0)));
        REQUIRE(quantize8_to6(v) == static_cast<std::uint32_t>(round_ref(v * 63 / 255.0)));
        // (v*31+127)/255 with a real division: the formula of the spec.
        REQUIRE(quantize8_to5(v) == (v * 31u + 127u) / 255u);
        REQUIRE(quantize8_to6(v) == (v * 63u + 127u) / 255u);
    }
    for (std::uint32_t c = 0; c < 32; ++c) {
        REQUIRE(expand5_to8(c) == static_cast<std::uint32_t>(round_ref(c * 255 / 31.0)));
        REQUIRE(quantize8_to5(expand5_to8(c)) == c);
    }
    for (std::uint32_t c = 0; c < 64; ++c) {
        REQUIRE(expand6_to8(c) == static_cast<std::uint32_t>(round_ref(c * 255 / 63.0)));
        REQUIRE(quantize8_to6(expand6_to8(c)) == c);
    }
}

TEST_CASE("RGB565: every 16-bit value unpacks and packs back to itself") {
    std::int64_t bad = 0;
    for (std::uint32_t p = 0; p < 65536; ++p) {
        const Rgba8 c = unpack_rgb565(static_cast<std::uint16_t>(p));
        if (!(c.a == 255)) ++bad;
        if (!(pack_rgb565(c) == p)) ++bad;
    }
    // Round trip 8 -> 565 -> 8 errs by at most half a step: 255/62 -> 4, 255/126 -> 2.
    int max_rb = 0, max_g = 0;
    for (int v = 0; v < 256; ++v) {
        const std::uint8_t b = static_cast<std::uint8_t>(v);
        const Rgba8 back = unpack_rgb565(pack_rgb565(Rgba8{b, b, b, 255}));
        max_rb = std::max(max_rb, absdiff(back.r, v));
        max_g = std::max(max_g, absdiff(back.g, v));
        CHECK(back.r == back.b);
    }
    CHECK(max_rb == 4);
    CHECK(max_g == 2);
    CHECK(pack_rgb565(Rgba8{255, 0, 0, 0}) == 0xF800);
    CHECK(pack_rgb565(Rgba8{0, 255, 0, 0}) == 0x07E0);
    CHECK(pack_rgb565(Rgba8{0, 0, 255, 0}) == 0x001F);
    CHECK(bad == 0);
}

TEST_CASE("pack_pixel byte order per format, round trips and the float path") {
    std::uint8_t buf[16];
    const Rgba8 c{10, 20, 30, 40};
    REQUIRE(pack_pixel(PixelFormat::rgba8888, c, buf) == Status::ok);
    CHECK((buf[0] == 10 && buf[1] == 20 && buf[2] == 30 && buf[3] == 40));
    REQUIRE(pack_pixel(PixelFormat::bgra8888, c, buf) == Status::ok);
    CHECK((buf[0] == 30 && buf[1] == 20 && buf[2] == 10 && buf[3] == 40));
    REQUIRE(pack_pixel(PixelFormat::rgb565, c, buf) == Status::ok);
    std::uint16_t u16;
    std::memcpy(&u16, buf, 2);
    CHECK(u16 == pack_rgb565(c));  // host-order uint16
    REQUIRE(pack_pixel(PixelFormat::rgba_f32, c, buf) == Status::ok);
    float f4[4];
    std::memcpy(f4, buf, 16);
    CHECK(f4[0] == 10.0f / 255.0f);
    CHECK(f4[3] == 40.0f / 255.0f);

    Rng rng(0xC0102u);
    const std::int64_t n = pixlit::test::scaled_count(200000, 5000);
    std::int64_t bad = 0;
    for (std::int64_t i = 0; i < n; ++i) {
        const Rgba8 in = random_rgba8(rng);
        for (PixelFormat f : kAllFormats) {
            std::uint8_t a[16] = {}, b[16] = {};
            Rgba8 out;
            if (pack_pixel(f, in, a) != Status::ok || unpack_pixel(f, a, &out) != Status::ok) ++bad;
            if (f == PixelFormat::rgba8888 || f == PixelFormat::bgra8888 || f == PixelFormat::rgba_f32) {
                if (out != in) ++bad;
            } else if (f == PixelFormat::rgb565) {
                if (absdiff(out.r, in.r) > 4 || absdiff(out.g, in.g) > 2 || absdiff(out.b, in.b) > 4 || out.a != 255) ++bad;
            } else {
                if (out.r != luma8(in) || out.g != out.r || out.b != out.r || out.a != 255) ++bad;
            }
            // The float path of an 8-bit format is the 8-bit path of to_rgba8(c).
            const RgbaF cf{rng.uniformf(-0.2f, 1.2f), rng.uniformf(-0.2f, 1.2f),
                           rng.uniformf(-0.2f, 1.2f), rng.uniformf(-0.2f, 1.2f)};
            if (pack_pixel(f, cf, a) != Status::ok) ++bad;
            if (f == PixelFormat::rgba_f32) {
                RgbaF back;
                unpack_pixel(f, a, &back);
                if (back.r != cf.r || back.g != cf.g || back.b != cf.b || back.a != cf.a) ++bad;
            } else {
                pack_pixel(f, to_rgba8(cf), b);
                if (std::memcmp(a, b, static_cast<std::size_t>(bytes_per_pixel(f))) != 0) ++bad;
            }
        }
    }
    CHECK(bad == 0);
}

TEST_CASE("luma8 is within 1 of round(Rec.601 luma)") {
    Rng rng(0x1A3Au);
    const std::int64_t n = pixlit::test::scaled_count(2000000, 20000);
    int worst = 0;
    for (std::int64_t i = 0; i < n; ++i) {
        const Rgba8 c = random_rgba8(rng);
        const int ref = round_ref(0.299 * c.r + 0.587 * c.g + 0.114 * c.b);
        worst = std::max(worst, absdiff(luma8(c), ref));
    }
    CHECK(worst <= 1);
    CHECK(luma8(Rgba8{255, 255, 255, 0}) == 255);
    CHECK(luma8(Rgba8{0, 0, 0, 255}) == 0);
    for (int v = 0; v < 256; ++v) {
        const std::uint8_t b = static_cast<std::uint8_t>(v);
        CHECK(luma8(Rgba8{b, b, b, 0}) == v);  // grey stays grey
    }
}

TEST_CASE("bad format values and null pointers are rejected without writing") {
    std::uint8_t buf[16];
    std::memset(buf, 0x77, sizeof buf);
    const PixelFormat bad = static_cast<PixelFormat>(77);
    Rgba8 out{1, 2, 3, 4};
    RgbaF outf;
    CHECK(pack_pixel(bad, Rgba8{}, buf) == Status::unsupported_format);
    CHECK(pack_pixel(bad, RgbaF{}, buf) == Status::unsupported_format);
    CHECK(unpack_pixel(bad, buf, &out) == Status::unsupported_format);
    CHECK(unpack_pixel(bad, buf, &outf) == Status::unsupported_format);
    for (std::uint8_t b : buf) CHECK(b == 0x77);
    CHECK(out == Rgba8{1, 2, 3, 4});
    CHECK(pack_pixel(PixelFormat::rgba8888, Rgba8{}, nullptr) == Status::null_pointer);
    CHECK(unpack_pixel(PixelFormat::rgba8888, nullptr, &out) == Status::null_pointer);
    CHECK(unpack_pixel(PixelFormat::rgba8888, buf, static_cast<Rgba8*>(nullptr)) == Status::null_pointer);
}

TEST_CASE("RGB565 ordered dither: exact ends, monotonic, unbiased over a 4x4 block") {
    std::int64_t bad = 0;
    double worst_rb = 0.0, worst_g = 0.0;
    for (int v = 0; v < 256; ++v) {
        const std::uint8_t b = static_cast<std::uint8_t>(v);
        double sum_r = 0.0, sum_g = 0.0;
        for (int y = 0; y < 4; ++y) {
            for (int x = 0; x < 4; ++x) {
                const std::uint16_t p = pack_rgb565_dither(Rgba8{b, b, b, 255}, x, y);
                const int r5 = p >> 11, g6 = (p >> 5) & 63, b5 = p & 31;
                if (!(r5 == b5)) ++bad;
                // Always one of the two nearest levels.
                if (!(std::fabs(r5 - v * 31 / 255.0) < 1.0)) ++bad;
                if (!(std::fabs(g6 - v * 63 / 255.0) < 1.0)) ++bad;
                if (v > 0) {
                    const std::uint16_t q = pack_rgb565_dither(Rgba8{static_cast<std::uint8_t>(v - 1), 0, 0, 0}, x, y);
                    if (!((q >> 11) <= r5)) ++bad;
                }
                sum_r += r5;
                sum_g += g6;
            }
        }
        worst_rb = std::max(worst_rb, std::fabs(sum_r / 16.0 - v * 31 / 255.0));
        worst_g = std::max(worst_g, std::fabs(sum_g / 16.0 - v * 63 / 255.0));
    }
    MESSAGE("dither mean error in steps: r/b " << worst_rb << ", g " << worst_g);
    CHECK(worst_rb <= 0.032);
    CHECK(worst_g <= 0.032);
    for (int y = -4; y < 4; ++y) {
        for (int x = -4; x < 4; ++x) {
            CHECK(pack_rgb565_dither(Rgba8{0, 0, 0, 0}, x, y) == 0);
            CHECK(pack_rgb565_dither(Rgba8{255, 255, 255, 255}, x, y) == 0xFFFF);
            CHECK(bayer4(x, y) == bayer4(x + 4, y - 8));  // periodic, also for negative x, y
        }
    }
    // Every Bayer index appears once per 4x4 block.
    unsigned seen = 0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) seen |= 1u << bayer4(x, y);
    CHECK(seen == 0xFFFFu);
    CHECK(bad == 0);
}

TEST_CASE("dithered rows written as strips and tiles equal the whole frame") {
    const std::int32_t w = 37, h = 23;
    Rng rng(0xD17Eu);
    std::vector<Rgba8> src(static_cast<std::size_t>(w * h));
    for (Rgba8& c : src) c = random_rgba8(rng);
    GuardedBuffer whole(w, h, 2, w * 2 + 4), parts(w, h, 2, w * 2 + 4);
    const ColorView vw = whole.color_view(PixelFormat::rgb565);
    const ColorView vp = parts.color_view(PixelFormat::rgb565);
    for (std::int32_t y = 0; y < h; ++y)
        REQUIRE(write_row(vw, 0, y, &src[static_cast<std::size_t>(y * w)], w, Dither::ordered) == Status::ok);
    // Tiles of 8x5 (edge tiles smaller), each written through its own sub-view.
    for (std::int32_t ty = 0; ty < h; ty += 5) {
        for (std::int32_t tx = 0; tx < w; tx += 8) {
            const Rect r{tx, ty, std::min<std::int32_t>(8, w - tx), std::min<std::int32_t>(5, h - ty)};
            ColorView t;
            REQUIRE(sub_view(vp, r, &t) == Status::ok);
            for (std::int32_t y = 0; y < r.height; ++y)
                for (std::int32_t x = 0; x < r.width; ++x)
                    REQUIRE(write_pixel(t, x, y, src[static_cast<std::size_t>((ty + y) * w + tx + x)], Dither::ordered) == Status::ok);
        }
    }
    for (std::int32_t y = 0; y < h; ++y)
        CHECK(std::memcmp(vw.row(y), vp.row(y), static_cast<std::size_t>(w * 2)) == 0);
    // An origin at the end of the int32 range dithers like its position mod 4 (no overflow).
    ColorView far = vp;
    far.origin_x = std::numeric_limits<std::int32_t>::max() - 1;  // 2 mod 4
    far.origin_y = std::numeric_limits<std::int32_t>::max();
    REQUIRE(write_row(far, 0, 0, src.data(), w, Dither::ordered) == Status::ok);
    for (std::int32_t x = 0; x < w; ++x) {
        std::uint16_t got;
        std::memcpy(&got, pixel_address(far, x, 0), 2);
        CHECK(got == pack_rgb565_dither(src[static_cast<std::size_t>(x)], (2 + x) & 3, 3));
    }
    CHECK(whole.check_guards().ok());
    CHECK(parts.check_guards().ok());
}

TEST_CASE("clear writes exactly the view's pixels, every format, padded strides") {
    const RgbaF c{0.25f, 0.5f, 0.75f, 1.0f};
    for (PixelFormat f : kAllFormats) {
        const int bpp = bytes_per_pixel(f);
        // 17 and 300: the first row is written by doubling copies, the last one partial.
        for (std::int32_t w : {1, 3, 4, 5, 17, 300}) {
            for (std::int32_t pad : {0, 4, 16}) {
                const std::int32_t h = 3;
                GuardedBuffer buf(w, h, bpp, w * bpp + pad);
                const ColorView v = buf.color_view(f);
                REQUIRE(clear(v, c) == Status::ok);
                std::uint8_t px[16];
                pack_pixel(f, c, px);
                for (std::int32_t y = 0; y < h; ++y)
                    for (std::int32_t x = 0; x < w; ++x)
                        REQUIRE(std::memcmp(pixel_address(v, x, y), px, static_cast<std::size_t>(bpp)) == 0);
                const auto g = buf.check_guards();
                CHECK_MESSAGE(g.ok(), format_name(f) << " w " << w << " pad " << pad << ": "
                                                     << g.first_bad_region << " at " << g.first_bad_offset);
                // The Rgba8 overload agrees with the float one through to_rgba8 (8-bit formats).
                if (f != PixelFormat::rgba_f32) {
                    REQUIRE(clear(v, Rgba8{0, 0, 0, 0}) == Status::ok);
                    REQUIRE(clear(v, to_rgba8(c)) == Status::ok);
                    for (std::int32_t y = 0; y < h; ++y)
                        CHECK(std::memcmp(v.row(y), pixel_address(v, 0, 0), static_cast<std::size_t>(bpp)) == 0);
                    Rgba8 back;
                    REQUIRE(read_pixel(v, w - 1, h - 1, &back) == Status::ok);
                    Rgba8 expect;
                    unpack_pixel(f, px, &expect);
                    CHECK(back == expect);
                }
                CHECK(buf.check_guards().ok());
            }
        }
    }
}

TEST_CASE("clear rejects non-finite colours and invalid views before writing") {
    GuardedBuffer buf(4, 4, 4);
    const ColorView v = buf.color_view(PixelFormat::rgba8888);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    CHECK(clear(v, RgbaF{nan, 0, 0, 0}) == Status::non_finite);
    CHECK(clear(v, RgbaF{0, 0, 0, inf}) == Status::non_finite);
    CHECK(clear(v, RgbaF{0, -inf, 0, 0}) == Status::non_finite);
    ColorView bad = v;
    bad.data = nullptr;
    CHECK(clear(bad, RgbaF{}) == Status::null_pointer);
    bad = v;
    bad.width = 0;
    CHECK(clear(bad, Rgba8{}) == Status::invalid_size);
    bad = v;
    bad.format = static_cast<PixelFormat>(200);
    CHECK(clear(bad, Rgba8{}) == Status::unsupported_format);
    CHECK(buf.count_pixel_bytes_equal(0xCD) == 4u * 4u * 4u);
    CHECK(buf.check_guards().ok());
    // Out-of-range but finite values clamp in 8-bit formats.
    REQUIRE(clear(v, RgbaF{-3.0f, 7.0f, 0.5f, 1e30f}) == Status::ok);
    Rgba8 p;
    REQUIRE(read_pixel(v, 3, 3, &p) == Status::ok);
    CHECK(p == Rgba8{0, 255, 128, 255});
}

TEST_CASE("depth conversions: d16 exact for every value, d32 against double") {
    std::int64_t bad = 0;
    for (std::uint32_t d = 0; d < 65536; ++d) {
        const float z = depth_from_d16(static_cast<std::uint16_t>(d));
        if (!(depth_to_d16(z) == d)) ++bad;
    }
    Rng rng(0xDE97u);
    const std::int64_t n = pixlit::test::scaled_count(1000000, 20000);
    std::int64_t bad16 = 0, bad32 = 0;
    for (std::int64_t i = 0; i < n; ++i) {
        const float z = rng.uniformf(-0.1f, 1.1f);
        const double c = z < 0.0f ? 0.0 : z > 1.0f ? 1.0 : static_cast<double>(z);
        if (depth_to_d16(z) != static_cast<std::uint32_t>(std::floor(c * 65535.0 + 0.5))) ++bad16;
        const double r32 = std::floor(c * 4294967295.0 + 0.5);
        if (std::fabs(static_cast<double>(depth_to_d32(z)) - r32) > 1.0) ++bad32;
    }
    CHECK(bad16 == 0);
    CHECK(bad32 == 0);
    CHECK(depth_to_d16(std::numeric_limits<float>::quiet_NaN()) == 0);
    CHECK(depth_to_d32(1.0f) == 0xFFFFFFFFu);
    CHECK(depth_to_d32(0.5f) == 0x80000000u);  // 2147483647.5 rounds up
    CHECK(depth_to_d16(0.5f) == 32768);
    CHECK(bad == 0);
}

TEST_CASE("depth clear and single-depth helpers, every format, guards intact") {
    for (DepthFormat f : kAllDepthFormats) {
        const int bpd = bytes_per_depth(f);
        GuardedBuffer buf(9, 5, bpd, 9 * bpd + 2 * bpd);
        const DepthView v = buf.depth_view(f);
        REQUIRE(clear(v, 0.75f) == Status::ok);
        for (std::int32_t y = 0; y < 5; ++y) {
            for (std::int32_t x = 0; x < 9; ++x) {
                float z = -1.0f;
                REQUIRE(read_depth(v, x, y, &z) == Status::ok);
                CHECK(std::fabs(z - 0.75f) <= (f == DepthFormat::d16 ? 0.5f / 65535.0f : 1e-7f));
            }
        }
        CHECK(buf.check_guards().ok());
        CHECK(clear(v, std::numeric_limits<float>::quiet_NaN()) == Status::non_finite);
        CHECK(clear(v, std::numeric_limits<float>::infinity()) == Status::non_finite);
        CHECK(clear(v, 1.5f) == Status::invalid_value);
        CHECK(clear(v, -0.01f) == Status::invalid_value);
        CHECK(write_depth(v, 9, 0, 0.5f) == Status::index_out_of_range);
        CHECK(write_depth(v, 0, -1, 0.5f) == Status::index_out_of_range);
        CHECK(write_depth(v, 0, 0, 2.0f) == Status::invalid_value);
        CHECK(read_depth(v, 0, 0, nullptr) == Status::null_pointer);
        REQUIRE(write_depth(v, 8, 4, 1.0f) == Status::ok);
        float z = 0.0f;
        REQUIRE(read_depth(v, 8, 4, &z) == Status::ok);
        CHECK(z == 1.0f);
        REQUIRE(read_depth(v, 7, 4, &z) == Status::ok);
        CHECK(z != 1.0f);
        CHECK(buf.check_guards().ok());
    }
    GuardedBuffer b16(4, 4, 2);
    const DepthView v16 = b16.depth_view(DepthFormat::d16);
    REQUIRE(clear(v16, 1.0f) == Status::ok);
    std::uint16_t raw;
    std::memcpy(&raw, v16.data, 2);
    CHECK(raw == 65535);
}

TEST_CASE("write_pixel/read_pixel/write_row bounds and errors") {
    GuardedBuffer buf(5, 4, 4, 24);
    const ColorView v = buf.color_view(PixelFormat::bgra8888);
    Rgba8 p;
    CHECK(write_pixel(v, 5, 0, Rgba8{}) == Status::index_out_of_range);
    CHECK(write_pixel(v, 0, 4, Rgba8{}) == Status::index_out_of_range);
    CHECK(write_pixel(v, -1, 0, Rgba8{}) == Status::index_out_of_range);
    CHECK(read_pixel(v, 0, -1, &p) == Status::index_out_of_range);
    CHECK(read_pixel(v, 0, 0, static_cast<Rgba8*>(nullptr)) == Status::null_pointer);
    const Rgba8 row[5] = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}, {17, 18, 19, 20}};
    CHECK(write_row(v, 1, 0, row, 5) == Status::index_out_of_range);
    CHECK(write_row(v, 0, 0, row, -1) == Status::invalid_size);
    CHECK(write_row(v, 0, 0, nullptr, 1) == Status::null_pointer);
    CHECK(buf.count_pixel_bytes_equal(0xCD) == 5u * 4u * 4u);
    REQUIRE(write_row(v, 0, 3, row, 5) == Status::ok);
    REQUIRE(write_row(v, 5, 2, row, 0) == Status::ok);  // empty span at the end is fine
    Rgba8 back[5];
    REQUIRE(read_row(v, 0, 3, back, 5) == Status::ok);
    for (int i = 0; i < 5; ++i) CHECK(back[i] == row[i]);
    REQUIRE(write_pixel(v, 4, 0, RgbaF{1.0f, 0.0f, 0.5f, 1.0f}) == Status::ok);
    RgbaF pf;
    REQUIRE(read_pixel(v, 4, 0, &pf) == Status::ok);
    CHECK(pf.r == 1.0f);
    CHECK(pf.b == 128.0f / 255.0f);
    CHECK(v.row(0)[16] == 128);  // bgra: byte 0 of the pixel is blue
    CHECK(buf.check_guards().ok());
}
