# AArch64 Linux (Cortex-A53; NEON is baseline), tests under qemu-aarch64.
# Debian 12: g++-aarch64-linux-gnu qemu-user.
#   cmake -S . -B build-x -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake
set(PIXLIT_CROSS_TRIPLE aarch64-linux-gnu)
set(PIXLIT_CROSS_PROCESSOR aarch64)
set(PIXLIT_CROSS_DEFAULT_CPU_FLAGS "-mcpu=cortex-a53")
set(PIXLIT_CROSS_QEMU qemu-aarch64)
set(PIXLIT_CROSS_DEFAULT_QEMU_CPU cortex-a53)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
