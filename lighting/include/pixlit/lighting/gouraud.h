// Gouraud drawing: the colour varyings of the vertex stage (vertex_stage.h) interpolated by the
// raster (perspective-correct) and summed per pixel as GL's colour sum does: C = clamp(C_pri +
// C_sec) (without texturing the secondary colour is added right away; with texturing it would
// be added after the texture environment). Two-sided lighting picks the back colours on
// back-facing triangles. The shader is compiled once per ISA of the build (gouraud_body.inl).
#ifndef PIXLIT_LIGHTING_GOURAUD_H
#define PIXLIT_LIGHTING_GOURAUD_H

#include <cstdint>

#include "pixlit/core/mesh.h"
#include "pixlit/core/status.h"
#include "pixlit/platform/cpu.h"
#include "pixlit/raster/raster.h"
#include "pixlit/lighting/vertex_stage.h"

namespace pixlit::gl {

struct GouraudUniforms {
    bool two_side = false;           // varyings 7..13 hold the back colours
    bool separate_specular = false;  // add varyings 4..6 (or 11..13)
};

// Draws call (its vertices must carry kGouraudVaryings or kGouraudTwoSidedVaryings varyings)
// with the Gouraud shader on the given ISA (isa_supported(isa) must hold, else not_available).
Status draw_gouraud(raster::Rasterizer& r, const raster::DrawCall& call, const GouraudUniforms& u,
                    Isa isa = best_isa()) noexcept;

// The whole per-vertex path in one call: run_vertex_stage into `scratch`, then draw the mesh's
// triangles into color/depth with `state`. transforms.viewport is ignored here: the raster
// state's viewport places the draw (frame pixels, y down).
Status render_gouraud(raster::Rasterizer& r, const Mesh& mesh, const Transforms& transforms,
                      const LightingState& lighting, const VertexStageOptions& options,
                      VertexStageOutput* scratch, const raster::RasterState& state,
                      const ColorView& color, const DepthView* depth, Isa isa = best_isa()) noexcept;

}  // namespace pixlit::gl

#endif
