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
