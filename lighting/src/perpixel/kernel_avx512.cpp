// The per-pixel kernels compiled for avx512 (cpu.h Isa::avx512, x86-64-v4: AVX-512 F, BW, DQ,
// VL): one instantiation per compiled variant of this part (kernel_part.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

// The lanes: one 512-bit vector is a block of 16 pixels, the size of AVX2's paired block, so
// the raster's blocks, rows and tiles are the same (traverse.inl's masks hold at most 16
// lanes, which is why this TU does not pair: avx512x2 would be 32). Not paired, a block is one
// dependency chain; the halved instruction count (one zmm operation where the pair issued
// two ymm ones) outweighs the overlap that pairing bought on AVX2 (docs/per-pixel.md,
// "Eighteenth session"). kernel_body.inl and kernel_combiners.inl have AVX-512 forms of the
// AVX2-specific helpers (guarded by PIXLIT_PLATFORM_SIMD_AVX512_H); the bytes are the same.
#include "pixlit/platform/simd_avx512.h"

#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "kernel_part.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace PIXLIT_PP_PART_NAME(k_avx512) {
// simd1, the block of the ISA-specific helpers (kernel_combiners.inl), is the block itself.
namespace simd1 = ::pixlit::simd::avx512;
namespace simd = ::pixlit::simd::avx512;
#define PIXLIT_PP_SIMD_TU 1
#include "kernel_tu.inl"
#undef PIXLIT_PP_SIMD_TU
}  // namespace k_avx512 (k_avx512_p<N> in part N)
namespace kpart = PIXLIT_PP_PART_NAME(k_avx512);

namespace detail {
VariantTable PIXLIT_PP_PART_NAME(variants_avx512)() noexcept {
    return {kpart::pp_tables::kTable.e, kpart::pp_tables::kCount};
}
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit
