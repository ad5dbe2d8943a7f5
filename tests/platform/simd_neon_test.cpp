// Lane test of the neon backend (simd_test_tu.inl).
#include "pixlit/platform/simd_neon.h"

#define PIXLIT_LANE_TEST_BACKEND neon
#include "simd_test_tu.inl"
