# Cross toolchain: arm-none-eabi GCC for Cortex-M4 with single-precision FPU (QEMU mps2-an386).
set(BCU_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(BCU_BOARD "an386" CACHE STRING "Target board: an386 (MPS2 Cortex-M4F) or an500 (MPS2 Cortex-M7)")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
