// Normal-map decode to float and Q1_15, generation from height maps, procedural maps.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "pixlit/core/procedural.h"
#include "pixlit/lighting/normal_map.h"
#include "rng.h"

using namespace pixlit;

TEST_CASE("normal decode to float and Q1_15 within the stated bounds, exhaustively") {
    double worst_q15 = 0.0;
    for (int b = 0; b < 256; ++b) {
        const auto u = static_cast<std::uint8_t>(b);
        const double exact = (2.0 * b - 255.0) / 255.0;
        CHECK(static_cast<double>(decode_unorm8(u)) == doctest::Approx(exact).epsilon(1e-7));
        const Q1_15 q = decode_unorm8_q15(u);
        worst_q15 = std::max(worst_q15, std::fabs(q.to_double() - exact));
        // Nearest, ties up, saturated at the top.
        const double want = std::min(32767.0, std::floor(exact * 32768.0 + 0.5));
        CHECK(static_cast<double>(q.raw) == want);
    }
    CHECK(worst_q15 <= std::ldexp(1.0, -15) + 1e-12);
    CHECK(decode_unorm8_q15(0).raw == -32768);
    CHECK(decode_unorm8_q15(255).raw == 32767);
    const NormalQ15 n = decode_normal_q15(Texel8{128, 0, 255, 255});
    CHECK(n.x.raw == 129);  // 1/255 * 32768 = 128.5 -> 129
    CHECK(n.y.raw == -32768);
    // Encode/decode of unit vectors: length within 1 +- 0.0068, direction within 0.5 degrees.
    test::Rng rng(4);
    double worst_len = 0.0, worst_angle = 0.0;
    for (int i = 0; i < 20000; ++i) {
        const glm::vec3 v = glm::normalize(glm::vec3(rng.uniformf(-1, 1), rng.uniformf(-1, 1),
                                                     rng.uniformf(-1, 1)) + glm::vec3(1e-3f));
        const glm::vec3 d = decode_normal(encode_normal(v));
        worst_len = std::max(worst_len, double(std::fabs(glm::length(d) - 1.0f)));
        const glm::vec3 u = decode_normal_unit(encode_normal(v));
        worst_angle = std::max(worst_angle, double(std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v))));
    }
    MESSAGE("encoded unit normals: max |len - 1| " << worst_len << ", max angle " << worst_angle << " rad");
    CHECK(worst_len <= 0.0068);
    CHECK(worst_angle <= 0.0087);
    CHECK(decode_normal_unit(Texel8{0, 0, 0, 0}) != glm::vec3(0.0f));
}

TEST_CASE("normal maps from height maps: flat, ramps, wrap, Sobel, errors") {
    const std::int32_t w = 8, h = 6;
    std::vector<std::uint8_t> height(static_cast<std::size_t>(w * h));
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w * h * 3), 0);
    const TextureView hv = make_texture_view(static_cast<const void*>(height.data()), w, h, 0,
                                             TextureFormat::l8);
    const MutableTextureView ov = make_texture_view(static_cast<void*>(out.data()), w, h, 0,
                                                    TextureFormat::rgb8);
    // Flat: every normal is +z (128, 128, 255).
    for (auto& b : height) b = 77;
    for (HeightFilter f : {HeightFilter::central_difference, HeightFilter::sobel}) {
        REQUIRE(normal_map_from_height(hv, ov, 4.0f, TextureWrap::repeat, f) == Status::ok);
        for (std::size_t i = 0; i < out.size(); i += 3) {
            CHECK(out[i] == 128);
            CHECK(out[i + 1] == 128);
            CHECK(out[i + 2] == 255);
        }
    }
    // A ramp along x rising 10 per texel: interior slope 10/255 per texel, normal tilts to -x.
    for (std::int32_t y = 0; y < h; ++y) {
        for (std::int32_t x = 0; x < w; ++x) height[std::size_t(y * w + x)] = std::uint8_t(10 * x);
    }
    const float bump = 8.0f;
    for (HeightFilter f : {HeightFilter::central_difference, HeightFilter::sobel}) {
        REQUIRE(normal_map_from_height(hv, ov, bump, TextureWrap::clamp, f) == Status::ok);
        const glm::vec3 want = glm::normalize(glm::vec3(-bump * 10.0f / 255.0f, 0.0f, 1.0f));
        for (std::int32_t y = 0; y < h; ++y) {
            for (std::int32_t x = 1; x < w - 1; ++x) {
                const std::uint8_t* p = &out[std::size_t((y * w + x) * 3)];
                CHECK(p[0] == encode_unorm8(want.x));
                CHECK(p[1] == 128);
                CHECK(p[2] == encode_unorm8(want.z));
            }
            // Clamped edge: one-sided half slope.
            const glm::vec3 edge = glm::normalize(glm::vec3(-bump * 5.0f / 255.0f, 0.0f, 1.0f));
            CHECK(out[std::size_t(y * w * 3)] == encode_unorm8(edge.x));
        }
    }
    // Repeat: the wrap-around jump from 70 to 0 gives the edge texels a strong +x tilt.
    REQUIRE(normal_map_from_height(hv, ov, bump, TextureWrap::repeat) == Status::ok);
    CHECK(out[0] > 128);
    // rg8 and rgba8 outputs; errors.
    std::vector<std::uint8_t> rg(static_cast<std::size_t>(w * h * 2));
    const MutableTextureView rgv = make_texture_view(static_cast<void*>(rg.data()), w, h, 0,
                                                     TextureFormat::rg8);
    CHECK(normal_map_from_height(hv, rgv, bump, TextureWrap::clamp) == Status::ok);
    CHECK(rg[2 * 3] == out[3 * 3]);
    const MutableTextureView small = make_texture_view(static_cast<void*>(out.data()), w - 1, h, 0,
                                                       TextureFormat::rgb8);
    CHECK(normal_map_from_height(hv, small, 1.0f, TextureWrap::clamp) == Status::invalid_size);
    const MutableTextureView l8 = make_texture_view(static_cast<void*>(out.data()), w, h, 0,
                                                    TextureFormat::l8);
    CHECK(normal_map_from_height(hv, l8, 1.0f, TextureWrap::clamp) == Status::unsupported_format);
    CHECK(normal_map_from_height(hv, ov, std::nanf(""), TextureWrap::clamp) == Status::non_finite);
    TextureView null_h = hv;
    null_h.data = nullptr;
    CHECK(normal_map_from_height(null_h, ov, 1.0f, TextureWrap::clamp) == Status::null_pointer);
}

TEST_CASE("procedural maps are deterministic, tile, and agree with height-derived normals") {
    const ProceduralSpec specs[] = {
        {ProceduralPattern::bricks, 4, 8, 0.15f, 1, 1},
        {ProceduralPattern::bumps, 3, 3, 0.4f, 1, 1},
        {ProceduralPattern::noise, 4, 4, 0.5f, 5, 1234},
    };
    for (const ProceduralSpec& s : specs) {
        REQUIRE(validate(s) == Status::ok);
        std::vector<std::uint8_t> a(64 * 32), b(64 * 32, 1);
        const MutableTextureView av = make_texture_view(static_cast<void*>(a.data()), 64, 32, 0,
                                                        TextureFormat::l8);
        const MutableTextureView bv = make_texture_view(static_cast<void*>(b.data()), 64, 32, 0,
                                                        TextureFormat::l8);
        REQUIRE(generate_height_map(s, av) == Status::ok);
        REQUIRE(generate_height_map(s, bv) == Status::ok);
        CHECK(a == b);
        std::uint8_t lo = 255, hi = 0;
        for (std::uint8_t x : a) {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        CHECK(hi - lo > 100);  // the pattern actually varies
        // Periodic with period 1.
        for (float u : {0.1f, 0.37f, 0.9f}) {
            CHECK(procedural_height(s, u, 0.3f) == doctest::Approx(procedural_height(s, u + 1.0f, 0.3f)).epsilon(1e-4));
            CHECK(procedural_height(s, u, 0.3f) == doctest::Approx(procedural_height(s, u, -0.7f)).epsilon(1e-4));
        }
        // Normal map from the continuous height vs from the quantised height map: same
        // directions within the quantisation's slope error.
        std::vector<std::uint8_t> n1(64 * 32 * 3), n2(64 * 32 * 3);
        const MutableTextureView n1v = make_texture_view(static_cast<void*>(n1.data()), 64, 32, 0,
                                                         TextureFormat::rgb8);
        const MutableTextureView n2v = make_texture_view(static_cast<void*>(n2.data()), 64, 32, 0,
                                                         TextureFormat::rgb8);
        REQUIRE(generate_normal_map(s, 2.0f, n1v) == Status::ok);
        REQUIRE(normal_map_from_height(av.view(), n2v, 2.0f, TextureWrap::repeat) == Status::ok);
        double worst = 0.0;
        for (std::size_t i = 0; i < n1.size(); ++i) worst = std::max(worst, std::fabs(double(n1[i]) - n2[i]));
        // Height bytes are off by <= 1/2 step each, so the slope by <= 2/255 * 2 = 0.0078
        // per texel; at bump 2 this moves an encoded component by <= 2 steps, +1 rounding.
        CHECK(worst <= 3.0);
    }
    ProceduralSpec bad = specs[0];
    bad.feature = 0.0f;
    CHECK(validate(bad) == Status::invalid_value);
    bad = specs[2];
    bad.octaves = 13;
    CHECK(validate(bad) == Status::invalid_size);
    bad.cells_x = 0;
    CHECK(validate(bad) == Status::invalid_size);
    std::vector<std::uint8_t> tiny(4);
    const MutableTextureView l8 = make_texture_view(static_cast<void*>(tiny.data()), 2, 2, 0,
                                                    TextureFormat::l8);
    CHECK(generate_normal_map(specs[0], 1.0f, l8) == Status::unsupported_format);
}
