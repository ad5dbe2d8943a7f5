#include "pixlit/platform/simd_sse2.h"
#include "pixlit/raster/raster.h"
#include "shaders_isa.h"

namespace pixlit::raster::isa_sse2 {
namespace simd = ::pixlit::simd::sse2;
#include "shaders_body.inl"
}  // namespace pixlit::raster::isa_sse2
