list(APPEND PIXLIT_LIGHTING_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/surface_tangent_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_sampling_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_normal_map_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_diagnostics_test.cpp
)
