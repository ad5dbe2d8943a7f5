// Lane test body compiled for the paired sse2 backend (simd_sse2x2.h: twice sse2's lanes
// as two halves); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_sse2x2.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace sse2x2 {
namespace simd = pixlit::simd::sse2x2;
#include "simd_test_body.inl"
}  // namespace sse2x2

LaneBackend sse2x2_backend() noexcept {
    return {"sse2x2", simd::sse2x2::kIsa, simd::sse2x2::kLanes, simd::sse2x2::kFlushesDenormals, &sse2x2::run_ops};
}

}  // namespace pixlit::test::lanes
