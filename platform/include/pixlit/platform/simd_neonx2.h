// pixlit paired lanes over the neon backend (simd_pair.h): pixlit::simd::neonx2, twice
// neon's lanes as two independent halves. Include only where simd_neon.h may be included.
#ifndef PIXLIT_PLATFORM_SIMD_NEONX2_H
#define PIXLIT_PLATFORM_SIMD_NEONX2_H

#include "pixlit/platform/simd_neon.h"
#include "pixlit/platform/simd_pair.h"

namespace pixlit::simd::neonx2 {
namespace base = ::pixlit::simd::neon;
#include "pixlit/platform/simd_pair_body.inl"
}  // namespace pixlit::simd::neonx2

#endif
