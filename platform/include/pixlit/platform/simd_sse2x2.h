// pixlit paired lanes over the sse2 backend (simd_pair.h): pixlit::simd::sse2x2, twice
// sse2's lanes as two independent halves. Include only where simd_sse2.h may be included.
#ifndef PIXLIT_PLATFORM_SIMD_SSE2X2_H
#define PIXLIT_PLATFORM_SIMD_SSE2X2_H

#include "pixlit/platform/simd_sse2.h"
#include "pixlit/platform/simd_pair.h"

namespace pixlit::simd::sse2x2 {
namespace base = ::pixlit::simd::sse2;
#include "pixlit/platform/simd_pair_body.inl"
}  // namespace pixlit::simd::sse2x2

#endif
