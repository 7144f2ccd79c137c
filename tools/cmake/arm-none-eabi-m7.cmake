# Cross toolchain: arm-none-eabi GCC for Cortex-M7 (QEMU mps2-an500). Single-precision FPU only (fpv5-sp-d16),
# so every float32 operation matches the Cortex-M4F build and the host bit for bit; double stays soft (and banned).
set(BCU_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-sp-d16 -mfloat-abi=hard")
set(BCU_BOARD "an500" CACHE STRING "Target board: an386 (MPS2 Cortex-M4F) or an500 (MPS2 Cortex-M7)")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
