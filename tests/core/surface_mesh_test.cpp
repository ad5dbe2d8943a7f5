// Meshes and generators: validation, counts, winding against normals, UV ranges, seams,
// analytic tangents.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "pixlit/core/mesh.h"
#include "pixlit/core/mesh_gen.h"

using namespace pixlit;

namespace {

struct Owned {
    std::vector<float> pos, nrm, uv, tan;
    std::vector<std::uint32_t> idx32;
    std::vector<std::uint16_t> idx16;
    Mesh mesh;
    Status status = Status::ok;
};

Owned make(const MeshSpec& spec, IndexType type = IndexType::u32) {
    Owned o;
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    // One guard record past the end of every array: the generator must not touch it.
    o.pos.assign(3u * (nv + 1u), -7.0f);
    o.nrm.assign(3u * (nv + 1u), -7.0f);
    o.uv.assign(2u * (nv + 1u), -7.0f);
    o.tan.assign(4u * (nv + 1u), -7.0f);
    o.idx32.assign(ni + 1u, 0xDEADBEEFu);
    o.idx16.assign(ni + 1u, 0xBEEFu);
    MeshBuffers b;
    b.positions = o.pos.data();
    b.normals = o.nrm.data();
    b.uvs = o.uv.data();
    b.tangents = o.tan.data();
    b.index_type = type;
    b.indices = type == IndexType::u32 ? static_cast<void*>(o.idx32.data())
                                       : static_cast<void*>(o.idx16.data());
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    o.status = generate_mesh(spec, b, &o.mesh);
    return o;
}

const MeshSpec kSpecs[] = {
    plane_spec(2.0f, 1.0f, 1, 1),        plane_spec(2.0f, 3.0f, 7, 3),
    sphere_spec(1.0f, 3, 2),             sphere_spec(2.0f, 16, 8),
    sphere_spec(1.0f, 33, 17),           torus_spec(1.0f, 0.25f, 3, 3),
    torus_spec(2.0f, 0.5f, 24, 12),      cube_spec(1.0f, 1),
    cube_spec(0.5f, 5),                  cylinder_spec(1.0f, 2.0f, 3, 1, true),
    cylinder_spec(0.5f, 1.0f, 17, 4, true), cylinder_spec(0.5f, 1.0f, 8, 2, false),
};

}  // namespace

TEST_CASE("mesh validate reports each kind of bad input") {
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t idx[3] = {0, 1, 2};
    Mesh m;
    m.positions = pos;
    m.indices = idx;
    m.vertex_count = 3;
    m.index_count = 3;
    CHECK(validate(m) == Status::ok);
    CHECK(validate(m, kMeshNormals) == Status::null_pointer);
    CHECK(validate(m, kMeshUvs) == Status::null_pointer);
    CHECK(validate(m, kMeshTangents) == Status::null_pointer);
    CHECK(validate(m, kMeshColors) == Status::null_pointer);
    Mesh bad = m;
    bad.positions = nullptr;
    CHECK(validate(bad) == Status::null_pointer);
    bad = m;
    bad.index_count = 2;
    CHECK(validate(bad) == Status::invalid_size);
    bad = m;
    bad.vertex_count = 0;
    CHECK(validate(bad) == Status::invalid_size);
    bad = m;
    bad.vertex_count = 2;
    CHECK(validate(bad) == Status::index_out_of_range);
    bad = m;
    bad.vertex_count = 70000;  // u16 cannot address it (and the arrays would be too short)
    CHECK(validate(bad) == Status::invalid_size);
    float nan_pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    nan_pos[4] = std::numeric_limits<float>::quiet_NaN();
    bad = m;
    bad.positions = nan_pos;
    CHECK(validate(bad) == Status::non_finite);
    nan_pos[4] = std::numeric_limits<float>::infinity();
    CHECK(validate(bad) == Status::non_finite);
    const std::uint32_t idx32[3] = {0, 1, 3};
    bad = m;
    bad.indices = idx32;
    bad.index_type = IndexType::u32;
    CHECK(validate(bad) == Status::index_out_of_range);
}

TEST_CASE("mesh specs are validated") {
    CHECK(validate(sphere_spec(1.0f, 2, 2)) == Status::invalid_size);
    CHECK(validate(sphere_spec(1.0f, 3, 1)) == Status::invalid_size);
    CHECK(validate(sphere_spec(0.0f, 8, 4)) == Status::invalid_value);
    CHECK(validate(sphere_spec(std::numeric_limits<float>::quiet_NaN(), 8, 4)) ==
          Status::non_finite);
    CHECK(validate(torus_spec(1.0f, 1.0f, 8, 8)) == Status::invalid_value);
    CHECK(validate(plane_spec(1.0f, 1.0f, 0, 1)) == Status::invalid_size);
    CHECK(validate(plane_spec(1.0f, 1.0f, kMaxMeshSegments + 1, 1)) == Status::invalid_size);
    CHECK(validate(cylinder_spec(1.0f, -1.0f, 8, 1, true)) == Status::invalid_value);
    CHECK(required_vertices(sphere_spec(1.0f, 2, 2)) == 0u);
    CHECK(required_indices(sphere_spec(1.0f, 2, 2)) == 0u);
}

TEST_CASE("generate_mesh refuses small or missing buffers without writing") {
    const MeshSpec spec = sphere_spec(1.0f, 8, 4);
    std::vector<float> pos(3u * required_vertices(spec), 5.0f);
    std::vector<std::uint16_t> idx(required_indices(spec), 9);
    MeshBuffers b;
    b.positions = pos.data();
    b.indices = idx.data();
    b.vertex_capacity = required_vertices(spec) - 1u;
    b.index_capacity = required_indices(spec);
    Mesh m;
    CHECK(generate_mesh(spec, b, &m) == Status::buffer_too_small);
    b.vertex_capacity = required_vertices(spec);
    b.index_capacity = required_indices(spec) - 1u;
    CHECK(generate_mesh(spec, b, &m) == Status::buffer_too_small);
    for (float p : pos) CHECK(p == 5.0f);
    b.index_capacity = required_indices(spec);
    CHECK(generate_mesh(spec, b, nullptr) == Status::null_pointer);
    b.positions = nullptr;
    CHECK(generate_mesh(spec, b, &m) == Status::null_pointer);
    // u16 indices cannot address more than 65536 vertices.
    const MeshSpec big = plane_spec(1.0f, 1.0f, 300, 300);
    std::vector<float> bp(3u * required_vertices(big));
    std::vector<std::uint16_t> bi(required_indices(big));
    MeshBuffers bb;
    bb.positions = bp.data();
    bb.indices = bi.data();
    bb.vertex_capacity = required_vertices(big);
    bb.index_capacity = required_indices(big);
    CHECK(generate_mesh(big, bb, &m) == Status::invalid_size);
}

TEST_CASE("every generated mesh is valid, counter-clockwise and right-handed") {
    for (const MeshSpec& spec : kSpecs) {
        for (IndexType type : {IndexType::u16, IndexType::u32}) {
            CAPTURE(shape_name(spec.shape));
            CAPTURE(spec.segments_u);
            CAPTURE(spec.segments_v);
            const Owned o = make(spec, type);
            REQUIRE(o.status == Status::ok);
            const Mesh& m = o.mesh;
            CHECK(m.vertex_count == required_vertices(spec));
            CHECK(m.index_count == required_indices(spec));
            CHECK(validate(m, kMeshNormals | kMeshUvs | kMeshTangents) == Status::ok);
            // Guards untouched.
            CHECK(o.pos[3u * m.vertex_count] == -7.0f);
            CHECK(o.nrm[3u * m.vertex_count + 2u] == -7.0f);
            CHECK(o.uv[2u * m.vertex_count] == -7.0f);
            CHECK(o.tan[4u * m.vertex_count + 3u] == -7.0f);
            if (type == IndexType::u32) CHECK(o.idx32[m.index_count] == 0xDEADBEEFu);
            if (type == IndexType::u16) CHECK(o.idx16[m.index_count] == 0xBEEFu);
            for (std::uint32_t v = 0; v < m.vertex_count; ++v) {
                CHECK(std::fabs(glm::length(m.normal(v)) - 1.0f) < 1e-5f);
                const glm::vec4 t = m.tangent(v);
                CHECK(std::fabs(glm::length(glm::vec3(t)) - 1.0f) < 1e-5f);
                CHECK(std::fabs(glm::dot(glm::vec3(t), m.normal(v))) < 1e-5f);
                CHECK(t.w == 1.0f);
                const glm::vec2 uv = m.uv(v);
                CHECK(uv.x >= 0.0f);
                CHECK(uv.x <= 1.0f);
                CHECK(uv.y >= 0.0f);
                CHECK(uv.y <= 1.0f);
            }
            std::uint32_t ccw = 0, uv_positive = 0, tangent_agrees = 0;
            for (std::uint32_t tri = 0; tri < m.triangle_count(); ++tri) {
                const std::uint32_t a = m.index(3 * tri), b = m.index(3 * tri + 1),
                                    c = m.index(3 * tri + 2);
                const glm::vec3 fn =
                    glm::cross(m.position(b) - m.position(a), m.position(c) - m.position(a));
                const glm::vec3 nsum = m.normal(a) + m.normal(b) + m.normal(c);
                if (glm::dot(fn, nsum) > 0.0f) ++ccw;
                const glm::vec2 d1 = m.uv(b) - m.uv(a), d2 = m.uv(c) - m.uv(a);
                const float det = d1.x * d2.y - d2.x * d1.y;
                if (det > 0.0f) ++uv_positive;
                // dP/du of the triangle agrees in direction with the analytic tangents.
                const glm::vec3 e1 = m.position(b) - m.position(a),
                                e2 = m.position(c) - m.position(a);
                const glm::vec3 t_face = (e1 * d2.y - e2 * d1.y) / det;
                const glm::vec3 tsum = glm::vec3(m.tangent(a)) + glm::vec3(m.tangent(b)) +
                                       glm::vec3(m.tangent(c));
                if (glm::dot(t_face, tsum) > 0.0f) ++tangent_agrees;
            }
            CHECK(ccw == m.triangle_count());
            CHECK(uv_positive == m.triangle_count());
            CHECK(tangent_agrees == m.triangle_count());
        }
    }
}

TEST_CASE("seam vertices are bit-identical duplicates, u differs by one") {
    for (const MeshSpec& spec : {sphere_spec(1.0f, 12, 6), torus_spec(1.0f, 0.3f, 10, 7),
                                 cylinder_spec(1.0f, 1.0f, 9, 3, false)}) {
        const Owned o = make(spec);
        REQUIRE(o.status == Status::ok);
        const Mesh& m = o.mesh;
        std::uint32_t seam_pairs = 0;
        for (std::uint32_t a = 0; a < m.vertex_count; ++a) {
            if (m.uv(a).x != 0.0f) continue;
            for (std::uint32_t b = 0; b < m.vertex_count; ++b) {
                if (m.uv(b).x == 1.0f && m.uv(b).y == m.uv(a).y) {
                    ++seam_pairs;
                    CHECK(m.position(a) == m.position(b));
                    CHECK(m.normal(a) == m.normal(b));
                    CHECK(m.tangent(a) == m.tangent(b));
                }
            }
        }
        const auto nv_rows = spec.shape == MeshShape::uv_sphere ? spec.segments_v - 1
                                                                  : spec.segments_v + 1;
        CHECK(seam_pairs == static_cast<std::uint32_t>(nv_rows));
    }
}

TEST_CASE("generated positions lie on the analytic surfaces") {
    const Owned s = make(sphere_spec(2.0f, 16, 9));
    for (std::uint32_t v = 0; v < s.mesh.vertex_count; ++v) {
        CHECK(std::fabs(glm::length(s.mesh.position(v)) - 2.0f) < 1e-5f);
        const glm::vec3 n = glm::normalize(s.mesh.position(v));
        CHECK(glm::length(n - s.mesh.normal(v)) < 1e-5f);
    }
    const Owned t = make(torus_spec(2.0f, 0.5f, 12, 8));
    for (std::uint32_t v = 0; v < t.mesh.vertex_count; ++v) {
        const glm::vec3 p = t.mesh.position(v);
        const float ring = std::sqrt(p.x * p.x + p.z * p.z) - 2.0f;
        CHECK(std::fabs(std::sqrt(ring * ring + p.y * p.y) - 0.5f) < 1e-5f);
    }
    const Owned c = make(cube_spec(0.75f, 3));
    for (std::uint32_t v = 0; v < c.mesh.vertex_count; ++v) {
        const glm::vec3 p = c.mesh.position(v);
        // On the face its normal names, inside the others' slabs.
        CHECK(std::fabs(glm::dot(p, c.mesh.normal(v)) - 0.75f) < 1e-6f);
        CHECK(std::fabs(p.x) <= 0.75f + 1e-6f);
        CHECK(std::fabs(p.y) <= 0.75f + 1e-6f);
        CHECK(std::fabs(p.z) <= 0.75f + 1e-6f);
    }
}
