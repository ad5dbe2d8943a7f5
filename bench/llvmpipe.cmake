# pixlit-bench-llvmpipe: Mesa's llvmpipe (through OSMesa) and pixlit on the per-pixel quads,
# side by side. Host only, and only where Mesa's offscreen library is installed (Debian:
# libosmesa6-dev), as tests/conformance.
if(CMAKE_CROSSCOMPILING OR PIXLIT_BARE_METAL OR NOT PIXLIT_HOST_IO)
  return()
endif()
find_path(PIXLIT_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(PIXLIT_OSMESA_LIBRARY OSMesa)
if(NOT PIXLIT_OSMESA_INCLUDE_DIR OR NOT PIXLIT_OSMESA_LIBRARY)
  message(STATUS "pixlit: OSMesa not found, pixlit-bench-llvmpipe not built (apt-get install libosmesa6-dev)")
  return()
endif()
add_executable(pixlit-bench-llvmpipe
  ${CMAKE_CURRENT_LIST_DIR}/llvmpipe/main.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../examples/demo/scene.cpp)
target_include_directories(pixlit-bench-llvmpipe PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/../examples/demo ${PIXLIT_OSMESA_INCLUDE_DIR})
target_link_libraries(pixlit-bench-llvmpipe PRIVATE pixlit::pixlit ${PIXLIT_OSMESA_LIBRARY})
pixlit_use_build_flags(pixlit-bench-llvmpipe)
