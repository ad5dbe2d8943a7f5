// footprint-requires: pixlit/lighting/render.h pixlit/core/mesh_gen.h
// footprint-links: lighting
// One per-pixel configuration: a normal-mapped sphere lit per pixel by one directional light
// into a 320x240 RGB565 frame rendered in 15 strips of 16 rows with a 16-bit depth strip,
// scalar kernels. By default the GeForce2 surface-local path at the register-combiner rung
// (integer only, bit-exact), diffuse only. When the build compiles exactly one variant
// (PIXLIT_VARIANTS=<one key>, as footprint.sh does), the app draws with that key's path,
// rung and features instead (the key must have one directional light and features among
// nm, ss, spec). Exit 0 when the sphere covers the centre.
#include <cstddef>
#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>

#include "pixlit/core/color.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/render.h"

#include "footprint_probe.h"

namespace {
constexpr std::int32_t kWidth = 320;
constexpr std::int32_t kHeight = 240;
constexpr std::int32_t kStripRows = 16;
constexpr std::int32_t kSlices = 16;
constexpr std::int32_t kStacks = 12;
constexpr std::uint32_t kMaxVertices = 256;   // checked against required_vertices() below
constexpr std::uint32_t kMaxIndices = 1152;
constexpr std::int32_t kMapSize = 16;
alignas(8) std::uint16_t g_color[kWidth * kStripRows];
alignas(8) std::uint16_t g_depth[kWidth * kStripRows];
float g_positions[3 * kMaxVertices];
float g_normals[3 * kMaxVertices];
float g_uvs[2 * kMaxVertices];
float g_tangents[4 * kMaxVertices];
std::uint16_t g_indices[kMaxIndices];
std::uint32_t g_normal_map[kMapSize * kMapSize];
// RenderOptions::vertex_slots, triangles_per_flush and cube_size bound it (the defaults need
// about 0.8 MB for this strip: whole-mesh lighting, 2048-triangle flushes, a 64-texel cube).
constexpr std::size_t kWorkspaceBytes = 16 * 1024;   // checked against render_workspace_bytes()
alignas(16) unsigned char g_workspace[kWorkspaceBytes];
std::uint16_t g_centre = 0;
}  // namespace

int main() {
    namespace pl = pixlit::lighting;
    const pixlit::MeshSpec spec = pixlit::sphere_spec(1.0f, kSlices, kStacks);
    if (pixlit::required_vertices(spec) > kMaxVertices || pixlit::required_indices(spec) > kMaxIndices) return 3;
    pixlit::MeshBuffers buffers;
    buffers.positions = g_positions;
    buffers.normals = g_normals;
    buffers.uvs = g_uvs;
    buffers.tangents = g_tangents;
    buffers.indices = g_indices;
    buffers.index_type = pixlit::IndexType::u16;
    buffers.vertex_capacity = kMaxVertices;
    buffers.index_capacity = kMaxIndices;
    pixlit::Mesh mesh;
    if (pixlit::generate_mesh(spec, buffers, &mesh) != pixlit::Status::ok) return 2;
    // A bumpy tangent-space normal map: rows alternate between tilted and flat normals.
    for (std::int32_t y = 0; y < kMapSize; ++y) {
        for (std::int32_t x = 0; x < kMapSize; ++x) {
            const std::uint32_t nx = (y & 2) != 0 ? 170u : 128u;
            const std::uint32_t nz = (y & 2) != 0 ? 230u : 255u;
            g_normal_map[y * kMapSize + x] = nx | (128u << 8) | (nz << 16) | (255u << 24);
        }
    }

    pl::SceneObject object;
    object.mesh = &mesh;
    object.model = glm::mat4(1.0f);
    object.normal_map.data = g_normal_map;
    object.normal_map.width = kMapSize;
    object.normal_map.height = kMapSize;
    object.normal_map.stride_bytes = kMapSize * 4;
    object.normal_map.format = pixlit::TextureFormat::rgba8;
    pl::RenderOptions options;
    options.path = pl::Path::surface_local;
    options.rung = pl::Rung::register_combiners;
    bool specular = false;
    if (pl::compiled_variant_count() == 1) {
        const pl::VariantKey k = pl::compiled_variant(0);
        const std::uint16_t known = pl::kFeatNormalMap | pl::kFeatSelfShadow | pl::kFeatSpecular;
        if (k.light_count != 1 || k.positional_mask != 0 || (k.features & ~known) != 0 ||
            (k.features & pl::kFeatNormalMap) == 0) {
            footprint::report("unsupported_variant_code", pl::encode(k));
            return 6;
        }
        options.path = k.path;
        options.rung = k.rung;
        options.self_shadow = (k.features & pl::kFeatSelfShadow) != 0;
        specular = (k.features & pl::kFeatSpecular) != 0;
    }
    pl::SceneLight light;
    light.position_world = glm::vec4(0.5f, 0.8f, 1.0f, 0.0f);
    if (!specular) light.specular = glm::vec3(0.0f);
    if (specular) {
        object.material.specular = glm::vec3(0.5f);
        object.material.shininess = 16.0f;
    }
    pl::Scene scene;
    scene.objects = &object;
    scene.object_count = 1;
    scene.lights = &light;
    scene.light_count = 1;
    scene.camera.view = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -3.0f));
    scene.camera.projection = glm::perspective(0.8f, 320.0f / 240.0f, 1.0f, 10.0f);
    options.isa = pixlit::Isa::scalar;
    options.frame_width = kWidth;
    options.frame_height = kHeight;
    // Memory over speed, as a small target would choose: 48 vertices lit at a time, flushes
    // of 16 triangles, and a 16-texel normalisation cube map (4.6 KB; the default 64 is 72 KB)
    // for the rungs that use one.
    options.vertex_slots = 48;
    options.triangles_per_flush = 16;
    options.cube_size = 16;
    const std::size_t workspace = pl::render_workspace_bytes(scene, options, kWidth, kStripRows);
    footprint::report("workspace_bytes_needed", workspace);
    if (workspace == 0 || workspace > kWorkspaceBytes) return 4;

    footprint::paint_stack();
    for (std::int32_t y0 = 0; y0 < kHeight; y0 += kStripRows) {
        pixlit::ColorView color = pixlit::make_color_view(g_color, kWidth, kStripRows, kWidth * 2,
                                                          pixlit::PixelFormat::rgb565);
        pixlit::DepthView depth = pixlit::make_depth_view(g_depth, kWidth, kStripRows, kWidth * 2,
                                                          pixlit::DepthFormat::d16);
        color.origin_y = y0;
        depth.origin_y = y0;
        if (pixlit::clear(color, pixlit::Rgba8{0, 0, 0, 255}) != pixlit::Status::ok) return 2;
        if (pixlit::clear(depth, 1.0f) != pixlit::Status::ok) return 2;
        pl::VariantKey missing;
        const pixlit::Status s =
            pl::render(scene, options, color, &depth, g_workspace, kWorkspaceBytes, &missing);
        if (s != pixlit::Status::ok) {
            footprint::report("render_status", static_cast<std::size_t>(s));
            footprint::report("missing_variant_code", pl::encode(missing));
            return 5;
        }
        if (y0 <= 120 && 120 < y0 + kStripRows) g_centre = g_color[(120 - y0) * kWidth + 160];
    }
    footprint::report("stack_bytes", footprint::stack_used());
    return g_centre != 0 ? 0 : 1;
}
