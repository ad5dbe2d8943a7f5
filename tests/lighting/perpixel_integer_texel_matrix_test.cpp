// The texel-matrix path at the integer rungs (combiner_newton, register_combiners) against
// the double-precision reference: quad-dir (unit frames, normal map) and a non-uniformly
// scaled sphere, where the texel matrix stays right and the surface-local integer rungs do
// not. Bit-identity across ISAs and threads is perpixel_isa_test's (it loops over every rung).
// The bounds are docs/integer-rungs.md's.
#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "../../examples/demo/scene.h"
#include "perpixel_render_util.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/render.h"
#include "pixlit/lighting/sampling.h"

namespace pl = pixlit::lighting;
using namespace pixlit_test::pp;

namespace {

// Measured maxima (8-bit units) at 128x96 (and the bare-metal 48x32), with margin; see
// docs/integer-rungs.md. [rung: newton, register combiners][filter: bilinear, nearest].
// Bilinear filtering shortens the fetched normal at the brick edges (to ~0.7 of unit): the
// two Newton steps bring it to within a few percent there (measured 17), the cube map
// ignores the length (measured 9); nearest: 5 and 4.
constexpr int kQuadDirBound[2][2] = {{22, 8}, {14, 8}};
// Non-uniformly scaled sphere (2, 0.5, 1), no normal map, no self-shadowing: measured 8 and
// 12 (surface-local at the same rungs: 125 and 124).
constexpr int kScaledBound[2] = {12, 16};

const pl::Rung kRungs[2] = {pl::Rung::combiner_newton, pl::Rung::register_combiners};

}  // namespace

TEST_CASE("perpixel integer: texel matrix at the integer rungs on quad-dir is within its bound") {
    demo::OwnedScene s;
    demo::build_quad_scene(s, demo::QuadScene::dir, kW, kH);
    for (int fi = 0; fi < 2; ++fi) {
        pl::RenderOptions ref_opt;
        ref_opt.path = pl::Path::reference;
        ref_opt.filter = fi ? pl::TexFilter::nearest : pl::TexFilter::bilinear;
        Image ref;
        if (!render_checked(s.scene, ref_opt, &ref)) return;
        for (int ri = 0; ri < 2; ++ri) {
            pl::RenderOptions o = ref_opt;
            o.path = pl::Path::texel_matrix;
            o.rung = kRungs[ri];
            Image img;
            if (!render_checked(s.scene, o, &img)) continue;
            const Err e = compare(img, ref);
            // The surface-local integer rung on the same scene, for the record.
            o.path = pl::Path::surface_local;
            Image sl;
            REQUIRE(render_checked(s.scene, o, &sl));
            const Err es = compare(sl, ref);
            MESSAGE((std::string(fi ? "nearest " : "bilinear ") + pl::rung_name(kRungs[ri])) << ": texel matrix max "
                    << e.max_diff << " rmse " << e.rmse << "; surface-local max " << es.max_diff << " rmse " << es.rmse);
            CHECK(e.max_diff <= kQuadDirBound[ri][fi]);
            CHECK(e.rmse < 3.0);
        }
    }
}

// Trilinear (fetch_bytes_mip): at 128x96 the quad-dir quad minifies (lod about 2.7; 4.1 at
// the bare-metal 48x32), so the
// levels and the blend matter. [rung: newton, register combiners]: measured max 19 and 21,
// rmse 2.80 and 3.00 at 128x96 (bound with margin; the bare-metal size is not measured yet,
// hence the wide margin). Level 0 read bilinearly (what the integer rungs did before) is far
// off (max 134, rmse 38.8): the test also requires the error to be below half of that.
constexpr int kTrilinearBound[2] = {30, 30};

TEST_CASE("perpixel integer: trilinear at the integer rungs follows the trilinear reference") {
    demo::OwnedScene s;
    demo::build_quad_scene(s, demo::QuadScene::dir, kW, kH);
    const pixlit::TextureView nm = s.objects[0].normal_map;
    std::vector<std::uint32_t> memory(pixlit::mip_chain_bytes(nm.width, nm.height, nm.format) / 4u + 1u, 0u);
    pixlit::MipChain chain;
    REQUIRE(pixlit::build_mip_chain(nm, memory.data(), memory.size() * 4u, pixlit::MipContent::normal_map, &chain) ==
            pixlit::Status::ok);
    s.objects[0].normal_map_mips = &chain;
    pl::RenderOptions ref_opt;
    ref_opt.path = pl::Path::reference;
    ref_opt.filter = pl::TexFilter::trilinear;
    Image ref;
    if (!render_checked(s.scene, ref_opt, &ref)) return;
    for (int ri = 0; ri < 2; ++ri) {
        pl::RenderOptions o = ref_opt;
        o.path = pl::Path::texel_matrix;
        o.rung = kRungs[ri];
        Image img;
        if (!render_checked(s.scene, o, &img)) continue;
        const Err e = compare(img, ref);
        // The same draw through level 0 only (bilinear) against the same reference.
        o.filter = pl::TexFilter::bilinear;
        Image lvl0;
        REQUIRE(render_checked(s.scene, o, &lvl0));
        const Err e0 = compare(lvl0, ref);
        MESSAGE((std::string("trilinear ") + pl::rung_name(kRungs[ri])) << ": texel matrix max " << e.max_diff << " rmse "
                << e.rmse << "; level 0 bilinear max " << e0.max_diff << " rmse " << e0.rmse);
        CHECK(e.max_diff <= kTrilinearBound[ri]);
        CHECK(e.rmse < 5.0);
        CHECK(e.rmse * 2.0 < e0.rmse);
    }
}

TEST_CASE("perpixel integer: under non-uniform scale the texel matrix integer rungs stay within their bound") {
    SphereScene sph;
    build_sphere_scene(sph);
    sph.obj.model = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 0, 1)) * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.5f, 1.0f));
    const pl::Scene& scene = sph.scene;
    pl::RenderOptions o;
    o.self_shadow = false;
    o.path = pl::Path::reference;
    Image ref;
    if (!render_checked(scene, o, &ref)) return;
    for (int ri = 0; ri < 2; ++ri) {
        o.rung = kRungs[ri];
        o.path = pl::Path::texel_matrix;
        Image tm;
        if (!render_checked(scene, o, &tm)) continue;
        o.path = pl::Path::surface_local;
        Image sl;
        if (!render_checked(scene, o, &sl)) continue;
        const Err et = compare(tm, ref), es = compare(sl, ref);
        MESSAGE(std::string(pl::rung_name(kRungs[ri])) << ": texel matrix max " << et.max_diff << " rmse " << et.rmse
                                          << "; surface-local max " << es.max_diff << " rmse " << es.rmse);
        CHECK(et.max_diff <= kScaledBound[ri]);
        CHECK(es.rmse > 2.0 * et.rmse);   // the surface-local path is wrong here, the texel matrix is not
    }
}
