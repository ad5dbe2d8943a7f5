// Per-pixel kernels against the double-precision reference, bit-exactness across ISAs and
// thread counts, the non-uniform-scale case, variant selection and bad input.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "../../examples/demo/scene.h"
#include "../../lighting/src/perpixel/kernel_isa.h"
#include "perpixel_render_util.h"
#include "perpixel_test_util.h"
#include "pixlit/config.h"
#include "pixlit/core/color.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/render.h"
#include "pixlit/platform/cpu.h"
#if PIXLIT_HAVE_THREADS
#include "pixlit/platform/threads.h"
#endif

namespace pl = pixlit::lighting;
using namespace pixlit_test::pp;

namespace {

struct RungCase {
    pl::Path path;
    pl::Rung rung;
    int max_lsb;   // bound on quad-dir vs the reference (measured, with margin)
};

}  // namespace

TEST_CASE("perpixel: float exact is within 1 LSB of the reference at every pixel") {
    const demo::QuadScene kinds[] = {demo::QuadScene::dir, demo::QuadScene::spot, demo::QuadScene::dir_diffuse_only};
    for (demo::QuadScene kind : kinds) {
        demo::OwnedScene s;
        demo::build_quad_scene(s, kind, kW, kH);
        pl::RenderOptions ref_opt;
        ref_opt.path = pl::Path::reference;
        Image ref;
        if (!render_checked(s.scene, ref_opt, &ref)) continue;
        pl::RenderOptions o;
        o.path = pl::Path::texel_matrix;
        o.rung = pl::Rung::float_exact;
        Image img;
        if (render_checked(s.scene, o, &img)) {
            const Err e = compare(img, ref);
            MESSAGE("texel matrix float exact vs reference: max " << e.max_diff << " rmse " << e.rmse);
            CHECK(e.max_diff <= 1);
        }
        if (kind != demo::QuadScene::spot) {   // directional: surface-local is exact too
            o.path = pl::Path::surface_local;
            if (render_checked(s.scene, o, &img)) {
                const Err e = compare(img, ref);
                MESSAGE("surface-local float exact vs reference: max " << e.max_diff << " rmse " << e.rmse);
                CHECK(e.max_diff <= 1);
            }
        }
        // Something was drawn: the reference is not the clear colour everywhere.
        int lit = 0;
        for (std::size_t i = 0; i < ref.px.size(); i += 4) lit += ref.px[i] > 20 ? 1 : 0;
        CHECK(lit > kW * kH / 2);
    }
}

TEST_CASE("perpixel: each rung's error against the reference on quad-dir stays within its bound") {
    demo::OwnedScene s;
    demo::build_quad_scene(s, demo::QuadScene::dir, kW, kH);
    // Bounds in 8-bit units (measured on this scene at 128x96 and at the bare-metal 48x32,
    // with margin; texel-matrix cube map: 10 and 13), bilinear / nearest
    // normal-map filtering. The surface-local hardware rungs use the fetched normal as is,
    // as the GeForce2 did: bilinear filtering shortens it at the brick edges, which
    // dominates their error; with nearest filtering the renormalisation error shows.
    const RungCase cases[] = {
        {pl::Path::texel_matrix, pl::Rung::float_fast, 8},
        {pl::Path::texel_matrix, pl::Rung::cube_map, 16},
        {pl::Path::texel_matrix, pl::Rung::none, 100},
        {pl::Path::surface_local, pl::Rung::float_fast, 8},
        {pl::Path::surface_local, pl::Rung::cube_map, 100},
        {pl::Path::surface_local, pl::Rung::combiner_newton, 100},
        {pl::Path::surface_local, pl::Rung::register_combiners, 100},
        {pl::Path::surface_local, pl::Rung::none, 100},
    };
    const int nearest_bound[] = {5, 4, 3, 5, 3, 5, 5, 3};
    for (int fi = 0; fi < 2; ++fi) {
        pl::RenderOptions ref_opt;
        ref_opt.path = pl::Path::reference;
        ref_opt.filter = fi ? pl::TexFilter::nearest : pl::TexFilter::bilinear;
        Image ref;
        if (!render_checked(s.scene, ref_opt, &ref)) return;
        int ci = 0;
        for (const RungCase& c : cases) {
            pl::RenderOptions o = ref_opt;
            o.path = c.path;
            o.rung = c.rung;
            Image img;
            const int bound = fi ? nearest_bound[ci] : c.max_lsb;
            ++ci;
            if (!render_checked(s.scene, o, &img)) continue;
            const Err e = compare(img, ref);
            MESSAGE((std::string(fi ? "nearest " : "bilinear ") + pl::path_name(c.path) + " " + pl::rung_name(c.rung))
                    << ": max " << e.max_diff << " rmse " << e.rmse);
            CHECK(e.max_diff <= bound);
        }
    }
}

// Rung none on the texel matrix with one directional light and an infinite viewer takes the
// rows' dots with L and H as its varyings (texel_dots); with a second light it keeps the nine
// rows. The second light here has zero colour: it adds +0 to every sum, so the two images
// differ only where the dots' roundings move a byte.
TEST_CASE("perpixel: texel matrix, rung none: the texel-space dots draw the rows' image") {
    pl::VariantKey one;
    one.path = pl::Path::texel_matrix;
    one.rung = pl::Rung::none;
    one.light_count = 1;
    one.features = pl::kFeatSpecular | pl::kFeatNormalMap | pl::kFeatSelfShadow;
    pl::VariantKey two = one;
    two.light_count = 2;
    CHECK(pl::detail::texel_dots(one));   // the comparison needs one key of each form
    CHECK(!pl::detail::texel_dots(two));
    CHECK(pl::detail::layout_for(one).frame < 0);
    CHECK(pl::detail::layout_for(one).count == 8);
    CHECK(pl::detail::layout_for(two).frame >= 0);
    for (int scaled = 0; scaled < 2; ++scaled) {
        for (pl::TexFilter filter : {pl::TexFilter::nearest, pl::TexFilter::bilinear}) {
            demo::OwnedScene s;
            demo::build_quad_scene(s, demo::QuadScene::dir, kW, kH);
            // Non-uniform scale and a tilt: the rows are then neither unit nor orthogonal.
            if (scaled)
                s.objects[0].model = glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(1, 1, 0)) *
                                     glm::scale(glm::mat4(1.0f), glm::vec3(1.6f, 0.7f, 1.0f)) * s.objects[0].model;
            pl::RenderOptions o;
            o.path = pl::Path::texel_matrix;
            o.rung = pl::Rung::none;
            o.filter = filter;
            CHECK(pl::variant_for(s.scene, s.objects[0], o).light_count == 1);
            Image dots[pixlit::kIsaCount], rows;
            bool have[pixlit::kIsaCount] = {};
            for (int ii = 0; ii < pixlit::kIsaCount; ++ii) {
                o.isa = static_cast<pixlit::Isa>(ii);
                if (!pixlit::isa_supported(o.isa)) continue;
                if (!render_checked(s.scene, o, &dots[ii])) return;
                have[ii] = true;
            }
            pl::SceneLight zero = s.lights[0];
            zero.position_world = glm::vec4(0.3f, -0.5f, 0.8f, 0.0f);
            zero.ambient = zero.diffuse = zero.specular = glm::vec3(0.0f);
            s.lights.push_back(zero);
            s.scene.lights = s.lights.data();
            s.scene.light_count = 2;
            for (int ii = 0; ii < pixlit::kIsaCount; ++ii) {
                if (!have[ii]) continue;
                o.isa = static_cast<pixlit::Isa>(ii);
                if (!render_checked(s.scene, o, &rows)) return;
                const Err e = compare(dots[ii], rows);
                std::size_t moved = 0, lit = 0;
                for (std::size_t i = 0; i < rows.px.size(); ++i) {
                    moved += dots[ii].px[i] != rows.px[i] ? 1u : 0u;
                    lit += i % 4 != 3 && rows.px[i] > 20 ? 1u : 0u;
                }
                CAPTURE(ii);
                CAPTURE(scaled);
                MESSAGE("texel dots vs rows, isa " << ii << std::string(scaled ? " non-uniform" : " uniform") << ": max "
                                                   << e.max_diff << ", " << moved << " of " << rows.px.size() * 3 / 4
                                                   << " channels");
                CHECK(lit > rows.px.size() / 4);   // lit: the comparison is not of black images
                CHECK(e.max_diff <= 1);
                // The two forms' dots differ by a few ulp (about 2.4e-7 relative); the
                // specular exponent 24 amplifies that to about 6e-6, under 1e-3 of an 8-bit
                // step on a term of at most 128 steps. A channel moves only where its value
                // lies that close to a rounding boundary: about 0.1 % of the lit channels at
                // most, 0.5 % with margin (measured: 0 or 1 of 36,864).
                CHECK(moved * 200 <= rows.px.size() * 3 / 4);
            }
        }
    }
}

TEST_CASE("perpixel: non-uniform scale breaks surface-local, not the texel matrix") {
    // A sphere squashed to (2, 0.5, 1): object-space angles are not eye-space angles.
    SphereScene sph;
    build_sphere_scene(sph);
    pl::SceneObject& obj = sph.obj;
    const pl::Scene& scene = sph.scene;
    pl::RenderOptions o;
    o.self_shadow = false;
    Err err[2][2];   // [uniform, non-uniform][surface-local, texel matrix]
    for (int scaled = 0; scaled < 2; ++scaled) {
        obj.model = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 0, 1)) *
                    glm::scale(glm::mat4(1.0f), scaled ? glm::vec3(2.0f, 0.5f, 1.0f) : glm::vec3(1.2f));
        o.path = pl::Path::reference;
        Image ref;
        if (!render_checked(scene, o, &ref)) return;
        for (int p = 0; p < 2; ++p) {
            o.path = p == 0 ? pl::Path::surface_local : pl::Path::texel_matrix;
            o.rung = pl::Rung::float_exact;
            Image img;
            if (!render_checked(scene, o, &img)) return;
            err[scaled][p] = compare(img, ref);
            MESSAGE((std::string(scaled ? "non-uniform " : "uniform ") + pl::path_name(o.path)) << ": max "
                                                           << err[scaled][p].max_diff << " rmse " << err[scaled][p].rmse);
        }
    }
    CHECK(err[0][0].max_diff <= 1);   // uniform scale: both paths exact
    CHECK(err[0][1].max_diff <= 1);
    CHECK(err[1][1].max_diff <= 1);   // texel matrix: still exact
    CHECK(err[1][0].max_diff >= 16);  // surface-local: visibly wrong
    CHECK(err[1][0].rmse > 10.0 * (err[1][1].rmse + 0.01));
}

TEST_CASE("perpixel: attenuation and spot per pixel versus per vertex (quad-spot)") {
    demo::OwnedScene s;
    demo::build_quad_scene(s, demo::QuadScene::spot, kW, kH);
    pl::RenderOptions o;
    o.path = pl::Path::reference;
    Image ref;
    if (!render_checked(s.scene, o, &ref)) return;
    o.path = pl::Path::texel_matrix;
    Image per_pixel, per_vertex;
    o.per_pixel_attenuation = true;
    if (!render_checked(s.scene, o, &per_pixel)) return;
    o.per_pixel_attenuation = false;
    if (!render_checked(s.scene, o, &per_vertex)) return;
    const Err ep = compare(per_pixel, ref), ev = compare(per_vertex, ref);
    MESSAGE("texel matrix, attenuation+spot per pixel: max " << ep.max_diff << " rmse " << ep.rmse
            << "; per vertex: max " << ev.max_diff << " rmse " << ev.rmse);
    CHECK(ep.max_diff <= 1);
    CHECK(ev.rmse > ep.rmse);   // interpolating att * spot across the quad costs accuracy
    CHECK(ev.max_diff > 1);
}

TEST_CASE("perpixel: bad input returns a status and leaves the colour buffer untouched") {
    demo::OwnedScene s;
    demo::build_quad_scene(s, demo::QuadScene::dir, kW, kH);
    pl::RenderOptions o;
    std::vector<std::uint8_t> px(static_cast<std::size_t>(kW * kH * 4), 0xA5);
    const pixlit::ColorView cv = pixlit::make_color_view(px.data(), kW, kH, kW * 4, pixlit::PixelFormat::rgba8888);
    std::vector<std::uint8_t> ws(pl::render_workspace_bytes(s.scene, o, kW, kH));
    REQUIRE(!ws.empty());
    CHECK(pl::render(s.scene, o, cv, nullptr, nullptr, ws.size()) == pixlit::Status::null_pointer);
    CHECK(pl::render(s.scene, o, cv, nullptr, ws.data(), ws.size() / 2) == pixlit::Status::buffer_too_small);
    pl::Scene bad = s.scene;
    pl::SceneLight four[4] = {};
    bad.lights = four;
    bad.light_count = 4;
    CHECK(pl::render(bad, o, cv, nullptr, ws.data(), ws.size()) == pixlit::Status::too_many_lights);
    bad = s.scene;
    pl::SceneLight nan_light = s.lights[0];
    nan_light.position_world.x = std::nanf("");
    bad.lights = &nan_light;
    CHECK(pl::render(bad, o, cv, nullptr, ws.data(), ws.size()) == pixlit::Status::non_finite);
    pl::SceneLight bad_spot = s.lights[0];
    bad_spot.position_world.w = 1.0f;
    bad_spot.spot_cutoff_deg = 120.0f;
    bad.lights = &bad_spot;
    CHECK(pl::render(bad, o, cv, nullptr, ws.data(), ws.size()) == pixlit::Status::invalid_value);
    pl::SceneObject rgb = s.objects[0];
    rgb.normal_map.format = pixlit::TextureFormat::rgb8;
    bad = s.scene;
    bad.objects = &rgb;
    CHECK(pl::render(bad, o, cv, nullptr, ws.data(), ws.size()) == pixlit::Status::unsupported_format);
    // A key this build does not contain: named through missing_key.
    pl::SceneObject plain = s.objects[0];
    plain.normal_map = pixlit::TextureView{};
    plain.material.specular = glm::vec3(0.0f);
    bad = s.scene;
    bad.objects = &plain;
    pl::RenderOptions odd = o;
    odd.self_shadow = false;
    odd.rung = pl::Rung::none;
    pl::VariantKey missing;
    const pl::VariantKey want = pl::variant_for(bad, plain, odd);
    if (!pl::variant_compiled(want)) {
        CHECK(pl::render(bad, odd, cv, nullptr, ws.data(), ws.size(), &missing) == pixlit::Status::variant_not_compiled);
        CHECK(missing == want);
        char name[128];
        pl::format_variant_key(missing, name, sizeof name);
        CHECK(std::string(name).find("texel_matrix/none/L1[d]") == 0);
    }
    for (std::uint8_t v : px) REQUIRE(v == 0xA5);
}

TEST_CASE("perpixel: a frame rendered as two strips equals the whole frame") {
    demo::OwnedScene s;
    demo::build_quad_scene(s, demo::QuadScene::spot, kW, kH);
    pl::RenderOptions o;
    o.path = pl::Path::surface_local;
    o.rung = pl::Rung::combiner_newton;
    Image whole;
    if (!render_checked(s.scene, o, &whole)) return;
    std::vector<std::uint8_t> strips(whole.px.size(), 0);
    const std::int32_t split = kH / 2 + 3;
    for (int part = 0; part < 2; ++part) {
        const std::int32_t y0 = part ? split : 0, h = part ? kH - split : split;
        std::vector<std::uint8_t> px(static_cast<std::size_t>(kW * h * 4));
        std::vector<std::uint32_t> depth(static_cast<std::size_t>(kW * h));
        pixlit::ColorView cv = pixlit::make_color_view(px.data(), kW, h, kW * 4, pixlit::PixelFormat::rgba8888);
        pixlit::DepthView dv = pixlit::make_depth_view(depth.data(), kW, h, kW * 4, pixlit::DepthFormat::d32);
        cv.origin_y = y0;
        dv.origin_y = y0;
        pixlit::clear(cv, pixlit::Rgba8{0, 0, 0, 255});
        pixlit::clear(dv, 1.0f);
        pl::RenderOptions so = o;
        so.frame_width = kW;
        so.frame_height = kH;
        std::vector<std::uint8_t> ws(pl::render_workspace_bytes(s.scene, so, kW, h));
        REQUIRE(pl::render(s.scene, so, cv, &dv, ws.data(), ws.size()) == pixlit::Status::ok);
        std::memcpy(&strips[static_cast<std::size_t>(y0 * kW * 4)], px.data(), px.size());
    }
    CHECK(strips == whole.px);
}


TEST_CASE("perpixel: a small workspace (vertex chunks, short flushes) draws the default bytes") {
    SphereScene s;
    build_sphere_scene(s);
    s.obj.model = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(1, 1, 0));
    struct PathRung {
        pl::Path path;
        pl::Rung rung;
    };
    const PathRung cases[] = {{pl::Path::texel_matrix, pl::Rung::float_exact},
                              {pl::Path::surface_local, pl::Rung::combiner_newton},
                              {pl::Path::per_vertex, pl::Rung::float_exact}};
    const std::int32_t flushes[] = {1, 7, 0};
    int ran = 0;   // builds with a few variants compile the texel-matrix key only
    for (const PathRung& pr : cases) {
        pl::RenderOptions o;
        o.path = pr.path;
        o.rung = pr.rung;
        Image whole;
        if (!render_checked(s.scene, o, &whole)) continue;
        ++ran;
        const std::size_t whole_bytes = pl::render_workspace_bytes(s.scene, o, kW, kH);
        const std::uint32_t nv = s.mesh.vertex_count;
        REQUIRE(nv > 200u);
        // Chunks hold at most 96 slots: below, at and above that, and one short of the mesh.
        const std::uint32_t slots[] = {3, 4, 5, 50, 96, 97, 200, nv - 1};
        std::size_t smallest = whole_bytes;
        for (std::uint32_t vs : slots)
            for (std::int32_t tpf : flushes) {
                pl::RenderOptions so = o;
                so.vertex_slots = vs;
                so.triangles_per_flush = tpf;
                const std::size_t bytes = pl::render_workspace_bytes(s.scene, so, kW, kH);
                CHECK(bytes < whole_bytes);
                smallest = bytes < smallest ? bytes : smallest;
                const Image img = render_image(s.scene, so);
                REQUIRE(img.status == pixlit::Status::ok);
                INFO("path " << static_cast<int>(pr.path) << " slots " << vs << " triangles per flush " << tpf);
                CHECK(img.px == whole.px);
            }
        MESSAGE("workspace: default " << whole_bytes << " B, smallest " << smallest << " B");
        CHECK(smallest * 20 < whole_bytes);
    }
    CHECK(ran >= 1);
    // Out of range: no workspace size, and render() returns a status without drawing.
    std::vector<std::uint8_t> ws(pl::render_workspace_bytes(s.scene, pl::RenderOptions{}, kW, kH));
    std::vector<std::uint8_t> px(static_cast<std::size_t>(kW * kH * 4), 7);
    const pixlit::ColorView cv = pixlit::make_color_view(px.data(), kW, kH, kW * 4, pixlit::PixelFormat::rgba8888);
    const auto rejected = [&](const pl::RenderOptions& bad) {
        CHECK(pl::render_workspace_bytes(s.scene, bad, kW, kH) == 0u);
        CHECK(pl::render(s.scene, bad, cv, nullptr, ws.data(), ws.size()) == pixlit::Status::invalid_value);
    };
    pl::RenderOptions bad;
    bad.vertex_slots = 2;
    rejected(bad);
    bad.vertex_slots = 0;
    bad.triangles_per_flush = -1;
    rejected(bad);
    bad.triangles_per_flush = pl::kMaxTrianglesPerFlush + 1;
    rejected(bad);
    CHECK(std::all_of(px.begin(), px.end(), [](std::uint8_t b) { return b == 7; }));
}
