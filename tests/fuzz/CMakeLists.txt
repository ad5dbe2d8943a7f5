# Fuzzers of pixlit's input paths: a separate project (like tests/package) that builds the
# library from this checkout with address+undefined sanitizers.
#   clang:  one libFuzzer executable per harness, pixlit-fuzz-<name>  (tools/fuzz.sh runs them)
#   any:    a replay driver per harness, pixlit-replay-<name>, that runs every file of
#           corpus/<name>/ and crashers/ through the harness; these are the ctest entries.
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
#   cmake --build build-fuzz -j2 && ctest --test-dir build-fuzz
cmake_minimum_required(VERSION 3.25)
project(pixlit_fuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(PIXLIT_FUZZ_SANITIZE "Build pixlit and the harnesses with address,undefined" ON)
# With clang the library also gets libFuzzer's coverage instrumentation (fuzzer-no-link), so
# the fuzzers see edges inside pixlit and not only in the harnesses.
if(PIXLIT_FUZZ_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(PIXLIT_SANITIZE "address,undefined,fuzzer-no-link" CACHE STRING "Sanitizers for every pixlit target")
elseif(PIXLIT_FUZZ_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU")
  # gcc's "undefined" leaves out float -> int overflow (clang's includes it).
  set(PIXLIT_SANITIZE "address,undefined,float-cast-overflow" CACHE STRING "Sanitizers for every pixlit target")
endif()
set(PIXLIT_HOST_IO ON CACHE BOOL "Build host image I/O")
# Sanitized, coverage-instrumented per-pixel kernels are slow to compile: the fuzz build keeps
# the scalar and SSE2 kernels and the demo variant set (other keys give variant_not_compiled,
# itself a path worth fuzzing). Override on the command line for a wider build.
set(PIXLIT_SIMD "sse2" CACHE STRING "SIMD kernels to compile")
set(PIXLIT_VARIANTS "demo" CACHE STRING "Per-pixel kernel variant sets to compile")

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. pixlit-build EXCLUDE_FROM_ALL)

set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(_support ${_fuzz_dir}/../support)

# The harnesses; each file defines LLVMFuzzerTestOneInput.
set(PIXLIT_FUZZ_HARNESSES image raster lighting surface render)
set(_libs_image pixlit::platform_io pixlit::core)
set(_libs_raster pixlit::raster)
set(_libs_lighting pixlit::lighting)
set(_libs_surface pixlit::lighting)
set(_libs_render pixlit::lighting)

add_library(pixlit_fuzz_support STATIC ${_support}/guarded_buffer.cpp)
target_include_directories(pixlit_fuzz_support PUBLIC ${_support} ${_fuzz_dir})
target_link_libraries(pixlit_fuzz_support PUBLIC pixlit::core)

set(_san_flags)
if(PIXLIT_FUZZ_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_san_flags -fsanitize=${PIXLIT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(pixlit_fuzz_support PUBLIC ${_san_flags})
  target_link_options(pixlit_fuzz_support PUBLIC -fsanitize=${PIXLIT_SANITIZE})
endif()

enable_testing()
add_custom_target(pixlit-fuzzers)
add_custom_target(pixlit-replays)
foreach(h IN LISTS PIXLIT_FUZZ_HARNESSES)
  set(_src ${_fuzz_dir}/fuzz_${h}.cpp)
  if(NOT EXISTS ${_src})
    continue()
  endif()
  if(h STREQUAL "image" AND NOT TARGET pixlit::platform_io)
    continue()
  endif()
  # Replay driver: any compiler.
  add_executable(pixlit-replay-${h} ${_src} ${_fuzz_dir}/replay_main.cpp)
  target_link_libraries(pixlit-replay-${h} PRIVATE pixlit_fuzz_support ${_libs_${h}})
  add_dependencies(pixlit-replays pixlit-replay-${h})
  add_test(NAME fuzz-replay-${h}
           COMMAND pixlit-replay-${h} ${_fuzz_dir}/corpus/${h} ${_fuzz_dir}/crashers/${h})
  # A single allocation above 1100 MB is a finding: image_io.h bounds what a hostile file can
  # make the decoder allocate at 1 GiB (tools/fuzz.sh passes -malloc_limit_mb=1100 likewise).
  set_tests_properties(fuzz-replay-${h} PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=max_allocation_size_mb=1100:allocator_may_return_null=0:detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  # libFuzzer executable: clang only.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(pixlit-fuzz-${h} ${_src})
    target_compile_options(pixlit-fuzz-${h} PRIVATE -fsanitize=fuzzer)
    target_link_options(pixlit-fuzz-${h} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(pixlit-fuzz-${h} PRIVATE pixlit_fuzz_support ${_libs_${h}})
    add_dependencies(pixlit-fuzzers pixlit-fuzz-${h})
  endif()
endforeach()
