# Footprint apps: minimal bare-metal programs that use one configuration of pixlit, linked
# with --gc-sections, so that their size minus the baseline app's is what that configuration
# costs in flash and RAM. pixlit comes in through add_subdirectory (tests off), as an embedded
# application would take it. Driven by tools/footprint/footprint.sh; configure with the
# bare-metal toolchain (cmake/toolchains/arm-none-eabi.cmake).
# An app lists the headers it needs in a "// footprint-requires: <header>..." line; apps whose
# headers do not exist yet in this checkout are skipped (and reported as missing). The
# pixlit_<module> library targets are built one by one by footprint.sh for the per-module table.
cmake_minimum_required(VERSION 3.25)
project(pixlit_footprint LANGUAGES C CXX)
set(PIXLIT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. CACHE PATH "pixlit source tree")
add_subdirectory(${PIXLIT_SOURCE_DIR} pixlit EXCLUDE_FROM_ALL)

if(NOT PIXLIT_STARTUP_SOURCE)
  message(FATAL_ERROR "footprint: configure with cmake/toolchains/arm-none-eabi.cmake")
endif()
add_library(footprint_startup OBJECT ${PIXLIT_STARTUP_SOURCE})

set(_skipped "")
file(GLOB _apps CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
foreach(_src IN LISTS _apps)
  get_filename_component(_name ${_src} NAME_WE)
  file(STRINGS ${_src} _req REGEX "^// footprint-requires:")
  set(_ok ON)
  if(_req)
    string(REGEX REPLACE "^// footprint-requires:[ ]*" "" _req "${_req}")
    separate_arguments(_req)
    foreach(_h IN LISTS _req)
      set(_found OFF)
      foreach(_m platform core raster lighting)
        if(EXISTS ${PIXLIT_SOURCE_DIR}/${_m}/include/${_h})
          set(_found ON)
        endif()
      endforeach()
      if(NOT _found)
        set(_ok OFF)
        list(APPEND _skipped "${_name}(needs ${_h})")
      endif()
    endforeach()
  endif()
  if(NOT _ok)
    continue()
  endif()
  # "// footprint-links: raster" links only those modules (default: pixlit::pixlit), so an app
  # measures what it uses and builds even while another module does not.
  file(STRINGS ${_src} _links REGEX "^// footprint-links:")
  set(_libs pixlit::pixlit)
  if(_links)
    string(REGEX REPLACE "^// footprint-links:[ ]*" "" _links "${_links}")
    separate_arguments(_links)
    list(TRANSFORM _links PREPEND "pixlit::" OUTPUT_VARIABLE _libs)
    list(REMOVE_ITEM _libs pixlit::none)
  endif()
  add_executable(fp-${_name} ${_src})
  target_link_libraries(fp-${_name} PRIVATE ${_libs} footprint_startup)
  target_compile_options(fp-${_name} PRIVATE -fno-exceptions -fno-rtti)
  target_link_options(fp-${_name} PRIVATE
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fp-${_name}.map -Wl,--print-memory-usage)
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/skipped.txt "${_skipped}\n")
