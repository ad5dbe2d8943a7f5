# Each benchmark: pixlit-bench-<area>, prints a table, --json prints one JSON object, --quick
# runs in seconds (CI runs every benchmark that way).
include(${CMAKE_CURRENT_SOURCE_DIR}/platform.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/raster.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/vertex.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/surfaces.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/perpixel.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/llvmpipe.cmake OPTIONAL)
