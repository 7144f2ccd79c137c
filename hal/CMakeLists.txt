add_library(bcu_hal_api INTERFACE)
target_include_directories(bcu_hal_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(BCU_PLATFORM STREQUAL "host")
  # Host backend: a bus object the lockstep simulator fills before each tick and reads after it.
  add_library(bcu_hal_host STATIC host/hal_host.cpp)
  target_include_directories(bcu_hal_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host)
  target_link_libraries(bcu_hal_host PUBLIC bcu_hal_api PRIVATE bcu_strict_flags)
endif()
