# core surface sources: meshes, generators, texture views, procedural textures
target_sources(pixlit_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_gen.cpp
  ${CMAKE_CURRENT_LIST_DIR}/texture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/procedural.cpp
)
