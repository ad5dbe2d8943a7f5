// Mesh generators that write into caller-provided arrays. Ask for the sizes first
// (required_vertices, required_indices), provide MeshBuffers with at least that capacity, then
// generate_mesh() fills them and returns a Mesh view over them. Nothing is allocated.
//
// Conventions shared by every shape (tests check each):
//  - Parameterisation: every surface is P(u, v) with cross(dP/du, dP/dv) pointing along the
//    outward normal, so the analytic tangent frame is right-handed (handedness w = +1) and
//    triangles are counter-clockwise seen from outside.
//  - v = 0 is the bottom/south/first texture row; u increases to the right seen from outside.
//  - UV seams are split: the seam column (u = 0 and u = 1) is stored twice with the same
//    position, normal and tangent, so a wrap-around texture shows no seam and an interpolated
//    u never runs backwards across a triangle.
//  - The sphere's poles are split into one vertex per slice (u at the slice's centre), each
//    used by one triangle: the pole row has no degenerate triangles, but the frames of the
//    coincident pole vertices differ (the pole is a singularity of any tangent field).
//  - The cube has one UV chart [0,1]^2 per face and no shared vertices between faces, so its
//    normals and tangents are discontinuous across the edges by design.
//  - If MeshBuffers::tangents is not null it receives the analytic tangent dP/du, normalised
//    (at the sphere's poles, the limit along the slice), w = +1.
#ifndef PIXLIT_CORE_MESH_GEN_H
#define PIXLIT_CORE_MESH_GEN_H

#include <cstdint>

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"

namespace pixlit {

enum class MeshShape : std::uint8_t {
    plane,      // XY plane at z = 0, normal +z, size x size2, segments_u x segments_v cells
    uv_sphere,  // radius size, axis +y, segments_u slices (>= 3), segments_v stacks (>= 2)
    torus,      // ring radius size around +y, tube radius size2, segments_u around the
                // ring (>= 3), segments_v around the tube (>= 3)
    cube,       // edge length 2 * size centred at the origin, segments_u x segments_u cells
                // per face (segments_v is ignored)
    cylinder,   // radius size, height size2 along +y centred at the origin, segments_u slices
                // (>= 3), segments_v stacks (>= 1), flat caps if caps is true
};

struct MeshSpec {
    MeshShape shape = MeshShape::plane;
    std::int32_t segments_u = 8;
    std::int32_t segments_v = 8;
    float size = 1.0f;
    float size2 = 1.0f;
    bool caps = true;
};

// Largest segment count per direction: the largest cube (6 faces of 1024 x 1024 cells) stays
// below kMaxMeshVertices and kMaxMeshIndices (static_asserts in mesh_gen.cpp).
inline constexpr std::int32_t kMaxMeshSegments = 1024;

constexpr MeshSpec plane_spec(float width, float height, std::int32_t cells_x,
                              std::int32_t cells_y) noexcept {
    return {MeshShape::plane, cells_x, cells_y, width, height, false};
}
constexpr MeshSpec sphere_spec(float radius, std::int32_t slices, std::int32_t stacks) noexcept {
    return {MeshShape::uv_sphere, slices, stacks, radius, 0.0f, false};
}
constexpr MeshSpec torus_spec(float ring_radius, float tube_radius, std::int32_t ring_segments,
                              std::int32_t tube_segments) noexcept {
    return {MeshShape::torus, ring_segments, tube_segments, ring_radius, tube_radius, false};
}
constexpr MeshSpec cube_spec(float half_extent, std::int32_t cells_per_edge) noexcept {
    return {MeshShape::cube, cells_per_edge, cells_per_edge, half_extent, 0.0f, false};
}
constexpr MeshSpec cylinder_spec(float radius, float height, std::int32_t slices,
                                 std::int32_t stacks, bool caps) noexcept {
    return {MeshShape::cylinder, slices, stacks, radius, height, caps};
}

// ok, or invalid_size (segments below the shape's minimum or above kMaxMeshSegments),
// invalid_value (size or size2 <= 0 where used, or a torus whose tube is not thinner than its
// ring), non_finite (NaN/Inf sizes).
Status validate(const MeshSpec& spec) noexcept;

// Exact counts generate_mesh() writes; 0 if the spec does not validate.
std::uint32_t required_vertices(const MeshSpec& spec) noexcept;
std::uint32_t required_indices(const MeshSpec& spec) noexcept;

// Fills positions, indices and whichever of normals, uvs, tangents are non-null, and sets
// *out to a Mesh over them. Errors (nothing written): validate(spec) failures; null_pointer
// (positions, indices or out); buffer_too_small (a capacity below the required count);
// invalid_size (u16 indices but more than 65536 vertices).
Status generate_mesh(const MeshSpec& spec, const MeshBuffers& buffers, Mesh* out) noexcept;

// "plane", "uv_sphere", ...
const char* shape_name(MeshShape shape) noexcept;

}  // namespace pixlit

#endif
