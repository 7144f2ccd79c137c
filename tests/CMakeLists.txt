find_package(GTest REQUIRED)
include(GoogleTest)

if(NOT BCU_NUMERIC STREQUAL "fixed")   # float-only: the unit tests compare Real with float literals (gtest)
add_executable(firmware_tests
  common/test_mat2.cpp
  config/test_bcu_params.cpp
  config/test_param_table.cpp
  sensing/test_wheel_speed_estimator.cpp
  estimation/test_grip_observer.cpp
  estimation/test_grip_momentum.cpp
  estimation/test_aircraft_speed_estimator.cpp
  estimation/test_reference_probe.cpp
  estimation/test_linear_tyre_anchor.cpp
  control/test_slip_pi.cpp
  control/test_ndi_release.cpp
  control/test_law_switch.cpp
  control/test_baseline_reference.cpp
  control/test_baseline_antiskid.cpp
  supervisor/test_slip_setpoint.cpp
  supervisor/test_mode_machine.cpp
  supervisor/test_autobrake.cpp
  supervisor/test_wheel_monitor.cpp
  supervisor/test_protections.cpp
  estimation/test_landing_speed_reference.cpp
  estimation/test_inertial_speed_reference.cpp
  supervisor/test_decel_monitor.cpp
  supervisor/test_power_up_test.cpp
  supervisor/test_chain_test_pulse.cpp
  supervisor/test_yaw_limit.cpp
  supervisor/test_brake_gain_monitor.cpp
  supervisor/test_supervisor.cpp
  supervisor/test_supervisor_faults.cpp
  supervisor/test_supervisor_modes.cpp
  core/test_bcu_core.cpp
  core/test_bcu_core_estimate.cpp
  supervisor/test_hydraulic_selector.cpp
  supervisor/test_inertial_monitor.cpp
  supervisor/test_reverser_monitor.cpp
)
target_link_libraries(firmware_tests PRIVATE bcu_firmware GTest::gtest_main)
gtest_discover_tests(firmware_tests PROPERTIES LABELS firmware)
endif()
# The application layer against a HAL whose inputs the test writes and whose commands it reads (the fuzzing HAL).
add_executable(app_tests app/test_bcu_app.cpp fuzz/fuzz_hal.cpp)
target_link_libraries(app_tests PRIVATE bcu_app GTest::gtest_main)
target_include_directories(app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(app_tests PROPERTIES LABELS firmware)

add_executable(sim_tests
  sim/test_scenario_parser.cpp
  sim/test_metrics.cpp
  sim/test_closed_loop.cpp
  faults/test_fault_scenarios.cpp
  faults/test_hydraulic_faults.cpp
  faults/test_fault_matrix.cpp
  faults/test_brakes_too_strong.cpp
  faults/test_alert_latency.cpp
  core/test_brake_gain_adapt.cpp
  sim/test_aircraft_rto.cpp
  sim/test_speed_estimate_recovery.cpp
  sim/test_ice_step_lock_bound.cpp
  sim/test_reference_stop.cpp
  sim/test_family.cpp
  sim/test_landing.cpp
  sim/test_inertial_landing.cpp
  sim/test_run_isolation.cpp
  sim/test_landing_keys.cpp
  sim/test_landing_envelope.cpp
  sim/test_g7_format.cpp
  sim/test_trace_writer.cpp
  sim/test_loss_of_braking.cpp
  sim/test_scenario_input.cpp
  sim/test_run_failure.cpp
  sim/test_baseline.cpp
  sim/test_scenario_keys.cpp
  sim/test_refused_inputs.cpp
)
target_link_libraries(sim_tests PRIVATE sim_core GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(sim_tests PROPERTIES LABELS sim)

if(NOT BCU_NUMERIC STREQUAL "fixed")   # float-only: sweeps the float parameter table by its float printing
# Every numeric scenario key and firmware parameter at both ends of its documented range (tests/sim/test_range_sweep.cpp).
add_executable(range_sweep_tests sim/test_range_sweep.cpp)
target_link_libraries(range_sweep_tests PRIVATE sim_core GTest::gtest_main)
target_compile_definitions(range_sweep_tests PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(range_sweep_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(range_sweep_tests PROPERTIES LABELS sim)

endif()
# Campaign tool: spec parser, draws, and the command line (jobs, shards, merge, resume, replay, Slurm, parallel).
add_subdirectory(campaign)
# The fixed-point foundation: unit tests and the Cortex-M3 soft-float evidence.
add_subdirectory(common)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plant/CMakeLists.txt)
  add_subdirectory(plant)
endif()

if(NOT BCU_NUMERIC STREQUAL "fixed")   # float-only: the invariant checker reads Real as float
# Fuzz entry point (R-01, R-02). Without libFuzzer: a fixed pseudo-random budget as a CTest entry.
add_executable(fuzz_bcu_core_replay fuzz/fuzz_bcu_core.cpp fuzz/fuzz_invariants.cpp fuzz/fuzz_hal.cpp
               fuzz/fuzz_replay_main.cpp)
target_link_libraries(fuzz_bcu_core_replay PRIVATE bcu_app)
add_test(NAME fuzz.bcu_core_fixed_budget COMMAND fuzz_bcu_core_replay 300 1)
# Passes only when the run ends normally (a violation traps before the report) and inputs reached the tick cap.
set_tests_properties(fuzz.bcu_core_fixed_budget PROPERTIES LABELS fuzz TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "\\([1-9][0-9]* reached the 20000-tick cap\\), 0 violations")
# ... and its invariant checker traps on planted violations.
add_executable(fuzz_invariants_tests fuzz/fuzz_invariants_test.cpp fuzz/fuzz_invariants.cpp fuzz/fuzz_hal.cpp)
target_link_libraries(fuzz_invariants_tests PRIVATE bcu_app GTest::gtest_main)
gtest_discover_tests(fuzz_invariants_tests PROPERTIES LABELS fuzz)
endif()
# Link codec and processor-in-the-loop tests (label pil).
add_subdirectory(pil)

# Firmware include allow-list and no heap / exception / RTTI keywords (nothing allocates or throws: no heap, no exceptions).
add_test(NAME firmware_headers_check COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/firmware_headers_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(firmware_headers_check PROPERTIES LABELS "gate")

# The command-line contract of bcu_sim (exit codes, nothing half-written, same bytes out).
add_test(NAME bcu_sim_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sim/cli_check.sh $<TARGET_FILE:bcu_sim>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_check)
set_tests_properties(bcu_sim_cli PROPERTIES LABELS "sim")
# ... and its outputs when a write fails (every write), in a reused folder, with any description bytes.
add_test(NAME bcu_sim_output_faults COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sim/output_faults_check.sh
         $<TARGET_FILE:bcu_sim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output_faults_check)
set_tests_properties(bcu_sim_output_faults PROPERTIES LABELS "sim" TIMEOUT 300)
# ... and the gate fails on a planted violation.
add_test(NAME firmware_headers_check_selftest
         COMMAND sh -c "d=$(mktemp -d) && mkdir $d/firmware && printf '#include <vector>\\n' > $d/firmware/x.cpp && ! sh ${CMAKE_CURRENT_SOURCE_DIR}/firmware_headers_check.sh $d >/dev/null; r=$?; rm -rf $d; exit $r")
set_tests_properties(firmware_headers_check_selftest PROPERTIES LABELS "gate")

# The float build's pins (trace sums, the simulator's instruction budget, the committed figures) are of the
# float32 arithmetic: the fixed-point build (host-fixed) checks its own against them with tools/fixed_parity.py.
set(bcu_float_pins ON)
if(BCU_NUMERIC STREQUAL "fixed")
  set(bcu_float_pins OFF)
endif()
# Behaviour pin: trace.csv of the paper RTOs, two fault runs and a family run are byte-identical to the
# committed sums (refresh on purpose with tests/sim/trace_pins.sh ... --update).
if(bcu_float_pins)
  add_test(NAME trace_pins COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sim/trace_pins.sh $<TARGET_FILE:bcu_sim>
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(trace_pins PROPERTIES LABELS "sim")
endif()
# Simulator speed by instruction count (valgrind), never by wall time: the optimised build only.
if(bcu_float_pins AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT BCU_SANITIZE AND NOT BCU_COVERAGE)
  add_test(NAME sim_speed_budget COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sim/speed_budget.sh $<TARGET_FILE:bcu_sim>
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(sim_speed_budget PROPERTIES LABELS "sim" SKIP_RETURN_CODE 77)
endif()

# At most 15 plain floating literals outside the allow-list {0, 1, 0.5, 2} in firmware .cpp files (tuning values
# live in the parameter table, fixed bounds in config/limits.hpp), and the gate counts, names and fails as it must
# on a planted tree and one below the tree's own count.
add_test(NAME firmware_float_constants COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/count_float_constants.sh
         ${PROJECT_SOURCE_DIR} 15)
set_tests_properties(firmware_float_constants PROPERTIES LABELS "gate")
add_test(NAME firmware_float_constants_selftest
         COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/float_constants_selftest.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(firmware_float_constants_selftest PROPERTIES LABELS "gate")

# bcu_tune --list prints one row per parameter; bad overrides exit 2 naming the parameter.
add_test(NAME bcu_tune_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sim/bcu_tune_check.sh $<TARGET_FILE:bcu_tune>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(bcu_tune_cli PROPERTIES LABELS "sim")
# bcu_table1 refuses an option it does not know (exit 2, the option named), never reads it as a folder.
add_test(NAME bcu_table1_cli COMMAND sh -c "out=$($0 --bogus 2>&1); rc=$?; [ $rc -eq 2 ] && echo \"$out\" | grep -q 'unknown option --bogus' && ! echo \"$out\" | grep -q 'cannot open'"
         $<TARGET_FILE:bcu_table1>)
set_tests_properties(bcu_table1_cli PROPERTIES LABELS "sim")

# The static-analysis gate fails on a firmware function over its size limit (.clang-tidy readability-function-size).
add_test(NAME function_size_selftest COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/function_size_selftest.sh
         ${PROJECT_SOURCE_DIR})
set_tests_properties(function_size_selftest PROPERTIES LABELS "gate" SKIP_RETURN_CODE 77)
# ... and on a simulator function over 80 lines (sim_host/.clang-tidy, run on sim_host/ by the same gate).
add_test(NAME function_size_selftest_sim_host COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/function_size_selftest.sh
         ${PROJECT_SOURCE_DIR} sim_host 80)
set_tests_properties(function_size_selftest_sim_host PROPERTIES LABELS "gate" SKIP_RETURN_CODE 77)
# ... and on a tools/ function over 80 lines (tools/.clang-tidy, run on tools/ by the same gate).
add_test(NAME function_size_selftest_tools COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/function_size_selftest.sh
         ${PROJECT_SOURCE_DIR} tools 80)
set_tests_properties(function_size_selftest_tools PROPERTIES LABELS "gate" SKIP_RETURN_CODE 77)
# ... and the Python tools to the same 80 lines (tools/gates/py_function_size.py), failing at 81 on a planted file.
add_test(NAME tools_py_function_size COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/gates/py_function_size.py
         ${PROJECT_SOURCE_DIR} 80)
add_test(NAME tools_py_function_size_selftest COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/py_function_size_selftest.sh
         ${PROJECT_SOURCE_DIR} 80)
set_tests_properties(tools_py_function_size tools_py_function_size_selftest PROPERTIES LABELS "gate" SKIP_RETURN_CODE 77)
# No source, script or test file over 400 lines (firmware, hal, sim_host, tools, tests), and the gate fails with a
# limit just below the longest file.
add_test(NAME file_size_gate COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/file_size.sh ${PROJECT_SOURCE_DIR} 400)
set_tests_properties(file_size_gate PROPERTIES LABELS "gate")
add_test(NAME file_size_gate_selftest
         COMMAND sh -c "n=$(cd \"$0\" && find firmware hal sim_host tools tests -type f -name '*.cpp' -exec wc -l {} + | awk '$2 != \"total\" && $1 > m { m = $1 } END { print m }'); ! sh \"$0/tools/gates/file_size.sh\" \"$0\" $((n - 1)) >/dev/null"
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(file_size_gate_selftest PROPERTIES LABELS "gate")
# hal/ includes no firmware header outside firmware/common/ (the HAL sits below the application layer), and the
# gate fails on a planted core/, config/ or app/ include.
add_test(NAME hal_includes_gate COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/hal_includes.sh ${PROJECT_SOURCE_DIR})
add_test(NAME hal_includes_gate_selftest COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/hal_includes_selftest.sh
         ${PROJECT_SOURCE_DIR})
set_tests_properties(hal_includes_gate hal_includes_gate_selftest PROPERTIES LABELS "gate")
# Every firmware module has its unit test tests/<folder>/test_<module>.cpp.
add_test(NAME tests_mirror_modules COMMAND sh ${PROJECT_SOURCE_DIR}/tools/gates/test_mirror.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(tests_mirror_modules PROPERTIES LABELS "gate")
# tools/campaign/compare.py (slip against baseline on the same seeds) on two hand-made runs.csv files.
add_test(NAME campaign_compare COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_compare.py)
add_test(NAME loss_by_phase COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_loss_by_phase.py $<TARGET_FILE:bcu_sim>)
set_tests_properties(campaign_compare PROPERTIES LABELS "unit")

# Figures in the README and the design notes equal a fresh run (tools/refresh_figures.py --check): Table 1 always;
# the image sizes and the PIL tick where the cross builds (and QEMU) are there, skipped with a message otherwise.
# The campaigns' tables are refreshed by the command only (tools/refresh_figures.py --long), not checked here.
# The optimised build only: the committed figures are those of the host preset.
find_package(Python3 COMPONENTS Interpreter)
if(bcu_float_pins AND Python3_Interpreter_FOUND AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT BCU_SANITIZE
   AND NOT BCU_COVERAGE)
  foreach(figure table1 image-sizes pil-tick)
    add_test(NAME figures_${figure}
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/refresh_figures.py --check --only ${figure}
                     --build ${PROJECT_BINARY_DIR} --cross-root ${PROJECT_SOURCE_DIR}/build)
    set_tests_properties(figures_${figure} PROPERTIES LABELS "figures" SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
  # ... and the refresh command itself on a scratch tree (stale found and rewritten, bad markers refused).
  add_test(NAME figures_refresh_tool
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_refresh_figures.py ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR})
  set_tests_properties(figures_refresh_tool PROPERTIES LABELS "figures")
endif()
