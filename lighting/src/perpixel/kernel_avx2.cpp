// The per-pixel kernel compiled for avx2 (one instantiation per compiled variant).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "pixlit/platform/simd_avx2.h"
#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace k_avx2 {
namespace simd = ::pixlit::simd::avx2;
#include "kernel_tu.inl"
}  // namespace k_avx2

namespace detail {
VariantTable variants_avx2() noexcept {
    return {k_avx2::pp_tables::kTable.e, k_avx2::pp_tables::kCount};
}
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit
