// Lane test of the paired avx512 backend (simd_avx512x2.h: twice avx512's lanes as two
// halves; simd_test_tu.inl).
#include "pixlit/platform/simd_avx512x2.h"

#define PIXLIT_LANE_TEST_BACKEND avx512x2
#include "simd_test_tu.inl"
