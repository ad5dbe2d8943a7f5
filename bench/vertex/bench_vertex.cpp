// pixlit-bench-vertex: lit vertices per second of run_vertex_stage (clip transform + the GL
// lighting equation per vertex, colours out) for 1 and 8 lights, eye / object /
// surface-local space, float and integer fixed point. --json prints one JSON object,
// --quick runs in well under a second.
#include <cstdio>
#include <cstring>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/gl_lighting.h"
#include "pixlit/lighting/vertex_stage.h"
#include "pixlit/platform/clock.h"
#include "../support/bench_args.h"

using namespace pixlit;
using namespace pixlit::gl;

namespace {

LightingState make_lights(int count) {
    LightingState s = default_state();
    s.front.specular = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    s.front.shininess = 24.0f;
    for (int i = 0; i < count; ++i) {
        Light& l = s.light[i];
        l.enabled = true;
        l.diffuse = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
        l.specular = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
        const float a = static_cast<float>(i);
        if (i % 3 == 0) {
            l.position_eye = glm::vec4(0.3f * a - 1.0f, 0.5f, 1.0f, 0.0f);
        } else {
            l.position_eye = glm::vec4(2.0f - a * 0.5f, 1.5f, -1.0f, 1.0f);
            l.linear_attenuation = 0.1f;
            if (i % 3 == 2) {
                l.spot_cutoff = 45.0f;
                l.spot_exponent = 4.0f;
                l.spot_direction_eye = glm::normalize(glm::vec3(0.0f, 0.0f, -4.0f) - glm::vec3(l.position_eye));
            }
        }
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    pixlit::bench::BenchArgs args;
    if (!pixlit::bench::parse_bench_args(argc, argv, &args)) return 2;
    const bool json = args.json, quick = args.quick;
    const MeshSpec spec = sphere_spec(1.0f, 64, 48);
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    std::vector<float> pos(3u * nv), nrm(3u * nv), tan(4u * nv), clip(4u * nv), var(14u * nv);
    std::vector<std::uint16_t> idx(ni);
    MeshBuffers b;
    b.positions = pos.data();
    b.normals = nrm.data();
    b.tangents = tan.data();
    b.indices = idx.data();
    b.vertex_capacity = nv;
    b.index_capacity = ni;
    Mesh mesh;
    if (generate_mesh(spec, b, &mesh) != Status::ok) return 1;
    Transforms t;
    t.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -4.0f)), 0.5f, glm::vec3(0, 1, 0));
    t.projection = glm::perspective(0.9f, 1.0f, 1.0f, 10.0f);
    t.viewport = {0, 0, 256, 256, 0.0f, 1.0f};
    t.normals.normalize = true;
    VertexStageOutput out;
    out.clip = clip.data();
    out.varyings = var.data();
    out.capacity = nv;
    const double min_time = quick ? 0.01 : 0.25;
    const LightingSpace spaces[3] = {LightingSpace::eye, LightingSpace::object, LightingSpace::surface_local};
    const char* space_names[3] = {"eye", "object", "surface_local"};
    const char* prec_names[2] = {"float", "fixed"};
    struct Row {
        int lights;
        int space;
        int prec;
        double mvps;  // million lit vertices per second; < 0: not available
    };
    std::vector<Row> rows;
    for (int lights : {1, 8}) {
        const LightingState s = make_lights(lights);
        for (int sp = 0; sp < 3; ++sp)
            for (int pr = 0; pr < 2; ++pr) {
                VertexStageOptions o;
                o.space = spaces[sp];
                o.precision = pr ? Precision::fixed : Precision::float32;
                if (run_vertex_stage(mesh, t, s, o, &out) != Status::ok) {
                    rows.push_back({lights, sp, pr, -1.0});
                    continue;
                }
                long long vertices = 0;
                const double t0 = now_seconds();
                double el = 0.0;
                do {
                    run_vertex_stage(mesh, t, s, o, &out);
                    vertices += nv;
                    el = now_seconds() - t0;
                } while (el < min_time);
                rows.push_back({lights, sp, pr, static_cast<double>(vertices) / el * 1e-6});
            }
    }
    if (json) {
        std::printf("{\"bench\":\"vertex\",\"vertices_per_call\":%u,\"unit\":\"Mvertices/s\",\"results\":[", nv);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Row& r = rows[i];
            std::printf("%s{\"lights\":%d,\"space\":\"%s\",\"precision\":\"%s\",\"mvertices_per_s\":", i ? "," : "",
                        r.lights, space_names[r.space], prec_names[r.prec]);
            if (r.mvps < 0) std::printf("null}");
            else std::printf("%.3f}", r.mvps);
        }
        std::printf("]}\n");
        return 0;
    }
    std::printf("pixlit-bench-vertex: %u-vertex sphere, run_vertex_stage (clip + GL lighting), Mvertices/s\n", nv);
    std::printf("%-7s %-14s %10s %10s\n", "lights", "space", "float", "fixed");
    for (std::size_t i = 0; i < rows.size(); i += 2) {
        const Row& f = rows[i];
        const Row& x = rows[i + 1];
        char fx[32];
        if (x.mvps < 0) std::snprintf(fx, sizeof fx, "n/a");
        else std::snprintf(fx, sizeof fx, "%.2f", x.mvps);
        std::printf("%-7d %-14s %10.2f %10s\n", f.lights, space_names[f.space], f.mvps, fx);
    }
    return 0;
}
