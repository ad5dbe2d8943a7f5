// Host texture loading through platform_io: in memory only (no filesystem needed).
#include "pixlit/config.h"

#if PIXLIT_HAVE_HOST_IO && defined(PIXLIT_TEST_TEXTURE_IO)

#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "pixlit/core/texture_io.h"
#include "pixlit/platform/image_io.h"

using namespace pixlit;

TEST_CASE("PNG bytes decode to every texture format; malformed data is a decode_error") {
    const int w = 5, h = 3;
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w * h * 4));
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(i * 37u + 11u);
    std::vector<std::uint8_t> png;
    REQUIRE(encode_png(rgba.data(), w, h, w * 4, png) == Status::ok);
    for (TextureFormat f : {TextureFormat::rgb8, TextureFormat::rgba8, TextureFormat::rg8,
                            TextureFormat::l8, TextureFormat::rgb565}) {
        LoadedTexture t;
        REQUIRE(decode_texture_png(png.data(), png.size(), f, &t) == Status::ok);
        REQUIRE(validate(t.view) == Status::ok);
        CHECK(t.view.width == w);
        CHECK(t.view.height == h);
        const Texel8 c = fetch_texel_raw(t.view, 3, 2);
        const std::uint8_t* p = &rgba[static_cast<std::size_t>((2 * w + 3) * 4)];
        if (f == TextureFormat::rgb565) {
            CHECK(std::abs(c.r - p[0]) <= 4);
            CHECK(std::abs(c.g - p[1]) <= 2);
        } else {
            CHECK(c.r == p[0]);
            if (f != TextureFormat::l8) CHECK(c.g == p[1]);
            if (f == TextureFormat::rgba8) CHECK(c.a == p[3]);
        }
    }
    LoadedTexture untouched;
    std::vector<std::uint8_t> bad = png;
    bad.resize(bad.size() / 2);  // truncated
    CHECK(decode_texture_png(bad.data(), bad.size(), TextureFormat::rgba8, &untouched) ==
          Status::decode_error);
    const std::uint8_t garbage[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    CHECK(decode_texture_png(garbage, sizeof garbage, TextureFormat::rgba8, &untouched) ==
          Status::decode_error);
    CHECK(untouched.view.data == nullptr);
    CHECK(decode_texture_png(png.data(), png.size(), TextureFormat::rgba8, nullptr) ==
          Status::null_pointer);
    CHECK(load_texture_png("/nonexistent/pixlit/texture.png", TextureFormat::rgba8, &untouched) ==
          Status::io_error);
}

#endif
