# core surface sources (meshes, textures): target_sources(pixlit_core PRIVATE src/surface/<file>.cpp)
