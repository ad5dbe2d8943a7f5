// Lane test of the scalar pair backend (simd_pair.h: 8 lanes as two 4-lane halves, built on every target, s390x and Cortex-M included; simd_test_tu.inl).
#include "pixlit/platform/simd_pair.h"

#define PIXLIT_LANE_TEST_BACKEND scalarx2
#include "simd_test_tu.inl"
