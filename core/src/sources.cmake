# core sources (fixed point, colour): target_sources(pixlit_core PRIVATE src/<file>.cpp)
