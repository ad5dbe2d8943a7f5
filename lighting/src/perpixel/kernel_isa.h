// Private: the per-ISA tables of compiled per-pixel variants.
#ifndef PIXLIT_LIGHTING_SRC_PERPIXEL_KERNEL_ISA_H
#define PIXLIT_LIGHTING_SRC_PERPIXEL_KERNEL_ISA_H

#include <cstddef>

#include "pixlit/core/status.h"
#include "pixlit/lighting/perpixel.h"
#include "pixlit/raster/raster.h"

namespace pixlit {
namespace lighting {
namespace detail {

using DrawFn = Status (*)(raster::Rasterizer& r, const raster::DrawCall& call, const KernelUniforms& u);

struct VariantEntry {
    VariantCode code;
    DrawFn draw;
};

struct VariantTable {
    const VariantEntry* entries;
    std::size_t count;
};

VariantTable variants_scalar() noexcept;
#if PIXLIT_ENABLE_SSE2
VariantTable variants_sse2() noexcept;
#endif
#if PIXLIT_ENABLE_AVX2
VariantTable variants_avx2() noexcept;
#endif
#if PIXLIT_ENABLE_NEON
VariantTable variants_neon() noexcept;
#endif

// Test hook: the lane pow of the kernel (scalar build), for its error bound.
void kernel_pow_scalar(const float* x, float e, float* out, int n) noexcept;
// Test hook: the integer-exponent lane pow (repeated squaring), n in 1..128.
void kernel_pow_int_scalar(const float* x, std::int32_t n, float* out, int count) noexcept;

}  // namespace detail
}  // namespace lighting
}  // namespace pixlit

#endif
