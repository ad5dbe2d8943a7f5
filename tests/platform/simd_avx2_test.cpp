// Lane test of the avx2 backend (simd_test_tu.inl).
#include "pixlit/platform/simd_avx2.h"

#define PIXLIT_LANE_TEST_BACKEND avx2
#include "simd_test_tu.inl"
