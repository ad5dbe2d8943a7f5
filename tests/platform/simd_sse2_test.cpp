// Lane test body compiled for sse2 (see simd_test_api.h); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_sse2.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace sse2 {
namespace simd = pixlit::simd::sse2;
#include "simd_test_body.inl"
}  // namespace sse2

LaneBackend sse2_backend() noexcept {
    return {"sse2", simd::sse2::kIsa, simd::sse2::kLanes, simd::sse2::kFlushesDenormals, &sse2::run_ops};
}

}  // namespace pixlit::test::lanes
