#include "pixlit/platform/simd_neon.h"
#include "pixlit/raster/raster.h"
#include "shaders_isa.h"

namespace pixlit::raster::isa_neon {
namespace simd = ::pixlit::simd::neon;
#include "shaders_body.inl"
}  // namespace pixlit::raster::isa_neon
