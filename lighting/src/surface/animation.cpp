#include "pixlit/lighting/animation.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace pixlit {

Status animate_flag(const Mesh& rest, const FlagWave& wave, float time, const MeshBuffers& out) noexcept {
    const Status st = validate(rest, kMeshNormals | kMeshTangents);
    if (st != Status::ok) return st;
    if (out.positions == nullptr) return Status::null_pointer;
    if (out.vertex_capacity < rest.vertex_count) return Status::buffer_too_small;
    if (!std::isfinite(wave.amplitude) || !std::isfinite(wave.wavelength) ||
        !std::isfinite(wave.speed) || !std::isfinite(wave.k_y) || !std::isfinite(time)) {
        return Status::non_finite;
    }
    if (!(wave.wavelength > 0.0f)) return Status::invalid_value;
    float x0 = rest.positions[0], x1 = x0;
    for (std::uint32_t v = 0; v < rest.vertex_count; ++v) {
        const float x = rest.positions[3u * v];
        x0 = x < x0 ? x : x0;
        x1 = x > x1 ? x : x1;
    }
    const float width = x1 - x0;
    if (!(width > 0.0f)) return Status::invalid_value;
    constexpr float kTwoPi = 6.283185307179586f;
    const float k = kTwoPi / wave.wavelength;
    const float omega_t = k * wave.speed * time;
    const float inv_width = 1.0f / width;
    for (std::uint32_t v = 0; v < rest.vertex_count; ++v) {
        const glm::vec3 p = rest.position(v);
        const float s = (p.x - x0) * inv_width;
        const float phase = k * (p.x - x0) + wave.k_y * p.y - omega_t;
        const float sn = std::sin(phase), cs = std::cos(phase);
        const float h = wave.amplitude * s * sn;
        const float h_x = wave.amplitude * (inv_width * sn + s * k * cs);
        const float h_y = wave.amplitude * s * wave.k_y * cs;
        // Read everything of vertex v before writing it, so that out may alias rest.
        const glm::vec3 n = rest.normal(v);
        const glm::vec4 t = rest.tangent(v);
        glm::vec3 n2{n.x - h_x * n.z, n.y - h_y * n.z, n.z};
        glm::vec3 t2{t.x, t.y, t.z + h_x * t.x + h_y * t.y};
        n2 = glm::normalize(n2);
        t2 = t2 - n2 * glm::dot(n2, t2);
        const float tl = glm::length(t2);
        t2 = tl > 1e-20f ? t2 / tl : glm::vec3(1.0f, 0.0f, 0.0f);
        out.positions[3u * v] = p.x;
        out.positions[3u * v + 1u] = p.y;
        out.positions[3u * v + 2u] = p.z + h;
        if (out.normals != nullptr) {
            out.normals[3u * v] = n2.x;
            out.normals[3u * v + 1u] = n2.y;
            out.normals[3u * v + 2u] = n2.z;
        }
        if (out.tangents != nullptr) {
            out.tangents[4u * v] = t2.x;
            out.tangents[4u * v + 1u] = t2.y;
            out.tangents[4u * v + 2u] = t2.z;
            out.tangents[4u * v + 3u] = t.w;
        }
    }
    return Status::ok;
}

}  // namespace pixlit
