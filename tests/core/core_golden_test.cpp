// Cross-platform goldens of core packing: the same bytes on x86-64, aarch64 and Cortex-M.
// The pattern goes through every float -> 8-bit conversion, the 565 dither, luma and the
// depth encodings; a checksum mismatch on one target means its arithmetic differs.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "golden.h"
#include "guarded_buffer.h"
#include "pixlit/core/color.h"

using namespace pixlit;
using namespace pixlit::test;

namespace {

// Regenerate with PIXLIT_REGENERATE_GOLDENS=1 and paste the printed lines.
const Golden kCoreGoldens[] = {
    {"core.pattern.rgba8888", 0x51EFC6ECu},
    {"core.pattern.bgra8888", 0xD958704Fu},
    {"core.pattern.rgb565", 0x7440B2C8u},
    {"core.pattern.rgb565_dither", 0x6DAE3E39u},
    {"core.pattern.l8", 0x91D712B9u},
    {"core.pattern.rgba_f32", 0xAC5DDFD5u},
    {"core.depth.d16", 0x7FAB6F8Bu},
    {"core.depth.d32", 0xF4256FB7u},
    {"core.depth.f32", 0x54A1FE0Bu},
};
const GoldenTable kCoreTable(kCoreGoldens);

constexpr std::int32_t kW = 67, kH = 13;

// A float colour with fractions that land near rounding boundaries of 255ths.
RgbaF pattern(std::int32_t x, std::int32_t y) {
    const float fx = static_cast<float>(x) / static_cast<float>(kW - 1);
    const float fy = static_cast<float>(y) / static_cast<float>(kH - 1);
    return RgbaF{fx, fy, (fx + fy) * 0.5f, 1.0f - fx * fy};
}

}  // namespace

TEST_CASE("core pattern goldens: every pixel format, with and without dither") {
    struct Case {
        PixelFormat f;
        Dither d;
        const char* name;
    };
    const Case cases[] = {{PixelFormat::rgba8888, Dither::none, "core.pattern.rgba8888"},
                          {PixelFormat::bgra8888, Dither::none, "core.pattern.bgra8888"},
                          {PixelFormat::rgb565, Dither::none, "core.pattern.rgb565"},
                          {PixelFormat::rgb565, Dither::ordered, "core.pattern.rgb565_dither"},
                          {PixelFormat::l8, Dither::none, "core.pattern.l8"},
                          {PixelFormat::rgba_f32, Dither::none, "core.pattern.rgba_f32"}};
    for (const Case& c : cases) {
        CAPTURE(c.name);
        GuardedBuffer buf = GuardedBuffer::for_color(c.f, kW, kH, 16);
        ColorView v = buf.color_view(c.f);
        v.origin_x = 5;  // dither is keyed to frame coordinates
        v.origin_y = 3;
        std::vector<Rgba8> row(kW);
        for (std::int32_t y = 0; y < kH; ++y) {
            if (c.f == PixelFormat::rgba_f32) {
                for (std::int32_t x = 0; x < kW; ++x) REQUIRE(write_pixel(v, x, y, pattern(x, y)) == Status::ok);
            } else {
                for (std::int32_t x = 0; x < kW; ++x) row[static_cast<std::size_t>(x)] = to_rgba8(pattern(x, y));
                REQUIRE(write_row(v, 0, y, row.data(), kW, c.d) == Status::ok);
            }
        }
        CHECK(check_golden(c.name, v));
        CHECK(buf.check_guards().ok());
    }
}

TEST_CASE("core depth goldens: d16, d32, f32 of a ramp") {
    struct Case {
        DepthFormat f;
        const char* name;
    };
    const Case cases[] = {{DepthFormat::d16, "core.depth.d16"},
                          {DepthFormat::d32, "core.depth.d32"},
                          {DepthFormat::f32, "core.depth.f32"}};
    for (const Case& c : cases) {
        CAPTURE(c.name);
        GuardedBuffer buf = GuardedBuffer::for_depth(c.f, kW, kH, 8);
        const DepthView v = buf.depth_view(c.f);
        for (std::int32_t y = 0; y < kH; ++y)
            for (std::int32_t x = 0; x < kW; ++x)
                REQUIRE(write_depth(v, x, y, static_cast<float>(y * kW + x) / static_cast<float>(kW * kH - 1)) == Status::ok);
        CHECK(check_golden(c.name, v));
        CHECK(buf.check_guards().ok());
    }
}
