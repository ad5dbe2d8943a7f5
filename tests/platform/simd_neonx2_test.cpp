// Lane test of the paired neon backend (simd_neonx2.h: twice neon's lanes as two halves; simd_test_tu.inl).
#include "pixlit/platform/simd_neonx2.h"

#define PIXLIT_LANE_TEST_BACKEND neonx2
#include "simd_test_tu.inl"
