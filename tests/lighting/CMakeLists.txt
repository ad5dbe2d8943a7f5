# One binary for the lighting module; each area lists its test files in its own fragment.
set(PIXLIT_LIGHTING_TEST_SOURCES "")
include(${CMAKE_CURRENT_SOURCE_DIR}/gl.cmake)        # list(APPEND PIXLIT_LIGHTING_TEST_SOURCES ...)
include(${CMAKE_CURRENT_SOURCE_DIR}/surface.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/perpixel.cmake)
pixlit_add_test_suite(lighting SOURCES ${PIXLIT_LIGHTING_TEST_SOURCES})
