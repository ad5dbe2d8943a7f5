# 32-bit Arm Linux, armv7-a hard-float with NEON (Cortex-A7), tests under qemu-arm.
# Debian armhf's baseline has no NEON (VFPv3-D16 only): -mfpu=neon-vfpv4 enables it (for
# A8/A9 use -mfpu=neon and PIXLIT_QEMU_CPU=cortex-a9). armv7 NEON flushes denormals to zero
# (not IEEE) and QEMU models that: NEON-vs-scalar float comparisons allow for it where a
# denormal reaches the kernel (tests/lighting/perpixel_isa_test.cpp).
# Debian 12: g++-arm-linux-gnueabihf qemu-user.
#   cmake -S . -B build-x -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabihf.cmake
set(PIXLIT_CROSS_TRIPLE arm-linux-gnueabihf)
set(PIXLIT_CROSS_PROCESSOR armv7-a)
set(PIXLIT_CROSS_DEFAULT_CPU_FLAGS "-march=armv7-a -mfpu=neon-vfpv4 -mfloat-abi=hard -mthumb")
# -fno-strict-aliasing: works around a GCC 12.2 wrong-code bug on this target (docs/ontarget.md,
# "armv7 findings"). At -O3 with NEON enabled, the scalar lane backend's bit casts (memcpy
# between the float and int32 lane arrays, simd_scalar.h) become an ldm/stm block copy on the
# stack, and the post-reload scheduler moves the vectorised load of the copy above the stm
# that writes it, so log2_lanes() read stale stack bytes: the scalar per-pixel float rungs were
# up to 247 steps off the reference and changed from run to run. Any of -fno-strict-aliasing,
# -fno-schedule-insns2 or -fno-tree-loop-vectorize removes it; the first is the one that
# targets the cause (a wrong no-alias answer) and costs the kernels nothing measurable.
set(PIXLIT_CROSS_EXTRA_FLAGS "-Wno-psabi -fno-strict-aliasing")
set(PIXLIT_CROSS_QEMU qemu-arm)
set(PIXLIT_CROSS_DEFAULT_QEMU_CPU cortex-a7)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
