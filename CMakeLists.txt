cmake_minimum_required(VERSION 3.25)
project(pixlit VERSION 0.1.0 DESCRIPTION "Software rasterizer for lit, normal-mapped geometry" LANGUAGES C CXX)

if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PixlitOptions)   # every PIXLIT_* option and the definitions it maps to
include(PixlitTargets)   # pixlit_add_module(), pixlit_isa_source()

find_package(glm REQUIRED)

# Dependency direction platform <- core <- raster <- lighting is enforced by targets and by
# include roots: each module exports only its own include/ directory.
add_subdirectory(platform)
add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(lighting)

add_library(pixlit INTERFACE)
add_library(pixlit::pixlit ALIAS pixlit)
target_link_libraries(pixlit INTERFACE pixlit_lighting pixlit_raster pixlit_core pixlit_platform)
set_target_properties(pixlit PROPERTIES EXPORT_NAME pixlit)

if(PIXLIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PIXLIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PIXLIT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PIXLIT_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(PIXLIT_INSTALL)
  include(PixlitInstall)
endif()
