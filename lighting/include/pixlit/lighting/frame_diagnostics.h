// How well-behaved a mesh's tangent frames are, as numbers. The criteria of the seed: frames
// that interpolate across a triangle without collapsing, stay nearly orthonormal, do not twist
// between neighbours, and keep their handedness.
//
// Over every triangle edge (v1, v2), with per-vertex frames (T, B = w cross(N, T), N):
//  - min over a in [0, 1] of |lerp(a, X1, X2)| for X = T, B, N: closed form, the minimum of
//    the quadratic |X1 + a (X2 - X1)|^2 at a* = -X1.(X2 - X1) / |X2 - X1|^2 clamped to [0, 1].
//    1 for identical unit vectors; 0 when they are opposite (the interpolated vector vanishes
//    mid-edge and per-pixel renormalisation amplifies noise there).
//  - max ||M^T M - I||_F of M(a) = [lerp T, lerp B, lerp N] (unnormalised, as the raster
//    interpolates them). Sampled at a = k/16, k = 0..16 on every edge, and at each triangle's
//    centroid: a lower bound on the true maximum, within O(1/16^2) of it for smooth meshes.
//  - twist: the rotation about the mean normal normalise(N1 + N2) between T1 and T2, both
//    projected on the plane normal to it (the geodesic curvature of the tangent field; a
//    sphere's latitude tangents twist by 2 pi / slices next to the poles).
//  - frame angle: the angle of the rotation taking [T1, cross(N1, T1), N1] to the same of v2
//    (bending and twist together).
//  - handedness flips: edges whose ends have different w.
// Per triangle: degenerate position (zero area) and degenerate UV (zero UV area) triangles,
// with the thresholds of compute_tangents().
// Seams (optional, needs scratch): pairs of vertices at the same position (within 1e-6 of the
// bounding box's largest extent) are split vertices; the largest frame angle between such a
// pair is the discontinuity a seam shows. A sphere's split poles and a cube's edges have large
// ones; the u = 0 / u = 1 seam of a sphere or torus has (nearly) none.
#ifndef PIXLIT_LIGHTING_FRAME_DIAGNOSTICS_H
#define PIXLIT_LIGHTING_FRAME_DIAGNOSTICS_H

#include <cstdint>

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"

namespace pixlit {

struct FrameReport {
    std::uint32_t vertex_count = 0;
    std::uint32_t triangle_count = 0;
    std::uint32_t edge_count = 0;                // triangle edges examined (3 per triangle)
    float min_lerp_tangent = 1.0f;
    float min_lerp_binormal = 1.0f;
    float min_lerp_normal = 1.0f;
    float max_vertex_orthonormality_error = 0.0f;  // at the vertices themselves
    float max_orthonormality_error = 0.0f;         // interpolated, see above
    float max_twist_degrees = 0.0f;
    float max_frame_angle_degrees = 0.0f;
    std::uint32_t handedness_flip_edges = 0;
    std::uint32_t degenerate_position_triangles = 0;
    std::uint32_t degenerate_uv_triangles = 0;
    bool seams_checked = false;
    std::uint32_t seam_pairs = 0;                 // coincident vertex pairs
    std::uint32_t seam_discontinuities = 0;       // of which frames differ by > 1 degree
    float max_seam_angle_degrees = 0.0f;
};

// The mesh needs normals, uvs and tangents. scratch (scratch_count >= vertex_count uint32)
// enables the seam check (O(n log n), std::sort on the scratch array); without it
// seams_checked is false. Errors: validate(mesh, normals|uvs|tangents); null_pointer (out).
Status frame_report(const Mesh& mesh, FrameReport* out, std::uint32_t* scratch = nullptr,
                    std::uint32_t scratch_count = 0) noexcept;

// min over a in [0, 1] of |x1 + a (x2 - x1)|, the closed form above (exposed for tests).
float min_lerp_length(const float x1[3], const float x2[3]) noexcept;

}  // namespace pixlit

#endif
