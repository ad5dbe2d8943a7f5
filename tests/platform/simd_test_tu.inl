// The translation unit of one backend's lane test: simd_<backend>_test.cpp includes that
// backend's header, defines PIXLIT_LANE_TEST_BACKEND as its namespace under pixlit::simd
// (scalar, sse2, avx2x2, ...) and includes this. It compiles simd_test_body.inl for the
// backend and defines pixlit::test::lanes::<backend>_backend() (simd_test_api.h); each such
// TU gets its ISA's flags (CMakeLists.txt), so it holds no doctest.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "simd_test_api.h"

#ifndef PIXLIT_LANE_TEST_BACKEND
#error "define PIXLIT_LANE_TEST_BACKEND (the backend namespace) before including simd_test_tu.inl"
#endif
#define PIXLIT_LANE_TEST_CAT_(a, b) a##b
#define PIXLIT_LANE_TEST_CAT(a, b) PIXLIT_LANE_TEST_CAT_(a, b)
#define PIXLIT_LANE_TEST_STR_(a) #a
#define PIXLIT_LANE_TEST_STR(a) PIXLIT_LANE_TEST_STR_(a)

// A TU that tests one backend compiled for another ISA's flags (simd_avx512_test.cpp: the avx2
// lanes built for x86-64-v4) also defines PIXLIT_LANE_TEST_NAME (its own name, so that
// <name>_backend() is distinct) and PIXLIT_LANE_TEST_ISA (the Isa it stands for).
#ifndef PIXLIT_LANE_TEST_NAME
#define PIXLIT_LANE_TEST_NAME PIXLIT_LANE_TEST_BACKEND
#endif
#ifndef PIXLIT_LANE_TEST_ISA
#define PIXLIT_LANE_TEST_ISA ::pixlit::simd::PIXLIT_LANE_TEST_BACKEND::kIsa
#endif

namespace pixlit::test::lanes {
namespace PIXLIT_LANE_TEST_NAME {
namespace simd = ::pixlit::simd::PIXLIT_LANE_TEST_BACKEND;
#include "simd_test_body.inl"
}  // namespace PIXLIT_LANE_TEST_NAME

LaneBackend PIXLIT_LANE_TEST_CAT(PIXLIT_LANE_TEST_NAME, _backend)() noexcept {
    namespace b = ::pixlit::simd::PIXLIT_LANE_TEST_BACKEND;
    return {PIXLIT_LANE_TEST_STR(PIXLIT_LANE_TEST_NAME), PIXLIT_LANE_TEST_ISA, b::kLanes, b::kFlushesDenormals,
            &PIXLIT_LANE_TEST_NAME::run_ops};
}

}  // namespace pixlit::test::lanes
