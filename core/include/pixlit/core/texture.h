// Texture views over memory the caller owns (RAM or flash), and the byte-level texel formats
// and encodings that every sampler shares. pixlit never allocates or frees texture memory.
//
// Addressing: texel (x, y) is at data + y * stride_bytes + x * bytes_per_texel; row 0 is the
// first row in memory and is sampled at v in [0, 1/height). Texel centres are at
// ((x + 0.5) / width, (y + 0.5) / height), as in OpenGL. Any size from 1 x 1 to
// kMaxTextureDimension in each direction, power of two or not.
#ifndef PIXLIT_CORE_TEXTURE_H
#define PIXLIT_CORE_TEXTURE_H

#include <cstddef>
#include <cstdint>

#include "pixlit/core/status.h"

namespace pixlit {

enum class TextureFormat : std::uint8_t {
    rgb8,     // bytes R, G, B
    rgba8,    // bytes R, G, B, A
    rg8,      // bytes X, Y of a unit normal (n * 0.5 + 0.5); Z >= 0 is reconstructed
    l8,       // one byte: a height or luminance
    rgb565,   // one uint16 in host order: R bits 15..11, G 10..5, B 4..0
};

// Largest width or height. The fixed-point sampler's texel coordinate, u * size in 16.16 bits,
// must fit int32 with headroom for the -0.5 texel offset: 2^16 * 2^13 = 2^29 < 2^31.
inline constexpr std::int32_t kMaxTextureDimension = 8192;
static_assert(static_cast<std::int64_t>(kMaxTextureDimension) * 65536 < (std::int64_t(1) << 30),
              "u * width in 16.16 must fit int32 twice over");

constexpr std::int32_t bytes_per_texel(TextureFormat f) noexcept {
    switch (f) {
        case TextureFormat::rgb8: return 3;
        case TextureFormat::rgba8: return 4;
        case TextureFormat::rg8: return 2;
        case TextureFormat::l8: return 1;
        case TextureFormat::rgb565: return 2;
    }
    return 0;
}

const char* format_name(TextureFormat f) noexcept;

struct TextureView {
    const void* data = nullptr;
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t stride_bytes = 0;   // >= width * bytes_per_texel; a multiple of 2 for rgb565
    TextureFormat format = TextureFormat::rgba8;

    const std::uint8_t* texel(std::int32_t x, std::int32_t y) const noexcept {
        return static_cast<const std::uint8_t*>(data) +
               static_cast<std::ptrdiff_t>(y) * stride_bytes +
               static_cast<std::ptrdiff_t>(x) * bytes_per_texel(format);
    }
};

// A writable texture (for mipmap levels, generated normal and height maps).
struct MutableTextureView {
    void* data = nullptr;
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t stride_bytes = 0;
    TextureFormat format = TextureFormat::rgba8;

    TextureView view() const noexcept { return {data, width, height, stride_bytes, format}; }
    std::uint8_t* texel(std::int32_t x, std::int32_t y) const noexcept {
        return static_cast<std::uint8_t*>(data) + static_cast<std::ptrdiff_t>(y) * stride_bytes +
               static_cast<std::ptrdiff_t>(x) * bytes_per_texel(format);
    }
};

// stride_bytes == 0 means tightly packed (width * bytes_per_texel). Not validated.
TextureView make_texture_view(const void* data, std::int32_t width, std::int32_t height,
                              std::int32_t stride_bytes, TextureFormat format) noexcept;
MutableTextureView make_texture_view(void* data, std::int32_t width, std::int32_t height,
                                     std::int32_t stride_bytes, TextureFormat format) noexcept;

// ok, or: null_pointer; invalid_size (width/height <= 0 or > kMaxTextureDimension);
// invalid_stride (stride < row bytes, or odd for rgb565); misaligned (rgb565 data not 2-byte
// aligned); unsupported_format.
Status validate(const TextureView& t) noexcept;
Status validate(const MutableTextureView& t) noexcept;

// Bytes a tightly packed texture needs.
constexpr std::size_t texture_bytes(std::int32_t width, std::int32_t height,
                                    TextureFormat f) noexcept {
    return width <= 0 || height <= 0
               ? 0u
               : static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                     static_cast<std::size_t>(bytes_per_texel(f));
}

// ---- texel values ---------------------------------------------------------------------------

struct Texel8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

// RGB565 to 8 bits per channel by bit replication (c << 3 | c >> 2), the expansion GPUs use:
// 0 -> 0 and 31 (63) -> 255 exactly; it differs from round(c * 255 / 31) by at most 1
// (tested exhaustively).
constexpr Texel8 expand_rgb565(std::uint16_t p) noexcept {
    const auto r = static_cast<std::uint32_t>(p >> 11) & 31u;
    const auto g = static_cast<std::uint32_t>(p >> 5) & 63u;
    const auto b = static_cast<std::uint32_t>(p) & 31u;
    return {static_cast<std::uint8_t>((r << 3) | (r >> 2)),
            static_cast<std::uint8_t>((g << 2) | (g >> 4)),
            static_cast<std::uint8_t>((b << 3) | (b >> 2)), 255};
}

// ---- the unsigned normal encoding n * 0.5 + 0.5 ---------------------------------------------
//
// encode: byte = floor((clamp(n, -1, 1) * 0.5 + 0.5) * 255 + 0.5)  (nearest, ties up; NaN -> 128)
// decode: n = byte * 2 / 255 - 1                                    (the combiners' expand())
// Round trips: -1 <-> 0 and +1 <-> 255 exactly. 0 encodes to 128, which decodes to
// +1/255 = 0.0039: zero is not representable (255 steps have no middle); byte 127 decodes to
// -1/255. Any n in [-1, 1] decodes back within 1/255 (half a step of 2/255), tested.
constexpr std::uint8_t encode_unorm8(float n) noexcept {
    if (!(n == n)) return 128;
    const float c = n < -1.0f ? -1.0f : (n > 1.0f ? 1.0f : n);
    // (c + 1) * 127.5 + 0.5 lies in [0.5, 255.5]; truncation is floor here.
    const float scaled = (c + 1.0f) * 127.5f + 0.5f;
    const auto b = static_cast<std::int32_t>(scaled);
    return static_cast<std::uint8_t>(b > 255 ? 255 : b);
}
constexpr float decode_unorm8(std::uint8_t b) noexcept {
    return static_cast<float>(2 * static_cast<std::int32_t>(b) - 255) * (1.0f / 255.0f);
}
// The same decode, exact in integers: 2 * byte - 255 in units of 1/255, range [-255, 255]
// (the 9-bit signed range of GeForce register combiners).
constexpr std::int32_t expand_unorm8(std::uint8_t b) noexcept {
    return 2 * static_cast<std::int32_t>(b) - 255;
}

// Z of a unit normal from its encoded X and Y bytes (RG8 maps): sqrt(max(0, 1 - x^2 - y^2)),
// x and y decoded as above, result encoded with encode_unorm8. Computed in integers only
// (a bit-by-bit integer square root), so it is the same on every target. Exact: the result is
// the byte nearest to (z + 1) * 127.5 for the exactly decoded x, y, ties rounded up
// (exhaustively tested against double).
std::uint8_t reconstruct_z_unorm8(std::uint8_t x, std::uint8_t y) noexcept;

// Decode one texel of any format to 8-bit RGBA: rgb8 -> a = 255; l8 -> (l, l, l, 255);
// rgb565 -> expand_rgb565; rg8 -> (x, y, reconstructed z, 255). The caller guarantees
// 0 <= x < width, 0 <= y < height.
Texel8 fetch_texel(const TextureView& t, std::int32_t x, std::int32_t y) noexcept;

// The raw channels without reconstruction (rg8 -> (x, y, 0, 255)), as filters use them.
Texel8 fetch_texel_raw(const TextureView& t, std::int32_t x, std::int32_t y) noexcept;

// Encode an RGBA8 value into one texel of t (rgb565: nearest 5/6-bit value, ties up; l8: the
// red channel; rg8: red and green). The caller guarantees the coordinates are inside t.
void store_texel(const MutableTextureView& t, std::int32_t x, std::int32_t y, Texel8 c) noexcept;

}  // namespace pixlit

#endif
