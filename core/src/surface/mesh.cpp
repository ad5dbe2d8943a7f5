#include "pixlit/core/mesh.h"

#include <cmath>

namespace pixlit {
namespace {

bool all_finite(const float* p, std::uint32_t n) noexcept {
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!std::isfinite(p[i])) return false;
    }
    return true;
}

}  // namespace

Status validate(const Mesh& mesh, std::uint32_t required) noexcept {
    if (mesh.positions == nullptr || mesh.indices == nullptr) return Status::null_pointer;
    if (((required & kMeshNormals) != 0u && mesh.normals == nullptr) ||
        ((required & kMeshUvs) != 0u && mesh.uvs == nullptr) ||
        ((required & kMeshTangents) != 0u && mesh.tangents == nullptr) ||
        ((required & kMeshColors) != 0u && mesh.colors == nullptr)) {
        return Status::null_pointer;
    }
    if (mesh.vertex_count == 0u || mesh.vertex_count > kMaxMeshVertices ||
        mesh.index_count == 0u || mesh.index_count > kMaxMeshIndices ||
        mesh.index_count % 3u != 0u) {
        return Status::invalid_size;
    }
    if (mesh.index_type == IndexType::u16 && mesh.vertex_count > 65536u) {
        return Status::invalid_size;
    }
    if (mesh.index_type != IndexType::u16 && mesh.index_type != IndexType::u32) {
        return Status::unsupported_format;
    }
    for (std::uint32_t i = 0; i < mesh.index_count; ++i) {
        if (mesh.index(i) >= mesh.vertex_count) return Status::index_out_of_range;
    }
    const std::uint32_t n = mesh.vertex_count;
    if (!all_finite(mesh.positions, 3u * n)) return Status::non_finite;
    if (mesh.normals != nullptr && !all_finite(mesh.normals, 3u * n)) return Status::non_finite;
    if (mesh.uvs != nullptr && !all_finite(mesh.uvs, 2u * n)) return Status::non_finite;
    if (mesh.tangents != nullptr && !all_finite(mesh.tangents, 4u * n)) return Status::non_finite;
    return Status::ok;
}

}  // namespace pixlit
