# Development tools and benchmarks (host only).
add_executable(bcu_tune bcu_tune.cpp)
target_link_libraries(bcu_tune PRIVATE sim_core)

add_executable(bcu_table1 bcu_table1.cpp)
target_compile_definitions(bcu_table1 PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bcu_table1 PRIVATE sim_core)

find_package(benchmark REQUIRED)
add_executable(bench_sim_speed bench_sim_speed.cpp)
target_compile_definitions(bench_sim_speed PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_sim_speed PRIVATE sim_core benchmark::benchmark)

# Text views of the firmware parameter table: bcu_tune --list and the generated firmware/config/PARAMETERS.md.
add_library(param_text STATIC param_text.cpp)
target_include_directories(param_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(param_text PUBLIC bcu_firmware)
target_link_libraries(bcu_tune PRIVATE param_text)
add_executable(param_doc param_doc.cpp)
target_link_libraries(param_doc PRIVATE param_text)
add_custom_target(parameters_md COMMAND param_doc ${PROJECT_SOURCE_DIR}/firmware/config/PARAMETERS.md
                  COMMENT "Regenerating firmware/config/PARAMETERS.md from the parameter table")
# The float build writes the table (the fixed-point build prints its constants after the Q31.32 fold).
if(NOT BCU_NUMERIC STREQUAL "fixed")
  add_test(NAME parameters_md_fresh
           COMMAND sh -c "$0 > \"$1\" && cmp -s \"$1\" \"$2\" || { echo 'firmware/config/PARAMETERS.md is stale: cmake --build --preset host --target parameters_md'; exit 1; }"
                   $<TARGET_FILE:param_doc> ${CMAKE_CURRENT_BINARY_DIR}/PARAMETERS.md.now
                   ${PROJECT_SOURCE_DIR}/firmware/config/PARAMETERS.md)
  set_tests_properties(parameters_md_fresh PROPERTIES LABELS "gate")
endif()
# Campaigns: many runs over an envelope, on worker processes, sharded over machines (tools/campaign/).
add_library(param_overrides STATIC param_overrides.cpp)
target_include_directories(param_overrides PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(param_overrides PUBLIC bcu_firmware)
add_library(campaign_core STATIC
  campaign/campaign_rng.cpp campaign/campaign_format.cpp campaign/campaign_spec.cpp campaign/campaign_sampler.cpp
  campaign/campaign_run.cpp campaign/campaign_pool.cpp campaign/campaign_table.cpp campaign/campaign_stats.cpp
  campaign/campaign_outputs.cpp campaign/campaign_generator_check.cpp campaign/campaign_row_check.cpp
  campaign/campaign_console.cpp
  campaign/campaign_landing_draw.cpp campaign/campaign_landing_stats.cpp)
target_include_directories(campaign_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/campaign)
target_compile_options(campaign_core PRIVATE -Wall -Wextra -ffp-contract=off)
target_compile_definitions(campaign_core PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(campaign_core PUBLIC sim_core param_overrides)
add_executable(bcu_campaign campaign/bcu_campaign_main.cpp)
target_compile_options(bcu_campaign PRIVATE -Wall -Wextra)
target_link_libraries(bcu_campaign PRIVATE campaign_core)
