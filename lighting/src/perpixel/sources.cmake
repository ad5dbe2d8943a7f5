# lighting/perpixel: per-pixel paths, precision rungs, variants, render entry point.
target_sources(pixlit_lighting PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cube_map.cpp
)
