list(APPEND PIXLIT_CORE_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/surface_mesh_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_texture_test.cpp
)
