// Lane test body compiled for the paired avx2 backend (simd_avx2x2.h: twice avx2's lanes
// as two halves); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_avx2x2.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace avx2x2 {
namespace simd = pixlit::simd::avx2x2;
#include "simd_test_body.inl"
}  // namespace avx2x2

LaneBackend avx2x2_backend() noexcept {
    return {"avx2x2", simd::avx2x2::kIsa, simd::avx2x2::kLanes, simd::avx2x2::kFlushesDenormals, &avx2x2::run_ops};
}

}  // namespace pixlit::test::lanes
