# GL lighting, normal transforms, spaces and vertex stage (lighting/gl).
list(APPEND PIXLIT_LIGHTING_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/gl_lighting_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_spaces_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_fixed_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_gouraud_test.cpp
)
