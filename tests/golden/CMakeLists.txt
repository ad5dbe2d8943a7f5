# Golden scenes: raster coverage and depth, Gouraud (float and fixed point), the integer
# per-pixel rungs (CRC-32 committed, the same on every target) and the float rungs against the
# double reference. One binary, one ctest entry "golden", linking the whole library.
pixlit_add_test_suite(golden LIBRARY pixlit::pixlit SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/raster_golden_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gouraud_golden_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/perpixel_golden_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/demo/scene.cpp
)
target_include_directories(pixlit-tests-golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
