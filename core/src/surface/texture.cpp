#include "pixlit/core/texture.h"

#include <cstdint>
#include <cstring>

namespace pixlit {
namespace {

bool known(TextureFormat f) noexcept { return bytes_per_texel(f) != 0; }

Status validate_fields(const void* data, std::int32_t w, std::int32_t h, std::int32_t stride,
                       TextureFormat f) noexcept {
    if (!known(f)) return Status::unsupported_format;
    if (data == nullptr) return Status::null_pointer;
    if (w <= 0 || h <= 0 || w > kMaxTextureDimension || h > kMaxTextureDimension) {
        return Status::invalid_size;
    }
    if (stride < w * bytes_per_texel(f)) return Status::invalid_stride;
    if (f == TextureFormat::rgb565) {
        if (stride % 2 != 0) return Status::invalid_stride;
        if (reinterpret_cast<std::uintptr_t>(data) % 2u != 0u) return Status::misaligned;
    }
    return Status::ok;
}

std::uint16_t load_u16(const std::uint8_t* p) noexcept {
    std::uint16_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// floor(sqrt(v)) for v < 2^32, bit by bit: integer-only and identical on every target.
std::uint32_t isqrt(std::uint32_t v) noexcept {
    std::uint32_t root = 0, bit = 1u << 30;
    while (bit > v) bit >>= 2;
    while (bit != 0u) {
        if (v >= root + bit) {
            v -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return root;
}

}  // namespace

const char* format_name(TextureFormat f) noexcept {
    switch (f) {
        case TextureFormat::rgb8: return "rgb8";
        case TextureFormat::rgba8: return "rgba8";
        case TextureFormat::rg8: return "rg8";
        case TextureFormat::l8: return "l8";
        case TextureFormat::rgb565: return "rgb565";
    }
    return "unknown";
}

TextureView make_texture_view(const void* data, std::int32_t width, std::int32_t height,
                              std::int32_t stride_bytes, TextureFormat format) noexcept {
    if (stride_bytes == 0) stride_bytes = width * bytes_per_texel(format);
    return {data, width, height, stride_bytes, format};
}

MutableTextureView make_texture_view(void* data, std::int32_t width, std::int32_t height,
                                     std::int32_t stride_bytes, TextureFormat format) noexcept {
    if (stride_bytes == 0) stride_bytes = width * bytes_per_texel(format);
    return {data, width, height, stride_bytes, format};
}

Status validate(const TextureView& t) noexcept {
    return validate_fields(t.data, t.width, t.height, t.stride_bytes, t.format);
}

Status validate(const MutableTextureView& t) noexcept {
    return validate_fields(t.data, t.width, t.height, t.stride_bytes, t.format);
}

std::uint8_t reconstruct_z_unorm8(std::uint8_t x, std::uint8_t y) noexcept {
    // In units of 1/255: X = 2x - 255, Y = 2y - 255, Z = 255 * sqrt(1 - (X^2 + Y^2) / 255^2)
    // = sqrt(255^2 - X^2 - Y^2). The wanted byte is floor((Z / 255 + 1) * 127.5 + 0.5)
    // = floor((Z + 256) / 2) = floor(sqrt(S) / 2) + 128 for S = 255^2 - X^2 - Y^2, and
    // floor(sqrt(S) / 2) = floor(floor(sqrt(S)) / 2) (sqrt(S) / 2 and its floor lie between
    // the same integers), so one integer square root gives the exact nearest byte.
    const std::int32_t ex = expand_unorm8(x), ey = expand_unorm8(y);
    const std::int32_t s = 255 * 255 - ex * ex - ey * ey;
    if (s <= 0) return 128;
    const std::uint32_t z = isqrt(static_cast<std::uint32_t>(s));
    return static_cast<std::uint8_t>(128u + (z >> 1));
}

Texel8 fetch_texel_raw(const TextureView& t, std::int32_t x, std::int32_t y) noexcept {
    const std::uint8_t* p = t.texel(x, y);
    switch (t.format) {
        case TextureFormat::rgb8: return {p[0], p[1], p[2], 255};
        case TextureFormat::rgba8: return {p[0], p[1], p[2], p[3]};
        case TextureFormat::rg8: return {p[0], p[1], 0, 255};
        case TextureFormat::l8: return {p[0], p[0], p[0], 255};
        case TextureFormat::rgb565: return expand_rgb565(load_u16(p));
    }
    return {};
}

Texel8 fetch_texel(const TextureView& t, std::int32_t x, std::int32_t y) noexcept {
    Texel8 c = fetch_texel_raw(t, x, y);
    if (t.format == TextureFormat::rg8) c.b = reconstruct_z_unorm8(c.r, c.g);
    return c;
}

void store_texel(const MutableTextureView& t, std::int32_t x, std::int32_t y, Texel8 c) noexcept {
    std::uint8_t* p = t.texel(x, y);
    switch (t.format) {
        case TextureFormat::rgb8: p[0] = c.r; p[1] = c.g; p[2] = c.b; break;
        case TextureFormat::rgba8: p[0] = c.r; p[1] = c.g; p[2] = c.b; p[3] = c.a; break;
        case TextureFormat::rg8: p[0] = c.r; p[1] = c.g; break;
        case TextureFormat::l8: p[0] = c.r; break;
        case TextureFormat::rgb565: {
            // Nearest 5/6-bit value: floor(c * 31 / 255 + 1/2) in integers.
            const auto r = (static_cast<std::uint32_t>(c.r) * 62u + 255u) / 510u;
            const auto g = (static_cast<std::uint32_t>(c.g) * 126u + 255u) / 510u;
            const auto b = (static_cast<std::uint32_t>(c.b) * 62u + 255u) / 510u;
            const auto v = static_cast<std::uint16_t>((r << 11) | (g << 5) | b);
            std::memcpy(p, &v, sizeof v);
            break;
        }
    }
}

}  // namespace pixlit
