#include "pixlit/lighting/spaces.h"

#include <cmath>

namespace pixlit::gl {

namespace {

bool finite(const glm::mat4& m) noexcept {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace

ModelviewAnalysis analyse_modelview(const glm::mat4& modelview, double tolerance) noexcept {
    ModelviewAnalysis a;
    const glm::dmat4 m(modelview);
    a.affine = m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0;
    const glm::dmat3 m3(m);
    const glm::dmat3 g = glm::transpose(m3) * m3;
    const double s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
    a.scale = std::cbrt(std::fabs(glm::determinant(m3)));
    bool uniform = s2 > 0.0 && std::isfinite(s2);
    for (int c = 0; c < 3 && uniform; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::fabs(g[c][r] - (c == r ? s2 : 0.0)) > tolerance * s2) uniform = false;
    a.angle_preserving = a.affine && uniform;
    if (a.angle_preserving) a.scale = std::sqrt(s2);
    return a;
}

template <class T>
Status prepare_lighting(const LightingState& s, const glm::mat4& modelview, LightingSpace requested,
                        NormalOptions normals, PreparedLighting<T>* out, SpacePolicy policy) noexcept {
    if (out == nullptr) return Status::null_pointer;
    if (!finite(modelview)) return Status::non_finite;
    const glm::dmat4 m(modelview);
    const glm::dmat3 m3(m);
    double mx = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) mx = std::fmax(mx, std::fabs(m3[c][r]));
    if (!(std::fabs(glm::determinant(m3)) > 1e-12 * mx * mx * mx)) return Status::invalid_value;
    const Status st = prepare_eye(s, out);
    if (st != Status::ok) return st;
    PreparedLighting<T>& p = *out;
    if (requested == LightingSpace::eye) return Status::ok;
    const ModelviewAnalysis a = analyse_modelview(modelview);
    if (!a.angle_preserving && policy == SpacePolicy::fall_back) return Status::ok;  // stays eye

    // Everything in double, then rounded once to T.
    const glm::dmat4 inv = glm::inverse(m);
    const glm::dmat3 m3t = glm::transpose(m3);
    const auto dir_to_object = [&](const glm::dvec3& d_eye) {
        const glm::dvec3 d = m3t * d_eye;
        const double len = glm::length(d);
        return len > 0.0 ? d / len : glm::dvec3(0.0);
    };
    int k = 0;
    for (const Light& l : s.light) {
        if (!l.enabled) continue;
        PreparedLight<T>& L = p.light[k++];
        const glm::dvec4 pe(l.position_eye);
        if (L.positional) {
            const glm::dvec4 po = inv * pe;
            L.position = Vec4<T>(Vec3<T>(glm::dvec3(po) / po.w), T(1));
        } else {
            L.position = Vec4<T>(Vec3<T>(dir_to_object(glm::dvec3(pe))), T(0));
        }
        L.spot_direction = Vec3<T>(dir_to_object(glm::dvec3(l.spot_direction_eye)));
    }
    const glm::dvec4 eye_o = inv * glm::dvec4(0.0, 0.0, 0.0, 1.0);
    p.eye_position = Vec3<T>(glm::dvec3(eye_o) / eye_o.w);
    p.eye_direction = Vec3<T>(dir_to_object(glm::dvec3(0.0, 0.0, 1.0)));
    p.distance_scale = static_cast<T>(a.scale);
    // GL: |n_eye| = f |n_object| / s with f = s under GL_RESCALE_NORMAL, 1 otherwise.
    p.object_normalize = normals.normalize;
    p.object_normal_scale = normals.rescale ? T(1) : static_cast<T>(1.0 / a.scale);
    p.space = requested;
    return Status::ok;
}

template Status prepare_lighting<float>(const LightingState&, const glm::mat4&, LightingSpace, NormalOptions,
                                        PreparedLighting<float>*, SpacePolicy) noexcept;
template Status prepare_lighting<double>(const LightingState&, const glm::mat4&, LightingSpace, NormalOptions,
                                         PreparedLighting<double>*, SpacePolicy) noexcept;

}  // namespace pixlit::gl
