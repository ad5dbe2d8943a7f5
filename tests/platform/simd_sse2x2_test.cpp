// Lane test of the paired sse2 backend (simd_sse2x2.h: twice sse2's lanes as two halves; simd_test_tu.inl).
#include "pixlit/platform/simd_sse2x2.h"

#define PIXLIT_LANE_TEST_BACKEND sse2x2
#include "simd_test_tu.inl"
