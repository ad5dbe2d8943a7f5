// pixlit paired lanes over the avx2 backend (simd_pair.h): pixlit::simd::avx2x2, twice
// avx2's lanes as two independent halves. Include only where simd_avx2.h may be included.
#ifndef PIXLIT_PLATFORM_SIMD_AVX2X2_H
#define PIXLIT_PLATFORM_SIMD_AVX2X2_H

#include "pixlit/platform/simd_avx2.h"
#include "pixlit/platform/simd_pair.h"

namespace pixlit::simd::avx2x2 {
namespace base = ::pixlit::simd::avx2;
#include "pixlit/platform/simd_pair_body.inl"
}  // namespace pixlit::simd::avx2x2

#endif
