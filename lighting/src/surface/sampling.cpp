#include "pixlit/lighting/sampling.h"

#include <cmath>

namespace pixlit {
namespace {

float reduce(float u, TextureWrap w) noexcept {
    if (w == TextureWrap::repeat) {
        const float f = u - std::floor(u);
        // NaN, Inf, and f rounded up to 1 (tiny negative u) all read as 0, which is where
        // 1 wraps to anyway.
        return f >= 0.0f && f < 1.0f ? f : 0.0f;
    }
    return u > 0.0f ? (u < 1.0f ? u : 1.0f) : 0.0f;
}

std::int32_t nearest_index(float f, std::int32_t size) noexcept {
    const auto x = static_cast<std::int32_t>(f * static_cast<float>(size));
    return x < size ? x : size - 1;
}

// Bilinear pair along one axis: x0, x1 and the weight of x1.
struct Pair {
    std::int32_t i0, i1;
    float a;
};

Pair bilinear_pair(float f, std::int32_t size, TextureWrap w) noexcept {
    const float t = f * static_cast<float>(size) - 0.5f;
    const float fl = std::floor(t);
    Pair p{static_cast<std::int32_t>(fl), static_cast<std::int32_t>(fl) + 1, t - fl};
    if (w == TextureWrap::repeat) {
        if (p.i0 < 0) p.i0 += size;
        if (p.i1 >= size) p.i1 -= size;
    } else {
        if (p.i0 < 0) p.i0 = 0;
        if (p.i1 > size - 1) p.i1 = size - 1;
    }
    return p;
}

glm::vec4 to_vec4(Texel8 c) noexcept {
    constexpr float k = 1.0f / 255.0f;
    return {static_cast<float>(c.r) * k, static_cast<float>(c.g) * k,
            static_cast<float>(c.b) * k, static_cast<float>(c.a) * k};
}

// Unit z from filtered x, y in [0, 1] encoding, re-encoded to [0, 1].
float reconstruct_z01(float r, float g) noexcept {
    const float x = 2.0f * r - 1.0f, y = 2.0f * g - 1.0f;
    const float zz = 1.0f - x * x - y * y;
    return 0.5f * (zz > 0.0f ? std::sqrt(zz) : 0.0f) + 0.5f;
}

// ---- fixed point ----------------------------------------------------------------------------

std::uint32_t reduce_fx(TexCoordFx u, TextureWrap w) noexcept {
    if (w == TextureWrap::repeat) return u.frac_raw();
    const std::int32_t r = u.raw;
    return r <= 0 ? 0u : (r >= 65536 ? 65536u : static_cast<std::uint32_t>(r));
}

struct PairFx {
    std::int32_t i0, i1;
    std::uint32_t a;  // weight of i1 in 1/256
};

PairFx bilinear_pair_fx(std::uint32_t f, std::int32_t size, TextureWrap w) noexcept {
    // f <= 2^16 and size <= 2^13, so t + 2^16 = f * size + 2^15 < 2^30 (texture.h asserts it).
    const std::uint32_t biased = f * static_cast<std::uint32_t>(size) + 32768u;
    PairFx p{static_cast<std::int32_t>(biased >> 16) - 1, static_cast<std::int32_t>(biased >> 16),
             (biased >> 8) & 255u};
    if (w == TextureWrap::repeat) {
        if (p.i0 < 0) p.i0 += size;
        if (p.i1 >= size) p.i1 -= size;
    } else {
        if (p.i0 < 0) p.i0 = 0;
        if (p.i1 > size - 1) p.i1 = size - 1;
    }
    return p;
}

std::uint8_t blend_fx(std::uint32_t c00, std::uint32_t c10, std::uint32_t c01, std::uint32_t c11,
                      std::uint32_t ax, std::uint32_t ay) noexcept {
    // Weights sum to 2^16; 255 * 2^16 + 2^15 < 2^32.
    const std::uint32_t bx = 256u - ax, by = 256u - ay;
    const std::uint32_t s = c00 * bx * by + c10 * ax * by + c01 * bx * ay + c11 * ax * ay;
    return static_cast<std::uint8_t>((s + 32768u) >> 16);
}

}  // namespace

glm::vec4 sample(const TextureView& t, const Sampler& s, float u, float v) noexcept {
    const float fu = reduce(u, s.wrap_u), fv = reduce(v, s.wrap_v);
    if (s.filter == TextureFilter::nearest) {
        return to_vec4(fetch_texel(t, nearest_index(fu, t.width), nearest_index(fv, t.height)));
    }
    const Pair px = bilinear_pair(fu, t.width, s.wrap_u);
    const Pair py = bilinear_pair(fv, t.height, s.wrap_v);
    const glm::vec4 c00 = to_vec4(fetch_texel_raw(t, px.i0, py.i0));
    const glm::vec4 c10 = to_vec4(fetch_texel_raw(t, px.i1, py.i0));
    const glm::vec4 c01 = to_vec4(fetch_texel_raw(t, px.i0, py.i1));
    const glm::vec4 c11 = to_vec4(fetch_texel_raw(t, px.i1, py.i1));
    const glm::vec4 top = c00 + (c10 - c00) * px.a;
    const glm::vec4 bottom = c01 + (c11 - c01) * px.a;
    glm::vec4 c = top + (bottom - top) * py.a;
    if (t.format == TextureFormat::rg8) c.z = reconstruct_z01(c.x, c.y);
    return c;
}

Texel8 sample_fx(const TextureView& t, const Sampler& s, TexCoordFx u, TexCoordFx v) noexcept {
    const std::uint32_t fu = reduce_fx(u, s.wrap_u), fv = reduce_fx(v, s.wrap_v);
    if (s.filter == TextureFilter::nearest) {
        auto x = static_cast<std::int32_t>((fu * static_cast<std::uint32_t>(t.width)) >> 16);
        auto y = static_cast<std::int32_t>((fv * static_cast<std::uint32_t>(t.height)) >> 16);
        if (x > t.width - 1) x = t.width - 1;
        if (y > t.height - 1) y = t.height - 1;
        return fetch_texel(t, x, y);
    }
    const PairFx px = bilinear_pair_fx(fu, t.width, s.wrap_u);
    const PairFx py = bilinear_pair_fx(fv, t.height, s.wrap_v);
    const Texel8 c00 = fetch_texel_raw(t, px.i0, py.i0), c10 = fetch_texel_raw(t, px.i1, py.i0);
    const Texel8 c01 = fetch_texel_raw(t, px.i0, py.i1), c11 = fetch_texel_raw(t, px.i1, py.i1);
    Texel8 out;
    out.r = blend_fx(c00.r, c10.r, c01.r, c11.r, px.a, py.a);
    out.g = blend_fx(c00.g, c10.g, c01.g, c11.g, px.a, py.a);
    out.b = blend_fx(c00.b, c10.b, c01.b, c11.b, px.a, py.a);
    out.a = blend_fx(c00.a, c10.a, c01.a, c11.a, px.a, py.a);
    if (t.format == TextureFormat::rg8) out.b = reconstruct_z_unorm8(out.r, out.g);
    return out;
}

// ---- mipmaps ----------------------------------------------------------------------------------

std::int32_t mip_level_count(std::int32_t width, std::int32_t height) noexcept {
    std::int32_t m = width > height ? width : height, n = 1;
    while (m > 1) {
        m >>= 1;
        ++n;
    }
    return n;
}

namespace {

std::int32_t level_size(std::int32_t size, std::int32_t level) noexcept {
    const std::int32_t s = size >> level;
    return s > 1 ? s : 1;
}

std::size_t align4(std::size_t n) noexcept { return (n + 3u) & ~static_cast<std::size_t>(3u); }

// Box weights of source texels along one axis for destination texel d: the footprint is
// [d * ratio, (d + 1) * ratio) with ratio = src / dst in [1, 3).
struct Footprint {
    std::int32_t first;
    std::int32_t count;
    float w[4];
};

Footprint footprint(std::int32_t d, std::int32_t src, std::int32_t dst) noexcept {
    const float ratio = static_cast<float>(src) / static_cast<float>(dst);
    const float lo = static_cast<float>(d) * ratio, hi = static_cast<float>(d + 1) * ratio;
    Footprint f{};
    f.first = static_cast<std::int32_t>(lo);
    std::int32_t last = static_cast<std::int32_t>(std::ceil(hi)) - 1;
    if (last > src - 1) last = src - 1;
    if (last - f.first + 1 > 4) last = f.first + 3;
    f.count = last - f.first + 1;
    float sum = 0.0f;
    for (std::int32_t k = 0; k < f.count; ++k) {
        const float a = static_cast<float>(f.first + k), b = a + 1.0f;
        const float w = (b < hi ? b : hi) - (a > lo ? a : lo);
        f.w[k] = w > 0.0f ? w : 0.0f;
        sum += f.w[k];
    }
    for (std::int32_t k = 0; k < f.count; ++k) f.w[k] /= sum;
    return f;
}

std::uint8_t round_byte(float v) noexcept {
    const float r = v + 0.5f;
    return static_cast<std::uint8_t>(r <= 0.0f ? 0 : (r >= 255.0f ? 255 : static_cast<int>(r)));
}

void downsample(const TextureView& src, const MutableTextureView& dst, MipContent content) noexcept {
    for (std::int32_t y = 0; y < dst.height; ++y) {
        const Footprint fy = footprint(y, src.height, dst.height);
        for (std::int32_t x = 0; x < dst.width; ++x) {
            const Footprint fx = footprint(x, src.width, dst.width);
            float acc[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            for (std::int32_t j = 0; j < fy.count; ++j) {
                for (std::int32_t i = 0; i < fx.count; ++i) {
                    const float w = fx.w[i] * fy.w[j];
                    const Texel8 c = content == MipContent::normal_map
                                         ? fetch_texel(src, fx.first + i, fy.first + j)
                                         : fetch_texel_raw(src, fx.first + i, fy.first + j);
                    if (content == MipContent::normal_map) {
                        acc[0] += w * decode_unorm8(c.r);
                        acc[1] += w * decode_unorm8(c.g);
                        acc[2] += w * decode_unorm8(c.b);
                    } else {
                        acc[0] += w * static_cast<float>(c.r);
                        acc[1] += w * static_cast<float>(c.g);
                        acc[2] += w * static_cast<float>(c.b);
                    }
                    acc[3] += w * static_cast<float>(c.a);
                }
            }
            Texel8 out;
            if (content == MipContent::normal_map) {
                const float len = std::sqrt(acc[0] * acc[0] + acc[1] * acc[1] + acc[2] * acc[2]);
                // Opposite normals can cancel; a flat +z is the neutral normal.
                const float k = len > 1e-6f ? 1.0f / len : 0.0f;
                out.r = encode_unorm8(len > 1e-6f ? acc[0] * k : 0.0f);
                out.g = encode_unorm8(len > 1e-6f ? acc[1] * k : 0.0f);
                out.b = encode_unorm8(len > 1e-6f ? acc[2] * k : 1.0f);
            } else {
                out.r = round_byte(acc[0]);
                out.g = round_byte(acc[1]);
                out.b = round_byte(acc[2]);
            }
            out.a = round_byte(acc[3]);
            store_texel(dst, x, y, out);
        }
    }
}

}  // namespace

std::size_t mip_chain_bytes(std::int32_t width, std::int32_t height, TextureFormat f) noexcept {
    if (width <= 0 || height <= 0 || width > kMaxTextureDimension ||
        height > kMaxTextureDimension) {
        return 0;
    }
    std::size_t total = 0;
    const std::int32_t n = mip_level_count(width, height);
    for (std::int32_t i = 1; i < n; ++i) {
        total = align4(total) + texture_bytes(level_size(width, i), level_size(height, i), f);
    }
    return align4(total);
}

Status build_mip_chain(const TextureView& base, void* memory, std::size_t bytes,
                       MipContent content, MipChain* out) noexcept {
    const Status st = validate(base);
    if (st != Status::ok) return st;
    if (out == nullptr) return Status::null_pointer;
    const std::int32_t n = mip_level_count(base.width, base.height);
    const std::size_t need = mip_chain_bytes(base.width, base.height, base.format);
    if (need > 0u && memory == nullptr) return Status::null_pointer;
    if (bytes < need) return Status::buffer_too_small;
    if (reinterpret_cast<std::uintptr_t>(memory) % 4u != 0u) return Status::misaligned;
    if (content == MipContent::normal_map &&
        (base.format == TextureFormat::l8 || base.format == TextureFormat::rgb565)) {
        return Status::unsupported_format;
    }
    MipChain chain;
    chain.levels[0] = base;
    chain.level_count = n;
    std::size_t offset = 0;
    for (std::int32_t i = 1; i < n; ++i) {
        offset = align4(offset);
        const std::int32_t w = level_size(base.width, i), h = level_size(base.height, i);
        const MutableTextureView level =
            make_texture_view(static_cast<std::uint8_t*>(memory) + offset, w, h, 0, base.format);
        downsample(chain.levels[i - 1], level, content);
        chain.levels[i] = level.view();
        offset += texture_bytes(w, h, base.format);
    }
    *out = chain;
    return Status::ok;
}

float mip_lod(std::int32_t width, std::int32_t height, float dudx, float dvdx, float dudy,
              float dvdy) noexcept {
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    const float ax = dudx * w, bx = dvdx * h, ay = dudy * w, by = dvdy * h;
    const float rx = ax * ax + bx * bx, ry = ay * ay + by * by;
    const float rho2 = rx > ry ? rx : ry;
    if (!(rho2 > 0.0f) || !std::isfinite(rho2)) return 0.0f;
    const float lod = 0.5f * std::log2(rho2);
    return lod < -32.0f ? -32.0f : (lod > 32.0f ? 32.0f : lod);
}

std::int32_t nearest_mip_level(const MipChain& chain, float lod) noexcept {
    const std::int32_t last = chain.level_count > 1 ? chain.level_count - 1 : 0;
    if (!(lod > 0.0f)) return 0;
    // Compared in float before the conversion: a lod of +Inf or beyond 2^31 (any caller's
    // value reaches here through sample_mip) must never be converted to int32.
    if (!(lod < static_cast<float>(last))) return last;
    const auto l = static_cast<std::int32_t>(std::floor(lod + 0.5f));
    return l < last ? l : last;
}

glm::vec4 sample_mip(const MipChain& chain, const Sampler& s, float u, float v,
                     float lod) noexcept {
    if (s.mip == MipFilter::none || !(lod > 0.0f) || chain.level_count <= 1) {
        return sample(chain.levels[0], s, u, v);
    }
    if (s.mip == MipFilter::nearest) return sample(chain.levels[nearest_mip_level(chain, lod)], s, u, v);
    const float top = static_cast<float>(chain.level_count - 1);
    const float l = lod < top ? lod : top;
    const auto l0 = static_cast<std::int32_t>(std::floor(l));
    const std::int32_t l1 = l0 + 1 < chain.level_count ? l0 + 1 : l0;
    const float a = l - static_cast<float>(l0);
    const glm::vec4 c0 = sample(chain.levels[l0], s, u, v);
    if (l1 == l0 || a <= 0.0f) return c0;
    const glm::vec4 c1 = sample(chain.levels[l1], s, u, v);
    return c0 + (c1 - c0) * a;
}

}  // namespace pixlit
