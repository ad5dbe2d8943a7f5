# pixlit-bench-platform: lane throughput per backend (bench/platform/). One body, one TU per
# ISA through pixlit_isa_source(), like a library kernel.
add_executable(pixlit-bench-platform
  ${CMAKE_CURRENT_LIST_DIR}/platform/lane_bench_main.cpp
  ${CMAKE_CURRENT_LIST_DIR}/platform/lane_bench_scalar.cpp)
pixlit_isa_source(pixlit-bench-platform sse2 ${CMAKE_CURRENT_LIST_DIR}/platform/lane_bench_sse2.cpp)
pixlit_isa_source(pixlit-bench-platform avx2 ${CMAKE_CURRENT_LIST_DIR}/platform/lane_bench_avx2.cpp)
pixlit_isa_source(pixlit-bench-platform neon ${CMAKE_CURRENT_LIST_DIR}/platform/lane_bench_neon.cpp)
target_link_libraries(pixlit-bench-platform PRIVATE pixlit::platform)
pixlit_use_build_flags(pixlit-bench-platform)

# pixlit-bench-threads: ThreadPool scheduling (hosted builds with threads only).
if(PIXLIT_THREADS)
  add_executable(pixlit-bench-threads ${CMAKE_CURRENT_LIST_DIR}/platform/threads_bench.cpp)
  target_link_libraries(pixlit-bench-threads PRIVATE pixlit::platform)
  pixlit_use_build_flags(pixlit-bench-threads)
endif()
