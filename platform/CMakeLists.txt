# platform: ISA and OS layer. Host image I/O is a separate target (pixlit_platform_io) so a
# bare-metal build never sees stb or a filesystem.
pixlit_add_module(platform
  SOURCES
    src/cpu.cpp
    src/clock.cpp
)
target_include_directories(pixlit_platform PUBLIC
  $<BUILD_INTERFACE:${PIXLIT_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:include>)
if(PIXLIT_THREADS)
  find_package(Threads REQUIRED)
  target_sources(pixlit_platform PRIVATE src/threads.cpp)
  target_link_libraries(pixlit_platform PUBLIC Threads::Threads)
endif()

# Host image I/O: PNG via stb_image / stb_image_write (Debian libstb-dev, header-only use:
# the implementation is compiled in src/image_io.cpp, libstb itself is not linked). Depends
# on core for pixlit::Status; installed with the package when built.
if(PIXLIT_HOST_IO)
  include(CheckIncludeFileCXX)
  check_include_file_cxx("stb/stb_image.h" PIXLIT_HAVE_STB_ON_DEFAULT_PATH)
  set(_pixlit_stb_dir "")
  if(NOT PIXLIT_HAVE_STB_ON_DEFAULT_PATH)
    # Cross compilers often do not search the host's /usr/include; stb is plain C, so the
    # host copy works, added after the target's own system headers (-idirafter).
    find_path(PIXLIT_STB_INCLUDE_DIR stb/stb_image.h PATHS /usr/include /usr/local/include
              NO_CMAKE_FIND_ROOT_PATH)
    if(NOT PIXLIT_STB_INCLUDE_DIR)
      message(FATAL_ERROR "PIXLIT_HOST_IO needs stb_image (Debian: apt-get install libstb-dev), "
                          "or configure with -DPIXLIT_HOST_IO=OFF")
    endif()
    set(_pixlit_stb_dir ${PIXLIT_STB_INCLUDE_DIR})
  endif()
  pixlit_add_module(platform_io SOURCES src/image_io.cpp DEPENDS platform core)
  if(_pixlit_stb_dir)
    target_compile_options(pixlit_platform_io PRIVATE -idirafter ${_pixlit_stb_dir})
  endif()
endif()
