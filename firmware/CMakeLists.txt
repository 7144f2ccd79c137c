# Firmware: C++17, MISRA-flavoured subset (see firmware/CODING_RULES.md). No heap, no exceptions, no RTTI,
# float32 only. These flags apply to every firmware and target-HAL source on every platform.
add_library(bcu_strict_flags INTERFACE)
target_compile_options(bcu_strict_flags INTERFACE
  -Wall -Wextra -Wpedantic -Werror
  -Wconversion -Wsign-conversion -Wdouble-promotion -Wfloat-conversion
  -Wshadow -Wold-style-cast -Wcast-qual -Wcast-align -Wnull-dereference
  -Wundef -Wmissing-declarations -Wredundant-decls -Wuseless-cast
  -fno-exceptions -fno-rtti -fno-threadsafe-statics
  # Same float32 operation sequence on host and target: no fused multiply-add contraction.
  -ffp-contract=off -fno-fast-math
)

# Layering held by the build: one library per firmware folder, linked only to the layers below it that it uses.
#   common <- config <- sensing, estimation, control <- supervisor <- core <- app
# Every include names its folder ("supervisor/protections.hpp"). A library's include root (build tree,
# firmware/layers/<folder>/) holds one link, to its own folder; it sees the folders of the libraries it links,
# and no other, so an upward include does not compile (CTest layering_upward_include_fails shows it).
set(BCU_LAYER_ROOT ${CMAKE_CURRENT_BINARY_DIR}/layers)
function(bcu_layer folder)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  set(root ${BCU_LAYER_ROOT}/${folder})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  add_library(bcu_${folder} STATIC ${L_SOURCES})
  target_include_directories(bcu_${folder} PUBLIC ${root})
  target_link_libraries(bcu_${folder} PUBLIC ${L_DEPS} PRIVATE bcu_strict_flags)
endfunction()

bcu_layer(common SOURCES common/mat2.cpp common/fixed_q.cpp common/fixed_real.cpp)
bcu_layer(config SOURCES config/bcu_params.cpp DEPS bcu_common)
bcu_layer(sensing SOURCES sensing/wheel_speed_estimator.cpp DEPS bcu_common bcu_config)
bcu_layer(estimation
  SOURCES estimation/grip_observer.cpp estimation/grip_momentum.cpp estimation/reference_probe.cpp
          estimation/aircraft_speed_estimator.cpp estimation/linear_tyre_anchor.cpp
  DEPS bcu_common bcu_config)
bcu_layer(control SOURCES control/slip_pi.cpp control/ndi_release.cpp control/law_switch.cpp
          control/baseline_reference.cpp control/baseline_antiskid.cpp
  DEPS bcu_common bcu_config)
bcu_layer(supervisor
  SOURCES supervisor/slip_setpoint.cpp supervisor/mode_machine.cpp supervisor/autobrake.cpp
          supervisor/wheel_monitor.cpp supervisor/protections.cpp supervisor/decel_monitor.cpp
          supervisor/power_up_test.cpp supervisor/chain_test_pulse.cpp supervisor/yaw_limit.cpp
          supervisor/brake_gain_monitor.cpp supervisor/supervisor.cpp supervisor/supervisor_modes.cpp
          supervisor/hydraulic_selector.cpp
          supervisor/inertial_monitor.cpp supervisor/reverser_monitor.cpp
  DEPS bcu_common bcu_config)
bcu_layer(core SOURCES core/bcu_core.cpp core/bcu_core_estimate.cpp core/brake_gain_adapt.cpp
  DEPS bcu_common bcu_config bcu_sensing bcu_estimation bcu_control bcu_supervisor)
# Application layer: the only firmware code that touches the HAL.
bcu_layer(app SOURCES app/bcu_app.cpp DEPS bcu_core bcu_hal_api)

# The whole firmware below the application layer, for the host tests and tools.
add_library(bcu_firmware INTERFACE)
target_link_libraries(bcu_firmware INTERFACE bcu_core)

# Self-test of the layering: a lower layer that includes an upper layer's header must not compile, and the same
# source including only its own layers must. Objects built on demand by the CTest tests below.
if(BCU_BUILD_TESTS)
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/layering_probe)
  file(WRITE ${probe_dir}/upward.cpp "#include \"core/bcu_core.hpp\"\nint layering_probe_upward();\n")
  file(WRITE ${probe_dir}/downward.cpp "#include \"common/real.hpp\"\n#include \"config/param_table.hpp\"\n")
  foreach(kind upward downward)
    add_library(layering_probe_${kind} OBJECT EXCLUDE_FROM_ALL ${probe_dir}/${kind}.cpp)
    target_link_libraries(layering_probe_${kind} PRIVATE bcu_common bcu_config bcu_strict_flags)
  endforeach()
  add_test(NAME layering_upward_include_fails
           COMMAND sh -c "out=$(\"$0\" --build \"$1\" --target layering_probe_upward 2>&1); rc=$?; if [ $rc -ne 0 ] && echo \"$out\" | grep -q 'core/bcu_core.hpp'; then echo 'upward include core/bcu_core.hpp from a control-layer source: build fails (as it must)'; else echo \"$out\"; echo 'FAIL: an upward include compiled'; exit 1; fi"
                   ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
  add_test(NAME layering_downward_include_builds
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layering_probe_downward)
  set_tests_properties(layering_upward_include_fails layering_downward_include_builds PROPERTIES LABELS "gate"
                       RESOURCE_LOCK bcu_build_tree)
endif()
