# Cross toolchain: arm-none-eabi GCC for Cortex-M3 (QEMU mps2-an385): no FPU, soft-float ABI. For the fixed-point
# build only: every float operation would be a libgcc call, so the firmware built with it must link none
# (tests/common/fixed_q_m3_check.sh reads BCU_CPU_FLAGS from this file). The cortex-m3 preset builds
# the firmware on its fixed-point Real (preset cortex-m3, firmware/common/FIXED_POINT.md).
set(BCU_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(BCU_BOARD "an385" CACHE STRING "Target board: an385 (MPS2 Cortex-M3)")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
