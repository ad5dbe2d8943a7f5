# One doctest executable per module (pixlit-tests-<module>), registered as one ctest entry per
# binary: under an emulator the start-up cost would otherwise dominate.
find_package(doctest REQUIRED)

add_library(pixlit_test_support STATIC
  support/test_main.cpp
  support/image_compare.cpp
)
target_include_directories(pixlit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(pixlit_test_support PUBLIC pixlit::core doctest::doctest)
target_compile_definitions(pixlit_test_support PUBLIC
  PIXLIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(PIXLIT_BARE_METAL)
  target_compile_definitions(pixlit_test_support PUBLIC
    DOCTEST_CONFIG_NO_POSIX_SIGNALS DOCTEST_CONFIG_NO_MULTITHREADING)
endif()
pixlit_use_build_flags(pixlit_test_support)

# pixlit_add_test_suite(<module> SOURCES <files...> [LIBS <targets...>])
function(pixlit_add_test_suite module)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;LIBS")
  set(exe pixlit-tests-${module})
  add_executable(${exe} ${ARG_SOURCES})
  target_link_libraries(${exe} PRIVATE pixlit_test_support pixlit::${module} ${ARG_LIBS})
  if(PIXLIT_STARTUP_SOURCE)   # bare-metal board support, set by the toolchain file
    target_sources(${exe} PRIVATE ${PIXLIT_STARTUP_SOURCE})
  endif()
  pixlit_use_build_flags(${exe})
  add_test(NAME ${module} COMMAND ${exe})
  set_tests_properties(${module} PROPERTIES LABELS "${module}")
endfunction()

add_subdirectory(platform)
add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(lighting)
