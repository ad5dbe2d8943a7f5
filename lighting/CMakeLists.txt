# lighting: the seed's mathematics. Each area keeps its own source list so that work on one
# area never edits another's build file.
pixlit_add_module(lighting
  DEPENDS raster
)
include(${CMAKE_CURRENT_SOURCE_DIR}/src/gl/sources.cmake)        # GL equation, spaces, vertex stage
include(${CMAKE_CURRENT_SOURCE_DIR}/src/surface/sources.cmake)   # tangent frames, sampling, normal maps
include(${CMAKE_CURRENT_SOURCE_DIR}/src/perpixel/sources.cmake)  # per-pixel paths, rungs, variants, render

# PIXLIT_PERPIXEL_KERNEL_OPTIONS (cmake/PixlitOptions.cmake): extra options for the per-pixel
# kernel translation units only, the generated parts included, after the build type's.
if(PIXLIT_PERPIXEL_KERNEL_OPTIONS)
  get_target_property(_pp_all_sources pixlit_lighting SOURCES)
  list(FILTER _pp_all_sources INCLUDE REGEX "perpixel/kernel_[a-z0-9]+(_p[0-9]+)?\\.cpp$")
  set_property(SOURCE ${_pp_all_sources} APPEND PROPERTY COMPILE_OPTIONS ${PIXLIT_PERPIXEL_KERNEL_OPTIONS})
endif()
if(PIXLIT_PERPIXEL_SIMD_KERNEL_OPTIONS)
  get_target_property(_pp_simd_sources pixlit_lighting SOURCES)
  list(FILTER _pp_simd_sources INCLUDE REGEX "perpixel/kernel_(sse2|avx2|avx512|neon)(_p[0-9]+)?\\.cpp$")
  set_property(SOURCE ${_pp_simd_sources} APPEND PROPERTY COMPILE_OPTIONS ${PIXLIT_PERPIXEL_SIMD_KERNEL_OPTIONS})
endif()
