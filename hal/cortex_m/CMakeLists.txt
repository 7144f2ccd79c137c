# Cortex-M target: startup, target HAL and the images of one board (BCU_BOARD, set by the preset/toolchain file).
#   bcu_pil_<board>.elf       PIL mode, paced by host frames over semihosting FIFOs (fast, default)
#   bcu_pil_uart_<board>.elf  PIL mode over the CMSDK UART0 driver (realistic, slow)
#   bcu_rt_<board>.elf        real-time mode, paced by the 7 ms SysTick interrupt
set(BCU_BOARD "an386" CACHE STRING "Target board: an386 (MPS2 Cortex-M4F), an500 (MPS2 Cortex-M7) or an385 (MPS2 Cortex-M3)")
set_property(CACHE BCU_BOARD PROPERTY STRINGS an386 an500 an385)
set(board_dir ${CMAKE_CURRENT_SOURCE_DIR}/mps2_${BCU_BOARD})
if(NOT EXISTS ${board_dir}/board.hpp)
  message(FATAL_ERROR "Unknown BCU_BOARD '${BCU_BOARD}' (expected an386, an500 or an385)")
endif()
if(BCU_BOARD STREQUAL "an385" AND NOT BCU_NUMERIC STREQUAL "fixed")
  message(FATAL_ERROR "BCU_BOARD an385 (Cortex-M3, no FPU) runs the fixed-point build only: BCU_NUMERIC=fixed")
endif()

add_library(bcu_hal_cortex_m STATIC
  common/startup.cpp
  common/hal_cortex_m.cpp
  common/semihosting.cpp
  common/uart_cmsdk.cpp
)
target_include_directories(bcu_hal_cortex_m PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common ${board_dir})
target_link_libraries(bcu_hal_cortex_m PUBLIC bcu_hal_api PRIVATE bcu_strict_flags)

# Heap use is a link error: every allocator entry point is wrapped and no wrapper exists.
set(bcu_no_heap_symbols malloc free calloc realloc _malloc_r _free_r _calloc_r _realloc_r _sbrk _sbrk_r
    _Znwj _Znaj _ZdlPv _ZdaPv _ZdlPvj _ZdaPvj _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t)
set(bcu_wrap_flags "")
foreach(sym IN LISTS bcu_no_heap_symbols)
  list(APPEND bcu_wrap_flags "-Wl,--wrap=${sym}")
endforeach()

function(bcu_add_image name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE bcu_app bcu_hal_cortex_m bcu_link bcu_strict_flags)
  target_link_options(${name} PRIVATE
    -nostartfiles --specs=nano.specs
    -L${board_dir} -L${CMAKE_CURRENT_SOURCE_DIR}/common -T${board_dir}/memory.ld
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map -Wl,--print-memory-usage
    ${bcu_wrap_flags})
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${board_dir}/memory.ld ${CMAKE_CURRENT_SOURCE_DIR}/common/sections.ld)
endfunction()

bcu_add_image(bcu_pil_${BCU_BOARD} common/pil_main.cpp common/transport_semihost.cpp)
bcu_add_image(bcu_pil_uart_${BCU_BOARD} common/pil_main.cpp common/transport_uart.cpp)
bcu_add_image(bcu_rt_${BCU_BOARD} common/rt_main.cpp)

# Embedded gates and QEMU smoke tests of this board's images: ctest --test-dir build/<preset>
set(bcu_lib_ci_dirs ${PROJECT_BINARY_DIR}/firmware ${PROJECT_BINARY_DIR}/hal/CMakeFiles
    ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/bcu_hal_cortex_m.dir)
# The FPU-less Cortex-M3 (fixed-point build): its own budgets (8-byte Real, 64-bit integer arithmetic) and the
# gate that no soft-float routine at all is linked.
set(bcu_gate_env "")
if(BCU_BOARD STREQUAL "an385")
  set(bcu_gate_env env BCU_GATE_BUDGETS=${PROJECT_SOURCE_DIR}/tools/gates/budgets_an385.txt BCU_GATE_NO_SOFT_FLOAT=1)
endif()
foreach(image bcu_pil_${BCU_BOARD} bcu_pil_uart_${BCU_BOARD} bcu_rt_${BCU_BOARD})
  add_test(NAME gate_${image}
    COMMAND ${bcu_gate_env} sh ${PROJECT_SOURCE_DIR}/tools/gates/check_image.sh $<TARGET_FILE:${image}>
            ${bcu_lib_ci_dirs} ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${image}.dir
            --isr Default_Handler --isr SysTick_Handler)
  set_tests_properties(gate_${image} PROPERTIES LABELS "gate")
endforeach()
add_test(NAME rt_smoke_${BCU_BOARD}
  COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/rt_smoke.sh $<TARGET_FILE:bcu_rt_${BCU_BOARD}> mps2-${BCU_BOARD})
set_tests_properties(rt_smoke_${BCU_BOARD} PROPERTIES LABELS "qemu" SKIP_RETURN_CODE 77 TIMEOUT 60)

# Gate self-tests: the image gate must FAIL on planted violations (objects built here with the cross compiler)
# and the stack gate must fail with the budget one byte below the measured worst path of the PIL image.
add_test(NAME gate_selftest_symbols
  COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/gate_selftest.sh symbols ${CMAKE_CXX_COMPILER} "${BCU_CPU_FLAGS}")
add_test(NAME gate_selftest_stack_${BCU_BOARD}
  COMMAND ${bcu_gate_env} sh ${PROJECT_SOURCE_DIR}/tools/gates/gate_selftest.sh stack $<TARGET_FILE:bcu_pil_${BCU_BOARD}>
          ${bcu_lib_ci_dirs} ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/bcu_pil_${BCU_BOARD}.dir
          --isr Default_Handler --isr SysTick_Handler)
set_tests_properties(gate_selftest_symbols gate_selftest_stack_${BCU_BOARD} PROPERTIES LABELS "gate")
