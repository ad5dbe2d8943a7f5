// pixlit paired lanes over the avx512 backend (simd_pair.h): pixlit::simd::avx512x2, twice
// avx512's lanes as two independent halves. Include only where simd_avx512.h may be included.
#ifndef PIXLIT_PLATFORM_SIMD_AVX512X2_H
#define PIXLIT_PLATFORM_SIMD_AVX512X2_H

#include "pixlit/platform/simd_avx512.h"
#include "pixlit/platform/simd_pair.h"

namespace pixlit::simd::avx512x2 {
namespace base = ::pixlit::simd::avx512;
#include "pixlit/platform/simd_pair_body.inl"
}  // namespace pixlit::simd::avx512x2

#endif
