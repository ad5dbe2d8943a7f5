pixlit_add_module(core
  SOURCES
    src/status.cpp
    src/view.cpp
  DEPENDS platform
  PUBLIC_LIBS glm::glm
)
include(${CMAKE_CURRENT_SOURCE_DIR}/src/sources.cmake)          # fixed point, colour, pixel formats
include(${CMAKE_CURRENT_SOURCE_DIR}/src/surface/sources.cmake)  # meshes, generators, texture views
