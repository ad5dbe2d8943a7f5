// Lane test body compiled for scalar (see simd_test_api.h); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_scalar.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace scalar {
namespace simd = pixlit::simd::scalar;
#include "simd_test_body.inl"
}  // namespace scalar

LaneBackend scalar_backend() noexcept {
    return {"scalar", simd::scalar::kIsa, simd::scalar::kLanes, simd::scalar::kFlushesDenormals, &scalar::run_ops};
}

}  // namespace pixlit::test::lanes
