cmake_minimum_required(VERSION 3.20)
project(bcu VERSION 0.1.0 LANGUAGES C CXX)

# BCU firmware, hardware abstraction layer and host plant simulator.
# BCU_PLATFORM selects the HAL backend linked under the firmware: "host" (lockstep simulator) or "cortex-m".
set(BCU_PLATFORM "host" CACHE STRING "HAL backend: host or cortex-m")
option(BCU_BUILD_TESTS "Build the GoogleTest suite (host only)" ON)
option(BCU_SANITIZE "Build with ASan and UBSan (host only)" OFF)
option(BCU_FUZZ "Build the libFuzzer harness tests/fuzz (needs clang; see tools/fuzz.sh)" OFF)
option(BCU_COVERAGE "Build with --coverage for branch coverage (host only, tools/coverage.sh)" OFF)
# The firmware's numeric type (common/real.hpp): float32 (default) or the saturating Q31.32 fixed point of an
# FPU-less target (firmware/common/FIXED_POINT.md). Global, so firmware, link codec, simulator and tests agree.
set(BCU_NUMERIC "float" CACHE STRING "Firmware numeric type Real: float or fixed")
set_property(CACHE BCU_NUMERIC PROPERTY STRINGS float fixed)
if(BCU_NUMERIC STREQUAL "fixed")
  add_compile_definitions(BCU_NUMERIC_FIXED=1)
elseif(NOT BCU_NUMERIC STREQUAL "float")
  message(FATAL_ERROR "BCU_NUMERIC must be float or fixed, not '${BCU_NUMERIC}'")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(BCU_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-divide-by-zero -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-divide-by-zero)
endif()

if(BCU_COVERAGE)
  add_compile_options(--coverage -fno-inline)
  add_link_options(--coverage)
endif()

# Tests on every platform: host unit/PIL tests, and the image gates + QEMU smoke tests of a cross build.
enable_testing()
add_subdirectory(firmware)
add_subdirectory(hal)

if(BCU_PLATFORM STREQUAL "host")
  enable_testing()
  add_subdirectory(sim_host)
  if(BCU_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
  add_subdirectory(tools)
endif()

if(BCU_FUZZ)
  # libFuzzer + ASan + UBSan over the firmware core (R-01, R-02). Configure with CXX=clang++ (tools/fuzz.sh).
  add_executable(fuzz_bcu_core tests/fuzz/fuzz_bcu_core.cpp tests/fuzz/fuzz_invariants.cpp tests/fuzz/fuzz_hal.cpp)
  target_compile_options(fuzz_bcu_core PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_bcu_core PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_bcu_core PRIVATE bcu_app)
  enable_testing()
  add_test(NAME fuzz.libfuzzer_short COMMAND fuzz_bcu_core -runs=20000 -max_len=4096 -seed=1)
  set_tests_properties(fuzz.libfuzzer_short PROPERTIES LABELS fuzz TIMEOUT 600)
endif()
