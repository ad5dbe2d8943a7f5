#include "pixlit/platform/simd_neon.h"
#include "pixlit/raster/raster.h"
#include "gouraud_isa.h"

namespace pixlit::gl::isa_neon {
namespace simd = ::pixlit::simd::neon;
#include "pixlit/raster/traverse.inl"
#include "gouraud_body.inl"
}  // namespace pixlit::gl::isa_neon
