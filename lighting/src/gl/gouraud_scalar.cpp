#include "pixlit/platform/simd_scalar.h"
#include "pixlit/raster/raster.h"
#include "gouraud_isa.h"

namespace pixlit::gl::isa_scalar {
namespace simd = ::pixlit::simd::scalar;
#include "pixlit/raster/traverse.inl"
#include "gouraud_body.inl"
}  // namespace pixlit::gl::isa_scalar
