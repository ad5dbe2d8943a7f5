// Lane test body compiled for avx2 (see simd_test_api.h); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_avx2.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace avx2 {
namespace simd = pixlit::simd::avx2;
#include "simd_test_body.inl"
}  // namespace avx2

LaneBackend avx2_backend() noexcept {
    return {"avx2", simd::avx2::kIsa, simd::avx2::kLanes, simd::avx2::kFlushesDenormals, &avx2::run_ops};
}

}  // namespace pixlit::test::lanes
