# 32-bit Arm Linux, armv7-a hard-float with NEON (Cortex-A7), tests under qemu-arm.
# Debian armhf's baseline has no NEON (VFPv3-D16 only): -mfpu=neon-vfpv4 enables it (for
# A8/A9 use -mfpu=neon and PIXLIT_QEMU_CPU=cortex-a9). armv7 NEON flushes denormals to zero
# (not IEEE) and QEMU models that, so NEON-vs-scalar float comparisons need that tolerance.
# Debian 12: g++-arm-linux-gnueabihf qemu-user.
#   cmake -S . -B build-x -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabihf.cmake
set(PIXLIT_CROSS_TRIPLE arm-linux-gnueabihf)
set(PIXLIT_CROSS_PROCESSOR armv7-a)
set(PIXLIT_CROSS_DEFAULT_CPU_FLAGS "-march=armv7-a -mfpu=neon-vfpv4 -mfloat-abi=hard -mthumb")
set(PIXLIT_CROSS_EXTRA_FLAGS "-Wno-psabi")
set(PIXLIT_CROSS_QEMU qemu-arm)
set(PIXLIT_CROSS_DEFAULT_QEMU_CPU cortex-a7)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
