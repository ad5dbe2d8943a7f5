#include "pixlit/platform/simd_avx2.h"
#include "pixlit/raster/raster.h"
#include "shaders_isa.h"

namespace pixlit::raster::isa_avx2 {
namespace simd = ::pixlit::simd::avx2;
#include "shaders_body.inl"
}  // namespace pixlit::raster::isa_avx2
