# Bare-metal Cortex-M (no OS): arm-none-eabi GCC, newlib with rdimon semihosting. Test
# executables run under qemu-system-arm on an MPS2 board model.
# Debian 12: gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
#            qemu-system-arm (the last only to run the tests)
#   cmake -S . -B build-m4f -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi.cmake
#         -DPIXLIT_MCU=cortex-m4f        (or use the presets: cmake --workflow --preset cortex-m4f)
# PIXLIT_MCU is read at the first configure only: use one build directory per core.
#
#   PIXLIT_MCU       flags                                               QEMU board   RAM base
#   cortex-m0plus    -mcpu=cortex-m0plus -mfloat-abi=soft                (none: build only)
#   cortex-m3        -mcpu=cortex-m3 -mfloat-abi=soft                    mps2-an385   0x21000000
#   cortex-m4f       -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard  mps2-an386   0x21000000
#   cortex-m7        -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard     mps2-an500   0x60000000
#   cortex-m33       -mcpu=cortex-m33 -mfpu=fpv5-sp-d16 -mfloat-abi=hard mps2-an505   0x80000000
# For another core, set PIXLIT_MCU=custom and PIXLIT_MCU_FLAGS; tests then build but have no
# runner unless PIXLIT_MPS2_MACHINE names a QEMU board with the same memory map.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(PIXLIT_MCU cortex-m4f CACHE STRING "Cortex-M core: cortex-m0plus|cortex-m3|cortex-m4f|cortex-m7|cortex-m33|custom")
set_property(CACHE PIXLIT_MCU PROPERTY STRINGS cortex-m0plus cortex-m3 cortex-m4f cortex-m7 cortex-m33 custom)
set(PIXLIT_MCU_FLAGS "" CACHE STRING "Compiler flags for PIXLIT_MCU=custom")
set(PIXLIT_MPS2_MACHINE "" CACHE STRING "QEMU machine for PIXLIT_MCU=custom (empty: no runner)")
# try_compile() projects re-read this file: hand the choice on to them.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PIXLIT_MCU PIXLIT_MCU_FLAGS PIXLIT_MPS2_MACHINE)

set(_pixlit_code_base 0x00000000)
set(_pixlit_ram_base 0x21000000)
set(_pixlit_machine "")
if(PIXLIT_MCU STREQUAL "cortex-m0plus")
  set(_pixlit_cpu "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
elseif(PIXLIT_MCU STREQUAL "cortex-m3")
  set(_pixlit_cpu "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
  set(_pixlit_machine mps2-an385)
elseif(PIXLIT_MCU STREQUAL "cortex-m4f")
  set(_pixlit_cpu "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
  set(_pixlit_machine mps2-an386)
elseif(PIXLIT_MCU STREQUAL "cortex-m7")
  set(_pixlit_cpu "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
  set(_pixlit_machine mps2-an500)
  set(_pixlit_ram_base 0x60000000)
elseif(PIXLIT_MCU STREQUAL "cortex-m33")     # boots in the Secure state: code at the S alias
  set(_pixlit_cpu "-mcpu=cortex-m33 -mthumb -mfpu=fpv5-sp-d16 -mfloat-abi=hard")
  set(_pixlit_machine mps2-an505)
  set(_pixlit_ram_base 0x80000000)
  set(_pixlit_code_base 0x10000000)
elseif(PIXLIT_MCU STREQUAL "custom")
  if(NOT PIXLIT_MCU_FLAGS)
    message(FATAL_ERROR "PIXLIT_MCU=custom needs PIXLIT_MCU_FLAGS, e.g. -mcpu=cortex-m55 -mthumb")
  endif()
  set(_pixlit_cpu "${PIXLIT_MCU_FLAGS}")
  set(_pixlit_machine "${PIXLIT_MPS2_MACHINE}")
else()
  message(FATAL_ERROR "PIXLIT_MCU must be cortex-m0plus, cortex-m3, cortex-m4f, cortex-m7, cortex-m33 or custom")
endif()

set(CMAKE_C_COMPILER   arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No start-up code during CMake's compiler checks: compile them as static libraries.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# -idirafter /usr/include: arm-none-eabi-gcc does not search /usr/include, where the
# header-only packages libglm-dev and doctest-dev live. Searching it after newlib's headers
# finds them without glibc's headers shadowing newlib's (never -I/-isystem /usr/include), and
# CMake then drops the -isystem /usr/include that glm::glm and doctest::doctest carry.
# -Wno-psabi: GCC 7.1 ABI-change notes that libstdc++ and doctest trigger on 32-bit Arm.
set(_pixlit_common "${_pixlit_cpu} -ffunction-sections -fdata-sections -idirafter /usr/include")
set(CMAKE_C_FLAGS_INIT   "${_pixlit_common}")
set(CMAKE_CXX_FLAGS_INIT "${_pixlit_common} -Wno-psabi")
set(CMAKE_ASM_FLAGS_INIT "${_pixlit_cpu}")

# Board support for executables (tests, the footprint app): linker script, start-up code and
# semihosting runner under cmake/boards/mps2/. rdimon.specs gives stdio, argv, clock and the
# exit status over semihosting. Not nano.specs: its libstdc++ cannot throw (a failing doctest
# REQUIRE would end the whole run) and its printf has no %f. --gc-sections also drops
# std::random_device, which would need a getentropy() that librdimon lacks.
set(PIXLIT_BOARD_DIR ${CMAKE_CURRENT_LIST_DIR}/../boards/mps2)
get_filename_component(PIXLIT_BOARD_DIR "${PIXLIT_BOARD_DIR}" ABSOLUTE)
set(PIXLIT_STARTUP_SOURCE ${PIXLIT_BOARD_DIR}/startup.c)
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "--specs=rdimon.specs -T${PIXLIT_BOARD_DIR}/mps2.ld -Wl,--defsym=__ram_base=${_pixlit_ram_base} -Wl,--defsym=__code_base=${_pixlit_code_base} -Wl,--gc-sections -Wl,--no-warn-rwx-segments")
set(CMAKE_EXECUTABLE_SUFFIX_C   .elf)
set(CMAKE_EXECUTABLE_SUFFIX_CXX .elf)

if(_pixlit_machine)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${PIXLIT_BOARD_DIR}/run-mps2.sh -M ${_pixlit_machine})
endif()

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# BOTH: the header-only glm and doctest package configs come from the host's /usr.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
