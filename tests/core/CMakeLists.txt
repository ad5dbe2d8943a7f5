set(PIXLIT_CORE_TEST_SOURCES core_smoke_test.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)      # fixed point, colour, views
include(${CMAKE_CURRENT_SOURCE_DIR}/surface.cmake)   # meshes, generators, texture views
pixlit_add_test_suite(core SOURCES ${PIXLIT_CORE_TEST_SOURCES})
