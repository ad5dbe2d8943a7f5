pixlit_add_module(raster
  SOURCES
    src/raster.cpp
    src/tiles.cpp
    src/shaders.cpp
  DEPENDS core
)
pixlit_isa_source(pixlit_raster scalar ${CMAKE_CURRENT_SOURCE_DIR}/src/shaders_scalar.cpp)
pixlit_isa_source(pixlit_raster sse2 ${CMAKE_CURRENT_SOURCE_DIR}/src/shaders_sse2.cpp)
pixlit_isa_source(pixlit_raster avx2 ${CMAKE_CURRENT_SOURCE_DIR}/src/shaders_avx2.cpp)
pixlit_isa_source(pixlit_raster neon ${CMAKE_CURRENT_SOURCE_DIR}/src/shaders_neon.cpp)
# Set-up of four fast-path triangles in AVX2 lanes (scalar twin: raster.cpp's fast path).
pixlit_isa_source(pixlit_raster avx2 ${CMAKE_CURRENT_SOURCE_DIR}/src/setup_avx2.cpp)
