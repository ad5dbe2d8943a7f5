// The per-vertex (Gouraud) path of the vertex stage: every vertex of a mesh is transformed to
// clip space and lit by the GL equation in the chosen space and precision, giving colour
// varyings for the raster (gouraud.h). Writes only into caller-owned arrays; no allocation.
#ifndef PIXLIT_LIGHTING_VERTEX_STAGE_H
#define PIXLIT_LIGHTING_VERTEX_STAGE_H

#include <cstdint>

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"
#include "pixlit/lighting/gl_lighting.h"
#include "pixlit/lighting/transform.h"

namespace pixlit::gl {

enum class Precision : std::uint8_t {
    float32,  // PreparedLighting<float>
    fixed,    // integer-only equation (gl_fixed.h); the vertex transforms stay float. Not with
              // colour material or surface-local space (variant_not_compiled).
};

// Varyings per vertex: primary RGBA, secondary RGB (0 in single-colour mode); two-sided
// lighting appends the back-face colours in the same layout.
inline constexpr std::int32_t kGouraudVaryings = 7;
inline constexpr std::int32_t kGouraudTwoSidedVaryings = 2 * kGouraudVaryings;

struct VertexStageOptions {
    LightingSpace space = LightingSpace::eye;  // requested; non-angle-preserving -> eye
    Precision precision = Precision::float32;
};

struct VertexStageOutput {
    float* clip = nullptr;       // 4 floats per vertex (x, y, z, w)
    float* varyings = nullptr;   // gouraud_varying_count(state) floats per vertex
    std::uint32_t capacity = 0;  // vertices both arrays can hold
    std::int32_t varying_count = 0;           // set by run_vertex_stage
    LightingSpace space_used = LightingSpace::eye;  // set by run_vertex_stage
};

std::int32_t gouraud_varying_count(const LightingState& s) noexcept;

// Lights mesh.vertex_count vertices. The current colour (colour material) is the mesh's
// colours array, or GL's initial (1, 1, 1, 1) without one. Surface-local space takes the frame
// from mesh.tangents (T, B = w cross(N, T), N = the normalised normal).
// Errors (nothing written): validate(mesh) with normals required (and tangents for
// surface_local), validate(transforms), prepare_lighting errors, null_pointer (out arrays),
// buffer_too_small (capacity < vertex_count), variant_not_compiled (fixed with colour
// material or surface_local), invalid_value (fixed with values outside gl_fixed.h's ranges).
Status run_vertex_stage(const Mesh& mesh, const Transforms& transforms, const LightingState& state,
                        const VertexStageOptions& options, VertexStageOutput* out) noexcept;

}  // namespace pixlit::gl

#endif
