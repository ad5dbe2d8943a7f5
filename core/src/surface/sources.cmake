# core surface sources: meshes, generators, texture views, procedural textures
target_sources(pixlit_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_gen.cpp
  ${CMAKE_CURRENT_LIST_DIR}/texture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/procedural.cpp
)

# Host-only texture loading over platform_io (stb_image); absent from bare-metal builds.
if(TARGET pixlit_platform_io)
  add_library(pixlit_texture_io STATIC ${CMAKE_CURRENT_LIST_DIR}/texture_io.cpp)
  add_library(pixlit::texture_io ALIAS pixlit_texture_io)
  target_link_libraries(pixlit_texture_io PUBLIC pixlit_core pixlit_platform_io)
  target_link_libraries(pixlit_texture_io PRIVATE $<BUILD_INTERFACE:pixlit_build_flags>)
endif()
