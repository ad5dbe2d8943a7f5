# lighting/gl sources: target_sources(pixlit_lighting PRIVATE src/gl/<file>.cpp)
