// Lane test of the avx512 backend (simd_test_tu.inl).
#include "pixlit/platform/simd_avx512.h"

#define PIXLIT_LANE_TEST_BACKEND avx512
#include "simd_test_tu.inl"
