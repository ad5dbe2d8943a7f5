// Lighting spaces. The GL defines lighting in eye space; the same colours come out of any space
// that preserves angles, because every term of the equation is a dot product of unit vectors,
// a distance (attenuation) or a colour.
//
//  - eye: vertices by the modelview, normals by the normal matrix (transform.h), per vertex.
//  - object: lights move instead (positions by M^-1, directions of infinite lights and spot
//    directions by M^T then renormalised, the eye by M^-1, the infinite viewer's (0,0,1) by M^T),
//    so a vertex needs no transform for lighting. Valid only when the upper 3x3 of M is s*R,
//    R orthogonal (rotations and mirrors) and s a uniform scale; s is handled: attenuation
//    distances are multiplied by s and normals by what GL's transform would do to their length
//    (1/s without rescale, f/s = 1 with GL_RESCALE_NORMAL, unit with GL_NORMALIZE).
//  - surface_local: object space, then per vertex the light and half vectors are moved into the
//    vertex's tangent frame (T, B, N columns, object space, from the surfaces module), where the
//    normal is (0, 0, 1). Equal to the GL result when the frame is orthonormal and N is the
//    vertex normal as GL would use it after normalisation (unit: GL_NORMALIZE, or unit object
//    normals under a modelview that preserves lengths).
//
// A modelview with non-uniform scale or shear (or a projective bottom row) does not preserve
// angles: prepare_lighting() then falls back to eye space, as Mesa does, and reports it in
// PreparedLighting::space.
#ifndef PIXLIT_LIGHTING_SPACES_H
#define PIXLIT_LIGHTING_SPACES_H

#include <cstdint>

#include <glm/glm.hpp>

#include "pixlit/core/status.h"
#include "pixlit/lighting/gl_lighting.h"
#include "pixlit/lighting/transform.h"

namespace pixlit::gl {

// Relative tolerance on M3^T M3 = s^2 I. 1e-5 admits matrices built in float from rotations
// and a scale (their error is ~1e-7 relative) and rejects a 1.00001 non-uniform stretch.
inline constexpr double kAnglePreservingTolerance = 1e-5;

struct ModelviewAnalysis {
    bool affine = false;            // bottom row (0, 0, 0, 1)
    bool angle_preserving = false;  // affine and upper 3x3 = s * orthogonal
    double scale = 1.0;             // s (the cube root of |det| when not angle preserving)
};

ModelviewAnalysis analyse_modelview(const glm::mat4& modelview,
                                    double tolerance = kAnglePreservingTolerance) noexcept;

// fall_back: object and surface-local requests become eye space when the modelview does not
// preserve angles. force: use the requested space anyway (a diagnostic, for showing the error a
// fallback avoids; never for rendering).
enum class SpacePolicy : std::uint8_t { fall_back, force };

// Prepares s for lighting in `requested` space under `modelview`. out->space is the space used.
// Errors: those of validate(LightingState), non_finite for a non-finite modelview,
// invalid_value for a singular one, null_pointer.
template <class T>
Status prepare_lighting(const LightingState& s, const glm::mat4& modelview, LightingSpace requested,
                        NormalOptions normals, PreparedLighting<T>* out,
                        SpacePolicy policy = SpacePolicy::fall_back) noexcept;

// The normal lighting uses in object space, from the object-space normal.
template <class T>
inline Vec3<T> object_normal(const PreparedLighting<T>& p, const Vec3<T>& n_object) noexcept {
    if (p.object_normalize) return detail::safe_normalize(n_object);
    return n_object * p.object_normal_scale;
}

// Surface-local evaluation: v_object and the frame (t, b, n columns) in object space.
template <class T>
inline LitColor<T> light_vertex_surface_local(const PreparedLighting<T>& p, const Vec3<T>& v_object,
                                              const Vec3<T>& t, const Vec3<T>& b, const Vec3<T>& n,
                                              bool back,
                                              const Vec4<typename PreparedLighting<T>::scalar_type>* vertex_color) noexcept {
    const Mat3x3<T> tbn(t, b, n);
    return detail::light_vertex_impl<T, true>(p, v_object, Vec3<T>(T(0), T(0), T(1)), &tbn, back, vertex_color);
}

// The GeForce2-style varyings of light i at one vertex: the unit vector to the light and the
// unit half vector in the vertex's tangent frame, and att_i * spot_i (0 outside the cone).
// p must be prepared for object or surface_local space.
template <class T>
inline void surface_local_vectors(const PreparedLighting<T>& p, int light, const Vec3<T>& v_object,
                                  const Vec3<T>& t, const Vec3<T>& b, const Vec3<T>& n,
                                  Vec3<T>* l_tangent, Vec3<T>* h_tangent, T* att_spot) noexcept {
    const PreparedLight<T>& L = p.light[light];
    Vec3<T> vp = Vec3<T>(L.position);
    T att = T(1);
    if (L.positional) {
        vp -= v_object;
        const T len = glm::length(vp);
        if (len > T(0)) vp /= len;
        if (L.attenuated) {
            const T d = len * p.distance_scale;
            att = T(1) / (L.k0 + L.k1 * d + L.k2 * d * d);
        }
    }
    if (L.spot) {
        const T sd = glm::dot(-vp, L.spot_direction);
        att = sd < L.cos_cutoff ? T(0) : att * detail::spot_or_specular_power(sd, L.spot_exponent);
    }
    const Vec3<T> vp_eye = p.local_viewer ? detail::safe_normalize(p.eye_position - v_object) : p.eye_direction;
    const Mat3x3<T> tbn(t, b, n);
    *l_tangent = vp * tbn;
    *h_tangent = detail::safe_normalize(Vec3<T>((vp + vp_eye) * tbn));
    *att_spot = att;
}

}  // namespace pixlit::gl

#endif
