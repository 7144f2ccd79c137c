# Link codec unit tests (always) and processor-in-the-loop tests (label "pil": need qemu-system-arm and the
# cortex-m4f image; they skip themselves when either is missing).
add_executable(bcu_link_codec_tests link_codec_test.cpp)
target_link_libraries(bcu_link_codec_tests PRIVATE bcu_link GTest::gtest_main)
gtest_discover_tests(bcu_link_codec_tests PROPERTIES LABELS "unit;link")

add_executable(bcu_pil_tests pil_link_test.cpp)
target_link_libraries(bcu_pil_tests PRIVATE sim_link GTest::gtest_main)
gtest_discover_tests(bcu_pil_tests PROPERTIES LABELS "pil" TIMEOUT 300)
