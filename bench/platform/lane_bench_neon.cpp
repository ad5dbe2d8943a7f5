// The lane benchmark body compiled for neon.
#include "lane_bench.h"
#include "pixlit/platform/simd_neon.h"

namespace pixlit::bench::lanes {
namespace neon {
namespace simd = pixlit::simd::neon;
#include "lane_bench_body.inl"
}  // namespace neon

KernelSet neon_kernels() noexcept {
    return {"neon", simd::neon::kLanes, &neon::float_math, &neon::q15_math, &neon::gather, &neon::pack_rgba};
}

}  // namespace pixlit::bench::lanes
