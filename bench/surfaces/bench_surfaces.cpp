// pixlit-bench-surfaces: tangent-frame generation (vertices/s) and texture sampling
// (samples/s) per precision: float UVs with exact weights, Q16_16 UVs with 8-bit weights.
//   pixlit-bench-surfaces [--json] [--quick]
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "pixlit/core/mesh_gen.h"
#include "pixlit/core/procedural.h"
#include "pixlit/lighting/animation.h"
#include "pixlit/lighting/sampling.h"
#include "pixlit/lighting/tangent_frame.h"
#include "pixlit/platform/clock.h"

using namespace pixlit;

namespace {

struct Row {
    std::string name;
    std::string unit;
    double rate;   // per second
    double checksum;
};

template <class F>
double rate_of(double min_seconds, double items_per_call, F&& f) {
    // Repeat until min_seconds pass; report the best of three such runs.
    double best = 0.0;
    for (int run = 0; run < 3; ++run) {
        std::int64_t calls = 0;
        const double t0 = now_seconds();
        double t1 = t0;
        do {
            f();
            ++calls;
            t1 = now_seconds();
        } while (t1 - t0 < min_seconds);
        const double r = static_cast<double>(calls) * items_per_call / (t1 - t0);
        if (r > best) best = r;
    }
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    bool json = false, quick = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0) {
            json = true;
        } else if (std::strcmp(argv[i], "--quick") == 0) {
            quick = true;
        } else {
            std::fprintf(stderr, "usage: %s [--json] [--quick]\n", argv[0]);
            return 2;
        }
    }
    const double min_seconds = quick ? 0.02 : 0.3;
    std::vector<Row> rows;

    // Meshes.
    const MeshSpec spec = sphere_spec(1.0f, 128, 64);
    const std::uint32_t nv = required_vertices(spec), ni = required_indices(spec);
    std::vector<float> pos(3 * nv), nrm(3 * nv), uv(2 * nv), tan(4 * nv), scratch(4 * nv);
    std::vector<std::uint32_t> idx(ni);
    Mesh mesh;
    if (generate_mesh(spec, MeshBuffers{pos.data(), nrm.data(), uv.data(), tan.data(), idx.data(),
                                        IndexType::u32, nv, ni},
                      &mesh) != Status::ok) {
        return 1;
    }
    for (TangentWeighting w : {TangentWeighting::angle, TangentWeighting::area}) {
        double sum = 0.0;
        const double r = rate_of(min_seconds, nv, [&] {
            compute_tangents(mesh, scratch.data(), nv, w);
            sum += static_cast<double>(scratch[0]);
        });
        rows.push_back({std::string("compute_tangents float ") +
                            (w == TangentWeighting::angle ? "angle" : "area") + " (sphere 128x64)",
                        "vertices/s", r, sum});
    }
    {
        double sum = 0.0;
        const double r = rate_of(min_seconds, nv, [&] {
            compute_normals(mesh, scratch.data(), nv);
            sum += static_cast<double>(scratch[1]);
        });
        rows.push_back({"compute_normals float angle (sphere 128x64)", "vertices/s", r, sum});
    }
    {
        const MeshSpec flag = plane_spec(2.0f, 1.0f, 64, 32);
        const std::uint32_t fv = required_vertices(flag), fi = required_indices(flag);
        std::vector<float> fp(3 * fv), fn(3 * fv), fu(2 * fv), ft(4 * fv), op(3 * fv), on(3 * fv),
            ot(4 * fv);
        std::vector<std::uint32_t> fidx(fi);
        Mesh fm;
        generate_mesh(flag, MeshBuffers{fp.data(), fn.data(), fu.data(), ft.data(), fidx.data(),
                                        IndexType::u32, fv, fi},
                      &fm);
        const MeshBuffers out{op.data(), on.data(), nullptr, ot.data(), nullptr, IndexType::u32, fv, 0};
        float time = 0.0f;
        double sum = 0.0;
        const double r = rate_of(min_seconds, fv, [&] {
            animate_flag(fm, FlagWave{}, time, out);
            time += 0.01f;
            sum += static_cast<double>(op[2 * 3 + 2]);
        });
        rows.push_back({"animate_flag Jacobian float (plane 64x32)", "vertices/s", r, sum});
    }

    // Textures: a 256x256 normal map in rgba8 and rg8, a height map in l8.
    const std::int32_t ts = 256;
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(ts * ts * 4)),
        rg(static_cast<std::size_t>(ts * ts * 2));
    ProceduralSpec bumps{ProceduralPattern::bumps, 8, 8, 0.4f, 1, 1};
    generate_normal_map(bumps, 4.0f, make_texture_view(static_cast<void*>(rgba.data()), ts, ts, 0,
                                                      TextureFormat::rgba8));
    generate_normal_map(bumps, 4.0f, make_texture_view(static_cast<void*>(rg.data()), ts, ts, 0,
                                                      TextureFormat::rg8));
    const TextureView t_rgba = make_texture_view(static_cast<const void*>(rgba.data()), ts, ts, 0,
                                                 TextureFormat::rgba8);
    const TextureView t_rg = make_texture_view(static_cast<const void*>(rg.data()), ts, ts, 0,
                                               TextureFormat::rg8);
    const int batch = 4096;
    std::vector<float> us(batch), vs(batch);
    std::vector<TexCoordFx> ufx(batch), vfx(batch);
    std::uint32_t lcg = 12345u;
    for (int i = 0; i < batch; ++i) {
        lcg = lcg * 1664525u + 1013904223u;
        us[static_cast<std::size_t>(i)] = static_cast<float>(lcg >> 8) * (4.0f / 16777216.0f) - 2.0f;
        lcg = lcg * 1664525u + 1013904223u;
        vs[static_cast<std::size_t>(i)] = static_cast<float>(lcg >> 8) * (4.0f / 16777216.0f) - 2.0f;
        ufx[static_cast<std::size_t>(i)] = TexCoordFx::from_float(us[static_cast<std::size_t>(i)]);
        vfx[static_cast<std::size_t>(i)] = TexCoordFx::from_float(vs[static_cast<std::size_t>(i)]);
    }
    for (const TextureView* t : {&t_rgba, &t_rg}) {
        for (TextureFilter f : {TextureFilter::bilinear, TextureFilter::nearest}) {
            const Sampler s{f, TextureWrap::repeat, TextureWrap::repeat, MipFilter::none};
            const std::string what = std::string(f == TextureFilter::bilinear ? "bilinear" : "nearest") +
                                     " " + format_name(t->format) + " 256x256 repeat";
            double sum = 0.0;
            const double rf = rate_of(min_seconds, batch, [&] {
                float acc = 0.0f;
                for (std::size_t i = 0; i < static_cast<std::size_t>(batch); ++i) {
                    acc += sample(*t, s, us[i], vs[i]).z;
                }
                sum += static_cast<double>(acc);
            });
            rows.push_back({"sample float UV  " + what, "samples/s", rf, sum});
            double sumx = 0.0;
            const double rx = rate_of(min_seconds, batch, [&] {
                std::uint32_t acc = 0;
                for (std::size_t i = 0; i < static_cast<std::size_t>(batch); ++i) {
                    acc += sample_fx(*t, s, ufx[i], vfx[i]).b;
                }
                sumx += acc;
            });
            rows.push_back({"sample Q16_16 UV " + what, "samples/s", rx, sumx});
        }
    }

    if (json) {
        std::printf("{\"benchmark\": \"surfaces\", \"quick\": %s, \"results\": [", quick ? "true" : "false");
        for (std::size_t i = 0; i < rows.size(); ++i) {
            std::printf("%s{\"name\": \"%s\", \"unit\": \"%s\", \"rate\": %.6g}", i ? ", " : "",
                        rows[i].name.c_str(), rows[i].unit.c_str(), rows[i].rate);
        }
        std::printf("]}\n");
    } else {
        std::printf("%-58s %14s  %s\n", "case", "rate", "unit");
        for (const Row& r : rows) {
            std::printf("%-58s %14.4g  %s\n", r.name.c_str(), r.rate, r.unit.c_str());
        }
    }
    return 0;
}
