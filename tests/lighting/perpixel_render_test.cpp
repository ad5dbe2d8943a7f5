// Per-pixel kernels against the double-precision reference, bit-exactness across ISAs and
// thread counts, the non-uniform-scale case, variant selection and bad input.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "../../examples/demo/scene.h"
#include "perpixel_test_util.h"
#include "pixlit/config.h"
#include "pixlit/core/color.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/render.h"
#include "pixlit/platform/cpu.h"
#if PIXLIT_HAVE_THREADS
#include "pixlit/platform/threads.h"
#endif

namespace pixlit {
namespace lighting {
namespace detail {
// The kernel's lane pow (scalar build), exported for its error bound (kernel_isa.h).
void kernel_pow_scalar(const float* x, float e, float* out, int n) noexcept;
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit

namespace pl = pixlit::lighting;

namespace {

#if PIXLIT_BARE_METAL
constexpr std::int32_t kW = 48, kH = 32;
#else
constexpr std::int32_t kW = 128, kH = 96;
#endif

struct Image {
    std::vector<std::uint8_t> px;
    pixlit::Status status = pixlit::Status::ok;
};

Image render_image(const pl::Scene& scene, pl::RenderOptions opt, std::int32_t w = kW, std::int32_t h = kH) {
    Image img;
    img.px.assign(static_cast<std::size_t>(w * h * 4), 0);
    std::vector<std::uint32_t> depth(static_cast<std::size_t>(w * h));
    const pixlit::ColorView cv = pixlit::make_color_view(img.px.data(), w, h, w * 4, pixlit::PixelFormat::rgba8888);
    const pixlit::DepthView dv = pixlit::make_depth_view(depth.data(), w, h, w * 4, pixlit::DepthFormat::d32);
    pixlit::clear(cv, pixlit::Rgba8{0, 0, 0, 255});
    pixlit::clear(dv, 1.0f);
    std::vector<std::uint8_t> ws(pl::render_workspace_bytes(scene, opt, w, h));
    img.status = pl::render(scene, opt, cv, &dv, ws.data(), ws.size());
    return img;
}

struct Err {
    int max_diff = 0;
    double rmse = 0;
};
Err compare(const Image& a, const Image& b) {
    Err e;
    double s = 0;
    for (std::size_t i = 0; i < a.px.size(); ++i) {
        if (i % 4 == 3) continue;
        const int d = std::abs(static_cast<int>(a.px[i]) - static_cast<int>(b.px[i]));
        e.max_diff = d > e.max_diff ? d : e.max_diff;
        s += static_cast<double>(d * d);
    }
    e.rmse = std::sqrt(s / static_cast<double>(a.px.size() * 3 / 4));
    return e;
}

bool compiled(const pl::Scene& s, const pl::RenderOptions& o) {
    return pl::variant_compiled(pl::variant_for(s, s.objects[0], o));
}

// Renders, and requires ok when the variant is in this build, variant_not_compiled else.
bool render_checked(const pl::Scene& s, const pl::RenderOptions& o, Image* out) {
    *out = render_image(s, o);
    if (!compiled(s, o)) {
        CHECK(out->status == pixlit::Status::variant_not_compiled);
        return false;
    }
    REQUIRE(out->status == pixlit::Status::ok);
    return true;
}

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

TEST_CASE("perpixel: every kernel gives identical bytes on every ISA and on 1 or 2 threads") {
    const demo::QuadScene kinds[] = {demo::QuadScene::dir, demo::QuadScene::spot};
    const pixlit::Isa isas[] = {pixlit::Isa::scalar, pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::neon};
    for (demo::QuadScene kind : kinds) {
        demo::OwnedScene s;
        demo::build_quad_scene(s, kind, kW, kH);
        for (int p = 1; p <= 2; ++p)
            for (int r = 0; r < pl::kRungCount; ++r) {
                pl::RenderOptions o;
                o.path = static_cast<pl::Path>(p);
                o.rung = static_cast<pl::Rung>(r);
                o.isa = pixlit::Isa::scalar;
                Image base;
                if (!render_checked(s.scene, o, &base)) continue;
                for (pixlit::Isa isa : isas) {
                    if (!pixlit::isa_supported(isa)) continue;
                    o.isa = isa;
                    const Image img = render_image(s.scene, o);
                    REQUIRE(img.status == pixlit::Status::ok);
                    INFO((std::string(pl::path_name(o.path)) + " " + pl::rung_name(o.rung)) << " isa " << static_cast<int>(isa));
                    CHECK(img.px == base.px);
                }
#if PIXLIT_HAVE_THREADS
                pixlit::ThreadPool pool(2);
                o.isa = pixlit::best_isa();
                o.pool = &pool;
                const Image two = render_image(s.scene, o);
                REQUIRE(two.status == pixlit::Status::ok);
                CHECK(two.px == base.px);
#endif
            }
    }
}

TEST_CASE("perpixel: non-uniform scale breaks surface-local, not the texel matrix") {
    // A sphere squashed to (2, 0.5, 1): object-space angles are not eye-space angles.
    pixlit::MeshSpec spec = pixlit::sphere_spec(1.0f, 32, 16);
    const std::uint32_t nv = pixlit::required_vertices(spec), ni = pixlit::required_indices(spec);
    std::vector<float> pos(3 * nv), nrm(3 * nv), uv(2 * nv), tan(4 * nv);
    std::vector<std::uint32_t> idx(ni);
    pixlit::MeshBuffers b;
    b.positions = pos.data();
    b.normals = nrm.data();
    b.uvs = uv.data();
    b.tangents = tan.data();
    b.indices = idx.data();
    b.index_type = pixlit::IndexType::u32;
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    pixlit::Mesh mesh;
    REQUIRE(pixlit::generate_mesh(spec, b, &mesh) == pixlit::Status::ok);
    pl::SceneObject obj;
    obj.mesh = &mesh;
    obj.material.specular = glm::vec3(0.6f);
    obj.material.shininess = 20.0f;
    pl::SceneLight light;
    light.position_world = glm::vec4(glm::normalize(glm::vec3(0.6f, 0.7f, 0.5f)), 0.0f);
    pl::Scene scene;
    scene.objects = &obj;
    scene.object_count = 1;
    scene.lights = &light;
    scene.light_count = 1;
    scene.camera.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    scene.camera.projection = glm::perspective(0.8f, static_cast<float>(kW) / static_cast<float>(kH), 1.0f, 10.0f);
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

TEST_CASE("perpixel: the kernel's lane pow is within its stated relative error") {
    pixlit_test::Rng rng(8);
    const int n = static_cast<int>(200000u / pixlit_test::kScaleDiv);
    std::vector<float> x(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n));
    for (float& v : x) v = static_cast<float>(rng.range(1e-6, 1.0));
    x[0] = 1.0f;
    x[1] = 0.0f;
    const float exps[] = {1.0f, 6.0f, 24.0f, 128.0f};
    for (float e : exps) {
        pixlit::lighting::detail::kernel_pow_scalar(x.data(), e, y.data(), n);
        double worst = 0;
        for (int i = 0; i < n; ++i) {
            const double want = std::pow(static_cast<double>(x[static_cast<std::size_t>(i)]), static_cast<double>(e));
            const double got = static_cast<double>(y[static_cast<std::size_t>(i)]);
            if (want < 1e-30) {
                CHECK(got < 1e-29);
                continue;
            }
            worst = std::fmax(worst, std::fabs(got - want) / want);
        }
        MESSAGE("pow exponent " << e << ": max relative error " << worst);
        CHECK(worst <= 2e-6 * (1.0 + static_cast<double>(e)));
    }
}
