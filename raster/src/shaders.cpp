#include "pixlit/raster/shaders.h"

#include "shaders_isa.h"

namespace pixlit::raster {

Status draw_flat(Rasterizer& r, const DrawCall& call, const FlatUniforms& u, Isa isa) noexcept {
    if (!isa_supported(isa)) return Status::not_available;
    // The colour is packed to bytes once per draw; a NaN or Inf would reach a float -> int
    // conversion (undefined behaviour), so it is refused before anything is drawn.
    for (const float c : u.rgba) {
        if (!(c - c == 0.0f)) return Status::non_finite;
    }
    switch (isa) {
        case Isa::scalar: return isa_scalar::draw_flat(r, call, u);
#if PIXLIT_ENABLE_SSE2
        case Isa::sse2: return isa_sse2::draw_flat(r, call, u);
#endif
#if PIXLIT_ENABLE_AVX2
        case Isa::avx2:
        case Isa::avx512: return isa_avx2::draw_flat(r, call, u);  // no avx512 TU: avx2's code
#endif
#if PIXLIT_ENABLE_NEON
        case Isa::neon: return isa_neon::draw_flat(r, call, u);
#endif
        default: break;
    }
    return Status::not_available;
}

Status draw_varying_color(Rasterizer& r, const DrawCall& call, const VaryingColorUniforms& u,
                          Isa isa) noexcept {
    if (!isa_supported(isa)) return Status::not_available;
    switch (isa) {
        case Isa::scalar: return isa_scalar::draw_varying_color(r, call, u);
#if PIXLIT_ENABLE_SSE2
        case Isa::sse2: return isa_sse2::draw_varying_color(r, call, u);
#endif
#if PIXLIT_ENABLE_AVX2
        case Isa::avx2:
        case Isa::avx512: return isa_avx2::draw_varying_color(r, call, u);  // no avx512 TU: avx2's code
#endif
#if PIXLIT_ENABLE_NEON
        case Isa::neon: return isa_neon::draw_varying_color(r, call, u);
#endif
        default: break;
    }
    return Status::not_available;
}

}  // namespace pixlit::raster
