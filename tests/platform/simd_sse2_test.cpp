// Lane test of the sse2 backend (simd_test_tu.inl).
#include "pixlit/platform/simd_sse2.h"

#define PIXLIT_LANE_TEST_BACKEND sse2
#include "simd_test_tu.inl"
