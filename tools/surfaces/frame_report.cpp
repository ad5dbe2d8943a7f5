// pixlit-frame-report: the frame diagnostics of every generated mesh, with tangents from
// compute_tangents() (default) or the generators' analytic tangents (--analytic).
//   pixlit-frame-report [--analytic] [--markdown]
#include <cstdio>
#include <cstring>
#include <vector>

#include "pixlit/core/mesh_gen.h"
#include "pixlit/lighting/frame_diagnostics.h"
#include "pixlit/lighting/tangent_frame.h"
#include "surface_meshes.h"

using namespace pixlit;

int main(int argc, char** argv) {
    bool analytic = false, markdown = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--analytic") == 0) {
            analytic = true;
        } else if (std::strcmp(argv[i], "--markdown") == 0) {
            markdown = true;
        } else {
            std::fprintf(stderr, "usage: %s [--analytic] [--markdown]\n", argv[0]);
            return 2;
        }
    }
    const char* head[] = {"mesh", "verts", "tris", "min len T", "min len B", "min len N", "orth.err",
                          "twist deg", "frame deg", "flips", "degen pos/uv", "fallback",
                          "seam pairs", "seam disc.", "seam deg"};
    const int n_head = static_cast<int>(sizeof head / sizeof head[0]);
    if (markdown) {
        for (int i = 0; i < n_head; ++i) std::printf("| %s ", head[i]);
        std::printf("|\n");
        for (int i = 0; i < n_head; ++i) std::printf("| --- ");
        std::printf("|\n");
    } else {
        std::printf("%-26s %6s %6s %9s %9s %9s %8s %9s %9s %5s %12s %8s %10s %10s %8s\n", head[0],
                    head[1], head[2], head[3], head[4], head[5], head[6], head[7], head[8],
                    head[9], head[10], head[11], head[12], head[13], head[14]);
    }
    for (const NamedSpec& ns : surface_tool_meshes()) {
        GeneratedMesh g;
        if (generate(ns.spec, &g) != Status::ok) {
            std::fprintf(stderr, "%s: generation failed\n", ns.name);
            return 1;
        }
        TangentStats ts{};
        if (!analytic) {
            const Status st = compute_tangents(g.mesh, g.tangents.data(), g.mesh.vertex_count,
                                               TangentWeighting::angle, &ts);
            if (st != Status::ok) {
                std::fprintf(stderr, "%s: compute_tangents: %s\n", ns.name, status_name(st));
                return 1;
            }
        }
        std::vector<std::uint32_t> scratch(g.mesh.vertex_count);
        FrameReport r;
        const Status st = frame_report(g.mesh, &r, scratch.data(), g.mesh.vertex_count);
        if (st != Status::ok) {
            std::fprintf(stderr, "%s: frame_report: %s\n", ns.name, status_name(st));
            return 1;
        }
        if (markdown) {
            std::printf("| %s | %u | %u | %.4f | %.4f | %.4f | %.4f | %.2f | %.2f | %u | %u/%u | %u "
                        "| %u | %u | %.1f |\n",
                        ns.name, r.vertex_count, r.triangle_count,
                        static_cast<double>(r.min_lerp_tangent),
                        static_cast<double>(r.min_lerp_binormal),
                        static_cast<double>(r.min_lerp_normal),
                        static_cast<double>(r.max_orthonormality_error),
                        static_cast<double>(r.max_twist_degrees),
                        static_cast<double>(r.max_frame_angle_degrees), r.handedness_flip_edges,
                        r.degenerate_position_triangles, r.degenerate_uv_triangles,
                        ts.fallback_vertices, r.seam_pairs, r.seam_discontinuities,
                        static_cast<double>(r.max_seam_angle_degrees));
        } else {
            char degen[32];
            std::snprintf(degen, sizeof degen, "%u/%u", r.degenerate_position_triangles,
                          r.degenerate_uv_triangles);
            std::printf("%-26s %6u %6u %9.4f %9.4f %9.4f %8.4f %9.2f %9.2f %5u %12s %8u %10u %10u "
                        "%8.1f\n",
                        ns.name, r.vertex_count, r.triangle_count,
                        static_cast<double>(r.min_lerp_tangent),
                        static_cast<double>(r.min_lerp_binormal),
                        static_cast<double>(r.min_lerp_normal),
                        static_cast<double>(r.max_orthonormality_error),
                        static_cast<double>(r.max_twist_degrees),
                        static_cast<double>(r.max_frame_angle_degrees), r.handedness_flip_edges,
                        degen, ts.fallback_vertices, r.seam_pairs, r.seam_discontinuities,
                        static_cast<double>(r.max_seam_angle_degrees));
        }
    }
    return 0;
}
