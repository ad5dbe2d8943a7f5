// Private: the vertex stage in two steps, so that render_gouraud() can light a mesh in chunks
// of vertices: plan once per draw (validation and prepared lighting), then light any vertex
// range. Which precisions and spaces exist is build-time configuration (PIXLIT_GL_VERTEX_STAGE,
// lighting/src/gl/sources.cmake -> pixlit_gl_config.h): a minimal build has only the float
// eye-space path and leaves the fixed-point equation, the double-precision preparation and the
// object/surface-local spaces out of the binary.
#ifndef PIXLIT_LIGHTING_SRC_GL_VERTEX_STAGE_PLAN_H
#define PIXLIT_LIGHTING_SRC_GL_VERTEX_STAGE_PLAN_H

#include <cstdint>

#include "pixlit/lighting/gl_fixed.h"
#include "pixlit/lighting/vertex_stage.h"
#include "pixlit_gl_config.h"

namespace pixlit::gl::detail {

struct VertexStagePlan {
    PreparedLighting<float> pf;
#if PIXLIT_GL_FIXED
    PreparedLightingFixed px;
#endif
    glm::mat4 mvp{1.0f};
    glm::mat4 modelview{1.0f};
    glm::mat3 nm{1.0f};
    float rescale = 1.0f;
    NormalOptions normals;
    LightingSpace used = LightingSpace::eye;
    bool fixed = false;
    bool two = false;
    std::int32_t nv = kGouraudVaryings;   // varyings per vertex
};

// run_vertex_stage()'s checks in its order, with `capacity < min_capacity` as buffer_too_small
// (run_vertex_stage: the vertex count; render_gouraud: up to 3, it lights in chunks).
Status plan_vertex_stage(const Mesh& mesh, const Transforms& t, const LightingState& s,
                         const VertexStageOptions& o, std::uint32_t capacity, std::uint32_t min_capacity,
                         VertexStagePlan* plan) noexcept;

// Lights vertex `v` of the mesh into clip[0..4) and varyings[0..plan.nv).
void light_vertex_at(const VertexStagePlan& plan, const Mesh& mesh, std::uint32_t v, float* clip,
                     float* varyings) noexcept;

}  // namespace pixlit::gl::detail

#endif
