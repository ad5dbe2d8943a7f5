// Tangent frames against a double-precision reference, degenerate and mirrored UVs, and the
// surface-local transforms (transpose and true inverse).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/tangent_frame.h"
#include "rng.h"
#include "test_scale.h"

using namespace pixlit;

namespace {

struct TestMesh {
    std::vector<float> pos, nrm, uv, tan;
    std::vector<std::uint32_t> idx;
    Mesh mesh() const {
        Mesh m;
        m.positions = pos.data();
        m.normals = nrm.data();
        m.uvs = uv.data();
        m.tangents = tan.empty() ? nullptr : tan.data();
        m.indices = idx.data();
        m.index_type = IndexType::u32;
        m.vertex_count = static_cast<std::uint32_t>(pos.size() / 3);
        m.index_count = static_cast<std::uint32_t>(idx.size());
        return m;
    }
};

struct D3 {
    double x, y, z;
};
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double len(D3 a) { return std::sqrt(dot(a, a)); }

// The reference: the same method as compute_tangents (angle weights, per-corner projection,
// handedness by majority weight) in double, written independently and without the
// single-float tricks.
std::vector<D3> reference_tangents(const TestMesh& t, std::vector<double>* sign) {
    const std::size_t nv = t.pos.size() / 3;
    auto P = [&](std::uint32_t v) {
        return D3{t.pos[3 * v], t.pos[3 * v + 1], t.pos[3 * v + 2]};
    };
    auto N = [&](std::uint32_t v) {
        D3 n{t.nrm[3 * v], t.nrm[3 * v + 1], t.nrm[3 * v + 2]};
        return n * (1.0 / len(n));
    };
    std::vector<double> right(nv, 0.0), left(nv, 0.0);
    struct F {
        std::uint32_t v[3];
        D3 t;
        double w[3], h;
        bool ok;
    };
    std::vector<F> faces;
    for (std::size_t tri = 0; tri < t.idx.size() / 3; ++tri) {
        F f{};
        for (int k = 0; k < 3; ++k) f.v[k] = t.idx[3 * tri + static_cast<std::size_t>(k)];
        const D3 p0 = P(f.v[0]), p1 = P(f.v[1]), p2 = P(f.v[2]);
        const D3 e1 = p1 - p0, e2 = p2 - p0;
        auto uvd = [&](std::uint32_t v, int c) { return double(t.uv[2 * v + std::uint32_t(c)]); };
        const double du1 = uvd(f.v[1], 0) - uvd(f.v[0], 0);
        const double dv1 = uvd(f.v[1], 1) - uvd(f.v[0], 1);
        const double du2 = uvd(f.v[2], 0) - uvd(f.v[0], 0);
        const double dv2 = uvd(f.v[2], 1) - uvd(f.v[0], 1);
        const double det = du1 * dv2 - du2 * dv1;
        f.ok = std::fabs(det) > 1e-9 * std::hypot(du1, dv1) * std::hypot(du2, dv2) &&
               len(cross(e1, e2)) > 1e-12 * len(e1) * len(e2);
        if (!f.ok) {
            faces.push_back(f);
            continue;
        }
        f.t = (e1 * dv2 - e2 * dv1) * (1.0 / det);
        const D3 fn = cross(e1, e2);
        f.h = (det > 0) == (dot(fn, N(f.v[0]) + N(f.v[1]) + N(f.v[2])) >= 0) ? 1.0 : -1.0;
        const D3 p[3] = {p0, p1, p2};
        for (int k = 0; k < 3; ++k) {
            const D3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
            f.w[k] = std::atan2(len(cross(a, b)), dot(a, b));
            (f.h > 0 ? right : left)[f.v[k]] += f.w[k];
        }
        faces.push_back(f);
    }
    std::vector<D3> acc(nv, D3{0, 0, 0});
    sign->assign(nv, 1.0);
    for (std::size_t v = 0; v < nv; ++v) (*sign)[v] = right[v] >= left[v] ? 1.0 : -1.0;
    for (const F& f : faces) {
        if (!f.ok) continue;
        for (int k = 0; k < 3; ++k) {
            if (f.h != (*sign)[f.v[k]]) continue;
            const D3 n = N(f.v[k]);
            const D3 tp = f.t - n * dot(n, f.t);
            acc[f.v[k]] = acc[f.v[k]] + tp * (f.w[k] / len(tp));
        }
    }
    for (std::size_t v = 0; v < nv; ++v) {
        const D3 n = N(static_cast<std::uint32_t>(v));
        const D3 a = acc[v] - n * dot(n, acc[v]);
        acc[v] = a * (1.0 / len(a));
    }
    return acc;
}

// A random height field: a (cells+1)^2 grid over [0,1]^2 with smooth random bumps and
// jittered UVs (kept monotonic, so every triangle has positive UV area), normals from the
// analytic height gradient.
TestMesh random_height_field(test::Rng& rng, int cells) {
    TestMesh t;
    const double a1 = rng.uniform(-0.3, 0.3), a2 = rng.uniform(-0.3, 0.3);
    const double f1 = rng.uniform(1.0, 4.0), f2 = rng.uniform(1.0, 4.0);
    const double ph = rng.uniform(0.0, 6.0);
    for (int j = 0; j <= cells; ++j) {
        for (int i = 0; i <= cells; ++i) {
            const double x = double(i) / cells, y = double(j) / cells;
            const double z = a1 * std::sin(f1 * x + ph) + a2 * std::cos(f2 * y);
            const double zx = a1 * f1 * std::cos(f1 * x + ph), zy = -a2 * f2 * std::sin(f2 * y);
            const double nl = std::sqrt(zx * zx + zy * zy + 1.0);
            t.pos.insert(t.pos.end(), {float(x), float(y), float(z)});
            t.nrm.insert(t.nrm.end(), {float(-zx / nl), float(-zy / nl), float(1.0 / nl)});
            const double ju = (i > 0 && i < cells) ? rng.uniform(-0.3, 0.3) / cells : 0.0;
            const double jv = (j > 0 && j < cells) ? rng.uniform(-0.3, 0.3) / cells : 0.0;
            t.uv.insert(t.uv.end(), {float(x * 2.0 + ju), float(y * 1.5 + jv)});
        }
    }
    const auto row = static_cast<std::uint32_t>(cells + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(cells); ++j) {
        for (std::uint32_t i = 0; i < std::uint32_t(cells); ++i) {
            const std::uint32_t a = j * row + i;
            t.idx.insert(t.idx.end(), {a, a + 1, a + row + 1, a, a + row + 1, a + row});
        }
    }
    t.tan.assign(t.pos.size() / 3 * 4, 0.0f);
    return t;
}

double angle_between(glm::vec3 a, D3 b) {
    const D3 ad{a.x, a.y, a.z};
    return std::atan2(len(cross(ad, b)), dot(ad, b));
}

bool all_finite(const std::vector<float>& v) {
    for (float x : v) {
        if (!std::isfinite(x)) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("tangents of seeded random height fields match a double-precision reference") {
    test::Rng rng(0x7A46E27u);
    const int meshes = static_cast<int>(test::scaled_count(40, 6));
    double worst = 0.0;
    for (int m = 0; m < meshes; ++m) {
        TestMesh t = random_height_field(rng, 4 + m % 9);
        TangentStats stats;
        REQUIRE(compute_tangents(t.mesh(), t.tan.data(), t.mesh().vertex_count,
                                 TangentWeighting::angle, &stats) == Status::ok);
        CHECK(stats.fallback_vertices == 0u);
        CHECK(stats.handedness_conflicts == 0u);
        std::vector<double> sign;
        const std::vector<D3> ref = reference_tangents(t, &sign);
        const Mesh mesh = t.mesh();
        for (std::uint32_t v = 0; v < mesh.vertex_count; ++v) {
            const glm::vec4 tg = mesh.tangent(v);
            CHECK(static_cast<double>(tg.w) == sign[v]);
            worst = std::max(worst, angle_between(glm::vec3(tg), ref[v]));
            CHECK(std::fabs(glm::length(glm::vec3(tg)) - 1.0f) < 1e-6f);
            CHECK(std::fabs(glm::dot(glm::vec3(tg), mesh.normal(v))) < 1e-6f);
        }
    }
    MESSAGE("max tangent angle error vs double: " << worst << " rad");
    CHECK(worst < 2e-6);
}

TEST_CASE("tangent weightings all give the exact frame of a flat plane") {
    const MeshSpec spec = plane_spec(3.0f, 2.0f, 5, 3);
    std::vector<float> pos(3 * required_vertices(spec)), nrm(pos.size()),
        uv(2 * required_vertices(spec)), tan(4 * required_vertices(spec));
    std::vector<std::uint16_t> idx(required_indices(spec));
    MeshBuffers b{pos.data(), nrm.data(), uv.data(), nullptr, idx.data(), IndexType::u16,
                  required_vertices(spec), required_indices(spec)};
    Mesh m;
    REQUIRE(generate_mesh(spec, b, &m) == Status::ok);
    for (TangentWeighting w : {TangentWeighting::angle, TangentWeighting::area,
                               TangentWeighting::area_and_angle}) {
        REQUIRE(compute_tangents(m, tan.data(), m.vertex_count, w) == Status::ok);
        m.tangents = tan.data();
        for (std::uint32_t v = 0; v < m.vertex_count; ++v) {
            CHECK(glm::length(glm::vec3(m.tangent(v)) - glm::vec3(1, 0, 0)) < 1e-6f);
            CHECK(m.tangent(v).w == 1.0f);
            const SurfaceFrame f = vertex_frame(m, v);
            CHECK(glm::length(f.b - glm::vec3(0, 1, 0)) < 1e-6f);
        }
    }
}

TEST_CASE("computed sphere tangents follow the analytic ones away from seams and poles") {
    const MeshSpec spec = sphere_spec(1.0f, 32, 16);
    const std::uint32_t nv = required_vertices(spec);
    std::vector<float> pos(3 * nv), nrm(3 * nv), uv(2 * nv), analytic(4 * nv), tan(4 * nv);
    std::vector<std::uint32_t> idx(required_indices(spec));
    MeshBuffers b{pos.data(), nrm.data(), uv.data(), analytic.data(), idx.data(),
                  IndexType::u32, nv, required_indices(spec)};
    Mesh m;
    REQUIRE(generate_mesh(spec, b, &m) == Status::ok);
    REQUIRE(compute_tangents(m, tan.data(), nv) == Status::ok);
    double worst = 0.0;
    for (std::uint32_t v = 0; v < nv; ++v) {
        const glm::vec2 t = m.uv(v);
        if (t.x == 0.0f || t.x == 1.0f || t.y <= 1.0f / 16 || t.y >= 15.0f / 16) continue;
        const glm::vec3 a(analytic[4 * v], analytic[4 * v + 1], analytic[4 * v + 2]);
        const glm::vec3 c(tan[4 * v], tan[4 * v + 1], tan[4 * v + 2]);
        worst = std::max(worst, double(std::atan2(glm::length(glm::cross(a, c)), glm::dot(a, c))));
        CHECK(tan[4 * v + 3] == 1.0f);
    }
    MESSAGE("sphere 32x16 interior tangent deviation from analytic: " << worst << " rad");
    CHECK(worst < 1e-5);
}

TEST_CASE("degenerate UV and position triangles get a finite fallback frame") {
    // Two triangles over four vertices; every UV identical, then collinear.
    TestMesh t;
    t.pos = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    t.nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    t.idx = {0, 1, 2, 0, 2, 3};
    t.tan.assign(16, 0.0f);
    for (int variant = 0; variant < 3; ++variant) {
        if (variant == 0) t.uv = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
        if (variant == 1) t.uv = {0.0f, 0.0f, 0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.75f};
        if (variant == 2) t.uv = {1e6f, -1e6f, 1e6f, -1e6f, 1e6f, -1e6f, 1e6f, -1e6f};
        TangentStats s;
        REQUIRE(compute_tangents(t.mesh(), t.tan.data(), 4, TangentWeighting::angle, &s) ==
                Status::ok);
        CHECK(s.degenerate_uv_triangles == 2u);
        CHECK(s.fallback_vertices == 4u);
        CHECK(all_finite(t.tan));
        for (std::size_t v = 0; v < 4; ++v) {
            // Fallback for N = +z is the x axis: a stable, deterministic choice.
            CHECK(t.tan[4 * v] == 1.0f);
            CHECK(t.tan[4 * v + 2] == 0.0f);
            CHECK(t.tan[4 * v + 3] == 1.0f);
        }
    }
    // Zero-area triangles (all positions equal, or collinear) next to a good one.
    t.pos = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0};
    t.uv = {0, 0, 1, 0, 1, 1, 0, 1};
    t.idx = {0, 1, 2, 0, 1, 3, 1, 1, 1};
    TangentStats s;
    REQUIRE(compute_tangents(t.mesh(), t.tan.data(), 4, TangentWeighting::area, &s) == Status::ok);
    CHECK(s.degenerate_position_triangles == 2u);
    CHECK(all_finite(t.tan));
    CHECK(t.tan[4 * 3 + 3] == 1.0f);
    CHECK(std::fabs(t.tan[0] - 1.0f) < 1e-6f);
    // A zero normal is replaced by +z, no NaN.
    t.nrm[0] = t.nrm[1] = t.nrm[2] = 0.0f;
    REQUIRE(compute_tangents(t.mesh(), t.tan.data(), 4) == Status::ok);
    CHECK(all_finite(t.tan));
}

TEST_CASE("mirrored UV charts: split vertices get w = -1; shared ones are reported") {
    // Two quads side by side; the right one's u runs backwards (a mirrored chart).
    TestMesh t;
    t.pos = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,      // left quad
             1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0};     // right quad, split at x = 1
    t.nrm.assign(24, 0.0f);
    for (std::size_t v = 0; v < 8; ++v) t.nrm[3 * v + 2] = 1.0f;
    t.uv = {0, 0, 1, 0, 1, 1, 0, 1, 1, 0, 0, 0, 0, 1, 1, 1};
    t.idx = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
    t.tan.assign(32, 0.0f);
    TangentStats s;
    REQUIRE(compute_tangents(t.mesh(), t.tan.data(), 8, TangentWeighting::angle, &s) == Status::ok);
    CHECK(s.handedness_conflicts == 0u);
    const Mesh m = t.mesh();
    for (std::uint32_t v = 0; v < 8; ++v) {
        const SurfaceFrame f = vertex_frame(m, v);
        const bool mirrored = v >= 4;
        CHECK(m.tangent(v).w == (mirrored ? -1.0f : 1.0f));
        CHECK(glm::length(f.t - glm::vec3(mirrored ? -1.0f : 1.0f, 0, 0)) < 1e-6f);
        CHECK(glm::length(f.b - glm::vec3(0, 1, 0)) < 1e-6f);  // v runs up on both charts
    }
    // Shared vertices at the mirror line (1 and 2 used by both charts): conflicts reported,
    // the larger weight wins, frames finite and unit.
    t.idx = {0, 1, 2, 0, 2, 3, 1, 5, 6, 1, 6, 2};
    REQUIRE(compute_tangents(t.mesh(), t.tan.data(), 8, TangentWeighting::angle, &s) == Status::ok);
    CHECK(s.handedness_conflicts == 2u);
    CHECK(all_finite(t.tan));
    for (std::uint32_t v = 0; v < 8; ++v) {
        CHECK(std::fabs(glm::length(glm::vec3(t.mesh().tangent(v))) - 1.0f) < 1e-5f);
    }
}

TEST_CASE("compute_tangents and compute_normals reject bad input without writing") {
    TestMesh t = [] {
        test::Rng rng(1);
        return random_height_field(rng, 2);
    }();
    std::vector<float> out(t.tan.size(), 42.0f);
    const std::uint32_t nv = t.mesh().vertex_count;
    CHECK(compute_tangents(t.mesh(), nullptr, nv) == Status::null_pointer);
    CHECK(compute_tangents(t.mesh(), out.data(), nv - 1) == Status::buffer_too_small);
    Mesh no_uv = t.mesh();
    no_uv.uvs = nullptr;
    CHECK(compute_tangents(no_uv, out.data(), nv) == Status::null_pointer);
    Mesh bad_index = t.mesh();
    t.idx[4] = 999;
    bad_index.indices = t.idx.data();
    CHECK(compute_tangents(bad_index, out.data(), nv) == Status::index_out_of_range);
    CHECK(compute_normals(bad_index, out.data(), nv) == Status::index_out_of_range);
    t.idx[4] = 1;
    t.uv[3] = std::numeric_limits<float>::quiet_NaN();
    CHECK(compute_tangents(t.mesh(), out.data(), nv) == Status::non_finite);
    for (float x : out) CHECK(x == 42.0f);
}

TEST_CASE("compute_normals matches a sphere's analytic normals") {
    const MeshSpec spec = sphere_spec(1.0f, 48, 24);
    const std::uint32_t nv = required_vertices(spec);
    std::vector<float> pos(3 * nv), nrm(3 * nv), out(3 * nv);
    std::vector<std::uint32_t> idx(required_indices(spec));
    MeshBuffers b{pos.data(), nrm.data(), nullptr, nullptr, idx.data(), IndexType::u32, nv,
                  required_indices(spec)};
    Mesh m;
    REQUIRE(generate_mesh(spec, b, &m) == Status::ok);
    for (TangentWeighting w : {TangentWeighting::angle, TangentWeighting::area,
                               TangentWeighting::area_and_angle}) {
        REQUIRE(compute_normals(m, out.data(), nv, w) == Status::ok);
        double worst = 0.0;
        for (std::uint32_t v = 0; v < nv; ++v) {
            // Split pole vertices see one triangle each: their normal tilts by about half a
            // stack; they are left out here.
            if (std::fabs(pos[3 * v + 1]) == 1.0f) continue;
            const glm::vec3 a(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]);
            const glm::vec3 c(out[3 * v], out[3 * v + 1], out[3 * v + 2]);
            worst = std::max(worst, double(glm::length(a - c)));
        }
        // Seam vertices see one side only: their normals tilt by up to half a slice's bend.
        CHECK(worst < 0.07);
    }
}

TEST_CASE("surface-local transforms: transpose for orthonormal frames, inverse otherwise") {
    test::Rng rng(99);
    const int cases = static_cast<int>(test::scaled_count(2000, 200));
    double worst_ortho = 0.0, worst_ratio = 0.0;
    for (int c = 0; c < cases; ++c) {
        // A random orthonormal frame of either handedness.
        glm::vec3 n = glm::normalize(glm::vec3(rng.uniformf(-1, 1), rng.uniformf(-1, 1),
                                               rng.uniformf(-1, 1)) + glm::vec3(0, 0, 0.01f));
        glm::vec3 a(rng.uniformf(-1, 1), rng.uniformf(-1, 1), rng.uniformf(-1, 1));
        glm::vec3 t = glm::normalize(a - n * glm::dot(n, a));
        const float w = rng.coin() ? 1.0f : -1.0f;
        SurfaceFrame f{t, w * glm::cross(n, t), n,
                       glm::vec3(rng.uniformf(-5, 5), rng.uniformf(-5, 5), rng.uniformf(-5, 5))};
        const glm::vec3 d(rng.uniformf(-3, 3), rng.uniformf(-3, 3), rng.uniformf(-3, 3));
        glm::mat3 inv;
        REQUIRE(surface_inverse(f, &inv) == Status::ok);
        worst_ortho = std::max(worst_ortho,
                               double(glm::length(object_to_surface_dir(f, d) - inv * d)) /
                                   (1e-3 + double(glm::length(d))));
        // Back to object space through S_l reproduces the point.
        const glm::vec3 x = f.p + d;
        const glm::vec3 l = object_to_surface_point(f, x);
        const glm::vec4 back = surface_local_matrix(f) * glm::vec4(l, 1.0f);
        CHECK(glm::length(glm::vec3(back) - x) < 1e-5f * (1.0f + glm::length(x)));
        // Perturb the frame (as interpolation does): the inverse stays exact, the transpose
        // errs within e sqrt(1 + e) / (1 - e) |d|.
        const float s = rng.uniformf(0.0f, 0.2f);
        SurfaceFrame g = f;
        g.t += s * glm::vec3(rng.uniformf(-1, 1), rng.uniformf(-1, 1), rng.uniformf(-1, 1));
        g.b += s * glm::vec3(rng.uniformf(-1, 1), rng.uniformf(-1, 1), rng.uniformf(-1, 1));
        g.n *= 1.0f - s;
        const glm::mat3 m(g.t, g.b, g.n);
        const glm::mat3 e_m = glm::transpose(m) * m - glm::mat3(1.0f);
        double e = 0.0;
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) e += double(e_m[i][j]) * double(e_m[i][j]);
        }
        e = std::sqrt(e);
        if (e >= 0.9) continue;
        glm::mat3 ginv;
        REQUIRE(surface_inverse(g, &ginv) == Status::ok);
        CHECK(glm::length(m * (ginv * d) - d) < 1e-4f * (1.0f + glm::length(d)));
        const double diff = glm::length(object_to_surface_dir(g, d) - ginv * d);
        const double bound = e * std::sqrt(1.0 + e) / (1.0 - e) * double(glm::length(d));
        if (bound > 1e-3) worst_ratio = std::max(worst_ratio, diff / bound);
        CHECK(diff <= bound * 1.001 + 1e-5);
    }
    MESSAGE("orthonormal: |transpose - inverse| / |d| max " << worst_ortho
            << "; perturbed: max diff/bound " << worst_ratio);
    CHECK(worst_ortho < 1e-5);
}

TEST_CASE("surface_inverse rejects singular and non-finite frames; light vectors") {
    SurfaceFrame f;
    f.b = f.t;  // coplanar
    glm::mat3 inv(2.0f);
    CHECK(surface_inverse(f, &inv) == Status::invalid_value);
    CHECK(inv == glm::mat3(2.0f));
    f.b = glm::vec3(0, std::numeric_limits<float>::infinity(), 0);
    CHECK(surface_inverse(f, &inv) == Status::non_finite);
    f = SurfaceFrame{};
    f.t = glm::vec3(0, 0, -1);
    f.b = glm::vec3(0, 1, 0);
    f.n = glm::vec3(1, 0, 0);
    f.p = glm::vec3(1, 0, 0);
    // A light straight above the point along N, the eye along T.
    SurfaceVectors sv = surface_light_vectors(f, glm::vec4(3, 0, 0, 1), glm::vec3(1, 0, -2));
    CHECK(glm::length(sv.l_surface - glm::vec3(0, 0, 1)) < 1e-6f);
    CHECK(glm::length(sv.v_surface - glm::vec3(1, 0, 0)) < 1e-6f);
    CHECK(glm::length(sv.h_surface - glm::normalize(glm::vec3(1, 0, 1))) < 1e-6f);
    // Directional light (w = 0) and the inverse path agree for an orthonormal frame.
    REQUIRE(surface_inverse(f, &inv) == Status::ok);
    const SurfaceVectors a = surface_light_vectors(f, glm::vec4(0, 1, 0, 0), glm::vec3(5, 5, 5));
    const SurfaceVectors b =
        surface_light_vectors(f, glm::vec4(0, 1, 0, 0), glm::vec3(5, 5, 5), &inv);
    CHECK(glm::length(a.l_surface - glm::vec3(0, 1, 0)) < 1e-6f);
    CHECK(glm::length(a.l_surface - b.l_surface) < 1e-6f);
    CHECK(glm::length(a.h_surface - b.h_surface) < 1e-6f);
    // The eye at the point itself: a defined (0, 0, 1), no NaN.
    const SurfaceVectors z = surface_light_vectors(f, glm::vec4(1, 0, 0, 1), f.p);
    CHECK(z.v_surface == glm::vec3(0, 0, 1));
    CHECK(z.l_surface == glm::vec3(0, 0, 1));
}
