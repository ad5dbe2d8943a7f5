#include "pixlit/lighting/normal_map.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace pixlit {

Texel8 encode_normal(glm::vec3 n) noexcept {
    return {encode_unorm8(n.x), encode_unorm8(n.y), encode_unorm8(n.z), 255};
}

glm::vec3 decode_normal(Texel8 c) noexcept {
    return {decode_unorm8(c.r), decode_unorm8(c.g), decode_unorm8(c.b)};
}

glm::vec3 decode_normal_unit(Texel8 c) noexcept {
    const glm::vec3 n = decode_normal(c);
    const float len2 = glm::dot(n, n);
    return len2 > 0.0f ? n / std::sqrt(len2) : glm::vec3(0.0f, 0.0f, 1.0f);
}

Q1_15 decode_unorm8_q15(std::uint8_t b) noexcept {
    // round(e * 2^15 / 255), e = 2b - 255 in [-255, 255], ties up: floor((e * 2^16 + 255) / 510)
    // computed on the non-negative e + 255 to keep the division a floor.
    const std::int32_t e = expand_unorm8(b);
    const std::int32_t num = (e + 255) * 65536 + 255;  // <= 510 * 65536 + 255 < 2^25
    const std::int32_t q = num / 510 - 32768;           // floor((e * 2^16 + 255) / 510)
    return Q1_15::from_raw(static_cast<std::int16_t>(q > 32767 ? 32767 : q));
}

NormalQ15 decode_normal_q15(Texel8 c) noexcept {
    return {decode_unorm8_q15(c.r), decode_unorm8_q15(c.g), decode_unorm8_q15(c.b)};
}

namespace {

std::int32_t wrap_index(std::int32_t i, std::int32_t size, TextureWrap w) noexcept {
    if (w == TextureWrap::repeat) {
        i %= size;
        return i < 0 ? i + size : i;
    }
    return i < 0 ? 0 : (i >= size ? size - 1 : i);
}

}  // namespace

Status normal_map_from_height(const TextureView& height, const MutableTextureView& out,
                              float bump_scale, TextureWrap wrap, HeightFilter filter) noexcept {
    Status st = validate(height);
    if (st != Status::ok) return st;
    st = validate(out);
    if (st != Status::ok) return st;
    if (height.width != out.width || height.height != out.height) return Status::invalid_size;
    if (out.format == TextureFormat::l8 || out.format == TextureFormat::rgb565) {
        return Status::unsupported_format;
    }
    if (!std::isfinite(bump_scale)) return Status::non_finite;
    const std::int32_t w = height.width, h = height.height;
    const auto hgt = [&](std::int32_t x, std::int32_t y) {
        return static_cast<float>(
                   fetch_texel_raw(height, wrap_index(x, w, wrap), wrap_index(y, h, wrap)).r) *
               (1.0f / 255.0f);
    };
    for (std::int32_t y = 0; y < h; ++y) {
        for (std::int32_t x = 0; x < w; ++x) {
            float dx, dy;
            if (filter == HeightFilter::sobel) {
                dx = ((hgt(x + 1, y - 1) + 2.0f * hgt(x + 1, y) + hgt(x + 1, y + 1)) -
                      (hgt(x - 1, y - 1) + 2.0f * hgt(x - 1, y) + hgt(x - 1, y + 1))) *
                     0.125f;
                dy = ((hgt(x - 1, y + 1) + 2.0f * hgt(x, y + 1) + hgt(x + 1, y + 1)) -
                      (hgt(x - 1, y - 1) + 2.0f * hgt(x, y - 1) + hgt(x + 1, y - 1))) *
                     0.125f;
            } else {
                dx = 0.5f * (hgt(x + 1, y) - hgt(x - 1, y));
                dy = 0.5f * (hgt(x, y + 1) - hgt(x, y - 1));
            }
            const glm::vec3 n = glm::normalize(glm::vec3(-bump_scale * dx, -bump_scale * dy, 1.0f));
            store_texel(out, x, y, encode_normal(n));
        }
    }
    return Status::ok;
}

}  // namespace pixlit
