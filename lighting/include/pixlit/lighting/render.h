// The render entry point: a scene (objects, lights, camera) and options (path, rung) drawn
// into the caller's colour (and depth) view, through the per-pixel kernels.
//
// Memory: render() uses only the workspace the caller passes (render_workspace_bytes());
// nothing is allocated while drawing. Textures are RGBA8 (TextureFormat::rgba8, stride a
// multiple of 4): the kernels gather one 32-bit texel per lane.
#ifndef PIXLIT_LIGHTING_RENDER_H
#define PIXLIT_LIGHTING_RENDER_H

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"
#include "pixlit/core/texture.h"
#include "pixlit/core/view.h"
#include "pixlit/lighting/combiners.h"
#include "pixlit/lighting/cube_map.h"
#include "pixlit/lighting/perpixel.h"
#include "pixlit/lighting/rungs.h"
#include "pixlit/lighting/sampling.h"
#include "pixlit/lighting/variant.h"
#include "pixlit/platform/cpu.h"

namespace pixlit {
class ThreadPool;   // pixlit/platform/threads.h (hosted builds with threads)

namespace lighting {

struct SceneMaterial {
    glm::vec3 emission{0.0f};
    glm::vec3 ambient{0.2f};
    glm::vec3 diffuse{0.8f};
    glm::vec3 specular{0.0f};
    float alpha = 1.0f;
    float shininess = 0.0f;   // [0, 128]
};

struct SceneObject {
    const Mesh* mesh = nullptr;        // needs normals; tangents and uvs for normal maps
    glm::mat4 model{1.0f};             // object -> world
    SceneMaterial material;
    TextureView normal_map;            // data == nullptr: no normal map
    TextureView base_texture;          // data == nullptr: no base texture
    // Mip chains (sampling.h build_mip_chain; levels[0] must be the texture itself), read by
    // TexFilter::trilinear; null: no chain (trilinear reads as bilinear).
    const MipChain* normal_map_mips = nullptr;
    const MipChain* base_texture_mips = nullptr;
};

// A light in world space (GL semantics: w = 0 is directional, towards the light).
struct SceneLight {
    glm::vec4 position_world{0.0f, 0.0f, 1.0f, 0.0f};
    glm::vec3 spot_direction_world{0.0f, 0.0f, -1.0f};
    float spot_cutoff_deg = 180.0f;    // [0, 90] or 180
    float spot_exponent = 0.0f;        // [0, 128]
    float k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;
    glm::vec3 ambient{0.0f};
    glm::vec3 diffuse{1.0f};
    glm::vec3 specular{1.0f};
};

struct Camera {
    glm::mat4 view{1.0f};              // world -> eye
    glm::mat4 projection{1.0f};        // eye -> clip
};

struct Scene {
    const SceneObject* objects = nullptr;
    std::int32_t object_count = 0;
    const SceneLight* lights = nullptr;
    std::int32_t light_count = 0;      // 0..kMaxPerPixelLights
    glm::vec3 global_ambient{0.2f};
    bool local_viewer = false;
    bool separate_specular = false;
    Camera camera;
};

struct RenderOptions {
    Path path = Path::texel_matrix;
    Rung rung = Rung::float_exact;
    TexFilter filter = TexFilter::bilinear;  // trilinear needs the objects' mip chains
    bool self_shadow = true;
    bool per_pixel_attenuation = true;       // texel_matrix: attenuation and spot per pixel
    rc::CombinerBudget budget = rc::CombinerBudget::unlimited;
    std::int32_t cube_size = 64;             // when the rung uses a cube map
    cube::Filter cube_filter = cube::Filter::bilinear;
    const std::uint8_t* cube_map = nullptr;  // a map of cube_size from cube_map.h, or null:
                                             // generated into the workspace
    Isa isa = best_isa();
    ThreadPool* pool = nullptr;              // pixlit/platform/threads.h; null: this thread only
    std::int32_t frame_width = 0;            // 0: the colour view is the whole frame
    std::int32_t frame_height = 0;
    // Workspace for small targets; both change only the memory, never the bytes drawn.
    // triangles_per_flush: triangles the raster bins before it renders them; 0: 2048
    // (1..kMaxTrianglesPerFlush). vertex_slots: vertices lit at a time; 0: the largest mesh's
    // vertex count; fewer (at least 3): a mesh with more vertices is lit and drawn in chunks
    // of at most 32 triangles, a vertex shared by two chunks lit twice.
    std::int32_t triangles_per_flush = 0;
    std::uint32_t vertex_slots = 0;
};

inline constexpr std::int32_t kDefaultTrianglesPerFlush = 2048;
inline constexpr std::int32_t kMaxTrianglesPerFlush = 1 << 20;

// The key render() would use for object `o` (for variant_compiled() and messages).
VariantKey variant_for(const Scene& scene, const SceneObject& o, const RenderOptions& opt) noexcept;

// Workspace bytes for render() with these inputs (0 if the inputs are invalid).
std::size_t render_workspace_bytes(const Scene& scene, const RenderOptions& opt,
                                   std::int32_t width, std::int32_t height) noexcept;

// Draws every object. The caller clears colour and depth. Errors, before anything is drawn:
// null_pointer, invalid_size (object/light counts), too_many_lights, invalid_value
// (triangles_per_flush or vertex_slots out of range, a spot
// cutoff/exponent or shininess outside GL's range, a texture that is not RGBA8 with a
// stride multiple of 4 -> unsupported_format), non_finite, buffer_too_small (workspace),
// variant_not_compiled (missing_key, if not null, receives the key), the mesh's validate()
// errors, and not_available (ISA not supported).
Status render(const Scene& scene, const RenderOptions& opt, const ColorView& color,
              const DepthView* depth, void* workspace, std::size_t workspace_bytes,
              VariantKey* missing_key = nullptr) noexcept;

}  // namespace lighting
}  // namespace pixlit

#endif
