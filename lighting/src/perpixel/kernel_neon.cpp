// The per-pixel kernels compiled for neon: one instantiation per compiled variant of this part
// (kernel_part.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "pixlit/platform/simd_neonx2.h"
#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "kernel_part.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace PIXLIT_PP_PART_NAME(k_neon) {
// PIXLIT_PP_PAIRED_NEON (sources.cmake, PIXLIT_PP_PAIRED_LANES): blocks of 2 x neon's lanes
// as two independent halves (simd_pair.h), whose dependency chains overlap; simd1 is one
// block of the ISA, the lanes of the ISA-specific helpers (kernel_combiners.inl).
namespace simd1 = ::pixlit::simd::neon;
#if PIXLIT_PP_PAIRED_NEON
namespace simd = ::pixlit::simd::neonx2;
#else
namespace simd = ::pixlit::simd::neon;
#endif
#define PIXLIT_PP_SIMD_TU 1
#include "kernel_tu.inl"
#undef PIXLIT_PP_SIMD_TU
}  // namespace k_neon (k_neon_p<N> in part N)
namespace kpart = PIXLIT_PP_PART_NAME(k_neon);

namespace detail {
VariantTable PIXLIT_PP_PART_NAME(variants_neon)() noexcept {
    return {kpart::pp_tables::kTable.e, kpart::pp_tables::kCount};
}
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit
