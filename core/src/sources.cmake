# core sources (fixed point, colour): target_sources(pixlit_core PRIVATE src/<file>.cpp)
target_sources(pixlit_core PRIVATE ${CMAKE_CURRENT_LIST_DIR}/color.cpp)
