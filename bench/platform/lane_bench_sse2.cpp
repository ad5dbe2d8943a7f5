// The lane benchmark body compiled for sse2.
#include "lane_bench.h"
#include "pixlit/platform/simd_sse2.h"

namespace pixlit::bench::lanes {
namespace sse2 {
namespace simd = pixlit::simd::sse2;
#include "lane_bench_body.inl"
}  // namespace sse2

KernelSet sse2_kernels() noexcept {
    return {"sse2", simd::sse2::kLanes, &sse2::float_math, &sse2::q15_math, &sse2::gather, &sse2::pack_rgba};
}

}  // namespace pixlit::bench::lanes
