# All pixlit options, and the one place where they become definitions (the generated
# pixlit/config.h). Nothing here touches CMAKE_CXX_FLAGS.

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(_pixlit_bare_metal ON)
else()
  set(_pixlit_bare_metal OFF)
endif()

set(PIXLIT_SIMD "auto" CACHE STRING "SIMD kernels to compile: auto|scalar|sse2|avx2|neon")
set_property(CACHE PIXLIT_SIMD PROPERTY STRINGS auto scalar sse2 avx2 neon)

option(PIXLIT_BUILD_TESTS "Build the doctest suites" ${PROJECT_IS_TOP_LEVEL})
if(PROJECT_IS_TOP_LEVEL AND NOT _pixlit_bare_metal)
  set(_pixlit_host_tools ON)
else()
  set(_pixlit_host_tools OFF)
endif()
option(PIXLIT_BUILD_BENCH "Build the pixlit-bench-* executables" ${_pixlit_host_tools})
option(PIXLIT_BUILD_EXAMPLES "Build the demo and examples" ${_pixlit_host_tools})
option(PIXLIT_BUILD_TOOLS "Build host tools (mesh baker, diagnostics)" ${_pixlit_host_tools})
option(PIXLIT_INSTALL "Generate install and package rules" ${PROJECT_IS_TOP_LEVEL})
if(_pixlit_bare_metal)
  set(_pixlit_hosted OFF)
else()
  set(_pixlit_hosted ON)
endif()
option(PIXLIT_HOST_IO "Build host image I/O (stb_image, stb_image_write)" ${_pixlit_hosted})
option(PIXLIT_THREADS "Allow rendering tiles on several threads" ${_pixlit_hosted})
option(PIXLIT_STATS "Compile raster statistics counters" ON)
# The raster's depth pass has code specialised per depth function (less, lequal) on top of
# the generic one: faster on hosts, about 3x more depth-pass code. Off on bare metal, where
# flash counts more (docs/embedded.md has the sizes).
if(_pixlit_bare_metal)
  set(_pixlit_raster_specialize OFF)
else()
  set(_pixlit_raster_specialize ON)
endif()
option(PIXLIT_RASTER_SPECIALIZE "Raster depth pass specialised per depth function (speed over code size)" ${_pixlit_raster_specialize})
option(PIXLIT_WERROR "Treat warnings as errors" OFF)
set(PIXLIT_SANITIZE "" CACHE STRING "Sanitizers for every pixlit target, e.g. address,undefined")
# Extra options for the per-pixel kernel translation units only (lighting/CMakeLists.txt). The
# sanitize preset compiles them at -O0: under ASan a scalar kernel part took 249 s at -O1 and
# takes 44 s at -O0, and ASan checks every access at -O0 too. Only these: the raster shaders
# and the lane tests at -O0 made the raster and platform suites ten times slower.
set(PIXLIT_PERPIXEL_KERNEL_OPTIONS "" CACHE STRING "Extra compile options for the per-pixel kernel translation units, e.g. -O0")
# Extra options for the SIMD ones among them (kernel_sse2/avx2/avx512/neon and their parts), after
# PIXLIT_PERPIXEL_KERNEL_OPTIONS. Under ASan GCC 12 compiled an AVX2 kernel TU in 72 s at -O0
# and 42 s at -Og (-O1: 72), but the scalar kernel TU in 59 s at -O0 and 108 s at -Og: so the
# sanitize preset gives the SIMD kernels -Og and leaves the scalar ones at -O0.
set(PIXLIT_PERPIXEL_SIMD_KERNEL_OPTIONS "" CACHE STRING "Extra compile options for the SIMD per-pixel kernel translation units only, e.g. -Og")

# How the test suites run. A cross build runs them through CMAKE_CROSSCOMPILING_EMULATOR (set
# by the toolchain files in cmake/toolchains/); PIXLIT_TEST_EMULATOR does the same for a
# native build, e.g. "qemu-x86_64;-cpu;Nehalem" to hide AVX2 (the nehalem preset).
set(PIXLIT_TEST_EMULATOR "" CACHE STRING "Command list that runs each native test binary (e.g. qemu-x86_64;-cpu;Nehalem)")
set(PIXLIT_TEST_EXPECT_ISA "" CACHE STRING "If set, a ctest entry checks that best_isa() is this ISA on the test machine")
if(CMAKE_CROSSCOMPILING OR PIXLIT_TEST_EMULATOR)
  set(_pixlit_test_timeout 600)    # emulated: tens of times slower than native
else()
  set(_pixlit_test_timeout 300)
endif()
set(PIXLIT_TEST_TIMEOUT ${_pixlit_test_timeout} CACHE STRING "ctest TIMEOUT in seconds for each test binary")

# Which ISA kernels exist in this build. The scalar kernel is always compiled: it is the twin
# that every SIMD kernel is tested against.
set(PIXLIT_ENABLE_SSE2 OFF)
set(PIXLIT_ENABLE_AVX2 OFF)
set(PIXLIT_ENABLE_NEON OFF)
string(TOLOWER "${CMAKE_SYSTEM_PROCESSOR}" _pixlit_cpu)
if(_pixlit_cpu MATCHES "^(x86_64|amd64)$")
  set(_pixlit_x86 ON)
else()
  set(_pixlit_x86 OFF)
endif()
if(_pixlit_cpu MATCHES "^(aarch64|arm64)$")
  set(_pixlit_neon_baseline ON)
else()
  set(_pixlit_neon_baseline OFF)
endif()

if(PIXLIT_SIMD STREQUAL "auto")
  if(_pixlit_x86)
    set(PIXLIT_ENABLE_SSE2 ON)
    set(PIXLIT_ENABLE_AVX2 ON)
  elseif(_pixlit_neon_baseline)
    set(PIXLIT_ENABLE_NEON ON)
  else()
    # 32-bit Arm: NEON only when the compile flags enable it (checked in the header too).
    include(CheckCXXSourceCompiles)
    check_cxx_source_compiles("
      #if !defined(__ARM_NEON) && !defined(__ARM_NEON__)
      #error no neon
      #endif
      int main() { return 0; }" PIXLIT_HAVE_NEON_FLAGS)
    if(PIXLIT_HAVE_NEON_FLAGS)
      set(PIXLIT_ENABLE_NEON ON)
    endif()
  endif()
elseif(PIXLIT_SIMD STREQUAL "sse2")
  set(PIXLIT_ENABLE_SSE2 ON)
elseif(PIXLIT_SIMD STREQUAL "avx2")
  set(PIXLIT_ENABLE_SSE2 ON)
  set(PIXLIT_ENABLE_AVX2 ON)
elseif(PIXLIT_SIMD STREQUAL "neon")
  set(PIXLIT_ENABLE_NEON ON)
elseif(NOT PIXLIT_SIMD STREQUAL "scalar")
  message(FATAL_ERROR "PIXLIT_SIMD must be auto, scalar, sse2, avx2 or neon (got '${PIXLIT_SIMD}')")
endif()
if((PIXLIT_ENABLE_SSE2 OR PIXLIT_ENABLE_AVX2) AND NOT _pixlit_x86)
  message(FATAL_ERROR "PIXLIT_SIMD=${PIXLIT_SIMD} needs an x86-64 target")
endif()

# avx512 (cpu.h Isa::avx512): the per-pixel kernels in 16-lane AVX-512 vectors
# (simd_avx512.h; x86-64-v4: AVX-512 F, BW, DQ, VL), the same bytes as every other ISA
# (docs/per-pixel.md, "Eighteenth session"). Wherever AVX2 is on and the compiler takes the
# flags; PIXLIT_AVX512=OFF drops it (one more kernel copy to compile and link).
# -mprefer-vector-width=256 keeps auto-vectorised code at ymm width (the kernels' zmm
# operations are explicit); -ffp-contract=off (pixlit_build_flags) still forbids the FMA
# contractions that -mavx512f would allow.
option(PIXLIT_AVX512 "Compile the per-pixel kernels for x86-64-v4 (AVX-512 F/BW/DQ/VL) too, selected at run time" ON)
set(PIXLIT_AVX2_FLAGS -mavx2 -mpopcnt)
set(PIXLIT_AVX512_FLAGS ${PIXLIT_AVX2_FLAGS} -mavx512f -mavx512vl -mavx512bw -mavx512dq -mprefer-vector-width=256)
set(PIXLIT_ENABLE_AVX512 OFF)
if(PIXLIT_AVX512 AND PIXLIT_ENABLE_AVX2 AND NOT _pixlit_bare_metal)
  include(CheckCXXSourceCompiles)
  set(_pixlit_saved_required_flags "${CMAKE_REQUIRED_FLAGS}")
  string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${PIXLIT_AVX512_FLAGS}")
  check_cxx_source_compiles("
    #include <immintrin.h>
    #if !defined(__AVX512F__) || !defined(__AVX512VL__) || !defined(__AVX512BW__) || !defined(__AVX512DQ__)
    #error no avx512
    #endif
    int main() { __m256i a = _mm256_set1_epi32(1); return _mm256_cmpeq_epi32_mask(a, a) == 0xff ? 0 : 1; }"
    PIXLIT_HAVE_AVX512_FLAGS)
  set(CMAKE_REQUIRED_FLAGS "${_pixlit_saved_required_flags}")
  if(PIXLIT_HAVE_AVX512_FLAGS)
    set(PIXLIT_ENABLE_AVX512 ON)
  endif()
endif()

if(_pixlit_bare_metal AND PIXLIT_HOST_IO)
  message(FATAL_ERROR "PIXLIT_HOST_IO needs a hosted target")
endif()
if(_pixlit_bare_metal AND PIXLIT_THREADS)
  message(FATAL_ERROR "PIXLIT_THREADS needs a hosted target")
endif()

# Build flags shared by every pixlit target (library, tests, tools). It is linked as a
# BUILD_INTERFACE only, so it never leaks into an installed package.
add_library(pixlit_build_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pixlit_build_flags INTERFACE
    -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
    -Wnull-dereference
    $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor -Woverloaded-virtual>
    # Not -Wcast-align: it fires only on strict-alignment targets (32-bit Arm), on casts of
    # byte row pointers whose alignment validate() has already checked for the pixel format.
    # Float kernels must give the same results whether or not a contraction to FMA exists.
    -ffp-contract=off)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
    target_compile_options(pixlit_build_flags INTERFACE -Wno-psabi)
  endif()
  if(PIXLIT_WERROR)
    target_compile_options(pixlit_build_flags INTERFACE -Werror)
  endif()
  if(PIXLIT_SANITIZE)
    target_compile_options(pixlit_build_flags INTERFACE
      -fsanitize=${PIXLIT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(pixlit_build_flags INTERFACE -fsanitize=${PIXLIT_SANITIZE})
  endif()
endif()

# The library proper never needs exceptions or RTTI; it is always compiled without them so
# that a bare-metal user never finds out otherwise.
add_library(pixlit_library_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pixlit_library_flags INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND PIXLIT_ENABLE_NEON AND NOT _pixlit_neon_baseline)
  # 32-bit Arm with NEON: GCC 12.2 miscompiles the scalar lane backend's memcpy bit casts at
  # -O3 (docs/ontarget.md, "armv7 findings"); -fno-strict-aliasing avoids it. Here, not only
  # in our toolchain file, so that a user's own armv7 toolchain gets it too.
  target_compile_options(pixlit_library_flags INTERFACE -fno-strict-aliasing)
endif()
if(_pixlit_bare_metal)
  # No threads on bare metal, so function-local statics need no thread-safe guard: the guard
  # (__cxa_guard_acquire) would pull about 4 KiB of libstdc++ exception support into the app.
  target_compile_options(pixlit_library_flags INTERFACE -ffunction-sections -fdata-sections
    $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics>)
endif()

set(PIXLIT_BARE_METAL ${_pixlit_bare_metal})
set(PIXLIT_X86 ${_pixlit_x86})

message(STATUS "pixlit: SIMD=${PIXLIT_SIMD} (sse2=${PIXLIT_ENABLE_SSE2} avx2=${PIXLIT_ENABLE_AVX2} avx512=${PIXLIT_ENABLE_AVX512} "
               "neon=${PIXLIT_ENABLE_NEON}) host_io=${PIXLIT_HOST_IO} threads=${PIXLIT_THREADS} "
               "bare_metal=${PIXLIT_BARE_METAL} tests=${PIXLIT_BUILD_TESTS}")
