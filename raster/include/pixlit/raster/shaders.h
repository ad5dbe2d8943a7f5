// The two shaders that ship with the raster (for tests, benchmarks and as examples), compiled
// for every ISA of the build inside pixlit_raster (src/shaders_<isa>.cpp include
// traverse.inl and shaders.inl). Their bodies are in shaders.inl.
#ifndef PIXLIT_RASTER_SHADERS_H
#define PIXLIT_RASTER_SHADERS_H

#include "pixlit/platform/cpu.h"
#include "pixlit/raster/raster.h"

namespace pixlit::raster {

// Every covered pixel gets one colour (linear, [0, 1] per channel after clamping). A NaN or
// infinite channel makes draw_flat return Status::non_finite without drawing.
struct FlatUniforms {
    float rgba[4] = {1.0f, 1.0f, 1.0f, 1.0f};
};

// Varyings first .. first+3 become R, G, B, A (a missing varying gives 0 for R, G, B and
// 1 for A). With show_depth, R = G = B = window z instead.
struct VaryingColorUniforms {
    std::int32_t first = 0;
    bool show_depth = false;
};

// Draw with the built-in shaders on the given ISA kernel (isa_supported(isa) must hold,
// else Status::not_available).
Status draw_flat(Rasterizer& r, const DrawCall& call, const FlatUniforms& u,
                 Isa isa = best_isa()) noexcept;
Status draw_varying_color(Rasterizer& r, const DrawCall& call, const VaryingColorUniforms& u,
                          Isa isa = best_isa()) noexcept;

}  // namespace pixlit::raster

#endif
