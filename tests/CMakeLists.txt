# One doctest executable per module (pixlit-tests-<module>), registered as one ctest entry per
# binary: under an emulator the start-up cost would otherwise dominate.
find_package(doctest REQUIRED)

add_library(pixlit_test_support STATIC
  support/test_main.cpp
  support/image_compare.cpp
)
include(${CMAKE_CURRENT_SOURCE_DIR}/support/support.cmake)
target_include_directories(pixlit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(pixlit_test_support PUBLIC pixlit::core doctest::doctest)
target_compile_definitions(pixlit_test_support PUBLIC
  PIXLIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(PIXLIT_BARE_METAL)
  target_compile_definitions(pixlit_test_support PUBLIC
    DOCTEST_CONFIG_NO_POSIX_SIGNALS DOCTEST_CONFIG_NO_MULTITHREADING)
endif()
pixlit_use_build_flags(pixlit_test_support)

# Bare-metal board support (vector table, FPU enable, fault reports), set by the toolchain
# file. Compiled once, as C, without the project's warning set: it is board code, not pixlit.
if(PIXLIT_STARTUP_SOURCE)
  add_library(pixlit_board_startup OBJECT ${PIXLIT_STARTUP_SOURCE})
endif()

# pixlit_add_test_suite(<module> SOURCES <files...> [LIBS <targets...>] [LIBRARY <target>])
# One ctest entry <module> per binary, linking pixlit::<module> (or LIBRARY, for a suite that
# is not one module's, such as the cross-module goldens). Cross builds run it through
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-user or the mps2 semihosting runner); native builds
# through PIXLIT_TEST_EMULATOR when that is set. A hang fails after PIXLIT_TEST_TIMEOUT s.
function(pixlit_add_test_suite module)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "LIBRARY" "SOURCES;LIBS")
  if(NOT ARG_LIBRARY)
    set(ARG_LIBRARY pixlit::${module})
  endif()
  set(exe pixlit-tests-${module})
  add_executable(${exe} ${ARG_SOURCES})
  target_link_libraries(${exe} PRIVATE pixlit_test_support ${ARG_LIBRARY} ${ARG_LIBS})
  if(TARGET pixlit_board_startup)
    target_link_libraries(${exe} PRIVATE pixlit_board_startup)
  endif()
  pixlit_use_build_flags(${exe})
  # Under an emulator (qemu-user, QEMU boards) the heaviest randomised sweeps run scaled down
  # (each still checks its bound on the target); natively they run at full size.
  if(CMAKE_CROSSCOMPILING OR PIXLIT_TEST_EMULATOR)
    target_compile_definitions(${exe} PRIVATE PIXLIT_TEST_EMULATED=1)
  endif()
  pixlit_register_test(${module} ${exe})
  set_tests_properties(${module} PROPERTIES LABELS "${module}")
endfunction()

# pixlit_register_test(<name> <target> [args...]): add_test with the native test emulator.
function(pixlit_register_test name target)
  if(PIXLIT_TEST_EMULATOR AND NOT CMAKE_CROSSCOMPILING)
    add_test(NAME ${name} COMMAND ${PIXLIT_TEST_EMULATOR} $<TARGET_FILE:${target}> ${ARGN})
  else()
    add_test(NAME ${name} COMMAND ${target} ${ARGN})
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${PIXLIT_TEST_TIMEOUT})
endfunction()

# The ISA that runtime dispatch picks on the test machine, checked against the preset's
# expectation: sse2 under qemu-x86_64 -cpu Nehalem, neon on aarch64/armv7, scalar on Cortex-M
# and s390x. The probe prints what it found, so every CI log records it.
if(PIXLIT_TEST_EXPECT_ISA)
  add_executable(pixlit-isa-probe ontarget/isa_probe.cpp)
  target_link_libraries(pixlit-isa-probe PRIVATE pixlit::platform)
  if(TARGET pixlit_board_startup)
    target_link_libraries(pixlit-isa-probe PRIVATE pixlit_board_startup)
  endif()
  pixlit_use_build_flags(pixlit-isa-probe)
  pixlit_register_test(best_isa pixlit-isa-probe ${PIXLIT_TEST_EXPECT_ISA})
  set_tests_properties(best_isa PROPERTIES LABELS "platform")
endif()

add_subdirectory(platform)
add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(lighting)
# Golden scenes across modules (raster, Gouraud, per-pixel): the bytes every target must give.
add_subdirectory(golden)

# Conformance against Mesa (host only, needs libosmesa6-dev); owned by the GL lighting area.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()
