// Lane test of the paired avx2 backend compiled with the avx512 flags (the lanes of the avx512
// per-pixel kernels; simd_test_tu.inl).
#include "pixlit/platform/simd_avx2x2.h"

#if !defined(__AVX512F__) || !defined(__AVX512VL__) || !defined(__AVX512BW__) || !defined(__AVX512DQ__)
#error "simd_avx512x2_test.cpp needs the avx512 flags (pixlit_isa_source(<target> avx512 <file>))"
#endif

#define PIXLIT_LANE_TEST_BACKEND avx2x2
#define PIXLIT_LANE_TEST_NAME avx512x2
#define PIXLIT_LANE_TEST_ISA ::pixlit::Isa::avx512
#include "simd_test_tu.inl"
