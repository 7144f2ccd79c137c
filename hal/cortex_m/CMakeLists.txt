# Cortex-M target: startup, target HAL and the images of one board (BCU_BOARD, set by the preset/toolchain file).
#   bcu_pil_<board>.elf       PIL mode, paced by host frames over semihosting FIFOs (fast, default)
#   bcu_pil_uart_<board>.elf  PIL mode over the CMSDK UART0 driver (realistic, slow)
#   bcu_rt_<board>.elf        real-time mode, paced by the 7 ms SysTick interrupt
set(BCU_BOARD "an386" CACHE STRING "Target board: an386 (MPS2 Cortex-M4F) or an500 (MPS2 Cortex-M7)")
set_property(CACHE BCU_BOARD PROPERTY STRINGS an386 an500)
set(board_dir ${CMAKE_CURRENT_SOURCE_DIR}/mps2_${BCU_BOARD})
if(NOT EXISTS ${board_dir}/board.hpp)
  message(FATAL_ERROR "Unknown BCU_BOARD '${BCU_BOARD}' (expected an386 or an500)")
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
