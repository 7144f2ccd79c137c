find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(firmware_tests
  firmware/test_wheel_speed_estimator.cpp
  firmware/test_grip_observer.cpp
  firmware/test_slip_control.cpp
  firmware/test_speed_estimator.cpp
  firmware/test_bcu_core.cpp
)
target_link_libraries(firmware_tests PRIVATE bcu_firmware GTest::gtest_main)
gtest_discover_tests(firmware_tests PROPERTIES LABELS firmware)

add_executable(sim_tests
  sim/test_scenario_parser.cpp
  sim/test_metrics.cpp
  sim/test_closed_loop.cpp
  sim/test_aircraft_rto.cpp
)
target_link_libraries(sim_tests PRIVATE sim_core GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(sim_tests PROPERTIES LABELS sim)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plant/CMakeLists.txt)
  add_subdirectory(plant)
endif()

# Link codec and processor-in-the-loop tests (label pil).
add_subdirectory(pil)
