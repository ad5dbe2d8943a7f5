// Lane test body compiled for the paired neon backend (simd_neonx2.h: twice neon's lanes
// as two halves); no doctest in this TU.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "pixlit/platform/simd_neonx2.h"
#include "simd_test_api.h"

namespace pixlit::test::lanes {
namespace neonx2 {
namespace simd = pixlit::simd::neonx2;
#include "simd_test_body.inl"
}  // namespace neonx2

LaneBackend neonx2_backend() noexcept {
    return {"neonx2", simd::neonx2::kIsa, simd::neonx2::kLanes, simd::neonx2::kFlushesDenormals, &neonx2::run_ops};
}

}  // namespace pixlit::test::lanes
