// Closed-loop hydraulic brake-system faults on the aircraft (sim_host/scenarios/faults/aircraft/): the changeover
// to the alternate path (hydraulic_selector.hpp) against its figures in FAULTS.md, each run beside its fault-free
// twin. Printed lines (HYDRAULIC ...) are the FAULTS.md figures.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"
#include "supervisor/supervisor_types.hpp"

namespace {

struct HydRun {
    sim::RunResult base, r;
    double ratio = 0.0;
    double changeover_s = -1.0;   // fault -> BRAKES ALTN
    double v_fault_mps = 0.0;
};

HydRun run_hyd(const std::string& file) {
    const sim::Scenario sc = sim_test::shipped_scenario("faults/aircraft/" + file);
    sim::Scenario clean = sc;
    clean.faults.clear();
    HydRun x;
    x.base = sim::run_closed_loop(clean, sim::make_host_firmware_step(), false);
    x.r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    EXPECT_TRUE(x.r.ok) << x.r.error;
    EXPECT_TRUE(x.r.reached_v_end) << file;
    x.ratio = x.r.stopping_distance_m / x.base.stopping_distance_m;
    for (const sim::TraceRow& row : x.r.trace) {
        if (x.v_fault_mps == 0.0 && row.time_s >= x.r.fault_time_s) x.v_fault_mps = row.v_true_mps;
        if ((row.alerts & bcu::alert::kBrakesAltn) != 0U) {
            x.changeover_s = row.time_s - x.r.fault_time_s;
            break;
        }
    }
    std::printf("HYDRAULIC %-36s v_fault %5.1f m/s changeover %6.3f s lock %.3f s e%% %5.2f distance %7.1f / %7.1f m "
                "= %.3f alerts 0x%05x\n",
                file.c_str(), x.v_fault_mps, x.changeover_s, x.r.max_lock_s, x.r.efficiency_pct,
                x.r.stopping_distance_m, x.base.stopping_distance_m, x.ratio, x.r.final_alerts);
    return x;
}

// Normal supply lost at 60 m/s: changeover <= 0.2 s, stop <= 1.15 x the fault-free run, no lock.
TEST(HydraulicFault, NormalSupplyLostAt60ChangesOverWithin200msDryAndWet) {
    for (const char* f : {"normal_supply_loss_dry.ini", "normal_supply_loss_wet.ini"}) {
        const HydRun x = run_hyd(f);
        EXPECT_NEAR(x.v_fault_mps, 60.0, 3.0) << f;
        ASSERT_GE(x.changeover_s, 0.0) << f;
        EXPECT_LE(x.changeover_s, 0.2) << f;
        EXPECT_LE(x.ratio, 1.15) << f;
        EXPECT_LE(x.r.max_lock_s, 0.1) << f;
    }
}

// A normal valve stuck or slow: the faulty wheel locks <= 0.4 s, the stop <= 1.3 x, and the unit is on alternate.
TEST(HydraulicFault, NormalValveStuckOrSlowBrakesOnTheAlternatePath) {
    for (const char* f : {"valve_stuck.ini", "valve_slow.ini"}) {
        const HydRun x = run_hyd(f);
        ASSERT_GE(x.changeover_s, 0.0) << f;
        EXPECT_LE(x.changeover_s, 1.0) << f;   // detection and changeover alert within 1 s
        EXPECT_LE(x.r.max_lock_s, 0.4) << f;
        EXPECT_LE(x.ratio, 1.3) << f;
    }
}

// Accumulator only (both supplies lost before brake onset): the stop is made on the accumulator at the 1000 psi
// limit with antiskid, BRAKE SOURCE is shown, no lock.
TEST(HydraulicFault, AccumulatorOnlyStopsWithItsAlerts) {
    for (const char* f : {"accumulator_only_dry.ini", "accumulator_only_wet.ini"}) {
        const HydRun x = run_hyd(f);
        EXPECT_NE(x.r.alerts_seen & bcu::alert::kBrakeSource, 0U) << f;
        EXPECT_NE(x.r.alerts_seen & bcu::alert::kBrakesAltn, 0U) << f;
        EXPECT_LE(x.r.max_lock_s, 0.1) << f;
        EXPECT_LE(x.ratio, 2.5) << f;   // 25.735(b): at least half the deceleration, measured in FAULTS.md
    }
}

// A second fault on the alternate path: the wheel is metered with the limit and announced, never locked silently.
TEST(HydraulicFault, SecondFaultOnTheAlternatePathIsMeteredAndAnnounced) {
    const HydRun x = run_hyd("valve_stuck_then_alt_valve_stuck.ini");
    EXPECT_NE(x.r.alerts_seen & bcu::alert::kAntiskidWheel0, 0U);
    EXPECT_NE(x.r.alerts_seen & bcu::alert::kBrakeChain, 0U);
    EXPECT_LE(x.ratio, 1.3);
    EXPECT_LE(x.r.max_lock_s, 0.4);
}

}  // namespace
