# 32-bit Arm Linux, armv7-a hard-float with NEON (Cortex-A7), tests under qemu-arm.
# Debian armhf's baseline has no NEON (VFPv3-D16 only): -mfpu=neon-vfpv4 enables it (for
# A8/A9 use -mfpu=neon and PIXLIT_QEMU_CPU=cortex-a9). armv7 NEON flushes denormals to zero
# (not IEEE) and QEMU models that, so NEON-vs-scalar float comparisons need that tolerance.
# Debian 12: g++-arm-linux-gnueabihf qemu-user. No binfmt_misc is assumed: tests run through
# CMAKE_CROSSCOMPILING_EMULATOR, which ctest and add_test(COMMAND <target>) honour.
#   cmake -S . -B build-x -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabihf.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7-a)

set(CMAKE_C_COMPILER   arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(PIXLIT_CROSS_SYSROOT /usr/arm-linux-gnueabihf)   # Debian's multiarch cross libc

set(PIXLIT_CROSS_CPU_FLAGS "-march=armv7-a -mfpu=neon-vfpv4 -mfloat-abi=hard -mthumb" CACHE STRING "Target ISA flags (-mcpu/-march/-mfpu)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PIXLIT_CROSS_CPU_FLAGS PIXLIT_QEMU_CPU)
set(CMAKE_C_FLAGS_INIT   "${PIXLIT_CROSS_CPU_FLAGS} -Wno-psabi")
set(CMAKE_CXX_FLAGS_INIT "${PIXLIT_CROSS_CPU_FLAGS} -Wno-psabi")

# A real core rather than QEMU's default "max", so that an instruction the core lacks raises
# SIGILL instead of passing.
set(PIXLIT_QEMU_CPU "cortex-a7" CACHE STRING "qemu-arm -cpu model for running the tests")
find_program(PIXLIT_QEMU NAMES qemu-arm qemu-arm-static)
if(PIXLIT_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${PIXLIT_QEMU} -L ${PIXLIT_CROSS_SYSROOT} -cpu ${PIXLIT_QEMU_CPU})
endif()

# Target libraries from the cross sysroot, programs from the host. Header-only host packages
# (libglm-dev, doctest-dev, libstb-dev) still work: Debian's cross g++ searches /usr/include
# last, and PACKAGE mode BOTH finds their configs under /usr.
set(CMAKE_FIND_ROOT_PATH ${PIXLIT_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
