// The aircraft-speed estimate after every wheel locked at a step onto ice: the wheels slide back up on
// the ice's grip, and none may pass for free rolling (and anchor v_hat) before it has spun up.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "config/param_table.hpp"
#include "link/firmware_link.hpp"
#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

sim::RunResult run(const bcu::BcuParams* params, const char* scenario = "envelope/lock_on_ice_low_gain.ini") {
    const sim::Scenario sc = sim_test::shipped_scenario(scenario);
    const std::unique_ptr<sim::FirmwareLink> link =
        params ? sim::make_host_link(sim::scenario_firmware_params(sc, *params)) : sim::make_host_link();
    return sim::run_closed_loop(sc, sim::link_firmware_step(*link), false);
}

TEST(SpeedEstimateRecovery, AWheelSpinningUpFromALockOnIceDoesNotAnchorTheSpeed) {
    const sim::RunResult r = run(nullptr);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.reached_v_end);
    EXPECT_LT(r.max_speed_error_pct, 10.0);   // 4.0 %
    // The tests it holds (`bcu_tune [free_spinup_max_mps2=100] [anchor_gate_sigmas=6] <this scenario>`): without the
    // spin-up test (a bound no wheel reaches) the same run reads 39.9 % low; the anchor gate alone (off by default: it
    // refuses the far-low anchor once, then takes the next probe's) holds it to 11.5 %.
    bcu::BcuParams p = bcu::kDefaultParams;
    p.free_spinup_max_mps2 = 100.0f;
    p.anchor_gate_sigmas = 6.0f;
    const sim::RunResult gate_only = run(&p);
    ASSERT_TRUE(gate_only.ok) << gate_only.error;
    EXPECT_LT(gate_only.max_speed_error_pct, 15.0);
    p.anchor_gate_sigmas = 0.0f;
    const sim::RunResult without = run(&p);
    ASSERT_TRUE(without.ok) << without.error;
    EXPECT_GT(without.max_speed_error_pct, 20.0);
}

TEST(SpeedEstimateRecovery, AWheelWhoseBrakeTheNdiDumpedAtAStepOntoIceIsNoAnchor) {
    // Every wheel dumped at slip ~0.22 on the ice, the valve still venting: such a wheel anchors only when the
    // estimate itself asks for an anchor (probe_wanted). Before that rule the run read 23.4 % low at 1.9 s.
    const sim::RunResult r = run(nullptr, "envelope/dump_on_ice_at_onset.ini");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.reached_v_end);
    EXPECT_LT(r.max_speed_error_pct, 5.0);   // 2.1 %
    EXPECT_LE(r.max_lock_s, 0.1);
}

}  // namespace
