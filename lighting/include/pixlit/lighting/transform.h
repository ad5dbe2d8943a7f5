// The GL transform chain for setup code: object -> eye (modelview) -> clip (projection) ->
// normalised device (divide by w) -> window (viewport, depth range), column vectors as in GL
// and GLM (p_eye = modelview * p_object). Normals go through the normal matrix, the
// inverse-transpose of the modelview's upper 3x3 (GL 2.1 section 2.11.3: n' = n M^-1 as a row
// vector), then optionally GL_RESCALE_NORMAL and GL_NORMALIZE.
#ifndef PIXLIT_LIGHTING_TRANSFORM_H
#define PIXLIT_LIGHTING_TRANSFORM_H

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "pixlit/core/status.h"

namespace pixlit::gl {

template <class T> using Mat3 = glm::mat<3, 3, T, glm::defaultp>;
template <class T> using Mat4 = glm::mat<4, 4, T, glm::defaultp>;

// glViewport + glDepthRange.
struct Viewport {
    std::int32_t x = 0, y = 0, width = 0, height = 0;
    float depth_near = 0.0f, depth_far = 1.0f;
};

// GL_NORMALIZE and GL_RESCALE_NORMAL are independent enables; with both, rescale comes first
// (GL 2.1 section 2.11.3: n'' = f n', then normalize), which makes rescale redundant.
struct NormalOptions {
    bool normalize = false;
    bool rescale = false;
};

struct Transforms {
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
    Viewport viewport;
    NormalOptions normals;
};

// ok; non_finite for NaN/Inf in a matrix or the depth range; invalid_value for a modelview
// whose upper 3x3 is singular (no normal matrix exists: |det| < 1e-12 * max|m_ij|^3) or a depth
// range outside [0, 1]; invalid_size for a viewport with width or height <= 0 or above
// kMaxViewDimension.
Status validate(const Transforms& t) noexcept;

// Inverse-transpose of the upper-left 3x3 of the modelview.
template <class T>
inline Mat3<T> normal_matrix(const Mat4<T>& modelview) noexcept {
    return glm::transpose(glm::inverse(Mat3<T>(modelview)));
}

// GL_RESCALE_NORMAL's factor f = 1 / sqrt(m31^2 + m32^2 + m33^2), m_ij the entries of the third
// row of the inverse of the modelview's upper 3x3 (GL 2.1 section 2.11.3). For a modelview
// R * s (R orthogonal, s uniform scale) f = s, so that f * normal_matrix * n keeps |n|.
template <class T>
inline T rescale_factor(const Mat4<T>& modelview) noexcept {
    const Mat3<T> inv = glm::inverse(Mat3<T>(modelview));
    // GLM is column-major: inv[c][r]; the third row is r = 2.
    const T sq = inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2];
    return T(1) / std::sqrt(sq);
}

// n_eye = normalize?(f * N * n_object) with f = rescale_factor or 1. GL leaves the result of
// normalising a zero vector undefined; pixlit returns the zero vector (no NaN reaches the
// lighting, which then adds only emission and ambient terms: n . VP = 0, so f_i = 0).
template <class T>
inline glm::vec<3, T, glm::defaultp> transform_normal(const Mat3<T>& normal_mat, T rescale,
                                                      NormalOptions opt,
                                                      const glm::vec<3, T, glm::defaultp>& n_object) noexcept {
    glm::vec<3, T, glm::defaultp> n = normal_mat * n_object;
    if (opt.rescale) n *= rescale;
    if (opt.normalize) {
        const T len = glm::length(n);
        n = len > T(0) ? n / len : glm::vec<3, T, glm::defaultp>(T(0));
    }
    return n;
}

// Clip coordinates to window coordinates (GL 2.1 section 2.11.1): x_w = (x_d + 1) w/2 + x,
// y_w = (y_d + 1) h/2 + y, z_w = (f - n)/2 z_d + (n + f)/2, with y up as in GL (window row 0 at
// the bottom). Returns w_clip in .w. Callers cull w <= 0 first.
template <class T>
inline glm::vec<4, T, glm::defaultp> clip_to_window(const Viewport& vp,
                                                     const glm::vec<4, T, glm::defaultp>& clip) noexcept {
    const T inv_w = T(1) / clip.w;
    const T xd = clip.x * inv_w, yd = clip.y * inv_w, zd = clip.z * inv_w;
    const T n = static_cast<T>(vp.depth_near), f = static_cast<T>(vp.depth_far);
    return {(xd + T(1)) * static_cast<T>(vp.width) * T(0.5) + static_cast<T>(vp.x),
            (yd + T(1)) * static_cast<T>(vp.height) * T(0.5) + static_cast<T>(vp.y),
            (f - n) * T(0.5) * zd + (n + f) * T(0.5), clip.w};
}

}  // namespace pixlit::gl

#endif
