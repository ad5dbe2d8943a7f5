// pixlit-bake-mesh: a generated mesh or a Wavefront OBJ file -> a C++ header of const arrays
// (flash-resident on MCUs) and an inline function returning a pixlit::Mesh over them, with
// normals (from the file or computed) and tangents from compute_tangents().
//   pixlit-bake-mesh --shape <plane|uv_sphere|torus|cube|cylinder> [--segments U V]
//                    [--size A B] --name NAME [-o out.h]
//   pixlit-bake-mesh --obj file.obj --name NAME [-o out.h]
// OBJ: v, vt, vn and f lines (polygons are fanned into triangles, negative indices allowed);
// other lines are ignored. Malformed lines and out-of-range indices are reported with their
// line number and the tool exits with status 1.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/tangent_frame.h"
#include "surface_meshes.h"

using namespace pixlit;

namespace {

struct Baked {
    std::vector<float> pos, nrm, uv, tan;
    std::vector<std::uint32_t> idx;
    bool has_uv = false;
};

bool parse_index(const std::string& s, long count, long* out) {
    if (s.empty()) {
        *out = -1;
        return true;
    }
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || v == 0) return false;
    const long i = v > 0 ? v - 1 : count + v;
    if (i < 0 || i >= count) return false;
    *out = i;
    return true;
}

bool load_obj(const char* path, Baked* b, std::string* err) {
    std::ifstream in(path);
    if (!in) {
        *err = std::string("cannot open ") + path;
        return false;
    }
    std::vector<float> v, vt, vn;
    std::map<std::tuple<long, long, long>, std::uint32_t> unique;
    bool any_normal = false;
    std::string line;
    for (int lineno = 1; std::getline(in, line); ++lineno) {
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        const auto fail = [&](const char* what) {
            *err = std::string(path) + ":" + std::to_string(lineno) + ": " + what;
            return false;
        };
        if (tag == "v" || tag == "vn" || tag == "vt") {
            const int n = tag == "vt" ? 2 : 3;
            std::vector<float>& dst = tag == "v" ? v : (tag == "vn" ? vn : vt);
            for (int k = 0; k < n; ++k) {
                float x;
                if (!(ls >> x)) return fail("expected a number");
                dst.push_back(x);
            }
        } else if (tag == "f") {
            std::vector<std::uint32_t> poly;
            std::string corner;
            while (ls >> corner) {
                std::string parts[3];
                int p = 0;
                for (char c : corner) {
                    if (c == '/') {
                        if (++p > 2) return fail("malformed face corner");
                    } else {
                        parts[p] += c;
                    }
                }
                long iv, it, in_;
                if (!parse_index(parts[0], static_cast<long>(v.size() / 3), &iv) || iv < 0 ||
                    !parse_index(parts[1], static_cast<long>(vt.size() / 2), &it) ||
                    !parse_index(parts[2], static_cast<long>(vn.size() / 3), &in_)) {
                    return fail("face index out of range or malformed");
                }
                const auto key = std::make_tuple(iv, it, in_);
                auto found = unique.find(key);
                if (found == unique.end()) {
                    const auto id = static_cast<std::uint32_t>(b->pos.size() / 3);
                    found = unique.emplace(key, id).first;
                    for (int k = 0; k < 3; ++k) b->pos.push_back(v[static_cast<std::size_t>(3 * iv + k)]);
                    for (int k = 0; k < 3; ++k) {
                        b->nrm.push_back(in_ >= 0 ? vn[static_cast<std::size_t>(3 * in_ + k)] : 0.0f);
                    }
                    for (int k = 0; k < 2; ++k) {
                        b->uv.push_back(it >= 0 ? vt[static_cast<std::size_t>(2 * it + k)] : 0.0f);
                    }
                    any_normal = any_normal || in_ >= 0;
                    b->has_uv = b->has_uv || it >= 0;
                }
                poly.push_back(found->second);
            }
            if (poly.size() < 3) return fail("a face needs at least 3 corners");
            for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
                b->idx.insert(b->idx.end(), {poly[0], poly[k], poly[k + 1]});
            }
        }
    }
    if (b->idx.empty()) {
        *err = std::string(path) + ": no faces";
        return false;
    }
    Mesh m;
    m.positions = b->pos.data();
    m.indices = b->idx.data();
    m.index_type = IndexType::u32;
    m.vertex_count = static_cast<std::uint32_t>(b->pos.size() / 3);
    m.index_count = static_cast<std::uint32_t>(b->idx.size());
    if (!any_normal) {
        const Status st = compute_normals(m, b->nrm.data(), m.vertex_count);
        if (st != Status::ok) {
            *err = std::string("compute_normals: ") + status_name(st);
            return false;
        }
    }
    return true;
}

void print_array(std::FILE* f, const char* type, const std::string& name, const std::vector<float>& a) {
    std::fprintf(f, "inline constexpr %s %s[] = {", type, name.c_str());
    for (std::size_t i = 0; i < a.size(); ++i) {
        std::fprintf(f, "%s%#.9gf", i % 8 == 0 ? "\n    " : " ", static_cast<double>(a[i]));
        if (i + 1 < a.size()) std::fputc(',', f);
    }
    std::fprintf(f, "\n};\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::string shape, obj, name, out_path;
    MeshSpec spec;
    int su = 16, sv = 8;
    float a = 1.0f, b2 = 0.5f;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--shape" && i + 1 < argc) {
            shape = argv[++i];
        } else if (arg == "--obj" && i + 1 < argc) {
            obj = argv[++i];
        } else if (arg == "--name" && i + 1 < argc) {
            name = argv[++i];
        } else if (arg == "-o" && i + 1 < argc) {
            out_path = argv[++i];
        } else if (arg == "--segments" && i + 2 < argc) {
            su = std::atoi(argv[++i]);
            sv = std::atoi(argv[++i]);
        } else if (arg == "--size" && i + 2 < argc) {
            a = static_cast<float>(std::atof(argv[++i]));
            b2 = static_cast<float>(std::atof(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: %s (--shape S [--segments U V] [--size A B] | --obj F) --name N [-o out.h]\n", argv[0]);
            return 2;
        }
    }
    if (name.empty() || (shape.empty() == obj.empty())) {
        std::fprintf(stderr, "%s: need --name and exactly one of --shape, --obj\n", argv[0]);
        return 2;
    }
    Baked bk;
    if (!obj.empty()) {
        std::string err;
        if (!load_obj(obj.c_str(), &bk, &err)) {
            std::fprintf(stderr, "pixlit-bake-mesh: %s\n", err.c_str());
            return 1;
        }
    } else {
        const MeshShape shapes[] = {MeshShape::plane, MeshShape::uv_sphere, MeshShape::torus,
                                    MeshShape::cube, MeshShape::cylinder};
        bool found = false;
        for (MeshShape s : shapes) {
            if (shape == shape_name(s)) {
                spec = MeshSpec{s, su, sv, a, b2, true};
                found = true;
            }
        }
        GeneratedMesh g;
        const Status st = found ? generate(spec, &g) : Status::invalid_value;
        if (st != Status::ok) {
            std::fprintf(stderr, "pixlit-bake-mesh: cannot generate '%s': %s\n", shape.c_str(), status_name(st));
            return 1;
        }
        bk.pos = g.positions;
        bk.nrm = g.normals;
        bk.uv = g.uvs;
        bk.idx = g.indices;
        bk.has_uv = true;
    }
    Mesh m;
    m.positions = bk.pos.data();
    m.normals = bk.nrm.data();
    m.uvs = bk.has_uv ? bk.uv.data() : nullptr;
    m.indices = bk.idx.data();
    m.index_type = IndexType::u32;
    m.vertex_count = static_cast<std::uint32_t>(bk.pos.size() / 3);
    m.index_count = static_cast<std::uint32_t>(bk.idx.size());
    const Status vs = validate(m, kMeshNormals);
    if (vs != Status::ok) {
        std::fprintf(stderr, "pixlit-bake-mesh: invalid mesh: %s\n", status_name(vs));
        return 1;
    }
    TangentStats ts{};
    if (bk.has_uv) {
        bk.tan.assign(4 * bk.pos.size() / 3, 0.0f);
        compute_tangents(m, bk.tan.data(), m.vertex_count, TangentWeighting::angle, &ts);
    }
    std::FILE* f = out_path.empty() ? stdout : std::fopen(out_path.c_str(), "w");
    if (f == nullptr) {
        std::fprintf(stderr, "pixlit-bake-mesh: cannot write %s\n", out_path.c_str());
        return 1;
    }
    const bool u16 = m.vertex_count <= 65536u;
    std::fprintf(f, "// Generated by pixlit-bake-mesh from %s: %u vertices, %u triangles.\n"
                    "// Tangents: compute_tangents (angle weights); %u fallback vertices, %u handedness conflicts.\n"
                    "#pragma once\n#include <cstdint>\n#include \"pixlit/core/mesh.h\"\n\nnamespace baked {\n\n",
                 obj.empty() ? shape.c_str() : obj.c_str(), m.vertex_count, m.triangle_count(),
                 ts.fallback_vertices, ts.handedness_conflicts);
    print_array(f, "float", name + "_positions", bk.pos);
    print_array(f, "float", name + "_normals", bk.nrm);
    if (bk.has_uv) {
        print_array(f, "float", name + "_uvs", bk.uv);
        print_array(f, "float", name + "_tangents", bk.tan);
    }
    std::fprintf(f, "inline constexpr std::uint%d_t %s_indices[] = {", u16 ? 16 : 32, name.c_str());
    for (std::size_t i = 0; i < bk.idx.size(); ++i) {
        std::fprintf(f, "%s%u%s", i % 16 == 0 ? "\n    " : " ", bk.idx[i], i + 1 < bk.idx.size() ? "," : "");
    }
    std::fprintf(f, "\n};\n\ninline pixlit::Mesh %s_mesh() {\n    pixlit::Mesh m;\n"
                    "    m.positions = %s_positions;\n    m.normals = %s_normals;\n",
                 name.c_str(), name.c_str(), name.c_str());
    if (bk.has_uv) {
        std::fprintf(f, "    m.uvs = %s_uvs;\n    m.tangents = %s_tangents;\n", name.c_str(), name.c_str());
    }
    std::fprintf(f, "    m.indices = %s_indices;\n    m.index_type = pixlit::IndexType::%s;\n"
                    "    m.vertex_count = %uu;\n    m.index_count = %uu;\n    return m;\n}\n\n}  // namespace baked\n",
                 name.c_str(), u16 ? "u16" : "u32", m.vertex_count, m.index_count);
    if (f != stdout) std::fclose(f);
    return 0;
}
