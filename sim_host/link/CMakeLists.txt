# Firmware links of the simulator runner: in-process host link and the QEMU processor-in-the-loop link.
# The default PIL image runs the same arithmetic as this build: the cortex-m4f image for float32, the cortex-m3
# image (mps2-an385) for the fixed-point build.
if(BCU_NUMERIC STREQUAL "fixed")
  set(bcu_pil_preset cortex-m3)
  set(bcu_pil_board an385)
else()
  set(bcu_pil_preset cortex-m4f)
  set(bcu_pil_board an386)
endif()
set(BCU_PIL_IMAGE_DEFAULT "${PROJECT_SOURCE_DIR}/build/${bcu_pil_preset}/hal/cortex_m/bcu_pil_${bcu_pil_board}.elf"
    CACHE FILEPATH "PIL image the PIL link starts by default (override at run time with BCU_PIL_IMAGE)")
set(BCU_PIL_UART_IMAGE_DEFAULT "${PROJECT_SOURCE_DIR}/build/${bcu_pil_preset}/hal/cortex_m/bcu_pil_uart_${bcu_pil_board}.elf"
    CACHE FILEPATH "PIL image using the UART transport")

# QEMU TCG plugin counting guest instructions between the tick markers (plain C, host compiler).
add_library(bcu_insn_count MODULE qemu_plugin/bcu_insn_count.c)
set_target_properties(bcu_insn_count PROPERTIES C_STANDARD 11 C_VISIBILITY_PRESET hidden PREFIX "lib")
target_compile_options(bcu_insn_count PRIVATE -Wall -Wextra -Werror)

add_library(sim_link STATIC host_link.cpp pil_link.cpp pil_options.cpp synthetic_sensors.cpp
  qemu_process.cpp pil_transport.cpp pil_protocol.cpp pil_fault_injection.cpp pil_timing_recorder.cpp)
target_include_directories(sim_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sim_link PUBLIC bcu_app bcu_hal_host bcu_link)
target_compile_definitions(sim_link PRIVATE
  BCU_PIL_DEFAULT_IMAGE="${BCU_PIL_IMAGE_DEFAULT}"
  BCU_PIL_DEFAULT_UART_IMAGE="${BCU_PIL_UART_IMAGE_DEFAULT}"
  BCU_PIL_DEFAULT_PLUGIN="$<TARGET_FILE:bcu_insn_count>")
add_dependencies(sim_link bcu_insn_count)
target_compile_options(sim_link PRIVATE -Wall -Wextra -Werror)

# Instruction-count run on the synthetic sequence, for tools/timing_report.py (and its budget check).
add_executable(bcu_pil_timing pil_timing_main.cpp)
target_link_libraries(bcu_pil_timing PRIVATE sim_link)
