// Tangent frames: per-vertex tangent T and handedness w from positions and UVs, and the
// surface-local matrix S_l = [T B N P] that moves light and eye vectors into the frame in
// which a tangent-space normal map is expressed.
//
// How compute_tangents() builds a frame (Lengyel's method with MikkTSpace-style weighting):
//  1. Per triangle with edges e1 = P1 - P0, e2 = P2 - P0 and UV deltas (du1, dv1), (du2, dv2):
//     det = du1 dv2 - du2 dv1, T_f = (e1 dv2 - e2 dv1) / det (= dP/du), B_f = dP/dv.
//     The triangle's handedness is sign(det), flipped if the face normal cross(e1, e2) points
//     away from the vertex normals.
//  2. Degenerate triangles contribute nothing: zero position area (|e1 x e2| <= 1e-12 of
//     |e1| |e2|) or zero UV area (|det| <= 1e-9 of |(du1, dv1)| |(du2, dv2)|: coincident or
//     collinear UVs).
//  3. Per corner, T_f is projected onto the tangent plane of that vertex's normal, normalised
//     and added with a weight (TangentWeighting: corner angle by default, as MikkTSpace, so a
//     frame does not depend on how a flat region is triangulated; or area; or both).
//  4. Mirrored UV charts: vertices are KEPT, never split (an index buffer in flash cannot
//     grow). A vertex whose triangles disagree in handedness takes the handedness of the
//     larger total weight and only those triangles' tangents; it is reported as a handedness
//     conflict (split such vertices in the asset; the generators never produce them).
//  5. T = normalise(acc - N (N . acc)) (Gram-Schmidt). If nothing was accumulated or the result
//     is shorter than 1e-4 of the total weight accumulated (all triangles degenerate, or unit
//     tangents cancelled), the fallback is
//     the projection of the coordinate axis least parallel to N: deterministic, continuous in
//     N away from ties, never NaN. A zero or non-finite normal is replaced by +z first.
//  The stored tangent is (T, w) with w = +1 or -1 and the binormal is B = w * cross(N, T).
#ifndef PIXLIT_LIGHTING_TANGENT_FRAME_H
#define PIXLIT_LIGHTING_TANGENT_FRAME_H

#include <cstdint>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"

namespace pixlit {

enum class TangentWeighting : std::uint8_t {
    angle,            // corner angle (default)
    area,             // triangle area
    area_and_angle,   // product of both
};

struct TangentStats {
    std::uint32_t degenerate_position_triangles = 0;
    std::uint32_t degenerate_uv_triangles = 0;
    std::uint32_t fallback_vertices = 0;       // vertices given the fallback tangent
    std::uint32_t handedness_conflicts = 0;    // vertices with triangles of both handedness
};

// Writes 4 floats per vertex (T.xyz, w) to out_tangents (4 * out_capacity floats). Needs
// positions, normals, uvs and indices. Errors (nothing written): validate(mesh, normals|uvs)
// failures; null_pointer (out_tangents); buffer_too_small (out_capacity < vertex_count).
// out_tangents may be the mesh's own tangent array. stats may be null.
Status compute_tangents(const Mesh& mesh, float* out_tangents, std::uint32_t out_capacity,
                        TangentWeighting weighting = TangentWeighting::angle,
                        TangentStats* stats = nullptr) noexcept;

// Vertex normals from the faces: sum of face normals weighted by `weighting` (angle, area,
// or both), normalised; a vertex of only degenerate triangles gets +z. Needs positions and
// indices. out_normals: 3 * out_capacity floats (may be the mesh's own normal array only if
// the caller does not need the old normals: they are not read).
Status compute_normals(const Mesh& mesh, float* out_normals, std::uint32_t out_capacity,
                       TangentWeighting weighting = TangentWeighting::angle) noexcept;

// ---- the surface-local frame ------------------------------------------------------------

// Columns of S_l = [T B N P]: surface-local to object space. Object-space points map as
// x_object = P + T l.x + B l.y + N l.z.
struct SurfaceFrame {
    glm::vec3 t{1.0f, 0.0f, 0.0f};
    glm::vec3 b{0.0f, 1.0f, 0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f};
    glm::vec3 p{0.0f, 0.0f, 0.0f};
};

// The frame of vertex v: T from the tangent array, B = w * cross(N, T), N and P from the mesh.
// The mesh must have normals and tangents (the caller validated it).
SurfaceFrame vertex_frame(const Mesh& mesh, std::uint32_t v) noexcept;

// S_l as a 4x4 matrix (columns T, B, N, P; last row 0 0 0 1).
glm::mat4 surface_local_matrix(const SurfaceFrame& f) noexcept;

// Object space to surface-local by the transpose: exact when T, B, N are orthonormal (what
// compute_tangents() produces). Directions: (T . d, B . d, N . d); points: the same on x - P.
// For a frame M = [T B N] that is orthonormal only to within e = ||M^T M - I|| (Frobenius,
// e.g. one interpolated across a triangle) with e < 1, the result differs from the true
// inverse's by at most e sqrt(1 + e) / (1 - e) |d|: with E = M^T M - I,
// M^-1 d - M^T d = -(I + E)^-1 E M^T d, ||(I + E)^-1|| <= 1 / (1 - e), |M^T d| <= sqrt(1 + e) |d|.
// (Tested on random perturbed frames.)
glm::vec3 object_to_surface_dir(const SurfaceFrame& f, glm::vec3 d_object) noexcept;
glm::vec3 object_to_surface_point(const SurfaceFrame& f, glm::vec3 x_object) noexcept;

// The true inverse of [T B N] for frames that are not orthonormal (unnormalised tangents,
// sheared UV mappings). Fails with invalid_value if |det| <= 1e-12 * |T| |B| |N| (the frame
// is singular: the vectors are coplanar), non_finite if any input is NaN/Inf; *out untouched.
Status surface_inverse(const SurfaceFrame& f, glm::mat3* out) noexcept;

// Object-space light and eye to surface-local unit vectors L and V at the frame's point (the
// GeForce2 per-vertex setup); H = normalise(L + V). light_object is homogeneous: w != 0 is a
// position (x/w), w == 0 a direction towards the light. Uses the transpose; `inverse`, if not
// null, is used instead (from surface_inverse). Zero-length vectors give (0, 0, 1).
struct SurfaceVectors {
    glm::vec3 l_surface{0.0f, 0.0f, 1.0f};
    glm::vec3 v_surface{0.0f, 0.0f, 1.0f};
    glm::vec3 h_surface{0.0f, 0.0f, 1.0f};
};
SurfaceVectors surface_light_vectors(const SurfaceFrame& f, glm::vec4 light_object,
                                     glm::vec3 eye_object,
                                     const glm::mat3* inverse = nullptr) noexcept;

}  // namespace pixlit

#endif
