# A separate project that uses pixlit the way an application would: it renders into its own
# buffer and checks pixels. Two ways in:
#   installed package:  cmake -S tests/package -B b -DCMAKE_PREFIX_PATH=<install prefix>
#   source tree:        cmake -S tests/package -B b -DPIXLIT_CONSUMER_USE_SUBDIR=ON
#                       [-DPIXLIT_CONSUMER_SOURCE_DIR=<pixlit checkout>]
# then: cmake --build b && ctest --test-dir b
cmake_minimum_required(VERSION 3.25)
project(pixlit_consumer LANGUAGES C CXX)

option(PIXLIT_CONSUMER_USE_SUBDIR "Use pixlit via add_subdirectory instead of find_package" OFF)
set(PIXLIT_CONSUMER_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH
    "pixlit source tree for PIXLIT_CONSUMER_USE_SUBDIR")

if(PIXLIT_CONSUMER_USE_SUBDIR)
  add_subdirectory(${PIXLIT_CONSUMER_SOURCE_DIR} pixlit EXCLUDE_FROM_ALL)
  # As a subproject pixlit must not drag in its tests, benches, tools or install rules.
  foreach(_t pixlit-tests-platform pixlit-tests-core pixlit_test_support)
    if(TARGET ${_t})
      message(FATAL_ERROR "pixlit as a subproject defined its test target ${_t}")
    endif()
  endforeach()
  if(PIXLIT_BUILD_TESTS OR PIXLIT_BUILD_BENCH OR PIXLIT_BUILD_TOOLS OR PIXLIT_INSTALL)
    message(FATAL_ERROR "pixlit as a subproject enabled tests/bench/tools/install")
  endif()
  set(_how "add_subdirectory")
else()
  find_package(pixlit 0.1 REQUIRED)
  set(_how "find_package (${pixlit_DIR})")
endif()
message(STATUS "pixlit consumer: pixlit through ${_how}")

add_executable(pixlit_consumer main.cpp)
target_link_libraries(pixlit_consumer PRIVATE pixlit::pixlit)
# The consumer's own strict flags: pixlit's public headers must be clean under them.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pixlit_consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion
                         -Wsign-conversion -Wshadow -Werror)
endif()

enable_testing()
add_test(NAME consumer COMMAND pixlit_consumer)
