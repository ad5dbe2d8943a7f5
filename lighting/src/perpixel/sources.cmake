# lighting/perpixel sources: target_sources(pixlit_lighting PRIVATE src/perpixel/<file>.cpp)
