// Per-pixel float kernels: the integer-exponent lane pow against double, trilinear filtering
// (mip chains from sampling.h) against the double-precision reference, its ISA/thread
// independence, and render()'s validation of mip chains.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "perpixel_render_util.h"
#include "pixlit/config.h"
#include "pixlit/lighting/sampling.h"
#include "pixlit/platform/cpu.h"
#include "../../examples/demo/scene.h"

namespace pixlit {
namespace lighting {
namespace detail {
void kernel_pow_int_scalar(const float* x, std::int32_t n, float* out, int count) noexcept;
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit

namespace {

namespace pl = pixlit::lighting;
using pixlit_test::pp::Image;
using pixlit_test::pp::compare;

TEST_CASE("pow_int_lanes: relative error <= (n - 1) 2^-24 (1 + n 2^-24) for every exponent 1..128") {
    std::mt19937 rng(20261212u);
    std::uniform_real_distribution<float> d01(0.0f, 1.0f);
    std::vector<float> x;
    for (float e : {0.0f, 1.0f, 0.5f, 0.999999940f, 1e-3f, 0.7f, 0.9f, 0.99f}) x.push_back(e);
#if PIXLIT_BARE_METAL
    const int n_random = 200;
#else
    const int n_random = 4000;
#endif
    for (int i = 0; i < n_random; ++i) x.push_back(d01(rng));
    // Values near 1, where the highlights are.
    for (int i = 0; i < n_random; ++i) x.push_back(1.0f - d01(rng) * 0.05f);
    std::vector<float> y(x.size());
    double worst_ratio = 0.0;
    for (std::int32_t n = 1; n <= 128; ++n) {
        pixlit::lighting::detail::kernel_pow_int_scalar(x.data(), n, y.data(), static_cast<int>(x.size()));
        const double u = std::ldexp(1.0, -24);
        const double bound = (n - 1) * u * (1.0 + n * u);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double ref = std::pow(static_cast<double>(x[i]), n);
            const double got = static_cast<double>(y[i]);
            if (ref < std::ldexp(1.0, -126)) {
                REQUIRE(std::fabs(got - ref) <= std::ldexp(1.0, -126));
                continue;
            }
            const double rel = std::fabs(got - ref) / ref;
            if (n > 1 && rel / bound > worst_ratio) worst_ratio = rel / bound;
            if (rel > bound) {
                CAPTURE(n);
                CAPTURE(x[i]);
                REQUIRE(rel <= bound);
            }
        }
    }
    MESSAGE("pow_int_lanes: worst error / bound = " << worst_ratio);
}

// The benchmark's quad-dir scene, rendered small enough that the 256x256 map minifies (lod
// about 2.7 at 128x96, 4.1 at 48x32) and the chain is used.
struct MippedQuad {
    demo::OwnedScene s;
    std::vector<std::uint32_t> memory;
    pixlit::MipChain chain;
    explicit MippedQuad(demo::QuadScene kind, std::int32_t w = pixlit_test::pp::kW, std::int32_t h = pixlit_test::pp::kH) {
        demo::build_quad_scene(s, kind, w, h);
        const pixlit::TextureView nm = s.objects[0].normal_map;
        memory.assign(pixlit::mip_chain_bytes(nm.width, nm.height, nm.format) / 4u + 1u, 0u);
        REQUIRE(pixlit::build_mip_chain(nm, memory.data(), memory.size() * 4u, pixlit::MipContent::normal_map,
                                        &chain) == pixlit::Status::ok);
        s.objects[0].normal_map_mips = &chain;
    }
};

pl::RenderOptions trilinear(pl::Path path) {
    pl::RenderOptions o;
    o.path = path;
    o.rung = pl::Rung::float_exact;
    o.filter = pl::TexFilter::trilinear;
    o.isa = pixlit::Isa::scalar;
    return o;
}

TEST_CASE("trilinear: float_exact within 1 LSB of the double reference, and the chain is used") {
    for (demo::QuadScene kind : {demo::QuadScene::dir, demo::QuadScene::spot}) {
        MippedQuad q(kind);
        Image ref, tm, sl, bil;
        if (!pixlit_test::pp::render_checked(q.s.scene, trilinear(pl::Path::reference), &ref)) continue;
        if (pixlit_test::pp::render_checked(q.s.scene, trilinear(pl::Path::texel_matrix), &tm)) {
            const auto e = compare(tm, ref);
            MESSAGE("trilinear texel_matrix float_exact vs reference: max " << e.max_diff << " rmse " << e.rmse);
            CHECK(e.max_diff <= 1);
        }
        if (kind == demo::QuadScene::dir &&
            pixlit_test::pp::render_checked(q.s.scene, trilinear(pl::Path::surface_local), &sl)) {
            const auto e = compare(sl, ref);
            MESSAGE("trilinear surface_local float_exact vs reference: max " << e.max_diff << " rmse " << e.rmse);
            CHECK(e.max_diff <= 1);
        }
        // The same draw without the chain reads level 0 bilinearly: visibly different at
        // this minification.
        pl::RenderOptions b = trilinear(pl::Path::reference);
        q.s.objects[0].normal_map_mips = nullptr;
        REQUIRE(pixlit_test::pp::render_checked(q.s.scene, b, &bil));
        CHECK(compare(bil, ref).max_diff > 8);
        b.filter = pl::TexFilter::bilinear;
        Image bil2;
        REQUIRE(pixlit_test::pp::render_checked(q.s.scene, b, &bil2));
        CHECK(compare(bil, bil2).max_diff == 0);
    }
}

// The float kernels reorder their arithmetic for a shorter dependency chain (n scaled by
// 1 / |n| after its dot products, the texel-matrix decode folded into the transform,
// bilinear as four weighted taps): each step states an error far below an 8-bit step
// (< 1e-6 relative, < 3e-5 of a step), so against the double reference only values within
// that distance of a rounding boundary may move, by one step. The check is on the share of
// such pixels (RMSE^2 bounds it), every filter, both paths, every ISA this CPU runs: a
// wrong weight, tap or term would move most pixels.
TEST_CASE("float_exact: the reordered float arithmetic stays within 1 LSB, on almost no pixels") {
    for (demo::QuadScene kind : {demo::QuadScene::dir, demo::QuadScene::spot}) {
        MippedQuad q(kind);
        for (pl::TexFilter f : {pl::TexFilter::nearest, pl::TexFilter::bilinear, pl::TexFilter::trilinear}) {
            pl::RenderOptions ro = trilinear(pl::Path::reference);
            ro.filter = f;
            Image ref;
            if (!pixlit_test::pp::render_checked(q.s.scene, ro, &ref)) continue;
            for (pl::Path path : {pl::Path::texel_matrix, pl::Path::surface_local}) {
                // Surface-local interpolates att x spot per vertex: only quad-dir is exact there.
                if (path == pl::Path::surface_local && kind == demo::QuadScene::spot) continue;
                for (pixlit::Isa isa : {pixlit::Isa::scalar, pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::avx512, pixlit::Isa::neon}) {
                    if (!pixlit::isa_supported(isa)) continue;
                    pl::RenderOptions o = trilinear(path);
                    o.filter = f;
                    o.isa = isa;
                    Image img;
                    if (!pixlit_test::pp::render_checked(q.s.scene, o, &img)) continue;
                    const auto e = compare(img, ref);
                    if (isa == pixlit::Isa::scalar)
                        MESSAGE("float_exact scene " << static_cast<int>(kind) << " filter " << static_cast<int>(f)
                                                     << " path " << static_cast<int>(path) << ": max " << e.max_diff
                                                     << " rmse " << e.rmse);
                    CAPTURE(static_cast<int>(kind));
                    CAPTURE(static_cast<int>(f));
                    CAPTURE(static_cast<int>(path));
                    CAPTURE(static_cast<int>(isa));
                    CHECK(e.max_diff <= 1);
                    // rmse^2 = share of channels one step off: at most 1 in 400.
                    CHECK(e.rmse * e.rmse <= 1.0 / 400.0);
                }
            }
        }
    }
}

TEST_CASE("trilinear: the same bytes on every ISA this CPU runs and on 1 or 2 threads") {
    for (demo::QuadScene kind : {demo::QuadScene::dir, demo::QuadScene::spot}) {
        MippedQuad q(kind);
        for (pl::Path path : {pl::Path::texel_matrix, pl::Path::surface_local}) {
            pl::RenderOptions o = trilinear(path);
            Image base;
            if (!pixlit_test::pp::render_checked(q.s.scene, o, &base)) continue;
            for (pixlit::Isa isa : {pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::avx512, pixlit::Isa::neon}) {
                if (!pixlit::isa_supported(isa)) continue;
                o.isa = isa;
                Image other;
                REQUIRE(pixlit_test::pp::render_checked(q.s.scene, o, &other));
                CAPTURE(static_cast<int>(isa));
                CHECK(compare(other, base).max_diff == 0);
            }
        }
    }
}

// Both paths, trilinear: every SIMD kernel this CPU runs gives the scalar kernel's bytes.
void trilinear_isas_match_scalar(const MippedQuad& q, std::int32_t w, std::int32_t h) {
    for (pl::Path path : {pl::Path::texel_matrix, pl::Path::surface_local}) {
        pl::RenderOptions o = trilinear(path);
        Image base;
        if (!pixlit_test::pp::render_checked(q.s.scene, o, &base, w, h)) continue;
        for (pixlit::Isa isa : {pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::avx512, pixlit::Isa::neon}) {
            if (!pixlit::isa_supported(isa)) continue;
            o.isa = isa;
            const Image other = pixlit_test::pp::render_image(q.s.scene, o, w, h);
            REQUIRE(other.status == pixlit::Status::ok);
            CAPTURE(w);
            CAPTURE(static_cast<int>(path));
            CAPTURE(static_cast<int>(isa));
            CHECK(compare(other, base).max_diff == 0);
        }
    }
}

// Near lod 0 (quad-dir: about +0.3 at 640x360, 0 at 800x450, -0.3 at 960x540, -1.3 at
// 1920x1080) the SIMD kernels skip the per-lane lod on chunks of rows whose planes prove
// magnification (row_facts); the scalar kernel always forms it. A proof that held where a
// lane minifies would read level 0 there instead of the blend: other bytes than scalar's.
TEST_CASE("trilinear near lod 0: the SIMD kernels' per-chunk magnification proof gives scalar's bytes") {
    const std::int32_t sizes[][2] = {{640, 360}, {800, 450}, {960, 540}};
    for (const auto& wh : sizes) {
        MippedQuad q(demo::QuadScene::dir, wh[0], wh[1]);
        trilinear_isas_match_scalar(q, wh[0], wh[1]);
    }
}

// quad-dir faces the eye, so its lod is the same on every pixel and every SIMD block sits
// on one level (fetch_float_blend's uniform path). Tilted away from the eye the lod grows
// from the near edge to the far one, so some blocks straddle two levels (the general path
// that samples every level from the block's lowest to its highest + 1: 112 of the 11,184
// AVX2 texel-matrix blocks of this test, counted with callgrind). Either way each lane's
// bytes must be scalar's, whose one-lane blocks never straddle.
TEST_CASE("trilinear on a tilted quad: blocks across a level boundary give scalar's bytes") {
    const std::int32_t sizes[][2] = {{320, 180}, {128, 96}, {16, 12}, {8, 6}};
    for (const auto& wh : sizes) {
        MippedQuad q(demo::QuadScene::dir, wh[0], wh[1]);
        q.s.objects[0].model = glm::rotate(glm::mat4(1.0f), 0.9f, glm::vec3(1.0f, 0.0f, 0.0f)) *
                               glm::scale(glm::mat4(1.0f), glm::vec3(1.05f));
        trilinear_isas_match_scalar(q, wh[0], wh[1]);
    }
}

// The SIMD texel-matrix kernels skip the self-shadow test on chunks of rows whose planes
// prove it passes for every lane (row_facts, self_shadow_saturates); the scalar kernel always
// runs it (rung none: the clamp of 8 L . N to 1, self_shadow_unit). quad-dir's flat quad
// has L . N = L.z and the test passes where 8 L.z >= |N| sqrt(1 + 2^-10) (none: 8 L.z >= 1):
// light directions on both sides of that edge (and grazing or behind) must give scalar's
// bytes.
TEST_CASE("self-shadow near saturation: the SIMD kernels' per-chunk proof gives scalar's bytes") {
    const float lz[] = {-0.2f, 0.0f, 0.05f, 0.12f, 0.1249f, 0.125f, 0.12506f, 0.1251f, 0.126f, 0.13f, 0.5f};
    for (float z : lz) {
        MippedQuad q(demo::QuadScene::dir);
        q.s.lights[0].position_world = glm::vec4(std::sqrt(1.0f - z * z), 0.0f, z, 0.0f);
        for (pl::TexFilter filter : {pl::TexFilter::nearest, pl::TexFilter::trilinear}) {
            for (pl::Rung rung : {pl::Rung::float_exact, pl::Rung::float_fast, pl::Rung::cube_map, pl::Rung::none}) {
                pl::RenderOptions o = trilinear(pl::Path::texel_matrix);
                o.filter = filter;
                o.rung = rung;
                Image base;
                if (!pixlit_test::pp::render_checked(q.s.scene, o, &base)) continue;
                for (pixlit::Isa isa : {pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::avx512, pixlit::Isa::neon}) {
                    if (!pixlit::isa_supported(isa)) continue;
                    o.isa = isa;
                    const Image other = pixlit_test::pp::render_image(q.s.scene, o);
                    REQUIRE(other.status == pixlit::Status::ok);
                    CAPTURE(z);
                    CAPTURE(static_cast<int>(filter));
                    CAPTURE(static_cast<int>(rung));
                    CAPTURE(static_cast<int>(isa));
                    CHECK(compare(other, base).max_diff == 0);
                }
            }
        }
    }
}

TEST_CASE("render: a mip chain that does not belong to its texture is refused before drawing") {
    MippedQuad q(demo::QuadScene::dir);
    pl::RenderOptions o = trilinear(pl::Path::texel_matrix);
    o.isa = pixlit::best_isa();
    pixlit::MipChain bad = q.chain;
    q.s.objects[0].normal_map_mips = &bad;
    bad.levels[0].data = q.memory.data();   // level 0 is not the normal map
    CHECK(pixlit_test::pp::render_image(q.s.scene, o).status == pixlit::Status::invalid_value);
    bad = q.chain;
    bad.level_count = 0;
    CHECK(pixlit_test::pp::render_image(q.s.scene, o).status == pixlit::Status::invalid_value);
    bad = q.chain;
    bad.levels[2].height += 1;   // not the halving of level 1
    CHECK(pixlit_test::pp::render_image(q.s.scene, o).status == pixlit::Status::invalid_size);
    bad = q.chain;
    bad.levels[1].data = nullptr;
    CHECK(pixlit_test::pp::render_image(q.s.scene, o).status == pixlit::Status::null_pointer);
    bad = q.chain;
    const pixlit::TextureView nm = q.s.objects[0].normal_map;
    q.s.objects[0].normal_map = pixlit::TextureView{};
    CHECK(pixlit_test::pp::render_image(q.s.scene, o).status == pixlit::Status::invalid_value);
    q.s.objects[0].normal_map = nm;
    CHECK(pixlit_test::pp::render_image(q.s.scene, o).status == pixlit::Status::ok);
}

}  // namespace

namespace {

// The "tests" variant set's textured key: one positional light with attenuation, specular,
// local viewer, normal map and base texture (per-vertex attenuation, no self-shadowing),
// both textures with chains.
struct TexturedQuad {
    MippedQuad q{demo::QuadScene::dir};
    demo::OwnedTexture colors = demo::brick_colors(128);
    std::vector<std::uint32_t> memory;
    pixlit::MipChain chain;
    TexturedQuad() {
        const pixlit::TextureView c = colors.view();
        memory.assign(pixlit::mip_chain_bytes(c.width, c.height, c.format) / 4u + 1u, 0u);
        REQUIRE(pixlit::build_mip_chain(c, memory.data(), memory.size() * 4u, pixlit::MipContent::color, &chain) ==
                pixlit::Status::ok);
        pl::SceneObject& o = q.s.objects[0];
        o.base_texture = c;
        o.base_texture_mips = &chain;
        q.s.lights[0].position_world = glm::vec4(0.3f, 0.4f, 1.5f, 1.0f);
        q.s.lights[0].k1 = 0.2f;
        q.s.scene.local_viewer = true;
    }
};

pl::RenderOptions textured(pl::Path path, pl::TexFilter f) {
    pl::RenderOptions o = trilinear(path);
    o.filter = f;
    o.self_shadow = false;
    o.per_pixel_attenuation = false;
    return o;
}

TEST_CASE("trilinear with a base texture: kernels agree across ISAs, and with the reference as bilinear does") {
    TexturedQuad t;
    const pl::Scene& sc = t.q.s.scene;
    for (pl::Path path : {pl::Path::texel_matrix, pl::Path::surface_local}) {
        Image tri, ref_tri, bil, ref_bil;
        if (!pixlit_test::pp::render_checked(sc, textured(path, pl::TexFilter::trilinear), &tri)) continue;
        REQUIRE(pixlit_test::pp::render_checked(sc, textured(pl::Path::reference, pl::TexFilter::trilinear), &ref_tri));
        REQUIRE(pixlit_test::pp::render_checked(sc, textured(path, pl::TexFilter::bilinear), &bil));
        REQUIRE(pixlit_test::pp::render_checked(sc, textured(pl::Path::reference, pl::TexFilter::bilinear), &ref_bil));
        // The per-vertex attenuation is the dominant error in both settings; the filtering
        // adds at most a rounding step.
        const auto et = compare(tri, ref_tri), eb = compare(bil, ref_bil);
        MESSAGE(std::string(pl::path_name(path)) << " textured: trilinear max " << et.max_diff << " rmse " << et.rmse
                                    << ", bilinear max " << eb.max_diff << " rmse " << eb.rmse);
        CHECK(et.max_diff <= eb.max_diff + 1);
        CHECK(et.rmse <= eb.rmse + 0.05);
        CHECK(compare(ref_tri, ref_bil).max_diff > 4);   // the chains are read
        pl::RenderOptions o = textured(path, pl::TexFilter::trilinear);
        for (pixlit::Isa isa : {pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::avx512, pixlit::Isa::neon}) {
            if (!pixlit::isa_supported(isa)) continue;
            o.isa = isa;
            Image other;
            REQUIRE(pixlit_test::pp::render_checked(sc, o, &other));
            CHECK(compare(other, tri).max_diff == 0);
        }
    }
}

}  // namespace
