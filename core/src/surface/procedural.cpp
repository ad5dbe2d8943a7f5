#include "pixlit/core/procedural.h"

#include <cmath>

namespace pixlit {
namespace {

float fract01(float x) noexcept {
    if (!std::isfinite(x)) return 0.0f;
    const float f = x - std::floor(x);
    return f < 1.0f ? f : 0.0f;
}

float clamp01(float x) noexcept { return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x); }

// C2 quintic step 6t^5 - 15t^4 + 10t^3: height maps stay smooth enough for normals.
float smooth(float t) noexcept { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

float bricks(const ProceduralSpec& s, float u, float v) noexcept {
    const float row_f = v * static_cast<float>(s.cells_y);
    const float row = std::floor(row_f);
    const float y = row_f - row;  // in brick heights
    const auto row_i = static_cast<std::int32_t>(row);
    float x_f = u * static_cast<float>(s.cells_x) + ((row_i & 1) != 0 ? 0.5f : 0.0f);
    x_f -= std::floor(x_f);
    // Distances to the brick's edges in brick heights (a brick is cells_y / cells_x heights
    // wide in UV units).
    const float aspect = static_cast<float>(s.cells_y) / static_cast<float>(s.cells_x);
    const float dx = (x_f < 0.5f ? x_f : 1.0f - x_f) / aspect;
    const float dy = y < 0.5f ? y : 1.0f - y;
    const float d = dx < dy ? dx : dy;
    const float half = 0.5f * s.feature;
    return smooth(clamp01((d - half) / half));
}

float bumps(const ProceduralSpec& s, float u, float v) noexcept {
    float x = u * static_cast<float>(s.cells_x), y = v * static_cast<float>(s.cells_y);
    x = x - std::floor(x) - 0.5f;
    y = y - std::floor(y) - 0.5f;
    const float q = 1.0f - (x * x + y * y) / (s.feature * s.feature);
    return q > 0.0f ? std::sqrt(q) : 0.0f;
}

// Integer hash of a lattice point to [0, 1): deterministic, no tables.
float lattice(std::uint32_t seed, std::uint32_t x, std::uint32_t y) noexcept {
    std::uint32_t h = seed * 0x9E3779B1u ^ x * 0x85EBCA77u ^ y * 0xC2B2AE3Du;
    h ^= h >> 15;
    h *= 0x2C1B3C6Du;
    h ^= h >> 12;
    h *= 0x297A2D39u;
    h ^= h >> 15;
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

float noise(const ProceduralSpec& s, float u, float v) noexcept {
    float sum = 0.0f, total = 0.0f, amp = 1.0f;
    auto px = static_cast<std::uint32_t>(s.cells_x), py = static_cast<std::uint32_t>(s.cells_y);
    for (std::int32_t o = 0; o < s.octaves; ++o) {
        const float x = u * static_cast<float>(px), y = v * static_cast<float>(py);
        const float fx = std::floor(x), fy = std::floor(y);
        const float tx = smooth(x - fx), ty = smooth(y - fy);
        const std::uint32_t x0 = static_cast<std::uint32_t>(fx) % px, y0 = static_cast<std::uint32_t>(fy) % py;
        const std::uint32_t x1 = (x0 + 1u) % px, y1 = (y0 + 1u) % py;
        const std::uint32_t seed = s.seed + static_cast<std::uint32_t>(o) * 0x632BE5ABu;
        const float a = lattice(seed, x0, y0), b = lattice(seed, x1, y0);
        const float c = lattice(seed, x0, y1), d = lattice(seed, x1, y1);
        const float top = a + (b - a) * tx, bottom = c + (d - c) * tx;
        sum += amp * (top + (bottom - top) * ty);
        total += amp;
        amp *= s.feature;
        px *= 2u;
        py *= 2u;
    }
    return clamp01(sum / total);
}

}  // namespace

Status validate(const ProceduralSpec& s) noexcept {
    if (!std::isfinite(s.feature)) return Status::non_finite;
    if (s.cells_x < 1 || s.cells_x > 1024 || s.cells_y < 1 || s.cells_y > 1024) {
        return Status::invalid_size;
    }
    switch (s.pattern) {
        case ProceduralPattern::bricks:
        case ProceduralPattern::bumps:
            if (!(s.feature > 0.0f && s.feature <= 0.5f)) return Status::invalid_value;
            return Status::ok;
        case ProceduralPattern::noise:
            if (s.octaves < 1 || s.octaves > 12) return Status::invalid_size;
            if (!(s.feature > 0.0f && s.feature <= 1.0f)) return Status::invalid_value;
            return Status::ok;
    }
    return Status::unsupported_format;
}

float procedural_height(const ProceduralSpec& s, float u, float v) noexcept {
    u = fract01(u);
    v = fract01(v);
    switch (s.pattern) {
        case ProceduralPattern::bricks: return bricks(s, u, v);
        case ProceduralPattern::bumps: return bumps(s, u, v);
        case ProceduralPattern::noise: return noise(s, u, v);
    }
    return 0.0f;
}

Status generate_height_map(const ProceduralSpec& spec, const MutableTextureView& out) noexcept {
    Status st = validate(spec);
    if (st != Status::ok) return st;
    st = validate(out);
    if (st != Status::ok) return st;
    for (std::int32_t y = 0; y < out.height; ++y) {
        const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(out.height);
        for (std::int32_t x = 0; x < out.width; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(out.width);
            const float h = procedural_height(spec, u, v);
            const auto b = static_cast<std::uint8_t>(static_cast<std::int32_t>(h * 255.0f + 0.5f));
            store_texel(out, x, y, Texel8{b, b, b, 255});
        }
    }
    return Status::ok;
}

Status generate_normal_map(const ProceduralSpec& spec, float bump_scale,
                           const MutableTextureView& out) noexcept {
    Status st = validate(spec);
    if (st != Status::ok) return st;
    st = validate(out);
    if (st != Status::ok) return st;
    if (out.format != TextureFormat::rgb8 && out.format != TextureFormat::rgba8 &&
        out.format != TextureFormat::rg8) {
        return Status::unsupported_format;
    }
    if (!std::isfinite(bump_scale)) return Status::non_finite;
    const float du = 1.0f / static_cast<float>(out.width), dv = 1.0f / static_cast<float>(out.height);
    for (std::int32_t y = 0; y < out.height; ++y) {
        const float v = (static_cast<float>(y) + 0.5f) * dv;
        for (std::int32_t x = 0; x < out.width; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) * du;
            const float hx = 0.5f * (procedural_height(spec, u + du, v) -
                                     procedural_height(spec, u - du, v));
            const float hy = 0.5f * (procedural_height(spec, u, v + dv) -
                                     procedural_height(spec, u, v - dv));
            const float nx = -bump_scale * hx, ny = -bump_scale * hy;
            const float inv = 1.0f / std::sqrt(nx * nx + ny * ny + 1.0f);
            store_texel(out, x, y,
                        Texel8{encode_unorm8(nx * inv), encode_unorm8(ny * inv),
                               encode_unorm8(inv), 255});
        }
    }
    return Status::ok;
}

}  // namespace pixlit
