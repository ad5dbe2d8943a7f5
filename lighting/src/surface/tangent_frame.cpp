#include "pixlit/lighting/tangent_frame.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace pixlit {
namespace {

// Relative thresholds of the header's step 2 and step 5.
constexpr float kDegenerateArea = 1e-12f;
constexpr float kDegenerateUv = 1e-9f;
constexpr float kCancelled = 1e-4f;

glm::vec3 safe_normal(glm::vec3 n) noexcept {
    const float len2 = glm::dot(n, n);
    if (!(len2 > 1e-30f) || !std::isfinite(len2)) return {0.0f, 0.0f, 1.0f};
    return n / std::sqrt(len2);
}

glm::vec3 fallback_tangent(glm::vec3 n) noexcept {
    const glm::vec3 a = glm::abs(n);
    glm::vec3 axis{1.0f, 0.0f, 0.0f};
    if (a.y < a.x && a.y <= a.z) {
        axis = {0.0f, 1.0f, 0.0f};
    } else if (a.z < a.x && a.z < a.y) {
        axis = {0.0f, 0.0f, 1.0f};
    }
    // The least parallel axis has |N . axis| <= 1/sqrt(3), so the projection has length
    // >= sqrt(2/3): never degenerate.
    return glm::normalize(axis - n * glm::dot(n, axis));
}

float corner_angle(glm::vec3 a, glm::vec3 b) noexcept {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

struct Face {
    std::uint32_t v[3];
    glm::vec3 t;           // dP/du, unnormalised
    glm::vec3 face_n;      // cross(e1, e2), length = 2 * area
    float weight[3];
    float handedness;      // +1 or -1
    bool degenerate_pos;
    bool degenerate_uv;
};

Face face(const Mesh& m, std::uint32_t tri, TangentWeighting wt, bool with_uv) noexcept {
    Face f{};
    for (std::uint32_t k = 0; k < 3; ++k) f.v[k] = m.index(3u * tri + k);
    const glm::vec3 p0 = m.position(f.v[0]), p1 = m.position(f.v[1]), p2 = m.position(f.v[2]);
    const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
    f.face_n = glm::cross(e1, e2);
    const float area2 = glm::length(f.face_n);
    f.degenerate_pos = !(area2 > kDegenerateArea * glm::length(e1) * glm::length(e2));
    const glm::vec3 p[3] = {p0, p1, p2};
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
        const float angle = corner_angle(a, b);
        switch (wt) {
            case TangentWeighting::angle: f.weight[k] = angle; break;
            case TangentWeighting::area: f.weight[k] = 0.5f * area2; break;
            case TangentWeighting::area_and_angle: f.weight[k] = 0.5f * area2 * angle; break;
        }
    }
    if (!with_uv) return f;
    const glm::vec2 w0 = m.uv(f.v[0]), w1 = m.uv(f.v[1]), w2 = m.uv(f.v[2]);
    const glm::vec2 d1 = w1 - w0, d2 = w2 - w0;
    const float det = d1.x * d2.y - d2.x * d1.y;
    f.degenerate_uv = !(std::fabs(det) > kDegenerateUv * glm::length(d1) * glm::length(d2));
    if (f.degenerate_uv) return f;
    f.t = (e1 * d2.y - e2 * d1.y) / det;
    float h = det > 0.0f ? 1.0f : -1.0f;
    const glm::vec3 n_sum = m.normal(f.v[0]) + m.normal(f.v[1]) + m.normal(f.v[2]);
    if (glm::dot(n_sum, f.face_n) < 0.0f) h = -h;
    f.handedness = h;
    return f;
}

}  // namespace

Status compute_tangents(const Mesh& mesh, float* out, std::uint32_t out_capacity,
                        TangentWeighting weighting, TangentStats* stats) noexcept {
    const Status st = validate(mesh, kMeshNormals | kMeshUvs);
    if (st != Status::ok) return st;
    if (out == nullptr) return Status::null_pointer;
    if (out_capacity < mesh.vertex_count) return Status::buffer_too_small;
    TangentStats s{};
    const std::uint32_t nv = mesh.vertex_count, nt = mesh.triangle_count();
    // When out aliases mesh.tangents nothing below reads mesh.tangents, so aliasing is safe.
    for (std::uint32_t i = 0; i < 4u * nv; ++i) out[i] = 0.0f;

    // Pass 1: per vertex, total weight of right-handed (x) and left-handed (y) triangles.
    for (std::uint32_t tri = 0; tri < nt; ++tri) {
        const Face f = face(mesh, tri, weighting, true);
        if (f.degenerate_pos) ++s.degenerate_position_triangles;
        if (f.degenerate_pos || f.degenerate_uv) {
            if (f.degenerate_uv && !f.degenerate_pos) ++s.degenerate_uv_triangles;
            continue;
        }
        for (int k = 0; k < 3; ++k) out[4u * f.v[k] + (f.handedness > 0.0f ? 0u : 1u)] += f.weight[k];
    }
    // The winning handedness and its total weight go to w as sign * (1 + total), so pass 2
    // can read both from one float.
    for (std::uint32_t v = 0; v < nv; ++v) {
        float* t = out + 4u * v;
        if (t[0] > 0.0f && t[1] > 0.0f) ++s.handedness_conflicts;
        t[3] = t[0] >= t[1] ? 1.0f + t[0] : -(1.0f + t[1]);
        t[0] = t[1] = 0.0f;
    }
    // Pass 2: accumulate unit tangents projected on each vertex's tangent plane.
    for (std::uint32_t tri = 0; tri < nt; ++tri) {
        const Face f = face(mesh, tri, weighting, true);
        if (f.degenerate_pos || f.degenerate_uv) continue;
        for (int k = 0; k < 3; ++k) {
            float* t = out + 4u * f.v[k];
            if ((t[3] > 0.0f) != (f.handedness > 0.0f)) continue;
            const glm::vec3 n = safe_normal(mesh.normal(f.v[k]));
            const glm::vec3 tp = f.t - n * glm::dot(n, f.t);
            const float len = glm::length(tp);
            if (!(len > 0.0f) || !std::isfinite(len)) continue;
            const glm::vec3 add = tp * (f.weight[k] / len);
            t[0] += add.x;
            t[1] += add.y;
            t[2] += add.z;
        }
    }
    for (std::uint32_t v = 0; v < nv; ++v) {
        float* t = out + 4u * v;
        const float total = std::fabs(t[3]) - 1.0f;
        const float sign = t[3] > 0.0f ? 1.0f : -1.0f;
        const glm::vec3 n = safe_normal(mesh.normal(v));
        glm::vec3 acc{t[0], t[1], t[2]};
        acc -= n * glm::dot(n, acc);
        const float len = glm::length(acc);
        glm::vec3 tangent;
        if (total > 0.0f && len > kCancelled * total && std::isfinite(len)) {
            tangent = acc / len;
        } else {
            tangent = fallback_tangent(n);
            ++s.fallback_vertices;
        }
        t[0] = tangent.x;
        t[1] = tangent.y;
        t[2] = tangent.z;
        t[3] = sign;
    }
    if (stats != nullptr) *stats = s;
    return Status::ok;
}

Status compute_normals(const Mesh& mesh, float* out, std::uint32_t out_capacity,
                       TangentWeighting weighting) noexcept {
    const Status st = validate(mesh);
    if (st != Status::ok) return st;
    if (out == nullptr) return Status::null_pointer;
    if (out_capacity < mesh.vertex_count) return Status::buffer_too_small;
    const std::uint32_t nv = mesh.vertex_count, nt = mesh.triangle_count();
    for (std::uint32_t i = 0; i < 3u * nv; ++i) out[i] = 0.0f;
    for (std::uint32_t tri = 0; tri < nt; ++tri) {
        const Face f = face(mesh, tri, weighting, false);
        if (f.degenerate_pos) continue;
        const glm::vec3 unit = glm::normalize(f.face_n);
        for (int k = 0; k < 3; ++k) {
            float* n = out + 3u * f.v[k];
            n[0] += unit.x * f.weight[k];
            n[1] += unit.y * f.weight[k];
            n[2] += unit.z * f.weight[k];
        }
    }
    for (std::uint32_t v = 0; v < nv; ++v) {
        float* n = out + 3u * v;
        const glm::vec3 unit = safe_normal({n[0], n[1], n[2]});
        n[0] = unit.x;
        n[1] = unit.y;
        n[2] = unit.z;
    }
    return Status::ok;
}

SurfaceFrame vertex_frame(const Mesh& mesh, std::uint32_t v) noexcept {
    SurfaceFrame f;
    f.n = safe_normal(mesh.normal(v));
    const glm::vec4 t = mesh.tangent(v);
    f.t = {t.x, t.y, t.z};
    f.b = (t.w < 0.0f ? -1.0f : 1.0f) * glm::cross(f.n, f.t);
    f.p = mesh.position(v);
    return f;
}

glm::mat4 surface_local_matrix(const SurfaceFrame& f) noexcept {
    return glm::mat4(glm::vec4(f.t, 0.0f), glm::vec4(f.b, 0.0f), glm::vec4(f.n, 0.0f),
                     glm::vec4(f.p, 1.0f));
}

glm::vec3 object_to_surface_dir(const SurfaceFrame& f, glm::vec3 d) noexcept {
    return {glm::dot(f.t, d), glm::dot(f.b, d), glm::dot(f.n, d)};
}

glm::vec3 object_to_surface_point(const SurfaceFrame& f, glm::vec3 x) noexcept {
    return object_to_surface_dir(f, x - f.p);
}

Status surface_inverse(const SurfaceFrame& f, glm::mat3* out) noexcept {
    const glm::mat3 m(f.t, f.b, f.n);
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            if (!std::isfinite(m[c][r])) return Status::non_finite;
        }
    }
    const float det = glm::determinant(m);
    const float scale = glm::length(f.t) * glm::length(f.b) * glm::length(f.n);
    if (!(std::fabs(det) > 1e-12f * scale) || !(scale > 0.0f)) return Status::invalid_value;
    if (out == nullptr) return Status::null_pointer;
    *out = glm::inverse(m);
    return Status::ok;
}

SurfaceVectors surface_light_vectors(const SurfaceFrame& f, glm::vec4 light_object,
                                     glm::vec3 eye_object, const glm::mat3* inverse) noexcept {
    const glm::vec3 l_dir = light_object.w != 0.0f
                                ? glm::vec3(light_object) / light_object.w - f.p
                                : glm::vec3(light_object);
    const glm::vec3 v_dir = eye_object - f.p;
    const auto to_local = [&](glm::vec3 d) {
        return inverse != nullptr ? (*inverse) * d : object_to_surface_dir(f, d);
    };
    const auto unit = [](glm::vec3 d) {
        const float len2 = glm::dot(d, d);
        return len2 > 0.0f && std::isfinite(len2) ? d / std::sqrt(len2) : glm::vec3(0, 0, 1);
    };
    SurfaceVectors out;
    out.l_surface = unit(to_local(l_dir));
    out.v_surface = unit(to_local(v_dir));
    out.h_surface = unit(out.l_surface + out.v_surface);
    return out;
}

}  // namespace pixlit
