# lighting/surface sources: target_sources(pixlit_lighting PRIVATE src/surface/<file>.cpp)
