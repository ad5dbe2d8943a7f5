# pixlit-bench-vertex: lit vertices per second of the per-vertex GL path (bench/vertex/).
add_executable(pixlit-bench-vertex ${CMAKE_CURRENT_LIST_DIR}/vertex/bench_vertex.cpp)
target_link_libraries(pixlit-bench-vertex PRIVATE pixlit::lighting pixlit::platform)
pixlit_use_build_flags(pixlit-bench-vertex)
