// Frame diagnostics on meshes whose answers are known, and animated frames against
// recomputation.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/animation.h"
#include "pixlit/lighting/frame_diagnostics.h"
#include "pixlit/lighting/tangent_frame.h"
#include "test_scale.h"

using namespace pixlit;

namespace {

struct Gen {
    std::vector<float> pos, nrm, uv, tan;
    std::vector<std::uint32_t> idx;
    std::vector<std::uint32_t> scratch;
    Mesh mesh;
};

Gen generate(const MeshSpec& spec, bool computed_tangents = true) {
    Gen g;
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    g.pos.resize(3 * nv);
    g.nrm.resize(3 * nv);
    g.uv.resize(2 * nv);
    g.tan.resize(4 * nv);
    g.idx.resize(ni);
    g.scratch.resize(nv);
    MeshBuffers b{g.pos.data(), g.nrm.data(), g.uv.data(), g.tan.data(), g.idx.data(),
                  IndexType::u32, nv, ni};
    REQUIRE(generate_mesh(spec, b, &g.mesh) == Status::ok);
    if (computed_tangents) REQUIRE(compute_tangents(g.mesh, g.tan.data(), nv) == Status::ok);
    return g;
}

FrameReport report(Gen& g) {
    FrameReport r;
    REQUIRE(frame_report(g.mesh, &r, g.scratch.data(), g.mesh.vertex_count) == Status::ok);
    return r;
}

}  // namespace

TEST_CASE("min_lerp_length is the closed-form minimum") {
    const float a[3] = {1, 0, 0}, b[3] = {-1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {2, 0, 0};
    CHECK(min_lerp_length(a, a) == 1.0f);
    CHECK(min_lerp_length(a, b) == 0.0f);
    CHECK(min_lerp_length(a, c) == doctest::Approx(std::sqrt(0.5)));
    CHECK(min_lerp_length(a, d) == 1.0f);  // minimum at the end point a = 0
    // Against a dense scan.
    const float e[3] = {0.3f, -0.8f, 0.2f}, f[3] = {-0.6f, 0.5f, 0.1f};
    const double ed[3] = {e[0], e[1], e[2]}, fd[3] = {f[0], f[1], f[2]};
    double scan = 10.0;
    for (int i = 0; i <= 100000; ++i) {
        const double t = i / 100000.0;
        const double x = ed[0] + t * (fd[0] - ed[0]), y = ed[1] + t * (fd[1] - ed[1]),
                     z = ed[2] + t * (fd[2] - ed[2]);
        scan = std::min(scan, std::sqrt(x * x + y * y + z * z));
    }
    CHECK(double(min_lerp_length(e, f)) == doctest::Approx(scan).epsilon(1e-5));
}

TEST_CASE("a flat grid is perfect") {
    Gen g = generate(plane_spec(2.0f, 1.0f, 6, 4));
    const FrameReport r = report(g);
    CHECK(r.min_lerp_tangent == 1.0f);
    CHECK(r.min_lerp_binormal == 1.0f);
    CHECK(r.min_lerp_normal == 1.0f);
    CHECK(r.max_orthonormality_error < 1e-6f);
    CHECK(r.max_twist_degrees == 0.0f);
    CHECK(r.max_frame_angle_degrees < 1e-3f);
    CHECK(r.handedness_flip_edges == 0u);
    CHECK(r.degenerate_position_triangles == 0u);
    CHECK(r.degenerate_uv_triangles == 0u);
    CHECK(r.seams_checked);
    CHECK(r.seam_pairs == 0u);
    CHECK(r.edge_count == 3u * r.triangle_count);
}

TEST_CASE("a sphere's poles are not: twist and split-pole discontinuities are reported") {
    const std::int32_t slices = 16;
    Gen g = generate(sphere_spec(1.0f, slices, 8), false);  // analytic tangents
    const FrameReport r = report(g);
    // Next to the poles, latitude tangents turn by 360/slices * sin(latitude) per edge.
    const double expected_twist = 360.0 / slices * std::sin(3.14159265358979 * 3.0 / 8.0);
    CHECK(double(r.max_twist_degrees) == doctest::Approx(expected_twist).epsilon(0.02));
    // The pole is split into `slices` coincident vertices with tangents all around.
    CHECK(r.seam_pairs == std::uint32_t(2 * slices * (slices - 1) / 2 + 7));
    CHECK(r.seam_discontinuities == std::uint32_t(2 * slices * (slices - 1) / 2));
    CHECK(r.max_seam_angle_degrees > 170.0f);
    CHECK(r.max_orthonormality_error > 0.01f);
    CHECK(r.min_lerp_tangent < 1.0f);
    CHECK(r.handedness_flip_edges == 0u);
    // Finer tessellation: less twist, better interpolated orthonormality, same pole seams.
    Gen fine = generate(sphere_spec(1.0f, 64, 32), false);
    const FrameReport rf = report(fine);
    CHECK(rf.max_twist_degrees < r.max_twist_degrees / 3.0f);
    CHECK(rf.max_orthonormality_error < r.max_orthonormality_error / 10.0f);
    CHECK(rf.max_seam_angle_degrees > 170.0f);
}

TEST_CASE("a cube's edges are not: every edge and corner vertex is a discontinuity") {
    for (std::int32_t n : {1, 4}) {
        Gen g = generate(cube_spec(1.0f, n));
        const FrameReport r = report(g);
        // Inside a face all is perfect.
        CHECK(r.min_lerp_tangent == 1.0f);
        CHECK(r.max_orthonormality_error < 1e-6f);
        CHECK(r.max_twist_degrees == 0.0f);
        // 12 edges with n - 1 interior vertices shared by 2 faces, 8 corners shared by 3.
        const std::uint32_t pairs = 12u * std::uint32_t(n - 1) + 8u * 3u;
        CHECK(r.seam_pairs == pairs);
        CHECK(r.seam_discontinuities == pairs);
        CHECK(r.max_seam_angle_degrees >= 90.0f);
    }
}

TEST_CASE("torus and cylinder seams; without scratch seams are not checked") {
    Gen t = generate(torus_spec(1.0f, 0.3f, 24, 12), false);
    const FrameReport r = report(t);
    CHECK(r.seam_pairs == 23u + 11u + 6u);  // two seam lines; the corner is 4 vertices, 6 pairs
    CHECK(r.seam_discontinuities == 0u);          // analytic frames agree across the seams
    CHECK(double(r.max_twist_degrees) == doctest::Approx(360.0 / 24).epsilon(0.02));
    FrameReport nos;
    REQUIRE(frame_report(t.mesh, &nos) == Status::ok);
    CHECK_FALSE(nos.seams_checked);
    CHECK(nos.seam_pairs == 0u);
    CHECK(frame_report(t.mesh, nullptr) == Status::null_pointer);
    Mesh no_tan = t.mesh;
    no_tan.tangents = nullptr;
    CHECK(frame_report(no_tan, &nos) == Status::null_pointer);
    Gen c = generate(cylinder_spec(0.5f, 2.0f, 24, 4, false), false);
    const FrameReport rc = report(c);
    CHECK(rc.max_twist_degrees < 1e-3f);
    CHECK(double(rc.max_frame_angle_degrees) == doctest::Approx(15.0).epsilon(0.01));
}

TEST_CASE("handedness flips and degenerate triangles are counted") {
    Gen g = generate(plane_spec(1.0f, 1.0f, 2, 1));
    g.tan[4 * 0 + 3] = -1.0f;  // vertex 0 claims a mirrored frame
    // A zero-area triangle and a zero-UV-area one appended.
    g.idx.insert(g.idx.end(), {0, 0, 1, 1, 2, 4});
    g.uv[2 * 4] = g.uv[2 * 1];
    g.uv[2 * 4 + 1] = g.uv[2 * 1 + 1];
    g.uv[2 * 2] = g.uv[2 * 1];
    g.uv[2 * 2 + 1] = g.uv[2 * 1 + 1];
    g.mesh.indices = g.idx.data();
    g.mesh.index_count = static_cast<std::uint32_t>(g.idx.size());
    FrameReport r;
    REQUIRE(frame_report(g.mesh, &r) == Status::ok);
    CHECK(r.degenerate_position_triangles == 1u);
    CHECK(r.degenerate_uv_triangles >= 1u);
    CHECK(r.handedness_flip_edges >= 2u);
    CHECK(r.min_lerp_binormal < 0.01f);  // B flips across those edges
}

TEST_CASE("animated flag: Jacobian frames match recomputation and stay within bounds") {
    const MeshSpec spec = plane_spec(2.0f, 1.0f, 64, 32);
    Gen rest = generate(spec, false);
    const std::uint32_t nv = rest.mesh.vertex_count;
    std::vector<float> pos(3 * nv), nrm(3 * nv), tan(4 * nv), rn(3 * nv), rt(4 * nv);
    const MeshBuffers out{pos.data(), nrm.data(), nullptr, tan.data(), nullptr, IndexType::u32,
                          nv, 0};
    const FlagWave wave{0.08f, 0.9f, 1.3f, 1.5f};
    double worst_normal = 0.0, worst_tangent = 0.0;
    // Four phases of the wave; bare metal (soft float on Cortex-M3: 17 s for four) runs two.
    const float times[] = {0.0f, 1.1f, 0.37f, 2.9f};
    const int n_times = static_cast<int>(pixlit::test::scaled_count(4, 2));
    for (int ti = 0; ti < n_times; ++ti) {
        const float time = times[ti];
        REQUIRE(animate_flag(rest.mesh, wave, time, out) == Status::ok);
        Mesh m = rest.mesh;
        m.positions = pos.data();
        m.normals = nrm.data();
        m.tangents = tan.data();
        FrameReport r;
        REQUIRE(frame_report(m, &r) == Status::ok);
        CHECK(r.max_vertex_orthonormality_error < 1e-5f);
        CHECK(r.handedness_flip_edges == 0u);
        // Two unit vectors theta apart interpolate to no less than cos(theta / 2), and
        // neither N nor T turns by more than the whole frame does.
        const float half = 0.5f * r.max_frame_angle_degrees * 0.017453292f;
        CHECK(r.min_lerp_normal >= std::cos(half) - 1e-5f);
        CHECK(r.min_lerp_tangent >= std::cos(half) - 1e-5f);
        // From scratch on the deformed positions.
        Mesh d = m;
        REQUIRE(compute_normals(d, rn.data(), nv) == Status::ok);
        d.normals = rn.data();
        REQUIRE(compute_tangents(d, rt.data(), nv) == Status::ok);
        d.tangents = rt.data();
        FrameReport rr;
        REQUIRE(frame_report(d, &rr) == Status::ok);
        // The updated frames are about as well-behaved as recomputed ones: recomputation
        // averages over each vertex's one-ring, so it turns a little less per edge (the
        // exact frames measure 5-10% worse here); 25% is the bound.
        CHECK(1.0f - r.min_lerp_normal <= 1.25f * (1.0f - rr.min_lerp_normal) + 1e-5f);
        CHECK(1.0f - r.min_lerp_tangent <= 1.25f * (1.0f - rr.min_lerp_tangent) + 1e-5f);
        CHECK(r.max_orthonormality_error <= 1.25f * rr.max_orthonormality_error + 1e-5f);
        CHECK(r.max_twist_degrees <= 1.25f * rr.max_twist_degrees + 1e-3f);
        for (std::uint32_t v = 0; v < nv; ++v) {
            const glm::vec3 a(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]);
            const glm::vec3 b(rn[3 * v], rn[3 * v + 1], rn[3 * v + 2]);
            const glm::vec3 ta(tan[4 * v], tan[4 * v + 1], tan[4 * v + 2]);
            const glm::vec3 tb(rt[4 * v], rt[4 * v + 1], rt[4 * v + 2]);
            const glm::vec2 uv = m.uv(v);
            // Boundary vertices see one-sided differences (O(h) instead of O(h^2)).
            if (uv.x == 0.0f || uv.x == 1.0f || uv.y == 0.0f || uv.y == 1.0f) continue;
            worst_normal = std::max(worst_normal, double(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b))));
            worst_tangent = std::max(worst_tangent, double(std::atan2(glm::length(glm::cross(ta, tb)), glm::dot(ta, tb))));
            CHECK(rt[4 * v + 3] == tan[4 * v + 3]);
        }
    }
    MESSAGE("flag 64x32: Jacobian vs recomputed, max angle normal " << worst_normal
            << " rad, tangent " << worst_tangent << " rad");
    CHECK(worst_normal < 0.01);
    CHECK(worst_tangent < 0.01);
    // Errors.
    FlagWave bad = wave;
    bad.wavelength = 0.0f;
    CHECK(animate_flag(rest.mesh, bad, 0.0f, out) == Status::invalid_value);
    CHECK(animate_flag(rest.mesh, wave, std::nanf(""), out) == Status::non_finite);
    MeshBuffers small = out;
    small.vertex_capacity = nv - 1;
    CHECK(animate_flag(rest.mesh, wave, 0.0f, small) == Status::buffer_too_small);
}
