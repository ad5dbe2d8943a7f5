pixlit_add_test_suite(raster SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/basic_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coverage_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/watertight_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/perspective_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/clip_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/consistency_test.cpp
)
