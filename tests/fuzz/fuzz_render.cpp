// Fuzzes the render entry point (pixlit/lighting/render.h) on the scalar kernels: a small
// random mesh (positions, normals, uvs, tangents incl. NaN/Inf, indices in and out of range),
// RGBA8 normal and base textures of random size and stride (sometimes not RGBA8), up to 4
// lights with random GL parameters, a random or sane camera, every path/rung/filter option,
// and guarded colour and depth buffers. The workspace is a heap block of exactly
// render_workspace_bytes() (or too small on purpose). Properties:
//   - no guard byte of colour or depth changes; ASan: nothing read or written past the
//     workspace, the mesh arrays or the textures
//   - a non-ok status leaves colour and depth unchanged
//   - a workspace below render_workspace_bytes() never returns ok
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "fuzz_input.h"
#include "guarded_buffer.h"
#include "pixlit/lighting/render.h"

namespace {

using namespace pixlit;
using namespace pixlit::lighting;
using pixlit::fuzz::fail;

float sane_or_nasty(fuzz::Input& in, bool nasty, float scale) {
    return nasty ? in.nasty_float(scale) : (static_cast<float>(in.u8()) / 127.5f - 1.0f) * scale;
}

glm::vec3 vec3_of(fuzz::Input& in, bool nasty, float scale) {
    return {sane_or_nasty(in, nasty, scale), sane_or_nasty(in, nasty, scale),
            sane_or_nasty(in, nasty, scale)};
}

struct OwnedTexture {
    std::unique_ptr<std::uint32_t[]> texels;
    TextureView view;
};

OwnedTexture texture_of(fuzz::Input& in) {
    OwnedTexture t;
    const std::uint8_t b = in.u8();
    if (b % 3u == 0) return t;   // none
    const std::int32_t w = in.range(1, 16), h = in.range(1, 16);
    const std::int32_t stride_texels = w + in.range(0, 2);
    const std::size_t n = static_cast<std::size_t>(h - 1) * static_cast<std::size_t>(stride_texels) +
                          static_cast<std::size_t>(w);
    t.texels.reset(new std::uint32_t[n]);
    for (std::size_t i = 0; i < n; ++i) t.texels[i] = in.u32();
    t.view = TextureView{t.texels.get(), w, h, stride_texels * 4, TextureFormat::rgba8};
    if (b % 16u == 1) t.view.format = TextureFormat::rgb8;          // not RGBA8
    if (b % 16u == 2) t.view.stride_bytes = stride_texels * 4 - 2;   // short / not a multiple of 4
    return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Input in(data, size);
    const std::uint8_t nb = in.u8();
    const bool nasty_mesh = (nb & 7u) == 0;

    // ---- mesh ----
    const std::uint32_t vc = static_cast<std::uint32_t>(in.range(0, 24));
    std::unique_ptr<float[]> pos(new float[3u * vc + 1u]), nrm(new float[3u * vc + 1u]),
        uvs(new float[2u * vc + 1u]), tan(new float[4u * vc + 1u]);
    for (std::uint32_t i = 0; i < vc; ++i) {
        const glm::vec3 p = vec3_of(in, nasty_mesh, 1.5f);
        glm::vec3 n = vec3_of(in, nasty_mesh, 1.0f);
        if (!nasty_mesh) n = glm::length(n) > 1e-3f ? glm::normalize(n) : glm::vec3(0, 0, 1);
        std::memcpy(&pos[3u * i], &p, 12);
        std::memcpy(&nrm[3u * i], &n, 12);
        uvs[2u * i] = sane_or_nasty(in, nasty_mesh, 2.0f);
        uvs[2u * i + 1u] = sane_or_nasty(in, nasty_mesh, 2.0f);
        const glm::vec3 t = vec3_of(in, nasty_mesh, 1.0f);
        std::memcpy(&tan[4u * i], &t, 12);
        tan[4u * i + 3u] = in.flag() ? 1.0f : -1.0f;
    }
    const std::uint32_t ic = 3u * static_cast<std::uint32_t>(in.range(0, 12)) + ((nb & 0x40u) ? 1u : 0u);
    std::unique_ptr<std::uint16_t[]> idx(new std::uint16_t[ic + 1u]);
    for (std::uint32_t i = 0; i < ic; ++i) {
        std::uint32_t k = in.u8();
        if (k < 0xF8u && vc) k %= vc;
        idx[i] = static_cast<std::uint16_t>(k);
    }
    Mesh mesh;
    mesh.positions = pos.get();
    mesh.normals = (nb & 0x08u) ? nullptr : nrm.get();
    mesh.uvs = uvs.get();
    mesh.tangents = tan.get();
    mesh.indices = idx.get();
    mesh.index_type = IndexType::u16;
    mesh.vertex_count = vc;
    mesh.index_count = ic;

    OwnedTexture normal_map = texture_of(in), base = texture_of(in);
    const std::int32_t object_count = in.range(0, 2) + ((nb & 0x10u) ? -1 : 0);
    SceneObject objects[2];
    for (SceneObject& o : objects) {
        o.mesh = &mesh;
        o.normal_map = normal_map.view;
        o.base_texture = base.view;
        o.material.diffuse = vec3_of(in, false, 1.0f);
        o.material.specular = vec3_of(in, (nb & 0x20u) != 0, 1.0f);
        o.material.shininess = in.flag() ? in.nasty_float(140.0f) : 16.0f;
        if (in.u8() % 8u == 0) o.model = glm::mat4(in.nasty_float(3.0f));
    }
    if (in.u8() == 0xFFu) objects[0].mesh = nullptr;

    // ---- lights ----
    SceneLight lights[4];
    const std::int32_t light_count = in.range(0, 4);
    for (SceneLight& l : lights) {
        const std::uint8_t lb = in.u8();
        const bool nasty = lb % 4u == 0;
        l.position_world = glm::vec4(vec3_of(in, nasty, 4.0f), (lb & 4u) ? 1.0f : 0.0f);
        l.spot_direction_world = vec3_of(in, nasty, 1.0f);
        l.spot_cutoff_deg = (lb & 8u) ? sane_or_nasty(in, nasty, 100.0f) : 180.0f;
        l.spot_exponent = (lb & 16u) ? sane_or_nasty(in, nasty, 130.0f) : 0.0f;
        if (lb & 32u) {
            l.k0 = sane_or_nasty(in, nasty, 1.0f);
            l.k1 = sane_or_nasty(in, nasty, 1.0f);
            l.k2 = sane_or_nasty(in, nasty, 1.0f);
        }
        l.diffuse = vec3_of(in, nasty, 1.0f);
    }

    Scene scene;
    scene.objects = objects;
    scene.object_count = object_count;
    scene.lights = lights;
    scene.light_count = light_count;
    scene.local_viewer = in.flag();
    scene.separate_specular = in.flag();
    scene.camera.view = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    scene.camera.projection = glm::perspective(0.9f, 1.0f, 0.5f, 10.0f);
    if (in.u8() % 8u == 0)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) scene.camera.projection[c][r] = in.nasty_float(2.0f);

    RenderOptions opt;
    const std::uint8_t ob = in.u8();
    opt.path = static_cast<Path>(ob % 4u);
    opt.rung = static_cast<Rung>((ob >> 2) % 6u);
    opt.filter = static_cast<TexFilter>((ob >> 5) & 1u);
    opt.self_shadow = (ob & 0x40u) != 0;
    opt.per_pixel_attenuation = (ob & 0x80u) != 0;
    const std::uint8_t ob2 = in.u8();
    opt.budget = static_cast<rc::CombinerBudget>(ob2 & 1u);
    const std::int32_t cube_sizes[4] = {8, 16, 32, 64};
    opt.cube_size = (ob2 & 0x80u) ? in.range(-4, 70) : cube_sizes[(ob2 >> 1) % 4u];
    opt.cube_filter = static_cast<cube::Filter>((ob2 >> 3) & 1u);
    opt.isa = Isa::scalar;

    // ---- targets ----
    const std::int32_t w = in.range(1, 48), h = in.range(1, 48);
    const bool f565 = in.flag();
    const PixelFormat cf = f565 ? PixelFormat::rgb565 : PixelFormat::rgba8888;
    test::GuardedBuffer cbuf = test::GuardedBuffer::for_color(cf, w, h, in.range(0, 2) * 4);
    const ColorView color = cbuf.color_view(cf);
    test::GuardedBuffer dbuf = test::GuardedBuffer::for_depth(DepthFormat::f32, w, h, 4);
    const DepthView depth = dbuf.depth_view(DepthFormat::f32);
    const bool use_depth = in.u8() % 4u != 0;

    const std::uint8_t wb = in.u8();
    // Read last, so that older corpus inputs keep their meaning (and the defaults, 0).
    const std::uint8_t mb = in.u8();
    if (mb & 1u) opt.vertex_slots = static_cast<std::uint32_t>(mb >> 2);   // 1 and 2: invalid_value
    if (mb & 2u) opt.triangles_per_flush = in.range(-2, 40);
    const std::size_t need = render_workspace_bytes(scene, opt, w, h);
    std::size_t give = need;
    if (wb % 8u == 0) give = need > 0 ? need - 1u - (need - 1u) % 16u : 0;   // too small
    if (need == 0) give = 4096;
    std::unique_ptr<std::uint8_t[]> workspace(new std::uint8_t[give + 1u]);
    VariantKey missing;
    const Status s = render(scene, opt, color, use_depth ? &depth : nullptr, workspace.get(), give,
                            &missing);

    if (std::getenv("PIXLIT_FUZZ_TRACE")) std::fprintf(stderr, "render: %s\n", status_name(s));
    if (!cbuf.check_guards().ok()) fail("render wrote outside the colour view", status_name(s));
    if (!dbuf.check_guards().ok()) fail("render wrote outside the depth view", status_name(s));
    if (s != Status::ok) {
        if (cbuf.count_pixel_bytes_equal(0xCD) !=
            static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(bytes_per_pixel(cf)))
            fail("render wrote colour although it failed", status_name(s));
        if (dbuf.count_pixel_bytes_equal(0xCD) != static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u)
            fail("render wrote depth although it failed", status_name(s));
    } else if (need > 0 && give < need) {
        fail("render ok with a workspace below render_workspace_bytes()");
    }
    return 0;
}
