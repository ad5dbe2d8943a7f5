# lighting/surface: tangent frames, diagnostics, sampling, normal maps, animation
target_sources(pixlit_lighting PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/tangent_frame.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sampling.cpp
  ${CMAKE_CURRENT_LIST_DIR}/normal_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_diagnostics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/animation.cpp
)
