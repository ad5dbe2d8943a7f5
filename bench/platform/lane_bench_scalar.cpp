// The lane benchmark body compiled for scalar.
#include "lane_bench.h"
#include "pixlit/platform/simd_scalar.h"

namespace pixlit::bench::lanes {
namespace scalar {
namespace simd = pixlit::simd::scalar;
#include "lane_bench_body.inl"
}  // namespace scalar

KernelSet scalar_kernels() noexcept {
    return {"scalar", simd::scalar::kLanes, &scalar::float_math, &scalar::q15_math, &scalar::gather, &scalar::pack_rgba};
}

}  // namespace pixlit::bench::lanes
