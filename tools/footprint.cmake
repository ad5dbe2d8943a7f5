# Footprint report for the Cortex-M4F build of the library (-Os and -O2): per module, per
# linked configuration, strip versus whole-frame RAM. Needs the arm-none-eabi toolchain
# (gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib); runs the apps
# under qemu-system-arm when it is installed.
#   cmake --build build --target pixlit-footprint
find_program(PIXLIT_ARM_NONE_EABI_GXX arm-none-eabi-g++)
if(PIXLIT_ARM_NONE_EABI_GXX)
  add_custom_target(pixlit-footprint
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/footprint/footprint.sh ${PROJECT_BINARY_DIR}/footprint
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "pixlit footprint report (Cortex-M4F, -Os and -O2)")
endif()
