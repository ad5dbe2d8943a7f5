// The per-pixel kernel compiled for sse2 (one instantiation per compiled variant).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "pixlit/platform/simd_sse2.h"
#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace k_sse2 {
namespace simd = ::pixlit::simd::sse2;
#include "kernel_tu.inl"
}  // namespace k_sse2

namespace detail {
VariantTable variants_sse2() noexcept {
    return {k_sse2::pp_tables::kTable.e, k_sse2::pp_tables::kCount};
}
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit
