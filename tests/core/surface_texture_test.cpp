// Texture views, texel formats and the unsigned normal encoding.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "pixlit/core/texture.h"
#include "test_scale.h"

using namespace pixlit;

TEST_CASE("texture views validate sizes, strides, alignment and formats") {
    alignas(4) std::uint8_t buf[64] = {};
    CHECK(validate(make_texture_view(static_cast<const void*>(buf), 4, 4, 0, TextureFormat::rgba8)) ==
          Status::ok);
    CHECK(make_texture_view(static_cast<const void*>(buf), 5, 1, 0, TextureFormat::rgb8).stride_bytes == 15);
    CHECK(validate(make_texture_view(static_cast<const void*>(nullptr), 4, 4, 0,
                                     TextureFormat::rgba8)) == Status::null_pointer);
    CHECK(validate(make_texture_view(static_cast<const void*>(buf), 0, 4, 0, TextureFormat::l8)) ==
          Status::invalid_size);
    CHECK(validate(make_texture_view(static_cast<const void*>(buf), kMaxTextureDimension + 1, 1,
                                     0, TextureFormat::l8)) == Status::invalid_size);
    CHECK(validate(make_texture_view(static_cast<const void*>(buf), 4, 4, 3, TextureFormat::l8)) ==
          Status::invalid_stride);
    CHECK(validate(make_texture_view(static_cast<const void*>(buf), 3, 1, 7, TextureFormat::rgb565)) ==
          Status::invalid_stride);
    CHECK(validate(make_texture_view(static_cast<const void*>(buf + 1), 2, 2, 4,
                                     TextureFormat::rgb565)) == Status::misaligned);
    TextureView bad = make_texture_view(static_cast<const void*>(buf), 2, 2, 0, TextureFormat::l8);
    bad.format = static_cast<TextureFormat>(99);
    CHECK(validate(bad) == Status::unsupported_format);
    // Mutable views validate the same way.
    CHECK(validate(make_texture_view(static_cast<void*>(buf), 4, 4, 0, TextureFormat::rg8)) ==
          Status::ok);
    CHECK(texture_bytes(3, 5, TextureFormat::rgb8) == 45u);
    CHECK(texture_bytes(0, 5, TextureFormat::rgb8) == 0u);
}

TEST_CASE("rgb565 expansion is within one step of exact rounding, exhaustively") {
    int worst = 0;
    for (std::uint32_t p = 0; p < 65536u; ++p) {
        const Texel8 c = expand_rgb565(static_cast<std::uint16_t>(p));
        const double r = std::floor(((p >> 11) & 31u) * 255.0 / 31.0 + 0.5);
        const double g = std::floor(((p >> 5) & 63u) * 255.0 / 63.0 + 0.5);
        const double b = std::floor((p & 31u) * 255.0 / 31.0 + 0.5);
        worst = std::max(worst, static_cast<int>(std::fabs(c.r - r)));
        worst = std::max(worst, static_cast<int>(std::fabs(c.g - g)));
        worst = std::max(worst, static_cast<int>(std::fabs(c.b - b)));
        if (c.a != 255) CHECK(c.a == 255);
    }
    CHECK(worst <= 1);
    CHECK(expand_rgb565(0xFFFF).r == 255);
    CHECK(expand_rgb565(0xFFFF).g == 255);
    CHECK(expand_rgb565(0).b == 0);
}

TEST_CASE("store and fetch round-trip every format, rgb565 to the nearest step") {
    alignas(4) std::uint8_t buf[4 * 3 * 2 + 8];
    for (TextureFormat f : {TextureFormat::rgb8, TextureFormat::rgba8, TextureFormat::rg8,
                            TextureFormat::l8, TextureFormat::rgb565}) {
        std::memset(buf, 0xA5, sizeof buf);
        const MutableTextureView t = make_texture_view(static_cast<void*>(buf), 3, 2, 0, f);
        REQUIRE(validate(t) == Status::ok);
        const Texel8 c{200, 17, 99, 33};
        store_texel(t, 2, 1, c);
        const Texel8 r = fetch_texel_raw(t.view(), 2, 1);
        const std::size_t used = texture_bytes(3, 2, f);
        CHECK(buf[used] == 0xA5);  // nothing past the texture
        switch (f) {
            case TextureFormat::rgba8: CHECK(r.a == 33); [[fallthrough]];
            case TextureFormat::rgb8: CHECK(r.b == 99); [[fallthrough]];
            case TextureFormat::rg8: CHECK(r.r == 200); CHECK(r.g == 17); break;
            case TextureFormat::l8: CHECK(r.r == 200); CHECK(r.g == 200); CHECK(r.b == 200); break;
            case TextureFormat::rgb565:
                CHECK(std::abs(r.r - 200) <= 4);
                CHECK(std::abs(r.g - 17) <= 2);
                CHECK(std::abs(r.b - 99) <= 4);
                break;
        }
    }
    // rgb565 store is the nearest 5/6-bit value for every byte.
    alignas(2) std::uint8_t px[2];
    const MutableTextureView t = make_texture_view(static_cast<void*>(px), 1, 1, 0,
                                                   TextureFormat::rgb565);
    for (int v = 0; v < 256; ++v) {
        store_texel(t, 0, 0, Texel8{static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v),
                                    static_cast<std::uint8_t>(v), 255});
        std::uint16_t p;
        std::memcpy(&p, px, 2);
        CHECK(static_cast<double>(p >> 11) == std::floor(v * 31.0 / 255.0 + 0.5));
        CHECK(static_cast<double>((p >> 5) & 63) == std::floor(v * 63.0 / 255.0 + 0.5));
    }
}

TEST_CASE("unorm8 normal encoding: -1, 1 exact, 0 -> 128, error <= 1/255") {
    CHECK(encode_unorm8(-1.0f) == 0);
    CHECK(encode_unorm8(1.0f) == 255);
    CHECK(encode_unorm8(0.0f) == 128);
    CHECK(decode_unorm8(0) == -1.0f);
    CHECK(decode_unorm8(255) == 1.0f);
    CHECK(std::fabs(decode_unorm8(128) - 1.0f / 255.0f) < 1e-7f);
    CHECK(std::fabs(decode_unorm8(127) + 1.0f / 255.0f) < 1e-7f);
    CHECK(encode_unorm8(-5.0f) == 0);
    CHECK(encode_unorm8(5.0f) == 255);
    CHECK(encode_unorm8(std::nanf("")) == 128);
    // Every byte round-trips, and every value in [-1, 1] decodes back within 1/255 (+ float
    // rounding).
    for (int b = 0; b < 256; ++b) {
        CHECK(encode_unorm8(decode_unorm8(static_cast<std::uint8_t>(b))) == b);
        CHECK(expand_unorm8(static_cast<std::uint8_t>(b)) == 2 * b - 255);
    }
    double worst = 0.0;
    const int steps = static_cast<int>(test::scaled_count(200000, 20000));
    for (int i = 0; i <= steps; ++i) {
        const float n = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(steps);
        const double back = decode_unorm8(encode_unorm8(n));
        worst = std::max(worst, std::fabs(back - static_cast<double>(n)));
    }
    CHECK(worst <= 1.0 / 255.0 + 1e-6);
    CHECK(worst > 0.99 / 255.0);  // the bound is tight
}

TEST_CASE("rg8 z reconstruction is the exactly rounded byte, exhaustively") {
    for (int x = 0; x < 256; ++x) {
        for (int y = 0; y < 256; ++y) {
            const double dx = (2.0 * x - 255.0) / 255.0, dy = (2.0 * y - 255.0) / 255.0;
            const double zz = 1.0 - dx * dx - dy * dy;
            const double z = zz > 0.0 ? std::sqrt(zz) : 0.0;
            const double want = std::floor((z + 1.0) * 127.5 + 0.5);
            const std::uint8_t got = reconstruct_z_unorm8(static_cast<std::uint8_t>(x),
                                                          static_cast<std::uint8_t>(y));
            if (static_cast<double>(got) != want) {
                CAPTURE(x);
                CAPTURE(y);
                CHECK(static_cast<double>(got) == want);
            }
        }
    }
    const std::uint8_t flat[2] = {128, 128};
    const TextureView t = make_texture_view(static_cast<const void*>(flat), 1, 1, 0,
                                            TextureFormat::rg8);
    CHECK(fetch_texel(t, 0, 0).b == 255);
    CHECK(fetch_texel_raw(t, 0, 0).b == 0);
}
