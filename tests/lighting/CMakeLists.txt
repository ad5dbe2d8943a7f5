# One binary for the lighting module; each area lists its test files in its own fragment.
set(PIXLIT_LIGHTING_TEST_SOURCES "")
include(${CMAKE_CURRENT_SOURCE_DIR}/gl.cmake)        # list(APPEND PIXLIT_LIGHTING_TEST_SOURCES ...)
include(${CMAKE_CURRENT_SOURCE_DIR}/surface.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/perpixel.cmake)
pixlit_add_test_suite(lighting SOURCES ${PIXLIT_LIGHTING_TEST_SOURCES})
# Under an emulator (qemu-user, QEMU boards) the heaviest sweeps run scaled down (the cube-map
# angular error: 2.2 million directions per face size and filter natively, under qemu-aarch64
# 47 of the suite's 63 s); natively they run at full size.
if(CMAKE_CROSSCOMPILING OR PIXLIT_TEST_EMULATOR)
  target_compile_definitions(pixlit-tests-lighting PRIVATE PIXLIT_LIGHTING_TEST_EMULATED=1)
endif()
