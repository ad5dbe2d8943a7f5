# pixlit-bench-llvmpipe: Mesa's llvmpipe (through OSMesa) and pixlit on the per-pixel quads,
# side by side. Host only, and only where Mesa's offscreen library is installed (Debian:
# libosmesa6-dev), as tests/conformance.
pixlit_find_osmesa("pixlit-bench-llvmpipe")
if(NOT PIXLIT_OSMESA_FOUND)
  return()
endif()
add_executable(pixlit-bench-llvmpipe
  ${CMAKE_CURRENT_LIST_DIR}/llvmpipe/main.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../examples/demo/scene.cpp)
target_include_directories(pixlit-bench-llvmpipe PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/../examples/demo ${PIXLIT_OSMESA_INCLUDE_DIR})
target_link_libraries(pixlit-bench-llvmpipe PRIVATE pixlit::pixlit ${PIXLIT_OSMESA_LIBRARY})
pixlit_use_build_flags(pixlit-bench-llvmpipe)
