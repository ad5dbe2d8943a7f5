// The per-pixel kernels compiled for sse2: one instantiation per compiled variant of this part
// (kernel_part.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "pixlit/platform/simd_sse2x2.h"
#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "kernel_part.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace PIXLIT_PP_PART_NAME(k_sse2) {
// PIXLIT_PP_PAIRED_SSE2 (sources.cmake, PIXLIT_PP_PAIRED_LANES): blocks of 2 x sse2's lanes
// as two independent halves (simd_pair.h), whose dependency chains overlap; simd1 is one
// block of the ISA, the lanes of the ISA-specific helpers (kernel_combiners.inl).
namespace simd1 = ::pixlit::simd::sse2;
#if PIXLIT_PP_PAIRED_SSE2
namespace simd = ::pixlit::simd::sse2x2;
#else
namespace simd = ::pixlit::simd::sse2;
#endif
#define PIXLIT_PP_SIMD_TU 1
#include "kernel_tu.inl"
#undef PIXLIT_PP_SIMD_TU
}  // namespace k_sse2 (k_sse2_p<N> in part N)
namespace kpart = PIXLIT_PP_PART_NAME(k_sse2);

namespace detail {
VariantTable PIXLIT_PP_PART_NAME(variants_sse2)() noexcept {
    return {kpart::pp_tables::kTable.e, kpart::pp_tables::kCount};
}
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit
