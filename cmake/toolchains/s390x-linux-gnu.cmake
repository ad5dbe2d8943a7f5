# s390x Linux: 64-bit BIG-endian, tests under qemu-s390x. The cheapest check that pixel
# formats, texture decoding, checksums and file code are endian-correct.
# Debian 12: g++-s390x-linux-gnu qemu-user.
#   cmake -S . -B build-x -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/s390x-linux-gnu.cmake
set(PIXLIT_CROSS_TRIPLE s390x-linux-gnu)
set(PIXLIT_CROSS_PROCESSOR s390x)
set(PIXLIT_CROSS_DEFAULT_CPU_FLAGS "")
set(PIXLIT_CROSS_QEMU qemu-s390x)
set(PIXLIT_CROSS_DEFAULT_QEMU_CPU max)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
