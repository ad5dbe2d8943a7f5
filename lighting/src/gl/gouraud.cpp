#include "pixlit/lighting/gouraud.h"

#include "gouraud_isa.h"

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
        case Isa::avx2: return isa_avx2::draw_gouraud(r, call, u);
#endif
#if PIXLIT_ENABLE_NEON
        case Isa::neon: return isa_neon::draw_gouraud(r, call, u);
#endif
        default: break;
    }
    return Status::not_available;
}

Status render_gouraud(raster::Rasterizer& r, const Mesh& mesh, const Transforms& transforms,
                      const LightingState& lighting, const VertexStageOptions& options,
                      VertexStageOutput* scratch, const raster::RasterState& state,
                      const ColorView& color, const DepthView* depth, Isa isa) noexcept {
    if (scratch == nullptr) return Status::null_pointer;
    if (!isa_supported(isa)) return Status::not_available;
    const Status st = run_vertex_stage(mesh, transforms, lighting, options, scratch);
    if (st != Status::ok) return st;
    raster::DrawCall call;
    call.state = state;
    call.vertices.positions = scratch->clip;
    call.vertices.position_stride_bytes = 16;
    call.vertices.vertex_count = static_cast<std::int32_t>(mesh.vertex_count);
    call.vertices.varyings = scratch->varyings;
    call.vertices.varying_count = scratch->varying_count;
    call.vertices.varying_stride_bytes = 4 * scratch->varying_count;
    call.indices.indices = mesh.indices;
    call.indices.type = mesh.index_type == IndexType::u16 ? raster::IndexType::u16 : raster::IndexType::u32;
    call.indices.count = static_cast<std::int32_t>(mesh.index_count);
    call.color = color;
    call.depth = depth;
    GouraudUniforms u;
    u.two_side = lighting.model.two_side;
    u.separate_specular = lighting.model.color_control == ColorControl::separate_specular_color;
    return draw_gouraud(r, call, u, isa);
}

}  // namespace pixlit::gl
