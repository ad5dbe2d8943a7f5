#include "pixlit/lighting/frame_diagnostics.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "pixlit/lighting/tangent_frame.h"

namespace pixlit {
namespace {

constexpr float kRadToDeg = 57.29577951308232f;
constexpr int kEdgeSamples = 16;

float orthonormality_error(const glm::mat3& m) noexcept {
    const glm::mat3 g = glm::transpose(m) * m - glm::mat3(1.0f);
    float s = 0.0f;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) s += g[c][r] * g[c][r];
    }
    return std::sqrt(s);
}

glm::mat3 frame_matrix(const SurfaceFrame& f) noexcept { return glm::mat3(f.t, f.b, f.n); }

// Right-handed [T, cross(N, T), N], so that frames of different handedness still compare.
glm::mat3 rotation_of(const SurfaceFrame& f) noexcept {
    return glm::mat3(f.t, glm::cross(f.n, f.t), f.n);
}

float rotation_angle(const glm::mat3& a, const glm::mat3& b) noexcept {
    const glm::mat3 r = glm::transpose(a) * b;
    const float c = 0.5f * (r[0][0] + r[1][1] + r[2][2] - 1.0f);
    return std::acos(c > 1.0f ? 1.0f : (c < -1.0f ? -1.0f : c)) * kRadToDeg;
}

float twist_angle(const SurfaceFrame& f1, const SurfaceFrame& f2) noexcept {
    const glm::vec3 nsum = f1.n + f2.n;
    const float len = glm::length(nsum);
    if (!(len > 1e-6f)) return 0.0f;  // opposite normals: no common plane to twist in
    const glm::vec3 nm = nsum / len;
    const glm::vec3 t1 = f1.t - nm * glm::dot(nm, f1.t), t2 = f2.t - nm * glm::dot(nm, f2.t);
    if (!(glm::length(t1) > 1e-6f) || !(glm::length(t2) > 1e-6f)) return 0.0f;
    return std::fabs(std::atan2(glm::dot(glm::cross(t1, t2), nm), glm::dot(t1, t2))) * kRadToDeg;
}

float min_lerp(glm::vec3 a, glm::vec3 b) noexcept {
    const float xa[3] = {a.x, a.y, a.z}, xb[3] = {b.x, b.y, b.z};
    return min_lerp_length(xa, xb);
}

}  // namespace

float min_lerp_length(const float x1[3], const float x2[3]) noexcept {
    const float d[3] = {x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2]};
    const float dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const float xd = x1[0] * d[0] + x1[1] * d[1] + x1[2] * d[2];
    float a = dd > 0.0f ? -xd / dd : 0.0f;
    a = a < 0.0f ? 0.0f : (a > 1.0f ? 1.0f : a);
    const float p[3] = {x1[0] + a * d[0], x1[1] + a * d[1], x1[2] + a * d[2]};
    return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

Status frame_report(const Mesh& mesh, FrameReport* out, std::uint32_t* scratch,
                    std::uint32_t scratch_count) noexcept {
    const Status st = validate(mesh, kMeshNormals | kMeshUvs | kMeshTangents);
    if (st != Status::ok) return st;
    if (out == nullptr) return Status::null_pointer;
    FrameReport r;
    r.vertex_count = mesh.vertex_count;
    r.triangle_count = mesh.triangle_count();
    for (std::uint32_t v = 0; v < mesh.vertex_count; ++v) {
        r.max_vertex_orthonormality_error =
            std::max(r.max_vertex_orthonormality_error,
                     orthonormality_error(frame_matrix(vertex_frame(mesh, v))));
    }
    for (std::uint32_t tri = 0; tri < r.triangle_count; ++tri) {
        std::uint32_t v[3];
        SurfaceFrame f[3];
        for (std::uint32_t k = 0; k < 3; ++k) {
            v[k] = mesh.index(3u * tri + k);
            f[k] = vertex_frame(mesh, v[k]);
        }
        const glm::vec3 e1 = mesh.position(v[1]) - mesh.position(v[0]);
        const glm::vec3 e2 = mesh.position(v[2]) - mesh.position(v[0]);
        const float area2 = glm::length(glm::cross(e1, e2));
        if (!(area2 > 1e-12f * glm::length(e1) * glm::length(e2))) {
            ++r.degenerate_position_triangles;
        } else {
            const glm::vec2 d1 = mesh.uv(v[1]) - mesh.uv(v[0]), d2 = mesh.uv(v[2]) - mesh.uv(v[0]);
            const float det = d1.x * d2.y - d2.x * d1.y;
            if (!(std::fabs(det) > 1e-9f * glm::length(d1) * glm::length(d2))) {
                ++r.degenerate_uv_triangles;
            }
        }
        const glm::mat3 centroid = (frame_matrix(f[0]) + frame_matrix(f[1]) + frame_matrix(f[2])) *
                                   (1.0f / 3.0f);
        r.max_orthonormality_error = std::max(r.max_orthonormality_error,
                                              orthonormality_error(centroid));
        for (int k = 0; k < 3; ++k) {
            const SurfaceFrame& a = f[k];
            const SurfaceFrame& b = f[(k + 1) % 3];
            ++r.edge_count;
            r.min_lerp_tangent = std::min(r.min_lerp_tangent, min_lerp(a.t, b.t));
            r.min_lerp_binormal = std::min(r.min_lerp_binormal, min_lerp(a.b, b.b));
            r.min_lerp_normal = std::min(r.min_lerp_normal, min_lerp(a.n, b.n));
            const glm::mat3 ma = frame_matrix(a), mb = frame_matrix(b);
            for (int s = 1; s < kEdgeSamples; ++s) {
                const float t = static_cast<float>(s) / kEdgeSamples;
                r.max_orthonormality_error = std::max(
                    r.max_orthonormality_error, orthonormality_error(ma + (mb - ma) * t));
            }
            r.max_twist_degrees = std::max(r.max_twist_degrees, twist_angle(a, b));
            r.max_frame_angle_degrees =
                std::max(r.max_frame_angle_degrees, rotation_angle(rotation_of(a), rotation_of(b)));
            const float wa = mesh.tangents[4u * v[k] + 3u];
            const float wb = mesh.tangents[4u * v[(k + 1) % 3] + 3u];
            if ((wa < 0.0f) != (wb < 0.0f)) ++r.handedness_flip_edges;
        }
    }
    r.max_orthonormality_error = std::max(r.max_orthonormality_error,
                                          r.max_vertex_orthonormality_error);
    if (scratch != nullptr && scratch_count >= mesh.vertex_count) {
        r.seams_checked = true;
        glm::vec3 lo = mesh.position(0), hi = lo;
        for (std::uint32_t v = 0; v < mesh.vertex_count; ++v) {
            scratch[v] = v;
            lo = glm::min(lo, mesh.position(v));
            hi = glm::max(hi, mesh.position(v));
        }
        const glm::vec3 ext = hi - lo;
        const float eps = 1e-6f * std::max(ext.x, std::max(ext.y, ext.z)) + 1e-30f;
        std::sort(scratch, scratch + mesh.vertex_count, [&](std::uint32_t a, std::uint32_t b) {
            return mesh.positions[3u * a] < mesh.positions[3u * b];
        });
        for (std::uint32_t i = 0; i < mesh.vertex_count; ++i) {
            const std::uint32_t a = scratch[i];
            const glm::vec3 pa = mesh.position(a);
            for (std::uint32_t j = i + 1u; j < mesh.vertex_count; ++j) {
                const std::uint32_t b = scratch[j];
                const glm::vec3 pb = mesh.position(b);
                if (pb.x - pa.x > eps) break;
                if (glm::length(pb - pa) > eps) continue;
                ++r.seam_pairs;
                const SurfaceFrame fa = vertex_frame(mesh, a), fb = vertex_frame(mesh, b);
                const float angle = rotation_angle(rotation_of(fa), rotation_of(fb));
                const bool flip = (mesh.tangents[4u * a + 3u] < 0.0f) !=
                                  (mesh.tangents[4u * b + 3u] < 0.0f);
                if (angle > 1.0f || flip) ++r.seam_discontinuities;
                r.max_seam_angle_degrees = std::max(r.max_seam_angle_degrees, angle);
            }
        }
    }
    *out = r;
    return Status::ok;
}

}  // namespace pixlit
