include(${CMAKE_CURRENT_SOURCE_DIR}/surfaces.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/footprint.cmake OPTIONAL)
