add_executable(campaign_tests test_campaign_spec.cpp test_campaign_landing.cpp)
target_link_libraries(campaign_tests PRIVATE campaign_core GTest::gtest_main)
gtest_discover_tests(campaign_tests PROPERTIES LABELS campaign)

add_test(NAME campaign_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/campaign_cli_check.sh $<TARGET_FILE:bcu_campaign>
         $<TARGET_FILE:bcu_sim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_check)
set_tests_properties(campaign_cli PROPERTIES LABELS "campaign" TIMEOUT 300)
# Write faults at every write, reused folders, statistics of finished runs, the corrupt-shard matrix of --merge.
add_test(NAME campaign_outputs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/campaign_outputs_check.sh $<TARGET_FILE:bcu_campaign>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/outputs_check)
set_tests_properties(campaign_outputs PROPERTIES LABELS "campaign" TIMEOUT 300)

# Spreading over machines with the engines people have: a one-node Slurm cluster, and GNU parallel.
add_test(NAME campaign_slurm COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_check.sh $<TARGET_FILE:bcu_campaign>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_check)
set_tests_properties(campaign_slurm PROPERTIES LABELS "campaign" TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME campaign_parallel COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/parallel_check.sh $<TARGET_FILE:bcu_campaign>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/parallel_check)
set_tests_properties(campaign_parallel PROPERTIES LABELS "campaign" TIMEOUT 300 SKIP_RETURN_CODE 77)
# The split-friction campaigns: directional control under one fault (faults_split.ini) and no lock on fault-free
# split landings (landing_split.ini), ~45 s.
add_test(NAME campaign_split COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/split_campaigns_check.sh $<TARGET_FILE:bcu_campaign>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/split_check)
set_tests_properties(campaign_split PROPERTIES LABELS "campaign" TIMEOUT 300)
