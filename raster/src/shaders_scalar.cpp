#include "pixlit/platform/simd_scalar.h"
#include "pixlit/raster/raster.h"
#include "shaders_isa.h"

namespace pixlit::raster::isa_scalar {
namespace simd = ::pixlit::simd::scalar;
#include "shaders_body.inl"
}  // namespace pixlit::raster::isa_scalar
