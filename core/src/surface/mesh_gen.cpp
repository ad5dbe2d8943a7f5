#include "pixlit/core/mesh_gen.h"

#include <cmath>

namespace pixlit {
namespace {

static_assert(6ull * (kMaxMeshSegments + 1) * (kMaxMeshSegments + 1) <= kMaxMeshVertices,
              "the largest cube must fit kMaxMeshVertices");
static_assert(36ull * kMaxMeshSegments * kMaxMeshSegments <= kMaxMeshIndices,
              "the largest cube's indices must fit kMaxMeshIndices");

constexpr double kPi = 3.14159265358979323846;

struct D3 {
    double x, y, z;
};

struct SurfacePoint {
    D3 p, n, t;
};

// Angle of ring step i of n. i == n gives exactly the angle of i == 0, so that duplicated seam
// vertices are bit-identical to the vertices they duplicate.
double ring_angle(std::int32_t i, std::int32_t n) noexcept {
    return 2.0 * kPi * static_cast<double>(i % n) / static_cast<double>(n);
}

class Writer {
public:
    explicit Writer(const MeshBuffers& b) noexcept : b_(b) {}

    std::uint32_t vertex(const SurfacePoint& s, double u, double v) noexcept {
        const std::uint32_t k = v_;
        float* p = b_.positions + 3u * k;
        p[0] = static_cast<float>(s.p.x);
        p[1] = static_cast<float>(s.p.y);
        p[2] = static_cast<float>(s.p.z);
        if (b_.normals != nullptr) {
            float* n = b_.normals + 3u * k;
            n[0] = static_cast<float>(s.n.x);
            n[1] = static_cast<float>(s.n.y);
            n[2] = static_cast<float>(s.n.z);
        }
        if (b_.uvs != nullptr) {
            b_.uvs[2u * k] = static_cast<float>(u);
            b_.uvs[2u * k + 1u] = static_cast<float>(v);
        }
        if (b_.tangents != nullptr) {
            float* t = b_.tangents + 4u * k;
            t[0] = static_cast<float>(s.t.x);
            t[1] = static_cast<float>(s.t.y);
            t[2] = static_cast<float>(s.t.z);
            t[3] = 1.0f;
        }
        ++v_;
        return k;
    }

    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) noexcept {
        put(a);
        put(b);
        put(c);
    }

    std::uint32_t vertices() const noexcept { return v_; }
    std::uint32_t indices() const noexcept { return i_; }

private:
    void put(std::uint32_t x) noexcept {
        if (b_.index_type == IndexType::u16) {
            static_cast<std::uint16_t*>(b_.indices)[i_] = static_cast<std::uint16_t>(x);
        } else {
            static_cast<std::uint32_t*>(b_.indices)[i_] = x;
        }
        ++i_;
    }

    const MeshBuffers& b_;
    std::uint32_t v_ = 0;
    std::uint32_t i_ = 0;
};

// A (nu + 1) x (nv + 1) vertex grid over [0,1]^2, rows of constant v, two counter-clockwise
// (in uv) triangles per cell. eval(i, j) gives the point at u = i / nu, v = j / nv.
template <class Eval>
void grid(Writer& w, std::int32_t nu, std::int32_t nv, Eval eval) noexcept {
    const std::uint32_t base = w.vertices();
    for (std::int32_t j = 0; j <= nv; ++j) {
        for (std::int32_t i = 0; i <= nu; ++i) {
            w.vertex(eval(i, j), static_cast<double>(i) / nu, static_cast<double>(j) / nv);
        }
    }
    const auto row = static_cast<std::uint32_t>(nu + 1);
    for (std::int32_t j = 0; j < nv; ++j) {
        for (std::int32_t i = 0; i < nu; ++i) {
            const std::uint32_t a = base + static_cast<std::uint32_t>(j) * row +
                                    static_cast<std::uint32_t>(i);
            w.triangle(a, a + 1u, a + row + 1u);
            w.triangle(a, a + row + 1u, a + row);
        }
    }
}

SurfacePoint sphere_point(double r, double phi, double lambda) noexcept {
    const double cl = std::cos(lambda), sl = std::sin(lambda);
    const double cp = std::cos(phi), sp = std::sin(phi);
    const D3 n{cl * cp, sl, -cl * sp};
    return {{r * n.x, r * n.y, r * n.z}, n, {-sp, 0.0, -cp}};
}

void gen_sphere(Writer& w, const MeshSpec& s) noexcept {
    const std::int32_t nu = s.segments_u, nv = s.segments_v;
    const double r = static_cast<double>(s.size);
    const auto unu = static_cast<std::uint32_t>(nu);
    const std::uint32_t south = w.vertices();
    for (std::int32_t i = 0; i < nu; ++i) {
        const double u = (i + 0.5) / nu;
        SurfacePoint p = sphere_point(r, 2.0 * kPi * u, -0.5 * kPi);
        p.p = {0.0, -r, 0.0};
        p.n = {0.0, -1.0, 0.0};
        w.vertex(p, u, 0.0);
    }
    const std::uint32_t rings = w.vertices();
    for (std::int32_t j = 1; j < nv; ++j) {
        const double v = static_cast<double>(j) / nv;
        const double lambda = kPi * (v - 0.5);
        for (std::int32_t i = 0; i <= nu; ++i) {
            w.vertex(sphere_point(r, ring_angle(i, nu), lambda), static_cast<double>(i) / nu, v);
        }
    }
    const std::uint32_t north = w.vertices();
    for (std::int32_t i = 0; i < nu; ++i) {
        const double u = (i + 0.5) / nu;
        SurfacePoint p = sphere_point(r, 2.0 * kPi * u, 0.5 * kPi);
        p.p = {0.0, r, 0.0};
        p.n = {0.0, 1.0, 0.0};
        w.vertex(p, u, 1.0);
    }
    const std::uint32_t row = unu + 1u;
    const std::uint32_t last = rings + static_cast<std::uint32_t>(nv - 2) * row;
    for (std::uint32_t i = 0; i < unu; ++i) {
        w.triangle(south + i, rings + i + 1u, rings + i);
    }
    for (std::int32_t j = 0; j + 2 < nv; ++j) {
        for (std::uint32_t i = 0; i < unu; ++i) {
            const std::uint32_t a = rings + static_cast<std::uint32_t>(j) * row + i;
            w.triangle(a, a + 1u, a + row + 1u);
            w.triangle(a, a + row + 1u, a + row);
        }
    }
    for (std::uint32_t i = 0; i < unu; ++i) {
        w.triangle(last + i, last + i + 1u, north + i);
    }
}

void gen_torus(Writer& w, const MeshSpec& s) noexcept {
    const double big = static_cast<double>(s.size), small = static_cast<double>(s.size2);
    grid(w, s.segments_u, s.segments_v, [&](std::int32_t i, std::int32_t j) {
        const double phi = ring_angle(i, s.segments_u), theta = ring_angle(j, s.segments_v);
        const double cp = std::cos(phi), sp = std::sin(phi);
        const double ct = std::cos(theta), st = std::sin(theta);
        const double ring = big + small * ct;
        return SurfacePoint{{ring * cp, small * st, -ring * sp}, {ct * cp, st, -ct * sp},
                            {-sp, 0.0, -cp}};
    });
}

void gen_plane(Writer& w, const MeshSpec& s) noexcept {
    const double width = static_cast<double>(s.size), height = static_cast<double>(s.size2);
    grid(w, s.segments_u, s.segments_v, [&](std::int32_t i, std::int32_t j) {
        const double u = static_cast<double>(i) / s.segments_u;
        const double v = static_cast<double>(j) / s.segments_v;
        return SurfacePoint{{(u - 0.5) * width, (v - 0.5) * height, 0.0}, {0.0, 0.0, 1.0},
                            {1.0, 0.0, 0.0}};
    });
}

void gen_cube(Writer& w, const MeshSpec& s) noexcept {
    // Per face: normal N and tangent T; B = cross(N, T), so each chart is right-handed.
    static const D3 kFaces[6][2] = {
        {{1, 0, 0}, {0, 0, -1}}, {{-1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {1, 0, 0}},
        {{0, -1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}},  {{0, 0, -1}, {-1, 0, 0}},
    };
    const double h = static_cast<double>(s.size);
    const std::int32_t n = s.segments_u;
    for (const auto& f : kFaces) {
        const D3 nn = f[0], t = f[1];
        const D3 b{nn.y * t.z - nn.z * t.y, nn.z * t.x - nn.x * t.z, nn.x * t.y - nn.y * t.x};
        grid(w, n, n, [&](std::int32_t i, std::int32_t j) {
            const double a = h * (2.0 * i / n - 1.0), c = h * (2.0 * j / n - 1.0);
            return SurfacePoint{{h * nn.x + a * t.x + c * b.x, h * nn.y + a * t.y + c * b.y,
                                 h * nn.z + a * t.z + c * b.z},
                                nn, t};
        });
    }
}

void gen_cylinder(Writer& w, const MeshSpec& s) noexcept {
    const double r = static_cast<double>(s.size), height = static_cast<double>(s.size2);
    const std::int32_t nu = s.segments_u;
    grid(w, nu, s.segments_v, [&](std::int32_t i, std::int32_t j) {
        const double phi = ring_angle(i, nu);
        const double cp = std::cos(phi), sp = std::sin(phi);
        const double y = height * (static_cast<double>(j) / s.segments_v - 0.5);
        return SurfacePoint{{r * cp, y, -r * sp}, {cp, 0.0, -sp}, {-sp, 0.0, -cp}};
    });
    if (!s.caps) return;
    const auto unu = static_cast<std::uint32_t>(nu);
    for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;  // top (+y), then bottom (-y)
        const D3 nn{0.0, sign, 0.0}, t{1.0, 0.0, 0.0};
        const std::uint32_t centre =
            w.vertex({{0.0, sign * 0.5 * height, 0.0}, nn, t}, 0.5, 0.5);
        for (std::int32_t i = 0; i < nu; ++i) {
            const double phi = ring_angle(i, nu);
            const double cp = std::cos(phi), sp = std::sin(phi);
            // Top: v grows along -z; bottom: along +z (B = cross(N, T) on each cap).
            w.vertex({{r * cp, sign * 0.5 * height, -r * sp}, nn, t}, 0.5 + 0.5 * cp,
                     0.5 + sign * 0.5 * sp);
        }
        for (std::uint32_t i = 0; i < unu; ++i) {
            const std::uint32_t a = centre + 1u + i, b = centre + 1u + (i + 1u) % unu;
            if (side == 0) {
                w.triangle(centre, a, b);
            } else {
                w.triangle(centre, b, a);
            }
        }
    }
}

std::uint64_t vertex_count64(const MeshSpec& s) noexcept {
    const auto nu = static_cast<std::uint64_t>(s.segments_u);
    const auto nv = static_cast<std::uint64_t>(s.segments_v);
    switch (s.shape) {
        case MeshShape::plane:
        case MeshShape::torus: return (nu + 1) * (nv + 1);
        case MeshShape::uv_sphere: return 2 * nu + (nv - 1) * (nu + 1);
        case MeshShape::cube: return 6 * (nu + 1) * (nu + 1);
        case MeshShape::cylinder: return (nu + 1) * (nv + 1) + (s.caps ? 2 * (nu + 1) : 0);
    }
    return 0;
}

std::uint64_t index_count64(const MeshSpec& s) noexcept {
    const auto nu = static_cast<std::uint64_t>(s.segments_u);
    const auto nv = static_cast<std::uint64_t>(s.segments_v);
    switch (s.shape) {
        case MeshShape::plane:
        case MeshShape::torus: return 6 * nu * nv;
        case MeshShape::uv_sphere: return 6 * nu * (nv - 1);
        case MeshShape::cube: return 36 * nu * nu;
        case MeshShape::cylinder: return 6 * nu * nv + (s.caps ? 6 * nu : 0);
    }
    return 0;
}

}  // namespace

Status validate(const MeshSpec& s) noexcept {
    if (!std::isfinite(s.size) || !std::isfinite(s.size2)) return Status::non_finite;
    std::int32_t min_u = 1, min_v = 1;
    bool uses_v = true, uses_size2 = false;
    switch (s.shape) {
        case MeshShape::plane: uses_size2 = true; break;
        case MeshShape::uv_sphere: min_u = 3; min_v = 2; break;
        case MeshShape::torus: min_u = 3; min_v = 3; uses_size2 = true; break;
        case MeshShape::cube: uses_v = false; break;
        case MeshShape::cylinder: min_u = 3; uses_size2 = true; break;
        default: return Status::invalid_value;
    }
    if (s.segments_u < min_u || s.segments_u > kMaxMeshSegments) return Status::invalid_size;
    if (uses_v && (s.segments_v < min_v || s.segments_v > kMaxMeshSegments)) {
        return Status::invalid_size;
    }
    if (!(s.size > 0.0f)) return Status::invalid_value;
    if (uses_size2 && !(s.size2 > 0.0f)) return Status::invalid_value;
    if (s.shape == MeshShape::torus && !(s.size2 < s.size)) return Status::invalid_value;
    return Status::ok;
}

std::uint32_t required_vertices(const MeshSpec& spec) noexcept {
    if (validate(spec) != Status::ok) return 0;
    return static_cast<std::uint32_t>(vertex_count64(spec));
}

std::uint32_t required_indices(const MeshSpec& spec) noexcept {
    if (validate(spec) != Status::ok) return 0;
    return static_cast<std::uint32_t>(index_count64(spec));
}

Status generate_mesh(const MeshSpec& spec, const MeshBuffers& buffers, Mesh* out) noexcept {
    const Status st = validate(spec);
    if (st != Status::ok) return st;
    if (buffers.positions == nullptr || buffers.indices == nullptr || out == nullptr) {
        return Status::null_pointer;
    }
    if (buffers.index_type != IndexType::u16 && buffers.index_type != IndexType::u32) {
        return Status::unsupported_format;
    }
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    if (buffers.vertex_capacity < nv || buffers.index_capacity < ni) {
        return Status::buffer_too_small;
    }
    if (buffers.index_type == IndexType::u16 && nv > 65536u) return Status::invalid_size;
    Writer w(buffers);
    switch (spec.shape) {
        case MeshShape::plane: gen_plane(w, spec); break;
        case MeshShape::uv_sphere: gen_sphere(w, spec); break;
        case MeshShape::torus: gen_torus(w, spec); break;
        case MeshShape::cube: gen_cube(w, spec); break;
        case MeshShape::cylinder: gen_cylinder(w, spec); break;
    }
    Mesh m;
    m.positions = buffers.positions;
    m.normals = buffers.normals;
    m.uvs = buffers.uvs;
    m.tangents = buffers.tangents;
    m.indices = buffers.indices;
    m.index_type = buffers.index_type;
    m.vertex_count = w.vertices();
    m.index_count = w.indices();
    *out = m;
    return Status::ok;
}

const char* shape_name(MeshShape shape) noexcept {
    switch (shape) {
        case MeshShape::plane: return "plane";
        case MeshShape::uv_sphere: return "uv_sphere";
        case MeshShape::torus: return "torus";
        case MeshShape::cube: return "cube";
        case MeshShape::cylinder: return "cylinder";
    }
    return "unknown";
}

}  // namespace pixlit
