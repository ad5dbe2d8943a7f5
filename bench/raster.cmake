# pixlit-bench-raster: small-triangle rate and full-screen fill rate per ISA kernel and thread
# count, against memset of the same buffers (bench/raster/).
add_executable(pixlit-bench-raster ${CMAKE_CURRENT_LIST_DIR}/raster/bench_raster.cpp)
target_link_libraries(pixlit-bench-raster PRIVATE pixlit::raster pixlit::platform)
pixlit_use_build_flags(pixlit-bench-raster)
