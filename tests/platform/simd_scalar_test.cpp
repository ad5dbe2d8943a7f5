// Lane test of the scalar backend (simd_test_tu.inl).
#include "pixlit/platform/simd_scalar.h"

#define PIXLIT_LANE_TEST_BACKEND scalar
#include "simd_test_tu.inl"
