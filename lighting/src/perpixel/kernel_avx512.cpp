// The per-pixel kernels compiled for avx512 (cpu.h Isa::avx512, x86-64-v4): one instantiation
// per compiled variant of this part (kernel_part.h). The TU's flags (cmake PIXLIT_AVX512_FLAGS)
// add AVX-512 F/BW/DQ/VL to AVX2's, so GCC has 32 vector registers, EVEX encodings and
// embedded broadcasts; -mprefer-vector-width=256 keeps auto-vectorised code at ymm width.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

// The lane choice of this TU, all of it here: AVX2's lanes (paired as PIXLIT_PP_PAIRED_AVX2
// says, sources.cmake), so the bytes equal kernel_avx2.cpp's by construction (same lane code,
// only the encodings differ) and the AVX2-specific paths of kernel_body.inl (guarded by
// PIXLIT_PLATFORM_SIMD_AVX2_H) apply as there. A 512-bit lane backend replaces these lines
// (the include and the two namespaces) and nothing else in this file.
#include "pixlit/platform/simd_avx2x2.h"
#define PIXLIT_PP_AVX512_LANES ::pixlit::simd::avx2
#define PIXLIT_PP_AVX512_PAIRED_LANES ::pixlit::simd::avx2x2
#define PIXLIT_PP_AVX512_PAIRED PIXLIT_PP_PAIRED_AVX2

#if !defined(__AVX512F__) || !defined(__AVX512VL__) || !defined(__AVX512BW__) || !defined(__AVX512DQ__)
#error "kernel_avx512.cpp needs the avx512 flags (pixlit_isa_source(<target> avx512 <file>))"
#endif

#include "pixlit/raster/raster.h"
#include "kernel_isa.h"
#include "kernel_part.h"
#include "pixlit/lighting/rsqrt.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {
namespace PIXLIT_PP_PART_NAME(k_avx512) {
// simd1 is one block of the lanes (the ISA-specific helpers of kernel_combiners.inl); simd the
// block of the kernel body, paired (two independent halves, simd_pair.h) or not.
namespace simd1 = PIXLIT_PP_AVX512_LANES;
#if PIXLIT_PP_AVX512_PAIRED
namespace simd = PIXLIT_PP_AVX512_PAIRED_LANES;
#else
namespace simd = PIXLIT_PP_AVX512_LANES;
#endif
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
