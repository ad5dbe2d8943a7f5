# pixlit-bench-core: frame clears (colour and depth, every format) against memset (bench/core/).
add_executable(pixlit-bench-core ${CMAKE_CURRENT_LIST_DIR}/core/main.cpp)
target_link_libraries(pixlit-bench-core PRIVATE pixlit::core)
pixlit_use_build_flags(pixlit-bench-core)
