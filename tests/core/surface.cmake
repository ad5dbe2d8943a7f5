list(APPEND PIXLIT_CORE_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/surface_mesh_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_texture_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_texture_io_test.cpp
)
# The texture loader test needs pixlit_texture_io, which exists only on hosted builds; the
# core test binary is created after this fragment, so the link is deferred to the end of
# this directory.
if(TARGET pixlit_texture_io)
  cmake_language(DEFER CALL target_link_libraries pixlit-tests-core PRIVATE pixlit_texture_io)
  cmake_language(DEFER CALL target_compile_definitions pixlit-tests-core PRIVATE
                 PIXLIT_TEST_TEXTURE_IO=1)
endif()
