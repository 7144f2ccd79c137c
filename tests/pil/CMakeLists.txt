# Link codec unit tests (always) and processor-in-the-loop tests (label "pil": need qemu-system-arm and the
# cortex-m4f image; they skip themselves when either is missing).
if(NOT BCU_NUMERIC STREQUAL "fixed")   # float-only: the codec tests and the M4F/M7 PIL tests compare float records
add_executable(bcu_link_codec_tests link_codec_test.cpp link_fuzz_test.cpp)
target_link_libraries(bcu_link_codec_tests PRIVATE bcu_link GTest::gtest_main)
gtest_discover_tests(bcu_link_codec_tests PROPERTIES LABELS "unit;link")

add_executable(bcu_pil_tests pil_link_test.cpp pil_link_fault_test.cpp)
target_link_libraries(bcu_pil_tests PRIVATE sim_link GTest::gtest_main)
target_include_directories(bcu_pil_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bcu_pil_tests PRIVATE
  BCU_PIL_M7_IMAGE="${PROJECT_SOURCE_DIR}/build/cortex-m7/hal/cortex_m/bcu_pil_an500.elf")
gtest_discover_tests(bcu_pil_tests PROPERTIES LABELS "pil" TIMEOUT 300)

# Tick-timing budget (tools/timing_budget.txt): instruction counts of the synthetic run, checked by the report.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME pil_timing_budget
    COMMAND sh -c "command -v qemu-system-arm >/dev/null && test -r '${BCU_PIL_IMAGE_DEFAULT}' || exit 77; \
$<TARGET_FILE:bcu_pil_timing> --ticks 2000 --csv tick_insns.csv && \
${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/timing_report.py tick_insns.csv --json tick_timing.json"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(pil_timing_budget PROPERTIES LABELS "pil" SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

endif()

# Whole-scenario PIL vs host comparison (label "pil"; skips without QEMU or the image).
add_executable(bcu_pil_scenario_tests pil_scenario_test.cpp)
target_link_libraries(bcu_pil_scenario_tests PRIVATE sim_core GTest::gtest_main)
target_compile_definitions(bcu_pil_scenario_tests PRIVATE BCU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bcu_pil_scenario_tests PROPERTIES LABELS "pil" TIMEOUT 300)

if(NOT BCU_NUMERIC STREQUAL "fixed")
# Host side of the PIL link against a fake target (no QEMU needed): truncated, cut, garbled and endless answers.
add_executable(bcu_fake_pil_target fake_pil_target.cpp)
target_link_libraries(bcu_fake_pil_target PRIVATE bcu_link)
add_executable(bcu_pil_fake_target_tests pil_fake_target_test.cpp)
target_link_libraries(bcu_pil_fake_target_tests PRIVATE sim_link GTest::gtest_main)
target_compile_definitions(bcu_pil_fake_target_tests PRIVATE BCU_FAKE_TARGET="$<TARGET_FILE:bcu_fake_pil_target>")
add_dependencies(bcu_pil_fake_target_tests bcu_fake_pil_target)
gtest_discover_tests(bcu_pil_fake_target_tests PROPERTIES LABELS "link" TIMEOUT 30)

# Tick-timing budget on whole scenarios in PIL (bcu_sim --pil; label "pil", skips without QEMU or the image): the
# paper RTOs and every shipped landing, whose inputs (inertial and reverser words, autobrake regulation, the
# linear-tyre anchor) make the heaviest ticks.
if(Python3_Interpreter_FOUND)
  file(GLOB timing_landings RELATIVE ${PROJECT_SOURCE_DIR}/sim_host/scenarios
       ${PROJECT_SOURCE_DIR}/sim_host/scenarios/landing/*.ini ${PROJECT_SOURCE_DIR}/sim_host/scenarios/landing/cases/*.ini)
  foreach(scenario rto_dry.ini rto_dry_to_very_wet.ini ${timing_landings})
    string(REGEX REPLACE "\\.ini$" "" name ${scenario})
    string(REPLACE "/" "_" name ${name})
    add_test(NAME pil_timing_${name}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pil_scenario_timing.sh $<TARGET_FILE:bcu_sim>
              ${PROJECT_SOURCE_DIR}/sim_host/scenarios/${scenario} ${CMAKE_CURRENT_BINARY_DIR}/timing_${name}
              ${BCU_PIL_IMAGE_DEFAULT} ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE})
    set_tests_properties(pil_timing_${name} PROPERTIES LABELS "pil" SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()
endif()
