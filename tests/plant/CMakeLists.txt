# Unit and calibration tests of the host plant simulator.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(plant_tests
  test_friction.cpp
  test_brake_chain.cpp
  test_speedometer.cpp
  test_runway.cpp
  test_single_wheel.cpp
  test_aircraft.cpp
  test_touchdown.cpp
  test_exp_fma.cpp
  test_wheel_x4.cpp
  test_hydraulic_system.cpp
)
target_link_libraries(plant_tests PRIVATE sim_plant GTest::gtest_main)
target_compile_options(plant_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(plant_tests DISCOVERY_TIMEOUT 60)

# Not a test: the cost of one aircraft-plant tick (run it from a Release build).
add_executable(plant_bench plant_bench.cpp)
target_link_libraries(plant_bench PRIVATE sim_plant)
target_compile_options(plant_bench PRIVATE -Wall -Wextra)
