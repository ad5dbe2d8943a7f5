// Per-pixel goldens. Integer rungs (combiner Newton, register combiners) use integers only
// after the float vertex stage, so their bytes are committed as CRC-32 and must hold on every
// target, ISA and thread count. Float rungs are compared on the target against the
// double-precision reference within the bounds tests/lighting/perpixel_render_test.cpp states.
//
// Scenes: demo::build_quad_scene (quad-dir, quad-spot) at 64 x 48 with the projection replaced
// by the same frustum built without tanf (golden_util.h), and quad-dir lit by one attenuated
// positional light with a base texture (the key of the "tests" variant set, which every
// preset compiles). A key that this build does not contain must report variant_not_compiled.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "../../examples/demo/scene.h"
#include "golden.h"
#include "golden_util.h"
#include "guarded_buffer.h"
#include "pixlit/config.h"
#include "pixlit/core/color.h"
#include "pixlit/lighting/render.h"
#if PIXLIT_HAVE_THREADS
#include "pixlit/platform/threads.h"
#endif

using namespace pixlit;
using namespace pixlit::golden;
using pixlit::test::check_golden;
using pixlit::test::Golden;
using pixlit::test::GoldenTable;
using pixlit::test::GuardedBuffer;
namespace pl = pixlit::lighting;

namespace {

// Regenerate on the host: PIXLIT_REGENERATE_GOLDENS=1 build-x/tests/golden/pixlit-tests-golden
// and paste the printed lines (docs/ontarget.md). The quad-spot lines are checked only where
// the quad_spot variant set is compiled (every preset of CMakePresets.json).
const Golden kPerPixelGoldens[] = {
    {"perpixel.dir.surface_local.combiner_newton.nearest", 0xF4A75DBFu},
    {"perpixel.dir.depth", 0x87378CEAu},
    {"perpixel.dir.surface_local.combiner_newton.bilinear", 0x0B47BD37u},
    {"perpixel.dir.surface_local.register_combiners.nearest", 0xD6999156u},
    {"perpixel.dir.surface_local.register_combiners.bilinear", 0xDB61835Au},
    {"perpixel.dir.texel_matrix.combiner_newton.nearest", 0x01B7DF6Eu},
    {"perpixel.dir.texel_matrix.combiner_newton.bilinear", 0x68DDA74Bu},
    {"perpixel.dir.texel_matrix.register_combiners.nearest", 0xDC3EF488u},
    {"perpixel.dir.texel_matrix.register_combiners.bilinear", 0xA2BFAFCFu},
    {"perpixel.spot.surface_local.combiner_newton.nearest", 0xC3F600E5u},
    {"perpixel.spot.depth", 0x87378CEAu},
    {"perpixel.spot.surface_local.combiner_newton.bilinear", 0xAF860C4Au},
    {"perpixel.spot.surface_local.register_combiners.nearest", 0x3CF57BB2u},
    {"perpixel.spot.surface_local.register_combiners.bilinear", 0x5CB6D374u},
    {"perpixel.spot.texel_matrix.combiner_newton.nearest", 0xF3F8A86Fu},
    {"perpixel.spot.texel_matrix.combiner_newton.bilinear", 0x8A4A0671u},
    {"perpixel.spot.texel_matrix.register_combiners.nearest", 0x27257694u},
    {"perpixel.spot.texel_matrix.register_combiners.bilinear", 0xEB69C304u},
    {"perpixel.point_tex.surface_local.combiner_newton.nearest", 0xB5C2DFB6u},
    {"perpixel.point_tex.depth", 0x87378CEAu},
    {"perpixel.point_tex.surface_local.combiner_newton.bilinear", 0x21107475u},
    {"perpixel.point_tex.surface_local.register_combiners.nearest", 0x17915F26u},
    {"perpixel.point_tex.surface_local.register_combiners.bilinear", 0x79A7779Au},
    {"perpixel.point_tex.texel_matrix.combiner_newton.nearest", 0xCD948F5Bu},
    {"perpixel.point_tex.texel_matrix.combiner_newton.bilinear", 0xE05984D6u},
    {"perpixel.point_tex.texel_matrix.register_combiners.nearest", 0xF25D3D9Fu},
    {"perpixel.point_tex.texel_matrix.register_combiners.bilinear", 0x30331ED1u},
};
const GoldenTable kPerPixelTable(kPerPixelGoldens);

constexpr std::int32_t kW = 64, kH = 48;

enum class Kind { dir, spot, point_tex };
const char* kind_name(Kind k) { return k == Kind::dir ? "dir" : k == Kind::spot ? "spot" : "point_tex"; }

struct OwnedQuad {
    demo::OwnedScene s;
    explicit OwnedQuad(Kind k) {
        demo::build_quad_scene(s, k == Kind::spot ? demo::QuadScene::spot : demo::QuadScene::dir, kW, kH);
        // build_quad_scene's glm::perspective(0.7853982, ...) without tanf: tan(0.3926991).
        s.scene.camera.projection =
            frustum_projection(0.41421357f, static_cast<float>(kW) / static_cast<float>(kH), 0.5f, 10.0f);
        if (k == Kind::point_tex) {
            s.textures.push_back(demo::brick_colors(64));
            s.objects[0].base_texture = s.textures.back().view();
            s.objects[0].normal_map = s.textures[0].view();   // push_back may have moved it
            s.lights[0] = pl::SceneLight{};
            s.lights[0].position_world = glm::vec4(0.4f, 0.5f, 1.1f, 1.0f);
            s.lights[0].k1 = 0.25f;
            s.lights[0].k2 = 0.125f;
            s.scene.local_viewer = true;
        }
    }
};

struct Shot {
    GuardedBuffer color = GuardedBuffer::for_color(PixelFormat::rgba8888, kW, kH, 12);
    GuardedBuffer depth = GuardedBuffer::for_depth(DepthFormat::d32, kW, kH, 4);
    ColorView cv;
    DepthView dv;
    Status status = Status::ok;
};

// Renders into a fresh guarded RGBA8888 / d32 target.
void render(const pl::Scene& scene, pl::RenderOptions o, const RunConfig& rc, Shot* out) {
    out->cv = out->color.color_view(PixelFormat::rgba8888);
    out->dv = out->depth.depth_view(DepthFormat::d32);
    REQUIRE(clear(out->cv, Rgba8{0, 0, 0, 255}) == Status::ok);
    REQUIRE(clear(out->dv, 1.0f) == Status::ok);
    o.isa = rc.isa;
#if PIXLIT_HAVE_THREADS
    ThreadPool pool(rc.threads);
    o.pool = rc.threads > 1 ? &pool : nullptr;
#endif
    std::vector<std::uint8_t> ws(pl::render_workspace_bytes(scene, o, kW, kH));
    REQUIRE(!ws.empty());
    out->status = pl::render(scene, o, out->cv, &out->dv, ws.data(), ws.size());
}

// Largest colour difference (R, G, B) between two shots, in 8-bit steps.
int max_diff(const Shot& a, const Shot& b) {
    int worst = 0;
    for (std::int32_t y = 0; y < kH; ++y)
        for (std::int32_t x = 0; x < kW * 4; ++x) {
            if (x % 4 == 3) continue;
            const int d = std::abs(static_cast<int>(a.cv.row(y)[x]) - static_cast<int>(b.cv.row(y)[x]));
            worst = d > worst ? d : worst;
        }
    return worst;
}

int lit_pixels(const Shot& a) {
    int n = 0;
    for (std::int32_t y = 0; y < kH; ++y)
        for (std::int32_t x = 0; x < kW; ++x) n += a.cv.row(y)[4 * x] > 20 ? 1 : 0;
    return n;
}

bool compiled(const pl::Scene& s, const pl::RenderOptions& o) {
    return pl::variant_compiled(pl::variant_for(s, s.objects[0], o));
}

pl::RenderOptions options(Kind k, pl::Path p, pl::Rung r, pl::TexFilter f) {
    pl::RenderOptions o;
    o.path = p;
    o.rung = r;
    o.filter = f;
    // The "tests" set's key: no self-shadow, attenuation per vertex.
    o.self_shadow = k != Kind::point_tex;
    o.per_pixel_attenuation = k != Kind::point_tex;
    return o;
}

}  // namespace

TEST_CASE("golden perpixel: integer rungs give the committed bytes on every ISA and thread count") {
    const Kind kinds[] = {Kind::dir, Kind::spot, Kind::point_tex};
    const pl::Path paths[] = {pl::Path::surface_local, pl::Path::texel_matrix};
    const pl::Rung rungs[] = {pl::Rung::combiner_newton, pl::Rung::register_combiners};
    const pl::TexFilter filters[] = {pl::TexFilter::nearest, pl::TexFilter::bilinear};
    int checked = 0;
    for (Kind k : kinds) {
        const OwnedQuad q(k);
        for (pl::Path p : paths)
            for (pl::Rung r : rungs)
                for (pl::TexFilter f : filters) {
                    const pl::RenderOptions o = options(k, p, r, f);
                    const std::string name = std::string("perpixel.") + kind_name(k) + "." + pl::path_name(p) + "." +
                                             pl::rung_name(r) + (f == pl::TexFilter::nearest ? ".nearest" : ".bilinear");
                    CAPTURE(name);
                    if (!compiled(q.s.scene, o)) {
                        // Not in this build (texel-matrix integer rungs until they exist; quad-spot
                        // where the quad_spot set is left out): the draw must say so.
                        Shot shot;
                        render(q.s.scene, o, RunConfig{}, &shot);
                        CHECK(shot.status == Status::variant_not_compiled);
                        MESSAGE(name << ": variant_not_compiled in this build");
                        continue;
                    }
                    for (const RunConfig& rc : run_configs()) {
                        const std::string cfg = config_name(rc);
                        CAPTURE(cfg);
                        Shot shot;
                        render(q.s.scene, o, rc, &shot);
                        REQUIRE(shot.status == Status::ok);
                        CHECK(check_golden(name.c_str(), shot.cv));
                        CHECK(check_golden((std::string("perpixel.") + kind_name(k) + ".depth").c_str(), shot.dv));
                        CHECK(shot.color.check_guards().ok());
                        CHECK(shot.depth.check_guards().ok());
                        if (rc.isa == Isa::scalar && rc.threads == 1) CHECK(lit_pixels(shot) > kW * kH / 2);
                    }
                    ++checked;
                }
    }
    // quad-dir surface-local integer rungs are in every build (quad_dir set).
    CHECK(checked >= 4);
}

TEST_CASE("golden perpixel: float rungs stay within their stated bounds of the reference on this target") {
    struct FloatCase {
        pl::Path path;
        pl::Rung rung;
        int bilinear, nearest;   // 8-bit steps, perpixel_render_test.cpp's bounds on quad-dir
    };
    const FloatCase cases[] = {
        {pl::Path::texel_matrix, pl::Rung::float_exact, 1, 1},
        {pl::Path::surface_local, pl::Rung::float_exact, 1, 1},
        {pl::Path::texel_matrix, pl::Rung::float_fast, 8, 5},
        {pl::Path::texel_matrix, pl::Rung::cube_map, 16, 4},
        {pl::Path::texel_matrix, pl::Rung::none, 100, 3},
        {pl::Path::surface_local, pl::Rung::float_fast, 8, 5},
        {pl::Path::surface_local, pl::Rung::cube_map, 100, 3},
        {pl::Path::surface_local, pl::Rung::none, 100, 3},
    };
    const OwnedQuad q(Kind::dir);
    const pl::TexFilter filters[] = {pl::TexFilter::bilinear, pl::TexFilter::nearest};
    for (pl::TexFilter f : filters) {
        const pl::RenderOptions ro = options(Kind::dir, pl::Path::reference, pl::Rung::float_exact, f);
        Shot ref;
        render(q.s.scene, ro, RunConfig{}, &ref);
        REQUIRE(compiled(q.s.scene, ro));
        REQUIRE(ref.status == Status::ok);
        CHECK(lit_pixels(ref) > kW * kH / 2);
        for (const FloatCase& c : cases) {
            const pl::RenderOptions o = options(Kind::dir, c.path, c.rung, f);
            const std::string name = std::string(pl::path_name(c.path)) + " " + pl::rung_name(c.rung) +
                                     (f == pl::TexFilter::nearest ? " nearest" : " bilinear");
            CAPTURE(name);
            REQUIRE(compiled(q.s.scene, o));
            for (const RunConfig& rc : run_configs()) {
                const std::string cfg = config_name(rc);
                CAPTURE(cfg);
                Shot shot;
                render(q.s.scene, o, rc, &shot);
                REQUIRE(shot.status == Status::ok);
                const int d = max_diff(shot, ref);
                CHECK(d <= (f == pl::TexFilter::nearest ? c.nearest : c.bilinear));
                CHECK(shot.color.check_guards().ok());
            }
        }
    }
}

TEST_CASE("golden perpixel: quad-spot texel matrix float exact (per-pixel attenuation) within 1 step of the reference") {
    const OwnedQuad q(Kind::spot);
    const pl::RenderOptions ro = options(Kind::spot, pl::Path::reference, pl::Rung::float_exact, pl::TexFilter::bilinear);
    const pl::RenderOptions o = options(Kind::spot, pl::Path::texel_matrix, pl::Rung::float_exact, pl::TexFilter::bilinear);
    if (!compiled(q.s.scene, ro) || !compiled(q.s.scene, o)) {
        Shot shot;
        render(q.s.scene, o, RunConfig{}, &shot);
        CHECK(shot.status == (compiled(q.s.scene, o) ? Status::ok : Status::variant_not_compiled));
        MESSAGE("quad-spot keys not in this build (PIXLIT_VARIANTS without quad_spot)");
        return;
    }
    Shot ref;
    render(q.s.scene, ro, RunConfig{}, &ref);
    REQUIRE(ref.status == Status::ok);
    for (const RunConfig& rc : run_configs()) {
        const std::string cfg = config_name(rc);
        CAPTURE(cfg);
        Shot shot;
        render(q.s.scene, o, rc, &shot);
        REQUIRE(shot.status == Status::ok);
        CHECK(max_diff(shot, ref) <= 1);
    }
}
