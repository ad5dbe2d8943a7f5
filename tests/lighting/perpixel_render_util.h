// Shared by the per-pixel render tests: render a scene into an RGBA8888 image with a d32
// depth buffer, compare two images, and the compiled-or-not check of a draw's key.
#ifndef PIXLIT_TESTS_PERPIXEL_RENDER_UTIL_H
#define PIXLIT_TESTS_PERPIXEL_RENDER_UTIL_H

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "pixlit/config.h"
#include <glm/gtc/matrix_transform.hpp>

#include "pixlit/core/color.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/render.h"

namespace pixlit_test {
namespace pp {

namespace pl = pixlit::lighting;

#if PIXLIT_BARE_METAL
inline constexpr std::int32_t kW = 48, kH = 32;
#else
inline constexpr std::int32_t kW = 128, kH = 96;
#endif

struct Image {
    std::vector<std::uint8_t> px;
    pixlit::Status status = pixlit::Status::ok;
};

inline Image render_image(const pl::Scene& scene, pl::RenderOptions opt, std::int32_t w = kW, std::int32_t h = kH) {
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
inline Err compare(const Image& a, const Image& b) {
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

inline bool compiled(const pl::Scene& s, const pl::RenderOptions& o) {
    return pl::variant_compiled(pl::variant_for(s, s.objects[0], o));
}

// Renders, and requires ok when the variant is in this build, variant_not_compiled else.
inline bool render_checked(const pl::Scene& s, const pl::RenderOptions& o, Image* out, std::int32_t w = kW,
                           std::int32_t h = kH) {
    *out = render_image(s, o, w, h);
    if (!compiled(s, o)) {
        CHECK(out->status == pixlit::Status::variant_not_compiled);
        return false;
    }
    REQUIRE(out->status == pixlit::Status::ok);
    return true;
}

// One lit 32x16 sphere seen from z = 5 under a directional light: the scene of the
// non-uniform-scale tests, which set obj.model. Not copyable (the scene points into it).
struct SphereScene {
    std::vector<float> pos, nrm, uv, tan;
    std::vector<std::uint32_t> idx;
    pixlit::Mesh mesh;
    pl::SceneObject obj;
    pl::SceneLight light;
    pl::Scene scene;
    SphereScene() = default;
    SphereScene(const SphereScene&) = delete;
    SphereScene& operator=(const SphereScene&) = delete;
};

inline void build_sphere_scene(SphereScene& s) {
    const pixlit::MeshSpec spec = pixlit::sphere_spec(1.0f, 32, 16);
    const std::uint32_t nv = pixlit::required_vertices(spec), ni = pixlit::required_indices(spec);
    s.pos.assign(3 * nv, 0.0f);
    s.nrm.assign(3 * nv, 0.0f);
    s.uv.assign(2 * nv, 0.0f);
    s.tan.assign(4 * nv, 0.0f);
    s.idx.assign(ni, 0u);
    pixlit::MeshBuffers b;
    b.positions = s.pos.data();
    b.normals = s.nrm.data();
    b.uvs = s.uv.data();
    b.tangents = s.tan.data();
    b.indices = s.idx.data();
    b.index_type = pixlit::IndexType::u32;
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    REQUIRE(pixlit::generate_mesh(spec, b, &s.mesh) == pixlit::Status::ok);
    s.obj.mesh = &s.mesh;
    s.obj.material.specular = glm::vec3(0.6f);
    s.obj.material.shininess = 20.0f;
    s.light.position_world = glm::vec4(glm::normalize(glm::vec3(0.6f, 0.7f, 0.5f)), 0.0f);
    s.scene.objects = &s.obj;
    s.scene.object_count = 1;
    s.scene.lights = &s.light;
    s.scene.light_count = 1;
    s.scene.camera.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    s.scene.camera.projection =
        glm::perspective(0.8f, static_cast<float>(kW) / static_cast<float>(kH), 1.0f, 10.0f);
}

}  // namespace pp
}  // namespace pixlit_test

#endif
