// Host image I/O: round trips, every truncation of a small PNG, random byte flips, empty and
// missing files, argument errors, and colour types made by an independent minimal encoder.
// Built only with PIXLIT_HOST_IO (the file is also guarded, so a stray inclusion is harmless).
#include "pixlit/config.h"

#if PIXLIT_HAVE_HOST_IO

#include <doctest/doctest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "pixlit/platform/image_io.h"
#include "rng.h"

namespace {

using pixlit::ImageRgba8;
using pixlit::Status;
using pixlit::test::Rng;

std::vector<std::uint8_t> random_image(Rng& rng, int w, int h, int stride) {
    std::vector<std::uint8_t> px(static_cast<std::size_t>(stride) * static_cast<std::size_t>(h), 0xEE);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < 4 * w; ++x) px[static_cast<std::size_t>(y * stride + x)] = rng.byte();
    return px;
}

bool same_pixels(const ImageRgba8& img, const std::vector<std::uint8_t>& src, int w, int h, int stride) {
    if (img.width != w || img.height != h) return false;
    if (img.pixels.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u) return false;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < 4 * w; ++x)
            if (img.pixels[static_cast<std::size_t>(y * 4 * w + x)] != src[static_cast<std::size_t>(y * stride + x)])
                return false;
    return true;
}

std::string temp_path(const char* name) {
    // ctest runs in the build tree; the file is removed by the test that makes it.
    return std::string("pixlit_image_io_test_") + name;
}

// ---- an independent, minimal PNG writer: stored (uncompressed) deflate blocks ----
std::uint32_t crc32(const std::uint8_t* p, std::size_t n, std::uint32_t crc = 0) {
    crc = ~crc;
    for (std::size_t i = 0; i < n; ++i) {
        crc ^= p[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}
void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
}
void chunk(std::vector<std::uint8_t>& png, const char* type, const std::vector<std::uint8_t>& data) {
    put32(png, static_cast<std::uint32_t>(data.size()));
    std::vector<std::uint8_t> body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    png.insert(png.end(), body.begin(), body.end());
    put32(png, crc32(body.data(), body.size()));
}
// raw: filter byte 0 + row bytes, per row.
std::vector<std::uint8_t> tiny_png(int w, int h, int bit_depth, int colour_type,
                                   const std::vector<std::uint8_t>& raw,
                                   const std::vector<std::uint8_t>& palette = {}) {
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    std::vector<std::uint8_t> ihdr;
    put32(ihdr, static_cast<std::uint32_t>(w));
    put32(ihdr, static_cast<std::uint32_t>(h));
    ihdr.push_back(static_cast<std::uint8_t>(bit_depth));
    ihdr.push_back(static_cast<std::uint8_t>(colour_type));
    ihdr.push_back(0);
    ihdr.push_back(0);
    ihdr.push_back(0);
    chunk(png, "IHDR", ihdr);
    if (!palette.empty()) chunk(png, "PLTE", palette);
    std::vector<std::uint8_t> z = {0x78, 0x01, 0x01};  // zlib header, one final stored block
    const auto len = static_cast<std::uint16_t>(raw.size());
    z.push_back(static_cast<std::uint8_t>(len & 0xFF));
    z.push_back(static_cast<std::uint8_t>(len >> 8));
    z.push_back(static_cast<std::uint8_t>(~len & 0xFF));
    z.push_back(static_cast<std::uint8_t>((~len >> 8) & 0xFF));
    z.insert(z.end(), raw.begin(), raw.end());
    std::uint32_t s1 = 1, s2 = 0;
    for (std::uint8_t b : raw) {
        s1 = (s1 + b) % 65521u;
        s2 = (s2 + s1) % 65521u;
    }
    put32(z, (s2 << 16) | s1);
    chunk(png, "IDAT", z);
    chunk(png, "IEND", {});
    return png;
}

}  // namespace

TEST_CASE("image_io: encode and decode round trip in memory, with row padding") {
    Rng rng(0x1D0u);
    const int sizes[][2] = {{1, 1}, {2, 3}, {17, 5}, {64, 1}, {1, 40}, {33, 33}};
    for (const auto& s : sizes) {
        const int w = s[0], h = s[1];
        for (const int pad : {0, 4, 13}) {
            const int stride = 4 * w + pad;
            const std::vector<std::uint8_t> px = random_image(rng, w, h, stride);
            std::vector<std::uint8_t> png;
            REQUIRE(pixlit::encode_png(px.data(), w, h, stride, png) == Status::ok);
            ImageRgba8 img;
            REQUIRE(pixlit::decode_image_memory(png.data(), png.size(), img) == Status::ok);
            CHECK_MESSAGE(same_pixels(img, px, w, h, stride), w, "x", h, " pad ", pad);
        }
    }
}

TEST_CASE("image_io: file round trip, read_png_into, missing and empty files") {
    Rng rng(0xF11Eu);
    const int w = 9, h = 7;
    const std::vector<std::uint8_t> px = random_image(rng, w, h, 4 * w);
    const std::string path = temp_path("roundtrip.png");
    REQUIRE(pixlit::write_png(path.c_str(), px.data(), w, h, 4 * w) == Status::ok);

    ImageRgba8 img;
    REQUIRE(pixlit::read_png(path.c_str(), img) == Status::ok);
    CHECK(same_pixels(img, px, w, h, 4 * w));

    // Into the caller's buffer with padded rows: padding and the tail stay untouched.
    const int stride = 4 * w + 8;
    std::vector<std::uint8_t> dst(static_cast<std::size_t>(stride * h) + 16, 0x5A);
    int rw = 0, rh = 0;
    CHECK(pixlit::read_png_into(path.c_str(), dst.data(), dst.size(), stride, &rw, &rh) == Status::ok);
    CHECK(rw == w);
    CHECK(rh == h);
    int bad = 0;
    for (std::size_t i = 0; i < dst.size(); ++i) {
        const int y = static_cast<int>(i) / stride, x = static_cast<int>(i) % stride;
        const bool inside = y < h && x < 4 * w;
        const std::uint8_t want = inside ? px[static_cast<std::size_t>(y * 4 * w + x)] : std::uint8_t{0x5A};
        if (dst[i] != want) ++bad;
    }
    CHECK(bad == 0);

    // Too small: status, size reported, buffer untouched.
    std::vector<std::uint8_t> small(static_cast<std::size_t>(4 * w * h) - 1, 0x5A);
    rw = rh = 0;
    CHECK(pixlit::read_png_into(path.c_str(), small.data(), small.size(), 4 * w, &rw, &rh) == Status::buffer_too_small);
    CHECK(rw == w);
    CHECK(rh == h);
    CHECK(pixlit::read_png_into(path.c_str(), dst.data(), dst.size(), 4 * w - 4, &rw, &rh) == Status::buffer_too_small);
    int touched = 0;
    for (std::uint8_t b : small) touched += b != 0x5A;
    CHECK(touched == 0);
    CHECK(pixlit::read_png_into(path.c_str(), dst.data(), dst.size(), 0, &rw, &rh) == Status::invalid_stride);
    CHECK(pixlit::read_png_into(path.c_str(), nullptr, dst.size(), stride, &rw, &rh) == Status::null_pointer);
    CHECK(pixlit::read_png_into(path.c_str(), dst.data(), dst.size(), stride, nullptr, &rh) == Status::null_pointer);
    std::remove(path.c_str());

    CHECK(pixlit::read_png(temp_path("does_not_exist.png").c_str(), img) == Status::io_error);
    CHECK(pixlit::read_png(".", img) == Status::io_error);  // a directory
    CHECK(pixlit::read_png(nullptr, img) == Status::null_pointer);

    const std::string empty = temp_path("empty.png");
    std::FILE* f = std::fopen(empty.c_str(), "wb");
    REQUIRE(f != nullptr);
    std::fclose(f);
    CHECK(pixlit::read_png(empty.c_str(), img) == Status::decode_error);
    std::remove(empty.c_str());

    CHECK(pixlit::write_png("/nonexistent-dir/x.png", px.data(), w, h, 4 * w) == Status::io_error);
}

TEST_CASE("image_io: argument errors") {
    std::vector<std::uint8_t> px(64, 0), png;
    CHECK(pixlit::encode_png(nullptr, 1, 1, 4, png) == Status::null_pointer);
    CHECK(pixlit::encode_png(px.data(), 0, 1, 4, png) == Status::invalid_size);
    CHECK(pixlit::encode_png(px.data(), 1, -1, 4, png) == Status::invalid_size);
    CHECK(pixlit::encode_png(px.data(), pixlit::kMaxImageDimension + 1, 1, 4 * (pixlit::kMaxImageDimension + 1), png) ==
          Status::invalid_size);
    CHECK(pixlit::encode_png(px.data(), 4, 1, 15, png) == Status::invalid_stride);
    CHECK(png.empty());
    CHECK(pixlit::write_png(nullptr, px.data(), 1, 1, 4) == Status::null_pointer);
    ImageRgba8 img;
    CHECK(pixlit::decode_image_memory(nullptr, 10, img) == Status::null_pointer);
    CHECK(pixlit::decode_image_memory(px.data(), 0, img) == Status::decode_error);
    CHECK(pixlit::decode_image_memory(px.data(), px.size(), img) == Status::decode_error);  // zeros
    const std::uint8_t bmp[] = {'B', 'M', 0x3A, 0, 0, 0, 0, 0, 0, 0, 0x36, 0, 0, 0, 0x28, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 24, 0};
    CHECK(pixlit::decode_image_memory(bmp, sizeof bmp, img) == Status::decode_error);  // PNG only
    CHECK(img.width == 0);
    CHECK(img.pixels.empty());
}

TEST_CASE("image_io: every truncation of a small PNG fails cleanly") {
    Rng rng(0x7A11u);
    const int w = 6, h = 5;
    const std::vector<std::uint8_t> px = random_image(rng, w, h, 4 * w);
    std::vector<std::uint8_t> png;
    REQUIRE(pixlit::encode_png(px.data(), w, h, 4 * w, png) == Status::ok);
    // Up to the end of the last IDAT chunk the pixels cannot be complete; the 12-byte IEND
    // chunk carries no data, so a decoder may accept a file cut inside it.
    const std::size_t iend = png.size() - 12;
    int unexpected = 0, accepted_without_iend = 0;
    for (std::size_t len = 0; len < png.size(); ++len) {
        // A copy of exactly len bytes, so that ASan sees any read past the end.
        std::vector<std::uint8_t> cut(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(len));
        ImageRgba8 img;
        const Status s = pixlit::decode_image_memory(len ? cut.data() : png.data(), len, img);
        if (len < iend) {
            if (s != Status::decode_error) ++unexpected;
        } else if (s == Status::ok) {
            ++accepted_without_iend;
            if (!same_pixels(img, px, w, h, 4 * w)) ++unexpected;
        } else if (s != Status::decode_error) {
            ++unexpected;
        }
    }
    CHECK(unexpected == 0);
    MESSAGE(png.size(), "-byte PNG: cuts inside IEND accepted: ", accepted_without_iend, " of 12");
}

TEST_CASE("image_io: random byte flips never crash and give ok or decode_error") {
    Rng rng(0xB17Fu);
    const int w = 8, h = 8;
    const std::vector<std::uint8_t> px = random_image(rng, w, h, 4 * w);
    std::vector<std::uint8_t> png;
    REQUIRE(pixlit::encode_png(px.data(), w, h, 4 * w, png) == Status::ok);
    int other = 0, ok = 0, errors = 0, bad_shape = 0;
    for (int it = 0; it < 3000; ++it) {
        std::vector<std::uint8_t> m = png;
        const int flips = static_cast<int>(rng.uniform_int(1, 4));
        for (int f = 0; f < flips; ++f) {
            const auto at = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(m.size()) - 1));
            m[at] = static_cast<std::uint8_t>(m[at] ^ (1u << rng.uniform_int(0, 7)));
        }
        ImageRgba8 img;
        const Status s = pixlit::decode_image_memory(m.data(), m.size(), img);
        if (s == Status::ok) {
            ++ok;
            if (img.width <= 0 || img.height <= 0 || img.width > pixlit::kMaxImageDimension ||
                img.pixels.size() != static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4u)
                ++bad_shape;
        } else if (s == Status::decode_error) {
            ++errors;
        } else {
            ++other;
        }
    }
    CHECK(other == 0);
    CHECK(bad_shape == 0);
    CHECK(errors > 0);  // the flips do reach the parser
    MESSAGE("byte flips: ", ok, " decoded, ", errors, " decode_error");
}

TEST_CASE("image_io: grey, grey+alpha, RGB, palette and 16-bit PNGs decode to RGBA8") {
    ImageRgba8 img;
    // 2x1 pixels each; raw rows start with filter type 0.
    auto decode = [&](const std::vector<std::uint8_t>& png) {
        return pixlit::decode_image_memory(png.data(), png.size(), img);
    };
    REQUIRE(decode(tiny_png(2, 1, 8, 0, {0, 10, 250})) == Status::ok);
    CHECK(img.pixels == std::vector<std::uint8_t>{10, 10, 10, 255, 250, 250, 250, 255});
    REQUIRE(decode(tiny_png(2, 1, 8, 4, {0, 10, 20, 30, 40})) == Status::ok);
    CHECK(img.pixels == std::vector<std::uint8_t>{10, 10, 10, 20, 30, 30, 30, 40});
    REQUIRE(decode(tiny_png(2, 1, 8, 2, {0, 1, 2, 3, 4, 5, 6})) == Status::ok);
    CHECK(img.pixels == std::vector<std::uint8_t>{1, 2, 3, 255, 4, 5, 6, 255});
    REQUIRE(decode(tiny_png(2, 1, 8, 3, {0, 1, 0}, {9, 8, 7, 6, 5, 4})) == Status::ok);
    CHECK(img.pixels == std::vector<std::uint8_t>{6, 5, 4, 255, 9, 8, 7, 255});
    REQUIRE(decode(tiny_png(2, 1, 16, 6, {0, 0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE, 0xF0,
                                          1, 2, 3, 4, 5, 6, 7, 8})) == Status::ok);
    CHECK(img.pixels == std::vector<std::uint8_t>{0x12, 0x56, 0x9A, 0xDE, 1, 3, 5, 7});
    // The same minimal file with a wrong colour type or palette index is rejected.
    CHECK(decode(tiny_png(2, 1, 8, 5, {0, 1, 2})) == Status::decode_error);
    CHECK(decode(tiny_png(2, 1, 8, 2, {0, 1, 2})) == Status::decode_error);  // too little data
}

#endif  // PIXLIT_HAVE_HOST_IO

TEST_CASE("image_io: a chunk length beyond the file is refused before decoding") {
    // Found by the image fuzzer: stb grows its IDAT buffer to the declared length first, so a
    // 1.4 GB length in a tiny file used to cost a 1.4 GB allocation.
    const std::vector<std::uint8_t> raw = {0, 10, 20, 30, 255};
    std::vector<std::uint8_t> png = tiny_png(1, 1, 8, 6, raw);
    ImageRgba8 img;
    REQUIRE(decode_image_memory(png.data(), png.size(), img) == Status::ok);
    // The IDAT chunk follows the 8-byte signature and the 25-byte IHDR chunk.
    REQUIRE(std::memcmp(png.data() + 33 + 4, "IDAT", 4) == 0);
    for (const std::uint32_t length : {0x52444849u, 0x7FFFFFFFu, 0xFFFFFFFFu}) {
        std::vector<std::uint8_t> bad = png;
        for (int i = 0; i < 4; ++i) bad[33u + std::size_t(i)] = std::uint8_t(length >> (24 - 8 * i));
        CHECK(decode_image_memory(bad.data(), bad.size(), img) == Status::decode_error);
    }
}
