# lighting/gl: the GL 2.1 lighting equation, normal transforms, lighting spaces, vertex stage.
target_sources(pixlit_lighting PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/gl_lighting.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_fixed.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spaces.cpp
)
