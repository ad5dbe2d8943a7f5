// footprint-requires: pixlit/lighting/gouraud.h pixlit/lighting/vertex_stage.h pixlit/core/mesh_gen.h
// footprint-links: lighting
// The minimal Gouraud-only configuration: a lit sphere (one directional light, GL lighting
// equation per vertex in float, eye space) rendered as a 320x240 RGB565 frame in 15 strips of
// 16 rows with a 16-bit depth strip, scalar kernels. Only render_gouraud and what it calls are
// linked (--gc-sections); footprint.sh builds it with PIXLIT_GL_VERTEX_STAGE=minimal (float
// eye-space lighting only). RAM: the vertex stage lights the mesh in chunks into a scratch of
// kScratchVertices vertices (render_gouraud draws chunk by chunk when the scratch is smaller
// than the mesh; same pixels), and the raster arena holds kTrianglesPerFlush triangles.
// Exit status 0 when the sphere covers the frame's centre.
#include <cstddef>
#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>

#include "pixlit/core/color.h"
#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/gouraud.h"
#include "pixlit/lighting/vertex_stage.h"
#include "pixlit/raster/raster.h"

#include "footprint_probe.h"

namespace {
constexpr std::int32_t kWidth = 320;
constexpr std::int32_t kHeight = 240;
constexpr std::int32_t kStripRows = 16;
constexpr std::int32_t kSlices = 16;
constexpr std::int32_t kStacks = 12;
constexpr std::uint32_t kMaxVertices = 256;   // checked against required_vertices() below
constexpr std::uint32_t kMaxIndices = 1152;
alignas(8) std::uint16_t g_color[kWidth * kStripRows];
alignas(8) std::uint16_t g_depth[kWidth * kStripRows];
float g_positions[3 * kMaxVertices];
float g_normals[3 * kMaxVertices];
std::uint16_t g_indices[kMaxIndices];
constexpr std::uint32_t kScratchVertices = 64;
float g_clip[4 * kScratchVertices];
float g_varyings[pixlit::gl::kGouraudVaryings * kScratchVertices];
// 12 triangles per flush keep the arena in 6 KiB since the raster's records became 64-byte
// aligned lines (fourth session: 16 per flush needed 6,896 bytes on x86-64); the pixels do
// not depend on the flush size.
constexpr std::int32_t kTrianglesPerFlush = 12;
constexpr std::size_t kArenaBytes = 6 * 1024;   // checked against arena_bytes_for() below
alignas(16) unsigned char g_arena[kArenaBytes];
std::uint16_t g_centre = 0;
}  // namespace

int main() {
    namespace pr = pixlit::raster;
    namespace gl = pixlit::gl;
    const pixlit::MeshSpec spec = pixlit::sphere_spec(1.0f, kSlices, kStacks);
    if (pixlit::required_vertices(spec) > kMaxVertices || pixlit::required_indices(spec) > kMaxIndices) {
        footprint::report("required_vertices", pixlit::required_vertices(spec));
        footprint::report("required_indices", pixlit::required_indices(spec));
        return 3;
    }
    pixlit::MeshBuffers buffers;
    buffers.positions = g_positions;
    buffers.normals = g_normals;
    buffers.indices = g_indices;
    buffers.index_type = pixlit::IndexType::u16;
    buffers.vertex_capacity = kMaxVertices;
    buffers.index_capacity = kMaxIndices;
    pixlit::Mesh mesh;
    if (pixlit::generate_mesh(spec, buffers, &mesh) != pixlit::Status::ok) return 2;

    gl::Transforms transforms;
    transforms.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -3.0f));
    transforms.projection = glm::perspective(0.8f, 320.0f / 240.0f, 1.0f, 10.0f);
    transforms.viewport = {0, 0, kWidth, kHeight, 0.0f, 1.0f};
    gl::LightingState lighting = gl::default_state();
    lighting.light[0].enabled = true;
    lighting.light[0].position_eye = glm::vec4(0.5f, 0.8f, 1.0f, 0.0f);
    const gl::VertexStageOptions options;
    gl::VertexStageOutput out;
    out.clip = g_clip;
    out.varyings = g_varyings;
    out.capacity = kScratchVertices;

    if (pr::Rasterizer::arena_bytes_for(kWidth, kStripRows, kTrianglesPerFlush, gl::kGouraudVaryings, 0) > kArenaBytes) return 4;
    pr::Rasterizer rasterizer(g_arena, kArenaBytes);
    pr::RasterState state;
    state.viewport = pixlit::Rect{0, 0, kWidth, kHeight};
    state.cull = pr::CullMode::back;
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
        if (gl::render_gouraud(rasterizer, mesh, transforms, lighting, options, &out, state, color,
                               &depth, pixlit::Isa::scalar) != pixlit::Status::ok) {
            return 2;
        }
        if (y0 <= 120 && 120 < y0 + kStripRows) g_centre = g_color[(120 - y0) * kWidth + 160];
    }
    footprint::report("stack_bytes", footprint::stack_used());
    footprint::report("arena_bytes_needed",
                      pr::Rasterizer::arena_bytes_for(kWidth, kStripRows, kTrianglesPerFlush, gl::kGouraudVaryings, 0));
    footprint::report("vertices", mesh.vertex_count);
    return g_centre != 0 ? 0 : 1;
}
