# Fixed-point foundation (common/fixed_q.hpp): its unit tests, its strict-warning compile on the host and the
# Cortex-M3 evidence that it needs no floating-point routine.
add_executable(fixed_q_tests test_fixed_q.cpp)
target_link_libraries(fixed_q_tests PRIVATE bcu_common GTest::gtest_main)
gtest_discover_tests(fixed_q_tests PROPERTIES LABELS firmware)

# Every operation instantiated under the firmware's -Werror warning set (-Wconversion, -Wsign-conversion, ...).
add_library(fixed_q_strict_probe OBJECT fixed_q_m3_probe.cpp)
target_link_libraries(fixed_q_strict_probe PRIVATE bcu_common bcu_strict_flags)

# Gate: the probe and fixed_q.cpp built for a soft-float Cortex-M3 (tools/cmake/arm-none-eabi-m3.cmake flags,
# the firmware's strict warnings) link without any __aeabi_f*/__aeabi_d* or libgcc soft-float routine.
# Skipped (77) without arm-none-eabi-g++; the selftest plants one float addition and must see the gate fail.
set(fixed_q_strict "$<JOIN:$<TARGET_PROPERTY:bcu_strict_flags,INTERFACE_COMPILE_OPTIONS>, >")
add_test(NAME fixed_q_m3_no_soft_float
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fixed_q_m3_check.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixed_q_m3_probe.cpp ${CMAKE_CURRENT_BINARY_DIR}/fixed_q_m3 "${fixed_q_strict}")
add_test(NAME fixed_q_m3_no_soft_float_selftest
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fixed_q_m3_check.sh ${PROJECT_SOURCE_DIR} --plant
                 ${CMAKE_CURRENT_BINARY_DIR}/fixed_q_m3_plant "${fixed_q_strict}")
set_tests_properties(fixed_q_m3_no_soft_float fixed_q_m3_no_soft_float_selftest PROPERTIES LABELS "gate"
                     SKIP_RETURN_CODE 77)

# The Q31.32 Real of the fixed-point build (common/fixed_real.hpp) against exact __int128 references.
add_executable(fixed_real_tests test_fixed_real.cpp)
target_link_libraries(fixed_real_tests PRIVATE bcu_common GTest::gtest_main)
gtest_discover_tests(fixed_real_tests PROPERTIES LABELS firmware)
