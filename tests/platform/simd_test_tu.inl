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

namespace pixlit::test::lanes {
namespace PIXLIT_LANE_TEST_BACKEND {
namespace simd = ::pixlit::simd::PIXLIT_LANE_TEST_BACKEND;
#include "simd_test_body.inl"
}  // namespace PIXLIT_LANE_TEST_BACKEND

LaneBackend PIXLIT_LANE_TEST_CAT(PIXLIT_LANE_TEST_BACKEND, _backend)() noexcept {
    namespace b = ::pixlit::simd::PIXLIT_LANE_TEST_BACKEND;
    return {PIXLIT_LANE_TEST_STR(PIXLIT_LANE_TEST_BACKEND), b::kIsa, b::kLanes, b::kFlushesDenormals,
            &PIXLIT_LANE_TEST_BACKEND::run_ops};
}

}  // namespace pixlit::test::lanes
