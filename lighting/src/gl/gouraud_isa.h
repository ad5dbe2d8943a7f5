// Per-ISA entry points of the Gouraud shader (gouraud_<isa>.cpp, only for enabled ISAs).
#ifndef PIXLIT_LIGHTING_SRC_GL_GOURAUD_ISA_H
#define PIXLIT_LIGHTING_SRC_GL_GOURAUD_ISA_H

#include "pixlit/config.h"
#include "pixlit/lighting/gouraud.h"

#define PIXLIT_GL_DECLARE_ISA(ns)                                                              \
    namespace pixlit::gl::ns {                                                                 \
    Status draw_gouraud(raster::Rasterizer& r, const raster::DrawCall& c,                      \
                        const GouraudUniforms& u) noexcept;                                    \
    }

PIXLIT_GL_DECLARE_ISA(isa_scalar)
#if PIXLIT_ENABLE_SSE2
PIXLIT_GL_DECLARE_ISA(isa_sse2)
#endif
#if PIXLIT_ENABLE_AVX2
PIXLIT_GL_DECLARE_ISA(isa_avx2)
#endif
#if PIXLIT_ENABLE_NEON
PIXLIT_GL_DECLARE_ISA(isa_neon)
#endif

#endif
