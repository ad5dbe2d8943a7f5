# pixlit-bench-surfaces: tangent generation (vertices/s) and texture sampling (samples/s) per
# precision (bench/surfaces/).
add_executable(pixlit-bench-surfaces ${CMAKE_CURRENT_LIST_DIR}/surfaces/bench_surfaces.cpp)
target_link_libraries(pixlit-bench-surfaces PRIVATE pixlit::lighting pixlit::platform)
pixlit_use_build_flags(pixlit-bench-surfaces)
