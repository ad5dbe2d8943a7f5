// Animated per-pixel shaded surfaces: a deformation applied to a rest mesh each frame, with
// normals and tangent frames carried through the deformation's Jacobian (no recomputation
// over neighbours, so a vertex's update reads only that vertex: it can run per vertex, in any
// order, in the vertex stage).
//
// The deformation is a waving flag: D(p) = p + (0, 0, h(x, y, t)) with
//   h = amplitude * s(x) * sin(k (x - x0) + k_y y - omega t),   s(x) = (x - x0) / width,
// k = 2 pi / wavelength, omega = k * speed, x0 and width the rest mesh's x extent: the edge
// x = x0 is pinned to the pole (s = 0) and the wave grows towards the free edge.
// With J = dD/dp = [[1, 0, 0], [0, 1, 0], [h_x, h_y, 1]]:
//   tangent  T' = J T (a tangent vector moves with the surface),
//   normal   N' = J^-T N = (n_x - h_x n_z, n_y - h_y n_z, n_z) (normals transform by the
//            inverse transpose), then both normalised and T' Gram-Schmidt'ed against N',
//   handedness unchanged (det J = 1 > 0).
// These are the exact frames of the deformed smooth surface at the vertex; recomputing from
// the deformed triangles (compute_normals + compute_tangents) converges to them as O(h^2) in
// the cell size h (the animation test measures the difference).
#ifndef PIXLIT_LIGHTING_ANIMATION_H
#define PIXLIT_LIGHTING_ANIMATION_H

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"

namespace pixlit {

struct FlagWave {
    float amplitude = 0.1f;    // object units
    float wavelength = 1.0f;   // object units along x
    float speed = 1.0f;        // phase speed, object units per second
    float k_y = 0.0f;          // wave number along y (radians per unit): diagonal waves
};

// Writes deformed positions, normals and tangents of every vertex of `rest` (which needs
// positions, normals and tangents) to out.positions/normals/tangents (any of normals and
// tangents may be null to skip). out may alias rest's arrays only if rest is not reused.
// Errors: validate(rest, normals|tangents); null_pointer (out.positions); buffer_too_small
// (out.vertex_capacity < vertex_count); non_finite (NaN/Inf wave parameters or time);
// invalid_value (wavelength <= 0, or the rest mesh has zero x extent).
Status animate_flag(const Mesh& rest, const FlagWave& wave, float time_seconds,
                    const MeshBuffers& out) noexcept;

}  // namespace pixlit

#endif
