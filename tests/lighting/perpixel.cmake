# lighting/perpixel tests: approximations (rsqrt, combiners, cube map), variants, kernels
# against the double-precision reference, bit-exactness across ISAs and threads.
# Every perpixel_*_test.cpp here belongs to the suite (new files are picked up on configure).
file(GLOB _pp_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/perpixel_*_test.cpp)
list(SORT _pp_tests)
list(APPEND PIXLIT_LIGHTING_TEST_SOURCES
  ${_pp_tests}
  ${CMAKE_CURRENT_LIST_DIR}/../../examples/demo/scene.cpp
)
