# Shared body of the Linux cross toolchains (aarch64, armv7-a hard-float, s390x). The including
# file sets PIXLIT_CROSS_TRIPLE, PIXLIT_CROSS_PROCESSOR, PIXLIT_CROSS_DEFAULT_CPU_FLAGS,
# PIXLIT_CROSS_QEMU (program name) and PIXLIT_CROSS_DEFAULT_QEMU_CPU, optionally
# PIXLIT_CROSS_EXTRA_FLAGS. No binfmt_misc is assumed: tests run through
# CMAKE_CROSSCOMPILING_EMULATOR, which ctest and add_test(COMMAND <target>) honour.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${PIXLIT_CROSS_PROCESSOR})

set(CMAKE_C_COMPILER   ${PIXLIT_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${PIXLIT_CROSS_TRIPLE}-g++)
set(PIXLIT_CROSS_SYSROOT /usr/${PIXLIT_CROSS_TRIPLE})   # Debian's multiarch cross libc

set(PIXLIT_CROSS_CPU_FLAGS "${PIXLIT_CROSS_DEFAULT_CPU_FLAGS}" CACHE STRING
    "Target ISA flags (-mcpu/-march/-mfpu)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PIXLIT_CROSS_CPU_FLAGS PIXLIT_QEMU_CPU)
set(CMAKE_C_FLAGS_INIT   "${PIXLIT_CROSS_CPU_FLAGS} ${PIXLIT_CROSS_EXTRA_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${PIXLIT_CROSS_CPU_FLAGS} ${PIXLIT_CROSS_EXTRA_FLAGS}")

# A real core rather than QEMU's default "max" where one exists, so that an instruction the
# core lacks raises SIGILL instead of passing.
set(PIXLIT_QEMU_CPU "${PIXLIT_CROSS_DEFAULT_QEMU_CPU}" CACHE STRING
    "${PIXLIT_CROSS_QEMU} -cpu model for running the tests")
find_program(PIXLIT_QEMU NAMES ${PIXLIT_CROSS_QEMU} ${PIXLIT_CROSS_QEMU}-static)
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
