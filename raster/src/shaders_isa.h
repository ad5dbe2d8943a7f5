// Declarations of the per-ISA entry points of the shipped shaders (defined by
// shaders_<isa>.cpp, which exist only for the ISAs the build enables).
#ifndef PIXLIT_RASTER_SRC_SHADERS_ISA_H
#define PIXLIT_RASTER_SRC_SHADERS_ISA_H

#include "pixlit/config.h"
#include "pixlit/raster/shaders.h"

#define PIXLIT_RASTER_DECLARE_ISA(ns)                                                          \
    namespace pixlit::raster::ns {                                                             \
    Status draw_flat(Rasterizer& r, const DrawCall& c, const FlatUniforms& u) noexcept;        \
    Status draw_varying_color(Rasterizer& r, const DrawCall& c,                                \
                              const VaryingColorUniforms& u) noexcept;                         \
    }

PIXLIT_RASTER_DECLARE_ISA(isa_scalar)
#if PIXLIT_ENABLE_SSE2
PIXLIT_RASTER_DECLARE_ISA(isa_sse2)
#endif
#if PIXLIT_ENABLE_AVX2
PIXLIT_RASTER_DECLARE_ISA(isa_avx2)
#endif
#if PIXLIT_ENABLE_NEON
PIXLIT_RASTER_DECLARE_ISA(isa_neon)
#endif

#endif
