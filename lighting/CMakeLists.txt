# lighting: the seed's mathematics. Each area keeps its own source list so that work on one
# area never edits another's build file.
pixlit_add_module(lighting
  DEPENDS raster
)
include(${CMAKE_CURRENT_SOURCE_DIR}/src/gl/sources.cmake)        # GL equation, spaces, vertex stage
include(${CMAKE_CURRENT_SOURCE_DIR}/src/surface/sources.cmake)   # tangent frames, sampling, normal maps
include(${CMAKE_CURRENT_SOURCE_DIR}/src/perpixel/sources.cmake)  # per-pixel paths, rungs, variants, render
