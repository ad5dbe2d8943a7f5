# lighting/perpixel tests: approximations (rsqrt, combiners, cube map), variants, kernels
# against the double-precision reference, bit-exactness across ISAs and threads.
list(APPEND PIXLIT_LIGHTING_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/perpixel_rsqrt_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/perpixel_combiners_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/perpixel_cube_map_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/perpixel_variant_test.cpp
)
list(APPEND PIXLIT_LIGHTING_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/perpixel_render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../../examples/demo/scene.cpp
)
