pixlit_add_test_suite(raster SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/basic_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coverage_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/watertight_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/perspective_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/clip_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/consistency_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/paint_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/small_box_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fast_setup_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lane_setup_test.cpp
)
# Emulated runs (PIXLIT_TEST_EMULATED, tests/CMakeLists.txt) scale the heaviest loops down;
# natively they run at full size (100,000 reference triangles).
# lane_setup_test.cpp calls the set-up's internal test hook (raster/src/setup_lanes.h).
target_include_directories(pixlit-tests-raster PRIVATE ${PROJECT_SOURCE_DIR}/raster/src)
