// Closed-loop runs of the shipped scenarios with the firmware in the loop: the figures the README quotes.
#include <gtest/gtest.h>

#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

TEST(ClosedLoop, SingleWheelDryRtoStopsEfficientlyWithoutLock) {
    const sim::Scenario sc = sim_test::shipped_scenario("rto_single_wheel_dry.ini");
    sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.reached_v_end);
    EXPECT_LE(r.max_lock_s, 0.1);
    EXPECT_GE(r.efficiency_pct, 95.0);
    // No torque before brake onset.
    for (const sim::TraceRow& row : r.trace) {
        if (row.time_s < sc.brake_onset_s - 1e-9) {
            EXPECT_EQ(row.wheel[0].torque_applied_Nm, 0.0f);
        }
    }
    r.min_distance_m = sim::run_min_distance(sc);
    EXPECT_LT(r.stopping_distance_m, r.min_distance_m * 1.06);
}

TEST(ClosedLoop, RunsAreDeterministic) {
    const sim::Scenario sc = sim_test::shipped_scenario("rto_single_wheel_dry.ini");
    const sim::RunResult a = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    const sim::RunResult b = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    EXPECT_EQ(a.stopping_distance_m, b.stopping_distance_m);
    for (size_t i = 0; i < a.trace.size(); ++i) {
        ASSERT_EQ(a.trace[i].wheel[0].torque_cmd_Nm, b.trace[i].wheel[0].torque_cmd_Nm) << i;
    }
}

}  // namespace
