#include "pixlit/lighting/gouraud.h"

#include "../common/triangle_chunks.h"
#include "gouraud_isa.h"
#include "vertex_stage_plan.h"

namespace pixlit::gl {

Status draw_gouraud(raster::Rasterizer& r, const raster::DrawCall& call, const GouraudUniforms& u,
                    Isa isa) noexcept {
    if (!isa_supported(isa)) return Status::not_available;
    const std::int32_t need = u.two_side ? kGouraudTwoSidedVaryings : kGouraudVaryings;
    if (call.vertices.varying_count < need) return Status::invalid_size;
    switch (isa) {
        case Isa::scalar: return isa_scalar::draw_gouraud(r, call, u);
#if PIXLIT_ENABLE_SSE2
        case Isa::sse2: return isa_sse2::draw_gouraud(r, call, u);
#endif
#if PIXLIT_ENABLE_AVX2
        case Isa::avx2:
        case Isa::avx512: return isa_avx2::draw_gouraud(r, call, u);  // no avx512 TU: avx2's code
#endif
#if PIXLIT_ENABLE_NEON
        case Isa::neon: return isa_neon::draw_gouraud(r, call, u);
#endif
        default: break;
    }
    return Status::not_available;
}

namespace {

// Chunked drawing (scratch smaller than the mesh): ../common/triangle_chunks.h.
// Its own frame (the plan stays alive across the chunk draws); the whole-mesh path keeps the
// vertex stage's frame apart from the draw's, so its stack high-water mark is the larger of
// the two, not their sum.
__attribute__((noinline)) Status render_chunked(raster::Rasterizer& r, const Mesh& mesh,
                                                const Transforms& transforms, const LightingState& lighting,
                                                const VertexStageOptions& options, VertexStageOutput* scratch,
                                                raster::DrawCall call, const GouraudUniforms& u,
                                                Isa isa) noexcept {
    detail::VertexStagePlan plan;
    const Status st = detail::plan_vertex_stage(mesh, transforms, lighting, options, scratch->capacity, 3u, &plan);
    if (st != Status::ok) return st;
    scratch->varying_count = plan.nv;
    scratch->space_used = plan.used;
    call.vertices.varying_count = plan.nv;
    call.vertices.varying_stride_bytes = 4 * plan.nv;
    // >= 3 slots (render_gouraud's test): every triangle fits a chunk.
    return lighting_detail::draw_in_chunks(
        mesh, scratch->capacity, call,
        [&](std::uint32_t v, std::uint32_t s) {
            detail::light_vertex_at(plan, mesh, v, scratch->clip + 4u * s,
                                    scratch->varyings + static_cast<std::size_t>(plan.nv) * s);
        },
        [&](const raster::DrawCall& c) { return draw_gouraud(r, c, u, isa); });
}

}  // namespace

Status render_gouraud(raster::Rasterizer& r, const Mesh& mesh, const Transforms& transforms,
                      const LightingState& lighting, const VertexStageOptions& options,
                      VertexStageOutput* scratch, const raster::RasterState& state,
                      const ColorView& color, const DepthView* depth, Isa isa) noexcept {
    if (scratch == nullptr || scratch->clip == nullptr || scratch->varyings == nullptr) return Status::null_pointer;
    if (!isa_supported(isa)) return Status::not_available;
    raster::DrawCall call;
    call.state = state;
    call.vertices.positions = scratch->clip;
    call.vertices.position_stride_bytes = 16;
    call.vertices.varyings = scratch->varyings;
    call.color = color;
    call.depth = depth;
    GouraudUniforms u;
    u.two_side = lighting.model.two_side;
    u.separate_specular = lighting.model.color_control == ColorControl::separate_specular_color;
    // A mesh of fewer than 3 vertices fits any scratch that passes this test.
    if (scratch->capacity < mesh.vertex_count && scratch->capacity >= 3u)
        return render_chunked(r, mesh, transforms, lighting, options, scratch, call, u, isa);
    const Status st = run_vertex_stage(mesh, transforms, lighting, options, scratch);
    if (st != Status::ok) return st;
    call.vertices.vertex_count = static_cast<std::int32_t>(mesh.vertex_count);
    call.vertices.varying_count = scratch->varying_count;
    call.vertices.varying_stride_bytes = 4 * scratch->varying_count;
    call.indices.indices = mesh.indices;
    call.indices.type = mesh.index_type == IndexType::u16 ? raster::IndexType::u16 : raster::IndexType::u32;
    call.indices.count = static_cast<std::int32_t>(mesh.index_count);
    return draw_gouraud(r, call, u, isa);
}

}  // namespace pixlit::gl
