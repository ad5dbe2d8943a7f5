// Lane test body compiled for the scalar pair backend (simd_pair.h): 8 lanes as two 4-lane
// halves, built on every target (s390x and Cortex-M included); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_pair.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace scalarx2 {
namespace simd = pixlit::simd::scalarx2;
#include "simd_test_body.inl"
}  // namespace scalarx2

LaneBackend scalarx2_backend() noexcept {
    return {"scalarx2", simd::scalarx2::kIsa, simd::scalarx2::kLanes, simd::scalarx2::kFlushesDenormals, &scalarx2::run_ops};
}

}  // namespace pixlit::test::lanes
