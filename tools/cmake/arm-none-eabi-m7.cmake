# Cross toolchain: arm-none-eabi GCC for Cortex-M7 (QEMU mps2-an500). Single-precision FPU only (fpv5-sp-d16),
# so every float32 operation matches the Cortex-M4F build and the host bit for bit; double stays soft (and banned).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(BCU_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-sp-d16 -mfloat-abi=hard")
set(BCU_BOARD "an500" CACHE STRING "Target board: an386 (MPS2 Cortex-M4F) or an500 (MPS2 Cortex-M7)")
# -fstack-usage/-fcallgraph-info feed the worst-path stack gate (tools/gates/stack_usage.py).
set(BCU_ANALYSIS_FLAGS "-fstack-usage -fcallgraph-info=su")
set(CMAKE_C_FLAGS_INIT "${BCU_CPU_FLAGS} -ffunction-sections -fdata-sections ${BCU_ANALYSIS_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${BCU_CPU_FLAGS} -ffunction-sections -fdata-sections ${BCU_ANALYSIS_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${BCU_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
