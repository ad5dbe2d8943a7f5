// Lane test body compiled for neon (see simd_test_api.h); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_neon.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace neon {
namespace simd = pixlit::simd::neon;
#include "simd_test_body.inl"
}  // namespace neon

LaneBackend neon_backend() noexcept {
    return {"neon", simd::neon::kIsa, simd::neon::kLanes, simd::neon::kFlushesDenormals, &neon::run_ops};
}

}  // namespace pixlit::test::lanes
