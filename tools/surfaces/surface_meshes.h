// Host-side helpers shared by the surface tools and benchmark: the list of generated meshes
// that reports cover, and a mesh that owns its arrays (std::vector: host code only).
#ifndef PIXLIT_TOOLS_SURFACE_MESHES_H
#define PIXLIT_TOOLS_SURFACE_MESHES_H

#include <cstdint>
#include <vector>

#include "pixlit/core/mesh_gen.h"

namespace pixlit {

struct NamedSpec {
    const char* name;
    MeshSpec spec;
};

inline std::vector<NamedSpec> surface_tool_meshes() {
    return {
        {"plane 8x8", plane_spec(2.0f, 2.0f, 8, 8)},
        {"uv_sphere 8x4", sphere_spec(1.0f, 8, 4)},
        {"uv_sphere 32x16", sphere_spec(1.0f, 32, 16)},
        {"uv_sphere 128x64", sphere_spec(1.0f, 128, 64)},
        {"torus 32x16", torus_spec(1.0f, 0.3f, 32, 16)},
        {"torus 8x6", torus_spec(1.0f, 0.3f, 8, 6)},
        {"cube 1", cube_spec(1.0f, 1)},
        {"cube 8", cube_spec(1.0f, 8)},
        {"cylinder 24x4 caps", cylinder_spec(0.5f, 2.0f, 24, 4, true)},
        {"cylinder 24x4 open", cylinder_spec(0.5f, 2.0f, 24, 4, false)},
    };
}

struct GeneratedMesh {
    std::vector<float> positions, normals, uvs, tangents;
    std::vector<std::uint32_t> indices;
    Mesh mesh;
};

inline Status generate(const MeshSpec& spec, GeneratedMesh* g) {
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    if (nv == 0u) return validate(spec);
    g->positions.assign(3u * nv, 0.0f);
    g->normals.assign(3u * nv, 0.0f);
    g->uvs.assign(2u * nv, 0.0f);
    g->tangents.assign(4u * nv, 0.0f);
    g->indices.assign(ni, 0u);
    MeshBuffers b;
    b.positions = g->positions.data();
    b.normals = g->normals.data();
    b.uvs = g->uvs.data();
    b.tangents = g->tangents.data();
    b.indices = g->indices.data();
    b.index_type = IndexType::u32;
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    return generate_mesh(spec, b, &g->mesh);
}

}  // namespace pixlit

#endif
