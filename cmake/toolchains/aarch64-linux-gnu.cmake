# AArch64 Linux (Cortex-A53; NEON is baseline), tests under qemu-aarch64.
# Debian 12: g++-aarch64-linux-gnu qemu-user. No binfmt_misc is assumed: tests run through
# CMAKE_CROSSCOMPILING_EMULATOR, which ctest and add_test(COMMAND <target>) honour.
#   cmake -S . -B build-x -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER   aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(PIXLIT_CROSS_SYSROOT /usr/aarch64-linux-gnu)   # Debian's multiarch cross libc

set(PIXLIT_CROSS_CPU_FLAGS "-mcpu=cortex-a53" CACHE STRING "Target ISA flags (-mcpu/-march/-mfpu)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PIXLIT_CROSS_CPU_FLAGS PIXLIT_QEMU_CPU)
set(CMAKE_C_FLAGS_INIT   "${PIXLIT_CROSS_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${PIXLIT_CROSS_CPU_FLAGS}")

# A real core rather than QEMU's default "max", so that an instruction the core lacks raises
# SIGILL instead of passing.
set(PIXLIT_QEMU_CPU "cortex-a53" CACHE STRING "qemu-aarch64 -cpu model for running the tests")
find_program(PIXLIT_QEMU NAMES qemu-aarch64 qemu-aarch64-static)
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
