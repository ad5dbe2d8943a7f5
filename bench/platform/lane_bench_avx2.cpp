// The lane benchmark body compiled for avx2.
#include "lane_bench.h"
#include "pixlit/platform/simd_avx2.h"

namespace pixlit::bench::lanes {
namespace avx2 {
namespace simd = pixlit::simd::avx2;
#include "lane_bench_body.inl"
}  // namespace avx2

KernelSet avx2_kernels() noexcept {
    return {"avx2", simd::avx2::kLanes, &avx2::float_math, &avx2::q15_math, &avx2::gather, &avx2::pack_rgba};
}

}  // namespace pixlit::bench::lanes
