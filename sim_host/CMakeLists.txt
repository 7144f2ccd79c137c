find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(plant)

add_library(sim_core STATIC
  scenario/ini_file.cpp
  scenario/scenario.cpp
  scenario/scenario_keys.cpp
  scenario/scenario_values.cpp
  scenario/crew_profile.cpp
  scenario/value_text.cpp
  scenario/fault_spec.cpp
  runner/metrics.cpp
  runner/landing_metrics.cpp
  runner/lockstep_runner.cpp
  runner/fault_injector.cpp
  runner/run_record.cpp
  runner/run_outputs.cpp
  runner/g7_format.cpp
  runner/trace_csv.cpp
  runner/trace_csv_writer.cpp
  runner/replace_file.cpp
  runner/child_process.cpp
  runner/out_dir.cpp
  runner/output_text.cpp
  runner/write_fault.cpp
)
target_include_directories(sim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sim_core PRIVATE -Wall -Wextra -ffp-contract=off)
target_link_libraries(sim_core PUBLIC sim_plant sim_link)

add_executable(bcu_sim bcu_sim_main.cpp)
target_compile_definitions(bcu_sim PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bcu_sim PRIVATE -Wall -Wextra)
target_link_libraries(bcu_sim PRIVATE sim_core)
# One process per run: a static image starts without relocating shared libraries (README, Speed).
if(NOT BCU_SANITIZE AND NOT BCU_COVERAGE)
  target_link_options(bcu_sim PRIVATE -static)
endif()

# Firmware links (host, PIL) used by the runner.
add_subdirectory(link)
