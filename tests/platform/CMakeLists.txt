# Platform tests. The lane test runs one body (simd_test_body.inl) per backend; each backend's
# TU gets its ISA's flags through pixlit_isa_source() and is left out when the build does not
# enable that ISA. The checks themselves (simd_test.cpp) are compiled for the baseline.
set(_pixlit_platform_test_sources
  platform_smoke_test.cpp
  simd_test.cpp
  simd_scalar_test.cpp
  simd_pair_test.cpp
  platform_sys_test.cpp
)
set(_pixlit_platform_test_libs "")
if(TARGET pixlit_platform_io)   # host builds with PIXLIT_HOST_IO
  list(APPEND _pixlit_platform_test_sources image_io_test.cpp)
  list(APPEND _pixlit_platform_test_libs pixlit::platform_io)
endif()
pixlit_add_test_suite(platform SOURCES ${_pixlit_platform_test_sources} LIBS ${_pixlit_platform_test_libs})
pixlit_isa_source(pixlit-tests-platform sse2 simd_sse2_test.cpp)
pixlit_isa_source(pixlit-tests-platform avx2 simd_avx2_test.cpp)
pixlit_isa_source(pixlit-tests-platform neon simd_neon_test.cpp)
pixlit_isa_source(pixlit-tests-platform sse2 simd_sse2x2_test.cpp)
pixlit_isa_source(pixlit-tests-platform avx2 simd_avx2x2_test.cpp)
pixlit_isa_source(pixlit-tests-platform neon simd_neonx2_test.cpp)
pixlit_isa_source(pixlit-tests-platform avx512 simd_avx512_test.cpp)

# The same binary with the ISA capped: the cpu test checks the cap, the lane test then runs
# only what the cap allows (and says so).
if(NOT PIXLIT_BARE_METAL)
  add_test(NAME platform_force_scalar COMMAND pixlit-tests-platform -tc=cpu*,lanes:*every*)
  set_tests_properties(platform_force_scalar PROPERTIES LABELS platform ENVIRONMENT PIXLIT_FORCE_ISA=scalar)
  if(PIXLIT_ENABLE_SSE2)
    add_test(NAME platform_force_sse2 COMMAND pixlit-tests-platform -tc=cpu*,lanes:*every*)
    set_tests_properties(platform_force_sse2 PROPERTIES LABELS platform ENVIRONMENT PIXLIT_FORCE_ISA=sse2)
  endif()
  # avx2 must now also exclude avx512; avx512 keeps avx2 and sse2 (platform_sys_test).
  if(PIXLIT_ENABLE_AVX2)
    add_test(NAME platform_force_avx2 COMMAND pixlit-tests-platform -tc=cpu*,lanes:*every*)
    set_tests_properties(platform_force_avx2 PROPERTIES LABELS platform ENVIRONMENT PIXLIT_FORCE_ISA=avx2)
  endif()
  if(PIXLIT_ENABLE_AVX512)
    add_test(NAME platform_force_avx512 COMMAND pixlit-tests-platform -tc=cpu*,lanes:*every*)
    set_tests_properties(platform_force_avx512 PROPERTIES LABELS platform ENVIRONMENT PIXLIT_FORCE_ISA=avx512)
  endif()
endif()
