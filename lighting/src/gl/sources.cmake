# lighting/gl: the GL 2.1 lighting equation, normal transforms, lighting spaces, vertex stage.
target_sources(pixlit_lighting PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/gl_lighting.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_fixed.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spaces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vertex_stage.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gouraud.cpp
)
pixlit_isa_source(pixlit_lighting scalar ${CMAKE_CURRENT_LIST_DIR}/gouraud_scalar.cpp)
pixlit_isa_source(pixlit_lighting sse2 ${CMAKE_CURRENT_LIST_DIR}/gouraud_sse2.cpp)
pixlit_isa_source(pixlit_lighting avx2 ${CMAKE_CURRENT_LIST_DIR}/gouraud_avx2.cpp)
pixlit_isa_source(pixlit_lighting neon ${CMAKE_CURRENT_LIST_DIR}/gouraud_neon.cpp)
