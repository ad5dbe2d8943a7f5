#include "scene.h"

#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "pixlit/core/mesh_gen.h"

namespace demo {

namespace pl = pixlit::lighting;

pixlit::TextureView OwnedTexture::view() const {
    return pixlit::make_texture_view(texels.data(), width, height, width * 4, pixlit::TextureFormat::rgba8);
}

namespace {

// One RGBA8 texel: bytes R, G, B, 255 in memory order on every host, since a TextureView is
// read byte by byte (a shifted uint32 put them in reverse order on big-endian hosts).
std::uint32_t pack(int r, int g, int b) {
    const auto c = [](int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); };
    const std::uint8_t bytes[4] = {c(r), c(g), c(b), 255};
    std::uint32_t texel;
    std::memcpy(&texel, bytes, sizeof texel);
    return texel;
}

std::uint32_t encode_normal(float x, float y, float z) {
    const float len = std::sqrt(x * x + y * y + z * z);
    const auto e = [len](float v) { return static_cast<int>(std::floor((v / len + 1.0f) * 127.5f + 0.5f)); };
    return pack(e(x), e(y), e(z));
}

std::uint32_t hash(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7FEB352Du;
    x ^= x >> 15;
    x *= 0x846CA68Bu;
    x ^= x >> 16;
    return x;
}

// Brick height field in [0, 1] with 8 courses of 4 bricks per tile; returns the brick id.
float brick_height(float u, float v, std::uint32_t* id) {
    const float rows = 8.0f, cols = 4.0f;
    const float fy = v * rows;
    const float row = std::floor(fy);
    const float fx = u * cols + (static_cast<int>(row) % 2 ? 0.5f : 0.0f);
    const float col = std::floor(fx);
    const float lx = fx - col, ly = fy - row;
    if (id) *id = hash(static_cast<std::uint32_t>(row) * 131u + static_cast<std::uint32_t>(static_cast<int>(col) & 3) * 7u + 1u);
    const float mortar = 0.06f, bevel = 0.10f;
    const float dx = std::fmin(lx, 1.0f - lx) * 2.0f;   // 0 at the joint, 1 mid-brick (x half)
    const float dy = std::fmin(ly, 1.0f - ly);
    const float d = std::fmin(dx * 0.5f, dy);
    if (d < mortar) return 0.0f;
    if (d < mortar + bevel) return (d - mortar) / bevel;
    return 1.0f;
}

template <class HeightFn>
OwnedTexture normal_map_from(std::int32_t size, float strength, HeightFn h) {
    OwnedTexture t;
    t.width = t.height = size;
    t.texels.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    const float e = 1.0f / static_cast<float>(size);
    for (std::int32_t y = 0; y < size; ++y)
        for (std::int32_t x = 0; x < size; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) * e, v = (static_cast<float>(y) + 0.5f) * e;
            const float dhdu = (h(u + e, v) - h(u - e, v)) / (2.0f * e);
            const float dhdv = (h(u, v + e) - h(u, v - e)) / (2.0f * e);
            t.texels[static_cast<std::size_t>(y * size + x)] =
                encode_normal(-dhdu * strength, -dhdv * strength, 1.0f);
        }
    return t;
}

float wrap01(float x) { return x - std::floor(x); }

OwnedTexture dimple_normal_map(std::int32_t size, float cells) {
    return normal_map_from(size, 0.04f, [cells](float u, float v) {
        const float fu = wrap01(u) * cells, fv = wrap01(v) * cells * 0.5f;
        const float cu = fu - std::floor(fu) - 0.5f, cv = fv - std::floor(fv) - 0.5f;
        const float r2 = (cu * cu + cv * cv) * 4.0f;
        return r2 < 1.0f ? -(1.0f - r2) * (1.0f - r2) : 0.0f;
    });
}

OwnedTexture solid_texture(std::int32_t size, int r, int g, int b, int r2, int g2, int b2, int stripes) {
    OwnedTexture t;
    t.width = t.height = size;
    t.texels.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    for (std::int32_t y = 0; y < size; ++y)
        for (std::int32_t x = 0; x < size; ++x) {
            const float s = 0.5f + 0.5f * std::sin((static_cast<float>(x) / static_cast<float>(size)) * 6.2831853f * static_cast<float>(stripes));
            const float n = static_cast<float>(hash(static_cast<std::uint32_t>(y * size + x)) & 31u) / 31.0f * 0.08f;
            const auto mix = [&](int a, int c) { return static_cast<int>((static_cast<float>(a) * (1 - s) + static_cast<float>(c) * s) * (0.96f + n)); };
            t.texels[static_cast<std::size_t>(y * size + x)] = pack(mix(r, r2), mix(g, g2), mix(b, b2));
        }
    return t;
}

void make_mesh(OwnedMesh& m, const pixlit::MeshSpec& spec, float uv_scale_u, float uv_scale_v) {
    const std::uint32_t nv = pixlit::required_vertices(spec), ni = pixlit::required_indices(spec);
    m.positions.resize(3u * nv);
    m.normals.resize(3u * nv);
    m.uvs.resize(2u * nv);
    m.tangents.resize(4u * nv);
    m.indices.resize(ni);
    pixlit::MeshBuffers b;
    b.positions = m.positions.data();
    b.normals = m.normals.data();
    b.uvs = m.uvs.data();
    b.tangents = m.tangents.data();
    b.indices = m.indices.data();
    b.index_type = pixlit::IndexType::u32;
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    pixlit::generate_mesh(spec, b, &m.mesh);
    for (std::uint32_t i = 0; i < nv; ++i) {
        m.uvs[2 * i] *= uv_scale_u;
        m.uvs[2 * i + 1] *= uv_scale_v;
    }
    // The tangent of a scaled uv chart keeps its direction: no tangent update needed.
}

pl::SceneObject object(const OwnedMesh& m, const glm::mat4& model, const OwnedTexture& nmap,
                       const OwnedTexture& tex, pl::SceneMaterial mat) {
    pl::SceneObject o;
    o.mesh = &m.mesh;
    o.model = model;
    o.material = mat;
    o.normal_map = nmap.view();
    o.base_texture = tex.view();
    return o;
}

}  // namespace

OwnedTexture brick_normal_map(std::int32_t size) {
    return normal_map_from(size, 0.035f, [](float u, float v) { return brick_height(wrap01(u), wrap01(v), nullptr); });
}

OwnedTexture brick_colors(std::int32_t size) {
    OwnedTexture t;
    t.width = t.height = size;
    t.texels.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    for (std::int32_t y = 0; y < size; ++y)
        for (std::int32_t x = 0; x < size; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
            std::uint32_t id = 0;
            const float h = brick_height(u, v, &id);
            const int grain = static_cast<int>(hash(static_cast<std::uint32_t>(y * size + x) + 77u) & 15u);
            if (h <= 0.0f) {
                t.texels[static_cast<std::size_t>(y * size + x)] = pack(170 + grain, 165 + grain, 155 + grain);
            } else {
                const int var = static_cast<int>(id & 63u) - 32;
                t.texels[static_cast<std::size_t>(y * size + x)] =
                    pack(178 + var + grain, 84 + var / 2 + grain, 60 + var / 3 + grain);
            }
        }
    return t;
}

void build_demo_scene(OwnedScene& s, std::int32_t width, std::int32_t height) {
    s.meshes.resize(4);
    make_mesh(s.meshes[0], pixlit::plane_spec(12.0f, 12.0f, 24, 24), 4.0f, 4.0f);
    make_mesh(s.meshes[1], pixlit::torus_spec(1.0f, 0.38f, 64, 32), 6.0f, 2.0f);
    make_mesh(s.meshes[2], pixlit::sphere_spec(0.9f, 48, 24), 1.0f, 1.0f);
    make_mesh(s.meshes[3], pixlit::sphere_spec(0.6f, 48, 24), 2.0f, 1.0f);

    s.textures.clear();
    s.textures.push_back(brick_normal_map(256));                         // 0
    s.textures.push_back(brick_colors(256));                             // 1
    s.textures.push_back(dimple_normal_map(256, 16.0f));                 // 2
    s.textures.push_back(solid_texture(64, 230, 190, 90, 250, 215, 120, 4));   // 3 gold
    s.textures.push_back(solid_texture(64, 70, 120, 220, 90, 150, 235, 8));    // 4 blue
    s.textures.push_back(solid_texture(64, 90, 200, 110, 130, 220, 140, 6));   // 5 green

    pl::SceneMaterial floor;
    floor.ambient = glm::vec3(0.35f);
    floor.diffuse = glm::vec3(0.95f);
    floor.specular = glm::vec3(0.25f);
    floor.shininess = 16.0f;
    pl::SceneMaterial gold;
    gold.ambient = glm::vec3(0.3f);
    gold.diffuse = glm::vec3(0.9f);
    gold.specular = glm::vec3(0.8f, 0.75f, 0.6f);
    gold.shininess = 32.0f;
    pl::SceneMaterial shiny = gold;
    shiny.specular = glm::vec3(0.9f);
    shiny.shininess = 48.0f;
    pl::SceneMaterial green = gold;
    green.specular = glm::vec3(0.6f);
    green.shininess = 24.0f;

    const glm::mat4 floor_m = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, -1.0f, 0)),
                                          -1.5707963f, glm::vec3(1, 0, 0));
    const glm::mat4 torus_m = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-1.9f, 0.1f, -0.2f)),
                                          1.1f, glm::vec3(1, 0.2f, 0));
    const glm::mat4 sphere_m = glm::translate(glm::mat4(1.0f), glm::vec3(1.9f, -0.05f, -0.3f));
    const glm::mat4 ellipsoid_m = glm::scale(
        glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, -0.55f, 1.5f)), 0.5f, glm::vec3(0, 1, 0)),
        glm::vec3(1.9f, 0.55f, 0.9f));   // the non-uniformly scaled object

    s.objects.clear();
    s.objects.push_back(object(s.meshes[0], floor_m, s.textures[0], s.textures[1], floor));
    s.objects.push_back(object(s.meshes[1], torus_m, s.textures[0], s.textures[3], gold));
    s.objects.push_back(object(s.meshes[2], sphere_m, s.textures[2], s.textures[4], shiny));
    s.objects.push_back(object(s.meshes[3], ellipsoid_m, s.textures[2], s.textures[5], green));

    // Mip chains: normal maps (textures 0 and 2) renormalised per level, colours averaged.
    s.mip_memory.assign(s.textures.size(), {});
    s.mips.assign(s.textures.size(), pixlit::MipChain{});
    for (std::size_t i = 0; i < s.textures.size(); ++i) {
        const pixlit::TextureView v = s.textures[i].view();
        s.mip_memory[i].assign(pixlit::mip_chain_bytes(v.width, v.height, v.format) / 4u + 1u, 0u);
        const pixlit::MipContent content = (i == 0 || i == 2) ? pixlit::MipContent::normal_map : pixlit::MipContent::color;
        if (pixlit::build_mip_chain(v, s.mip_memory[i].data(), s.mip_memory[i].size() * 4u, content, &s.mips[i]) !=
            pixlit::Status::ok)
            s.mips[i] = pixlit::MipChain{};
    }
    for (pl::SceneObject& o : s.objects)
        for (std::size_t i = 0; i < s.textures.size(); ++i) {
            if (s.mips[i].level_count == 0) continue;
            if (o.normal_map.data == s.textures[i].texels.data()) o.normal_map_mips = &s.mips[i];
            if (o.base_texture.data == s.textures[i].texels.data()) o.base_texture_mips = &s.mips[i];
        }

    s.lights.assign(3, pl::SceneLight{});
    pl::SceneLight& spot = s.lights[0];
    spot.position_world = glm::vec4(0.6f, 4.5f, 2.2f, 1.0f);
    spot.spot_direction_world = glm::normalize(glm::vec3(-0.2f, -1.0f, -0.5f));
    spot.spot_cutoff_deg = 32.0f;
    spot.spot_exponent = 6.0f;
    spot.k0 = 1.0f;
    spot.k1 = 0.02f;
    spot.k2 = 0.01f;
    spot.diffuse = glm::vec3(1.0f, 0.92f, 0.75f);
    spot.specular = glm::vec3(1.0f, 0.95f, 0.85f);
    pl::SceneLight& point = s.lights[1];
    point.position_world = glm::vec4(-3.2f, 1.4f, 2.4f, 1.0f);
    point.k0 = 0.3f;
    point.k1 = 0.15f;
    point.k2 = 0.06f;
    point.diffuse = glm::vec3(0.45f, 0.65f, 1.0f);
    point.specular = glm::vec3(0.5f, 0.7f, 1.0f);
    pl::SceneLight& sun = s.lights[2];
    sun.position_world = glm::vec4(glm::normalize(glm::vec3(0.6f, 1.0f, 0.35f)), 0.0f);
    sun.diffuse = glm::vec3(0.35f, 0.33f, 0.3f);
    sun.specular = glm::vec3(0.3f);

    s.scene.objects = s.objects.data();
    s.scene.object_count = static_cast<std::int32_t>(s.objects.size());
    s.scene.lights = s.lights.data();
    s.scene.light_count = static_cast<std::int32_t>(s.lights.size());
    s.scene.global_ambient = glm::vec3(0.12f);
    s.scene.local_viewer = true;
    s.scene.separate_specular = true;
    s.scene.camera.view = glm::lookAt(glm::vec3(0.0f, 2.3f, 6.6f), glm::vec3(0.0f, -0.1f, 0.0f), glm::vec3(0, 1, 0));
    s.scene.camera.projection = glm::perspective(0.75f, static_cast<float>(width) / static_cast<float>(height), 0.5f, 40.0f);
}

void build_quad_scene(OwnedScene& s, QuadScene which, std::int32_t width, std::int32_t height) {
    s.meshes.resize(1);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    // The quad's aspect is in the mesh, not in the model matrix: a non-uniform model scale
    // would put the surface-local path's known error into every benchmark figure.
    make_mesh(s.meshes[0], pixlit::plane_spec(2.0f * aspect, 2.0f, 8, 8), 3.0f, 2.0f);
    s.textures.clear();
    s.textures.push_back(brick_normal_map(256));
    pl::SceneMaterial m;
    m.ambient = glm::vec3(0.3f, 0.25f, 0.2f);
    m.diffuse = glm::vec3(0.75f, 0.45f, 0.35f);
    m.specular = which == QuadScene::dir_diffuse_only ? glm::vec3(0.0f) : glm::vec3(0.5f);
    m.shininess = 24.0f;
    s.objects.clear();
    pl::SceneObject o;
    o.mesh = &s.meshes[0].mesh;
    // The quad spans [-aspect, aspect] x [-1, 1] at z = 0, scaled by 1.05 to cover the view.
    o.model = glm::scale(glm::mat4(1.0f), glm::vec3(1.05f));
    o.material = m;
    o.normal_map = s.textures[0].view();
    s.objects.push_back(o);
    s.lights.assign(which == QuadScene::spot ? 2 : 1, pl::SceneLight{});
    if (which == QuadScene::spot) {
        s.lights[0].position_world = glm::vec4(-0.5f, 0.3f, 1.2f, 1.0f);
        s.lights[0].spot_direction_world = glm::normalize(glm::vec3(0.3f, -0.1f, -1.0f));
        s.lights[0].spot_cutoff_deg = 35.0f;
        s.lights[0].spot_exponent = 6.0f;
        s.lights[0].k1 = 0.2f;
        s.lights[0].k2 = 0.1f;
        s.lights[1].position_world = glm::vec4(0.8f, -0.4f, 0.9f, 1.0f);
        s.lights[1].k1 = 0.3f;
        s.lights[1].k2 = 0.2f;
        s.lights[1].diffuse = glm::vec3(0.8f, 0.8f, 1.0f);
    } else {
        s.lights[0].position_world = glm::vec4(glm::normalize(glm::vec3(0.4f, 0.5f, 1.0f)), 0.0f);
    }
    s.scene.objects = s.objects.data();
    s.scene.object_count = 1;
    s.scene.lights = s.lights.data();
    s.scene.light_count = static_cast<std::int32_t>(s.lights.size());
    s.scene.global_ambient = glm::vec3(0.1f);
    s.scene.local_viewer = which == QuadScene::spot;
    s.scene.separate_specular = which == QuadScene::spot;
    // Eye at z = 2.414 with a 45 degree vertical field of view sees y in [-1, 1] at z = 0.
    s.scene.camera.view = glm::lookAt(glm::vec3(0, 0, 2.4142135f), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    s.scene.camera.projection = glm::perspective(0.7853982f, static_cast<float>(width) / static_cast<float>(height), 0.5f, 10.0f);
}

}  // namespace demo
