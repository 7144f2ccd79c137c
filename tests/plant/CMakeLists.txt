# Unit and calibration tests of the host plant simulator.
add_executable(plant_tests
  test_friction.cpp
  test_brake_chain.cpp
  test_speedometer.cpp
  test_single_wheel.cpp
)
target_link_libraries(plant_tests PRIVATE sim_plant GTest::gtest_main)
target_compile_options(plant_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(plant_tests DISCOVERY_TIMEOUT 60)
