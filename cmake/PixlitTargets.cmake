# Helpers that give every module the same shape: a static library pixlit_<name> with the
# alias pixlit::<name>, public headers under <name>/include/pixlit/<name>/, and only the
# include roots of the modules it depends on.

set(PIXLIT_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
foreach(_flag PIXLIT_ENABLE_SSE2 PIXLIT_ENABLE_AVX2 PIXLIT_ENABLE_AVX512 PIXLIT_ENABLE_NEON PIXLIT_HOST_IO
              PIXLIT_THREADS PIXLIT_STATS PIXLIT_BARE_METAL PIXLIT_RASTER_SPECIALIZE)
  if(${_flag})
    set(${_flag}_01 1)
  else()
    set(${_flag}_01 0)
  endif()
endforeach()
configure_file(${CMAKE_CURRENT_LIST_DIR}/config.h.in
               ${PIXLIT_GENERATED_INCLUDE_DIR}/pixlit/config.h @ONLY)

# pixlit_add_module(<name> SOURCES <files...> [DEPENDS <module names...>] [PUBLIC_LIBS ...])
function(pixlit_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;DEPENDS;PUBLIC_LIBS")
  set(target pixlit_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(pixlit::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME pixlit_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  foreach(dep IN LISTS ARG_DEPENDS)
    target_link_libraries(${target} PUBLIC pixlit_${dep})
  endforeach()
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS})
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:pixlit_build_flags>
                                          $<BUILD_INTERFACE:pixlit_library_flags>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_property(GLOBAL APPEND PROPERTY PIXLIT_MODULE_TARGETS ${target})
endfunction()

# pixlit_isa_source(<target> <isa> <file>): compiles one translation unit of a kernel for one
# ISA, with that ISA's flags on that file only. Files for ISAs this build does not enable are
# left out, so the dispatch tables only list kernels that exist.
function(pixlit_isa_source target isa file)
  if(isa STREQUAL "scalar")
    target_sources(${target} PRIVATE ${file})
  elseif(isa STREQUAL "sse2")
    if(PIXLIT_ENABLE_SSE2)
      target_sources(${target} PRIVATE ${file})
    endif()
  elseif(isa STREQUAL "avx2" OR isa STREQUAL "avx512")
    string(TOUPPER "${isa}" _pixlit_isa)
    if(PIXLIT_ENABLE_${_pixlit_isa})
      target_sources(${target} PRIVATE ${file})
      set_source_files_properties(${file} TARGET_DIRECTORY ${target}
                                  PROPERTIES COMPILE_OPTIONS "${PIXLIT_${_pixlit_isa}_FLAGS}")
    endif()
  elseif(isa STREQUAL "neon")
    if(PIXLIT_ENABLE_NEON)
      target_sources(${target} PRIVATE ${file})
    endif()
  else()
    message(FATAL_ERROR "pixlit_isa_source: unknown ISA '${isa}'")
  endif()
endfunction()

# pixlit_use_build_flags(<target>): warnings and sanitizers for tests, benches and tools.
function(pixlit_use_build_flags target)
  target_link_libraries(${target} PRIVATE pixlit_build_flags)
endfunction()

# pixlit_find_osmesa(<what>): PIXLIT_OSMESA_FOUND in the caller's scope (and the cache entries
# PIXLIT_OSMESA_INCLUDE_DIR, PIXLIT_OSMESA_LIBRARY) where a host build finds Mesa's offscreen
# library, for the targets that compare with Mesa (tests/conformance, bench/llvmpipe); not
# when cross compiling or bare metal, where there is no Mesa to run. Otherwise a status line
# says that <what> is not built.
function(pixlit_find_osmesa what)
  set(PIXLIT_OSMESA_FOUND OFF PARENT_SCOPE)
  if(CMAKE_CROSSCOMPILING OR PIXLIT_BARE_METAL OR NOT PIXLIT_HOST_IO)
    return()
  endif()
  find_path(PIXLIT_OSMESA_INCLUDE_DIR GL/osmesa.h)
  find_library(PIXLIT_OSMESA_LIBRARY OSMesa)
  if(NOT PIXLIT_OSMESA_INCLUDE_DIR OR NOT PIXLIT_OSMESA_LIBRARY)
    message(STATUS "pixlit: OSMesa not found, ${what} not built (apt-get install libosmesa6-dev)")
    return()
  endif()
  set(PIXLIT_OSMESA_FOUND ON PARENT_SCOPE)
endfunction()
