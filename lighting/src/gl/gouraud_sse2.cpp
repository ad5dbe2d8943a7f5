#include "pixlit/platform/simd_sse2.h"
#include "pixlit/raster/raster.h"
#include "gouraud_isa.h"

namespace pixlit::gl::isa_sse2 {
namespace simd = ::pixlit::simd::sse2;
#include "pixlit/raster/traverse.inl"
#include "gouraud_body.inl"
}  // namespace pixlit::gl::isa_sse2
