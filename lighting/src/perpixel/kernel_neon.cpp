// The per-pixel kernel compiled for neon (one instantiation per compiled variant).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "pixlit/platform/simd_neon.h"
#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace k_neon {
namespace simd = ::pixlit::simd::neon;
#include "kernel_tu.inl"
}  // namespace k_neon

namespace detail {
VariantTable variants_neon() noexcept {
    return {k_neon::pp_tables::kTable.e, k_neon::pp_tables::kCount};
}
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit
