#include "pixlit/platform/simd_avx2.h"
#include "pixlit/raster/raster.h"
#include "gouraud_isa.h"

namespace pixlit::gl::isa_avx2 {
namespace simd = ::pixlit::simd::avx2;
#include "pixlit/raster/traverse.inl"
#include "gouraud_body.inl"
}  // namespace pixlit::gl::isa_avx2
