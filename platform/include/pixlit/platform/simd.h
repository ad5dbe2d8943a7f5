// pixlit lanes: how a kernel is written once and compiled for every ISA.
//
// The lane API (types F32, I32, M32, I16 and their operations, with exact semantics) is
// documented at the top of simd_scalar.h. Each backend header defines the same API in its
// own namespace:
//
//   simd_scalar.h  pixlit::simd::scalar  kLanes 4  any target, the reference
//   simd_sse2.h    pixlit::simd::sse2    kLanes 4  x86-64 baseline (SSE2 only, no SSE4.1)
//   simd_avx2.h    pixlit::simd::avx2    kLanes 8  TU compiled with -mavx2 -mpopcnt
//   simd_avx512.h  pixlit::simd::avx512  kLanes 16 TU compiled with the avx512 flags (x86-64-v4:
//                                                  AVX-512 F, BW, DQ, VL; M32 is an opmask)
//   simd_neon.h    pixlit::simd::neon    kLanes 4  aarch64, or armv7 with NEON flags
//
// Paired lanes (simd_pair.h): the same API at twice a backend's width, as two independent
// halves, for kernels whose blocks are latency-bound (two dependency chains in flight):
//   simd_pair.h    pixlit::simd::scalarx2  kLanes 8   any target
//   simd_sse2x2.h  pixlit::simd::sse2x2    kLanes 8   TU rules of sse2
//   simd_avx2x2.h  pixlit::simd::avx2x2    kLanes 16  TU rules of avx2
//   simd_neonx2.h  pixlit::simd::neonx2    kLanes 8   TU rules of neon
//
// Every operation gives the same bits on every backend for every input (tests/platform
// checks it against scalar), with two stated exceptions: the payload and sign of a NaN
// result, and denormal floats on armv7 NEON (flushed to zero there).
//
// Writing a kernel:
//   1. Put the body in a .inl that uses only `simd::` names and `simd::kLanes`, no
//      #include of its own and no ISA intrinsics:
//          // shade_body.inl
//          void shade(const float* x, float* out, int n) {
//              int i = 0;
//              for (; i + simd::kLanes <= n; i += simd::kLanes)
//                  simd::store(out + i, simd::sqrt(simd::load_f32(x + i)));
//              const int rest = n - i;   // the tail: same lanes, partial load/store
//              simd::store_partial(out + i, simd::sqrt(simd::load_partial_f32(x + i, rest)), rest);
//          }
//   2. One translation unit per ISA includes its backend and the body inside its own
//      namespace:
//          // shade_avx2.cpp
//          #include "pixlit/platform/simd_avx2.h"
//          namespace pixlit::raster::avx2 {
//          namespace simd = pixlit::simd::avx2;
//          #include "shade_body.inl"
//          }
//   3. In the module's sources.cmake, list the scalar TU normally and the others with
//      pixlit_isa_source(<target> <isa> <file>) (sse2, avx2, avx512, neon): the file gets that ISA's
//      flags and is left out when the ISA is not enabled (check PIXLIT_ENABLE_<ISA> from
//      pixlit/config.h before referring to its functions).
//   4. Pick the function once per renderer/draw setup with pixlit::best_isa() (cpu.h), never
//      per pixel, e.g. a table of function pointers indexed by Isa.
//
// Rules for ISA translation units:
//   - A backend header may only be included in a TU compiled for that ISA (the scalar one
//     anywhere). simd_avx2.h refuses to compile without __AVX2__.
//   - An -mavx2 TU must not instantiate inline functions or templates that baseline TUs also
//     instantiate (std::vector, std::sort, glm, ...): the linker keeps one copy, and an AVX2
//     copy would crash a pre-AVX2 CPU. Pass plain pointers and structs of scalars into the
//     kernel. pixlit's own lane functions are protected: they live in an inline namespace
//     named after the TU's flags (PIXLIT_SIMD_TU_NS).
//   - Float kernels must not rely on FMA: the build passes -ffp-contract=off, and the lane
//     API has no fused multiply-add.
//   - Approximations (rcp, rsqrt, pow) belong to the kernel, written with exact lane ops, so
//     that they give the same bits on every ISA; state their error bound beside them.
#ifndef PIXLIT_PLATFORM_SIMD_H
#define PIXLIT_PLATFORM_SIMD_H

#include "pixlit/config.h"
#include "pixlit/platform/cpu.h"
#include "pixlit/platform/simd_scalar.h"

#endif
