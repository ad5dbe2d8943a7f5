// Lane test of the paired avx2 backend (simd_avx2x2.h: twice avx2's lanes as two halves; simd_test_tu.inl).
#include "pixlit/platform/simd_avx2x2.h"

#define PIXLIT_LANE_TEST_BACKEND avx2x2
#include "simd_test_tu.inl"
