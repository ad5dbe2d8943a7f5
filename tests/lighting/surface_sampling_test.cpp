// Every sampler mode against a scalar double-precision reference at random UVs, float against
// fixed-point, extremes (UVs of +-1e6, 1x1 and 4096x1 textures), mipmaps and level selection.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "pixlit/core/texture.h"
#include "pixlit/lighting/sampling.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;

namespace {

struct Tex {
    std::vector<std::uint16_t> storage;  // 2-byte aligned for rgb565
    TextureView view;
};

Tex random_texture(test::Rng& rng, std::int32_t w, std::int32_t h, TextureFormat f,
                   std::int32_t pad = 3) {
    Tex t;
    std::int32_t stride = w * bytes_per_texel(f) + pad;
    if (stride % 2 != 0) ++stride;
    t.storage.assign(static_cast<std::size_t>(stride * h / 2 + 1), 0);
    auto* bytes = reinterpret_cast<std::uint8_t*>(t.storage.data());
    for (std::size_t i = 0; i < static_cast<std::size_t>(stride * h); ++i) bytes[i] = rng.byte();
    t.view = make_texture_view(static_cast<const void*>(bytes), w, h, stride, f);
    return t;
}

// Independent decode of one texel's channels to doubles in [0, 255] (rg8: b = 0).
void ref_texel(const TextureView& t, std::int32_t x, std::int32_t y, double c[4]) {
    const auto* p = static_cast<const std::uint8_t*>(t.data) + y * t.stride_bytes;
    switch (t.format) {
        case TextureFormat::rgba8: p += 4 * x; c[0] = p[0]; c[1] = p[1]; c[2] = p[2]; c[3] = p[3]; return;
        case TextureFormat::rgb8: p += 3 * x; c[0] = p[0]; c[1] = p[1]; c[2] = p[2]; c[3] = 255; return;
        case TextureFormat::rg8: p += 2 * x; c[0] = p[0]; c[1] = p[1]; c[2] = 0; c[3] = 255; return;
        case TextureFormat::l8: p += x; c[0] = c[1] = c[2] = p[0]; c[3] = 255; return;
        case TextureFormat::rgb565: {
            std::uint16_t v;
            std::memcpy(&v, p + 2 * x, 2);
            const unsigned r = v >> 11, g = (v >> 5) & 63u, b = v & 31u;
            c[0] = (r << 3) | (r >> 2);
            c[1] = (g << 2) | (g >> 4);
            c[2] = (b << 3) | (b >> 2);
            c[3] = 255;
            return;
        }
    }
}

double ref_z(double r255, double g255) {
    const double x = 2.0 * r255 / 255.0 - 1.0, y = 2.0 * g255 / 255.0 - 1.0;
    const double zz = 1.0 - x * x - y * y;
    return ((zz > 0.0 ? std::sqrt(zz) : 0.0) + 1.0) * 127.5;
}

double ref_reduce(double u, TextureWrap w) {
    if (!std::isfinite(u)) return 0.0;
    if (w == TextureWrap::repeat) {
        const double f = u - std::floor(u);
        return f < 1.0 ? f : 0.0;
    }
    return u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
}

std::int32_t ref_index(std::int64_t i, std::int32_t size, TextureWrap w) {
    if (w == TextureWrap::repeat) return static_cast<std::int32_t>(((i % size) + size) % size);
    return static_cast<std::int32_t>(i < 0 ? 0 : (i >= size ? size - 1 : i));
}

// The reference sampler, channels in [0, 255]. weight_bits > 0 quantises bilinear weights to
// that many bits by truncation (the fixed path's rule). *near_edge is set when the texel
// choice is within `edge` texels of a boundary (float and double may then disagree).
void ref_sample(const TextureView& t, const Sampler& s, double u, double v, int weight_bits,
                double out[4], bool* near_edge, double edge = 1e-4) {
    const double fu = ref_reduce(u, s.wrap_u), fv = ref_reduce(v, s.wrap_v);
    *near_edge = false;
    if (s.filter == TextureFilter::nearest) {
        const double tx = fu * t.width, ty = fv * t.height;
        if (std::fabs(tx - std::round(tx)) < edge || std::fabs(ty - std::round(ty)) < edge) {
            *near_edge = true;
        }
        const auto x = std::min<std::int64_t>(static_cast<std::int64_t>(std::floor(tx)), t.width - 1);
        const auto y = std::min<std::int64_t>(static_cast<std::int64_t>(std::floor(ty)), t.height - 1);
        ref_texel(t, static_cast<std::int32_t>(x), static_cast<std::int32_t>(y), out);
        if (t.format == TextureFormat::rg8) out[2] = std::floor(ref_z(out[0], out[1]) + 0.5);
        return;
    }
    const double tx = fu * t.width - 0.5, ty = fv * t.height - 0.5;
    const double x0 = std::floor(tx), y0 = std::floor(ty);
    double ax = tx - x0, ay = ty - y0;
    if (weight_bits > 0) {
        const double q = std::ldexp(1.0, weight_bits);
        ax = std::floor(ax * q) / q;
        ay = std::floor(ay * q) / q;
    }
    const std::int32_t xi0 = ref_index(static_cast<std::int64_t>(x0), t.width, s.wrap_u);
    const std::int32_t xi1 = ref_index(static_cast<std::int64_t>(x0) + 1, t.width, s.wrap_u);
    const std::int32_t yi0 = ref_index(static_cast<std::int64_t>(y0), t.height, s.wrap_v);
    const std::int32_t yi1 = ref_index(static_cast<std::int64_t>(y0) + 1, t.height, s.wrap_v);
    double c00[4], c10[4], c01[4], c11[4];
    ref_texel(t, xi0, yi0, c00);
    ref_texel(t, xi1, yi0, c10);
    ref_texel(t, xi0, yi1, c01);
    ref_texel(t, xi1, yi1, c11);
    for (int k = 0; k < 4; ++k) {
        out[k] = c00[k] * (1 - ax) * (1 - ay) + c10[k] * ax * (1 - ay) + c01[k] * (1 - ax) * ay +
                 c11[k] * ax * ay;
    }
    if (t.format == TextureFormat::rg8) out[2] = ref_z(out[0], out[1]);
}

const TextureFormat kFormats[] = {TextureFormat::rgb8, TextureFormat::rgba8, TextureFormat::rg8,
                                  TextureFormat::l8, TextureFormat::rgb565};
const std::int32_t kSizes[][2] = {{1, 1}, {4096, 1}, {1, 13}, {7, 5}, {16, 16}, {3, 64}};

float random_uv(test::Rng& rng) {
    switch (rng.uniform_i32(0, 5)) {
        case 0: return 1e6f;
        case 1: return -1e6f;
        case 2: return 1e6f + static_cast<float>(rng.uniform_i32(-64, 64)) * 0.0625f;
        case 3: return rng.uniformf(-1e-3f, 1e-3f) + static_cast<float>(rng.uniform_i32(-2, 2));
        default: return rng.uniformf(-4.0f, 4.0f);
    }
}

}  // namespace

TEST_CASE("float sampling matches the double reference in every mode and format") {
    test::Rng rng(0x5A3B1E);
    const int per = static_cast<int>(test::scaled_count(600, 40));
    double worst_bilinear[2] = {0.0, 0.0};  // relative to the bound, small / large textures
    std::uint64_t compared = 0;
    for (TextureFormat f : kFormats) {
        for (const auto& sz : kSizes) {
            const Tex t = random_texture(rng, sz[0], sz[1], f);
            REQUIRE(validate(t.view) == Status::ok);
            for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::bilinear}) {
                for (TextureWrap wu : {TextureWrap::repeat, TextureWrap::clamp}) {
                    for (TextureWrap wv : {TextureWrap::repeat, TextureWrap::clamp}) {
                        const Sampler s{filter, wu, wv, MipFilter::none};
                        for (int i = 0; i < per; ++i) {
                            const float u = random_uv(rng), v = random_uv(rng);
                            double ref[4];
                            bool edge;
                            ref_sample(t.view, s, u, v, 0, ref, &edge);
                            const glm::vec4 got = sample(t.view, s, u, v);
                            const double g[4] = {got.x, got.y, got.z, got.w};
                            const int size = std::max(sz[0], sz[1]);
                            // The header's bound, in [0, 1] units, for the bilinear case.
                            const double bound = size * std::ldexp(1.0, -24) + std::ldexp(1.0, -22);
                            for (int k = 0; k < 4; ++k) {
                                const double err = std::fabs(g[k] - ref[k] / 255.0);
                                if (filter == TextureFilter::nearest) {
                                    if (!edge && err > 1e-7) {
                                        CAPTURE(u);
                                        CAPTURE(v);
                                        CHECK(err <= 1e-7);
                                    }
                                } else {
                                    double b = bound;
                                    if (f == TextureFormat::rg8 && k == 2) {
                                        // z = sqrt(1 - x^2 - y^2) amplifies input error by
                                        // |x| / z; only meaningful away from the horizon.
                                        const double x = 2 * ref[0] / 255 - 1, y = 2 * ref[1] / 255 - 1;
                                        const double zz = 1 - x * x - y * y;
                                        if (zz < 0.01) continue;
                                        b = bound * 4.0 / std::sqrt(zz) + 1e-6;
                                    }
                                    worst_bilinear[size > 64 ? 1 : 0] =
                                        std::max(worst_bilinear[size > 64 ? 1 : 0], err / b);
                                    if (err > b) {
                                        CAPTURE(u);
                                        CAPTURE(v);
                                        CAPTURE(k);
                                        CHECK(err <= b);
                                    }
                                }
                                ++compared;
                            }
                        }
                    }
                }
            }
        }
    }
    MESSAGE(compared << " channels; bilinear error / bound: small textures "
                     << worst_bilinear[0] << ", 4096 wide " << worst_bilinear[1]);
}

TEST_CASE("fixed-point sampling equals the quantised-weight double reference bit for bit") {
    test::Rng rng(0xF1ED);
    const int per = static_cast<int>(test::scaled_count(500, 40));
    double worst_vs_exact = 0.0;
    for (TextureFormat f : kFormats) {
        for (const auto& sz : kSizes) {
            const Tex t = random_texture(rng, sz[0], sz[1], f);
            for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::bilinear}) {
                for (TextureWrap w : {TextureWrap::repeat, TextureWrap::clamp}) {
                    const Sampler s{filter, w, w, MipFilter::none};
                    for (int i = 0; i < per; ++i) {
                        // Any int32 UV: wrap is modulo 1, clamp saturates.
                        const std::int32_t ru = i % 7 == 0 ? static_cast<std::int32_t>(rng.next_u32())
                                                           : rng.uniform_i32(-5 * 65536, 5 * 65536);
                        const std::int32_t rv = rng.uniform_i32(-3 * 65536, 3 * 65536);
                        const TexCoordFx u = TexCoordFx::from_raw(ru), v = TexCoordFx::from_raw(rv);
                        double ref[4], exact[4];
                        bool edge;
                        ref_sample(t.view, s, u.to_double(), v.to_double(), 8, ref, &edge);
                        ref_sample(t.view, s, u.to_double(), v.to_double(), 0, exact, &edge);
                        const Texel8 got = sample_fx(t.view, s, u, v);
                        const double g[4] = {double(got.r), double(got.g), double(got.b), double(got.a)};
                        for (int k = 0; k < 4; ++k) {
                            double want = std::floor(ref[k] + 0.5);
                            if (f == TextureFormat::rg8 && k == 2) {
                                // z is reconstructed from the rounded x, y bytes.
                                want = std::floor(ref_z(std::floor(ref[0] + 0.5),
                                                        std::floor(ref[1] + 0.5)) + 0.5);
                                if (filter == TextureFilter::nearest) want = ref[2];
                            } else if (filter == TextureFilter::bilinear) {
                                worst_vs_exact = std::max(worst_vs_exact, std::fabs(g[k] - exact[k]));
                            }
                            if (g[k] != want) {
                                CAPTURE(ru);
                                CAPTURE(rv);
                                CAPTURE(k);
                                CHECK(g[k] == want);
                            }
                        }
                    }
                }
            }
        }
    }
    MESSAGE("fixed bilinear vs exact-weight double: max " << worst_vs_exact << " (bound 2.5)");
    CHECK(worst_vs_exact <= 2.5);
}

TEST_CASE("float and fixed paths agree where the maths allows") {
    test::Rng rng(0xA9EE);
    const int per = static_cast<int>(test::scaled_count(3000, 200));
    double worst = 0.0;
    for (TextureFormat f : {TextureFormat::rgba8, TextureFormat::l8, TextureFormat::rgb565}) {
        for (std::int32_t size : {1, 5, 16, 255, 256}) {
            const Tex t = random_texture(rng, size, 256 / size + 1, f);
            for (TextureWrap w : {TextureWrap::repeat, TextureWrap::clamp}) {
                for (int i = 0; i < per; ++i) {
                    const std::int32_t ru = rng.uniform_i32(-3 * 65536, 3 * 65536);
                    const std::int32_t rv = rng.uniform_i32(-3 * 65536, 3 * 65536);
                    const TexCoordFx u = TexCoordFx::from_raw(ru), v = TexCoordFx::from_raw(rv);
                    const Sampler sn{TextureFilter::nearest, w, w, MipFilter::none};
                    const Texel8 a = sample_fx(t.view, sn, u, v);
                    const glm::vec4 b = sample(t.view, sn, u.to_float(), v.to_float());
                    // Same texel: the same byte, converted as the float path does.
                    const bool same = static_cast<float>(a.r) * (1.0f / 255.0f) == b.x &&
                                      static_cast<float>(a.a) * (1.0f / 255.0f) == b.w;
                    if (!same) {
                        CAPTURE(ru);
                        CAPTURE(rv);
                        CHECK(same);
                    }
                    const Sampler sb{TextureFilter::bilinear, w, w, MipFilter::none};
                    const Texel8 c = sample_fx(t.view, sb, u, v);
                    const glm::vec4 d = sample(t.view, sb, u.to_float(), v.to_float());
                    worst = std::max(worst, std::fabs(double(c.g) - 255.0 * double(d.y)));
                }
            }
        }
    }
    MESSAGE("|fixed - 255 float| bilinear max " << worst);
    CHECK(worst <= 2.5);
}

TEST_CASE("samplers read NaN and Inf UVs as 0; 1x1 textures return their texel") {
    const std::uint8_t texel[4] = {10, 20, 30, 40};
    const TextureView t = make_texture_view(static_cast<const void*>(texel), 1, 1, 0,
                                            TextureFormat::rgba8);
    const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                         std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity(), 1e30f, -1e30f, 0.5f};
    for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::bilinear}) {
        for (TextureWrap w : {TextureWrap::repeat, TextureWrap::clamp}) {
            for (float u : bad) {
                const glm::vec4 c = sample(t, Sampler{filter, w, w, MipFilter::none}, u, u);
                CHECK(c.x == 10.0f / 255.0f);
                CHECK(c.w == 40.0f / 255.0f);
            }
            const Texel8 q = sample_fx(t, Sampler{filter, w, w, MipFilter::none},
                                       TexCoordFx::max(), TexCoordFx::min());
            CHECK(q.g == 20);
        }
    }
}

namespace {

// Double reference of one box-filtered level: exact area overlaps.
double ref_box(const TextureView& src, std::int32_t dw, std::int32_t dh, std::int32_t x,
               std::int32_t y, int k) {
    const double rx = double(src.width) / dw, ry = double(src.height) / dh;
    double sum = 0.0, wsum = 0.0;
    const auto j0 = static_cast<std::int32_t>(std::floor(y * ry));
    const auto j1 = std::min(src.height, static_cast<std::int32_t>(std::ceil((y + 1) * ry)));
    const auto i0 = static_cast<std::int32_t>(std::floor(x * rx));
    const auto i1 = std::min(src.width, static_cast<std::int32_t>(std::ceil((x + 1) * rx)));
    for (std::int32_t j = j0; j < j1; ++j) {
        const double oy = std::min(j + 1.0, (y + 1) * ry) - std::max(double(j), y * ry);
        if (oy <= 0) continue;
        for (std::int32_t i = i0; i < i1; ++i) {
            const double ox = std::min(i + 1.0, (x + 1) * rx) - std::max(double(i), x * rx);
            if (ox <= 0) continue;
            double c[4];
            ref_texel(src, i, j, c);
            sum += ox * oy * c[k];
            wsum += ox * oy;
        }
    }
    return sum / wsum;
}

}  // namespace

TEST_CASE("mip chains: sizes, box filter against double, normal maps renormalised") {
    test::Rng rng(0xB0B);
    CHECK(mip_level_count(1, 1) == 1);
    CHECK(mip_level_count(4096, 1) == 13);
    CHECK(mip_level_count(7, 5) == 3);
    CHECK(mip_level_count(8192, 8192) == kMaxMipLevels);
    CHECK(mip_chain_bytes(1, 1, TextureFormat::rgba8) == 0u);
    for (const auto& sz : {std::array<std::int32_t, 2>{16, 16}, {7, 5}, {4096, 1}, {1, 9}, {1, 1}}) {
        for (TextureFormat f : {TextureFormat::rgba8, TextureFormat::rgb8, TextureFormat::l8}) {
            const Tex t = random_texture(rng, sz[0], sz[1], f);
            const std::size_t bytes = mip_chain_bytes(sz[0], sz[1], f);
            std::vector<std::uint32_t> mem(bytes / 4 + 2, 0xA5A5A5A5u);
            MipChain chain;
            REQUIRE(build_mip_chain(t.view, mem.data(), bytes, MipContent::color, &chain) ==
                    Status::ok);
            CHECK(mem[bytes / 4] == 0xA5A5A5A5u);  // nothing past the stated size
            CHECK(chain.level_count == mip_level_count(sz[0], sz[1]));
            double worst = 0.0;
            for (std::int32_t l = 1; l < chain.level_count; ++l) {
                const TextureView& lv = chain.levels[l];
                CHECK(lv.width == std::max<std::int32_t>(1, sz[0] >> l));
                CHECK(lv.height == std::max<std::int32_t>(1, sz[1] >> l));
                for (std::int32_t y = 0; y < lv.height; ++y) {
                    for (std::int32_t x = 0; x < lv.width; ++x) {
                        double c[4];
                        ref_texel(lv, x, y, c);
                        for (int k = 0; k < 4; ++k) {
                            const double want = ref_box(chain.levels[l - 1], lv.width, lv.height, x, y, k);
                            worst = std::max(worst, std::fabs(c[k] - want));
                        }
                    }
                }
            }
            CHECK(worst <= 0.5 + 1e-3);  // rounded to nearest
        }
    }
    // Normal maps: random unit normals, every level decodes to unit length within encoding
    // error.
    std::vector<std::uint8_t> nm(32 * 32 * 3);
    for (std::size_t i = 0; i < 32 * 32; ++i) {
        double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(0.2, 1);
        const double l = std::sqrt(x * x + y * y + z * z);
        nm[3 * i] = encode_unorm8(float(x / l));
        nm[3 * i + 1] = encode_unorm8(float(y / l));
        nm[3 * i + 2] = encode_unorm8(float(z / l));
    }
    const TextureView base = make_texture_view(static_cast<const void*>(nm.data()), 32, 32, 0,
                                               TextureFormat::rgb8);
    std::vector<std::uint32_t> mem(mip_chain_bytes(32, 32, TextureFormat::rgb8) / 4);
    MipChain chain;
    REQUIRE(build_mip_chain(base, mem.data(), mem.size() * 4, MipContent::normal_map, &chain) ==
            Status::ok);
    double worst_len = 0.0;
    for (std::int32_t l = 1; l < chain.level_count; ++l) {
        for (std::int32_t y = 0; y < chain.levels[l].height; ++y) {
            for (std::int32_t x = 0; x < chain.levels[l].width; ++x) {
                const Texel8 c = fetch_texel(chain.levels[l], x, y);
                const double nx = decode_unorm8(c.r), ny = decode_unorm8(c.g), nz = decode_unorm8(c.b);
                worst_len = std::max(worst_len, std::fabs(std::sqrt(nx * nx + ny * ny + nz * nz) - 1.0));
            }
        }
    }
    MESSAGE("normal-map mip levels: max |length - 1| = " << worst_len);
    CHECK(worst_len <= 3.0 * 1.0 / 255.0 * 1.01);
    // Errors.
    CHECK(build_mip_chain(base, mem.data(), mem.size() * 4 - 1, MipContent::color, &chain) ==
          Status::buffer_too_small);
    CHECK(build_mip_chain(base, reinterpret_cast<std::uint8_t*>(mem.data()) + 1, mem.size() * 4,
                          MipContent::color, &chain) == Status::misaligned);
    CHECK(build_mip_chain(base, nullptr, mem.size() * 4, MipContent::color, &chain) ==
          Status::null_pointer);
    const TextureView l8 = make_texture_view(static_cast<const void*>(nm.data()), 32, 32, 0,
                                             TextureFormat::l8);
    CHECK(build_mip_chain(l8, mem.data(), mem.size() * 4, MipContent::normal_map, &chain) ==
          Status::unsupported_format);
}

TEST_CASE("level of detail from UV derivatives and mip sampling") {
    CHECK(mip_lod(64, 64, 1.0f / 64, 0.0f, 0.0f, 1.0f / 64) == doctest::Approx(0.0f));
    CHECK(mip_lod(64, 64, 4.0f / 64, 0.0f, 0.0f, 1.0f / 64) == doctest::Approx(2.0f));
    CHECK(mip_lod(64, 32, 0.0f, 0.0f, 0.0f, 8.0f / 32) == doctest::Approx(3.0f));
    CHECK(mip_lod(64, 64, 0.0f, 0.0f, 0.0f, 0.0f) == 0.0f);
    CHECK(mip_lod(64, 64, std::nanf(""), 0.0f, 0.0f, 0.0f) == 0.0f);
    CHECK(mip_lod(64, 64, 1e-12f, 0.0f, 0.0f, 0.0f) == -32.0f);
    // A chain of constant levels: level l filled with 10 * l (built by hand) shows which
    // level(s) a sample reads.
    std::vector<std::vector<std::uint8_t>> levels;
    MipChain chain;
    chain.level_count = mip_level_count(8, 8);
    for (std::int32_t l = 0; l < chain.level_count; ++l) {
        const std::int32_t s = 8 >> l;
        levels.emplace_back(static_cast<std::size_t>(s * s), static_cast<std::uint8_t>(10 * l));
    }
    for (std::int32_t l = 0; l < chain.level_count; ++l) {
        chain.levels[l] = make_texture_view(static_cast<const void*>(levels[std::size_t(l)].data()),
                                            8 >> l, 8 >> l, 0, TextureFormat::l8);
    }
    Sampler s{TextureFilter::bilinear, TextureWrap::repeat, TextureWrap::repeat, MipFilter::nearest};
    CHECK(nearest_mip_level(chain, 1.49f) == 1);
    CHECK(nearest_mip_level(chain, 1.5f) == 2);
    CHECK(nearest_mip_level(chain, 99.0f) == 3);
    // Found by the surface fuzzer: lods beyond int32 (and +Inf) used to reach a float->int cast.
    CHECK(nearest_mip_level(chain, 3.0e9f) == 3);
    CHECK(nearest_mip_level(chain, std::numeric_limits<float>::infinity()) == 3);
    CHECK(nearest_mip_level(chain, std::numeric_limits<float>::quiet_NaN()) == 0);
    CHECK(sample_mip(chain, s, 0.3f, 0.7f, std::numeric_limits<float>::infinity()).x * 255.0f ==
          doctest::Approx(30.0f));
    CHECK(sample_mip(chain, s, 0.3f, 0.7f, 1.6f).x * 255.0f == doctest::Approx(20.0f));
    s.mip = MipFilter::linear;
    CHECK(sample_mip(chain, s, 0.3f, 0.7f, 1.25f).x * 255.0f == doctest::Approx(12.5f));
    CHECK(sample_mip(chain, s, 0.3f, 0.7f, 10.0f).x * 255.0f == doctest::Approx(30.0f));
    CHECK(sample_mip(chain, s, 0.3f, 0.7f, -1.0f).x == 0.0f);
    s.mip = MipFilter::none;
    CHECK(sample_mip(chain, s, 0.3f, 0.7f, 2.0f).x == 0.0f);
}
