// The per-pixel kernels compiled for scalar: one instantiation per compiled variant of this part
// (kernel_part.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "pixlit/platform/simd_scalar.h"
#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "kernel_part.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace PIXLIT_PP_PART_NAME(k_scalar) {
namespace simd = ::pixlit::simd::scalar;
namespace simd1 = ::pixlit::simd::scalar;   // single lanes: the footprint builds' kernel
#include "kernel_tu.inl"
}  // namespace k_scalar (k_scalar_p<N> in part N)
namespace kpart = PIXLIT_PP_PART_NAME(k_scalar);

namespace detail {
VariantTable PIXLIT_PP_PART_NAME(variants_scalar)() noexcept {
    return {kpart::pp_tables::kTable.e, kpart::pp_tables::kCount};
}

#if PIXLIT_KERNEL_PART == 0
void kernel_pow_scalar(const float* x, float e, float* out, int n) noexcept {
    namespace simd = ::pixlit::simd::scalar;
    for (int i = 0; i < n; i += simd::kLanes) {
        const int m = n - i < simd::kLanes ? n - i : simd::kLanes;
        const simd::F32 v = simd::load_partial_f32(x + i, m);
        simd::store_partial(out + i, k_scalar::pp_kernel::pow_lanes(v, e), m);
    }
}
void kernel_pow_int_scalar(const float* x, std::int32_t n, float* out, int count) noexcept {
    namespace simd = ::pixlit::simd::scalar;
    for (int i = 0; i < count; i += simd::kLanes) {
        const int m = count - i < simd::kLanes ? count - i : simd::kLanes;
        const simd::F32 v = simd::load_partial_f32(x + i, m);
        simd::store_partial(out + i, k_scalar::pp_kernel::pow_int_lanes(v, n), m);
    }
}
#endif
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit
