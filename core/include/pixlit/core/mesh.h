// An indexed triangle mesh over arrays the caller owns: mutable buffers, or const arrays that
// can live in flash (see pixlit-bake-mesh). A Mesh is a plain view: pixlit never allocates,
// copies or frees what it points at, and drawing one needs no allocation.
//
// Layout: every attribute is a tightly packed array of floats, one record per vertex:
//   positions 3 floats (x, y, z)          required
//   normals   3 floats (unit length)      optional (required by lighting)
//   uvs       2 floats (u, v)             optional (required by texturing, tangent frames)
//   tangents  4 floats (x, y, z, w)       optional; w = handedness +1 or -1, the binormal is
//                                         B = w * cross(N, T)
//   colors    4 bytes (R, G, B, A)        optional
// Indices: a triangle list of uint16 or uint32, counter-clockwise seen from the side the
// normals point to.
#ifndef PIXLIT_CORE_MESH_H
#define PIXLIT_CORE_MESH_H

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pixlit/core/status.h"

namespace pixlit {

enum class IndexType : std::uint8_t { u16, u32 };

// Largest vertex or index count of a mesh. It keeps every byte offset (count * 16) inside a
// 32-bit size_t, so the same code is safe on Cortex-M.
inline constexpr std::uint32_t kMaxMeshVertices = 1u << 26;
inline constexpr std::uint32_t kMaxMeshIndices = 1u << 26;
static_assert(static_cast<std::uint64_t>(kMaxMeshVertices) * 16u <= 0xFFFFFFFFull,
              "vertex byte offsets must fit 32 bits");

// Attribute bits for validate(): which optional arrays a caller requires.
enum MeshAttribute : std::uint32_t {
    kMeshPositions = 0,   // always required
    kMeshNormals = 1u << 0,
    kMeshUvs = 1u << 1,
    kMeshTangents = 1u << 2,
    kMeshColors = 1u << 3,
};

struct Mesh {
    const float* positions = nullptr;
    const float* normals = nullptr;
    const float* uvs = nullptr;
    const float* tangents = nullptr;
    const std::uint8_t* colors = nullptr;
    const void* indices = nullptr;   // std::uint16_t[] or std::uint32_t[] per index_type
    IndexType index_type = IndexType::u16;
    std::uint32_t vertex_count = 0;
    std::uint32_t index_count = 0;   // a multiple of 3

    std::uint32_t triangle_count() const noexcept { return index_count / 3u; }
    std::uint32_t index(std::uint32_t i) const noexcept {
        return index_type == IndexType::u16 ? static_cast<const std::uint16_t*>(indices)[i]
                                            : static_cast<const std::uint32_t*>(indices)[i];
    }
    glm::vec3 position(std::uint32_t v) const noexcept {
        return {positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u]};
    }
    glm::vec3 normal(std::uint32_t v) const noexcept {
        return {normals[3u * v], normals[3u * v + 1u], normals[3u * v + 2u]};
    }
    glm::vec2 uv(std::uint32_t v) const noexcept { return {uvs[2u * v], uvs[2u * v + 1u]}; }
    glm::vec4 tangent(std::uint32_t v) const noexcept {
        return {tangents[4u * v], tangents[4u * v + 1u], tangents[4u * v + 2u],
                tangents[4u * v + 3u]};
    }
};

// ok, or the first problem found:
//   null_pointer        positions, indices, or an attribute named in `required` is null
//   invalid_size        vertex_count or index_count is 0, above its kMax*, or index_count is
//                       not a multiple of 3; or u16 indices with more than 65536 vertices
//   index_out_of_range  an index >= vertex_count
//   non_finite          a NaN or Inf in positions, normals, uvs or tangents (when present)
// It reads every index and float once: O(vertices + indices), no allocation.
Status validate(const Mesh& mesh, std::uint32_t required = kMeshPositions) noexcept;

// Mutable arrays for code that writes meshes (generators, tangent generation, animation).
// Capacities are in vertices and indices, not bytes. Null optional arrays are skipped.
struct MeshBuffers {
    float* positions = nullptr;   // 3 * vertex_capacity floats
    float* normals = nullptr;     // 3 * vertex_capacity floats, optional
    float* uvs = nullptr;         // 2 * vertex_capacity floats, optional
    float* tangents = nullptr;    // 4 * vertex_capacity floats, optional
    void* indices = nullptr;      // index_capacity uint16 or uint32
    IndexType index_type = IndexType::u16;
    std::uint32_t vertex_capacity = 0;
    std::uint32_t index_capacity = 0;
};

}  // namespace pixlit

#endif
