add_library(bcu_hal_api INTERFACE)
target_include_directories(bcu_hal_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(BCU_PLATFORM STREQUAL "host")
  # Host backend: a bus object the lockstep simulator fills before each tick and reads after it.
  add_library(bcu_hal_host STATIC host/hal_host.cpp)
  target_include_directories(bcu_hal_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host)
  target_link_libraries(bcu_hal_host PUBLIC bcu_hal_api PRIVATE bcu_strict_flags)
endif()

# Processor-in-the-loop frame codec: the same source on the host (sim_host/link) and on the target PIL loop,
# built with the firmware flags on both. Include as "link/link_frame.hpp".
add_library(bcu_link STATIC link/link_frame.cpp)
target_include_directories(bcu_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bcu_link PUBLIC bcu_hal_api bcu_common PRIVATE bcu_strict_flags)

if(BCU_PLATFORM STREQUAL "cortex-m")
  # Cortex-M target HAL, startup, linker scripts and the PIL / real-time images of board BCU_BOARD.
  add_subdirectory(cortex_m)
endif()
