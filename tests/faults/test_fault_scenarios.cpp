// Every fault scenario of sim_host/scenarios/faults/ against its fault-free run, plus runway
// and friction-step robustness runs. Figures are printed for FAULTS.md.
#include <gtest/gtest.h>

#include "config/bcu_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "supervisor/supervisor_types.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

constexpr double kDistanceBound = 2.0;   // single fault, braked distance at most twice the fault-free run
constexpr double kAlertBound_s = 1.0;

sim::Scenario from_text(const std::string& text) { return sim_test::scenario_from_text("inline.ini", text); }

void expect_commands_valid(const sim::RunResult& r) {
    for (const sim::TraceRow& row : r.trace) {
        for (int i = 0; i < r.wheels; ++i) {
            ASSERT_TRUE(std::isfinite(row.wheel[i].torque_cmd_Nm));
            ASSERT_GE(row.wheel[i].torque_cmd_Nm, 0.0f);
        }
    }
}

// Runs a fault scenario and its fault-free twin; latencies relative to the first injection (-1 = never).
struct FaultRun {
    sim::RunResult base, r;
    double ratio = 0.0, latency = -1.0, alert = -1.0;
};

FaultRun run_with_baseline(const sim::Scenario& sc) {
    FaultRun f;
    sim::Scenario clean = sc;
    clean.faults.clear();
    f.base = sim::run_closed_loop(clean, sim::make_host_firmware_step(), false);
    f.r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    EXPECT_TRUE(f.r.ok) << f.r.error;
    EXPECT_TRUE(f.r.reached_v_end) << f.r.error;
    EXPECT_GT(f.r.faults_applied, 0);
    expect_commands_valid(f.r);
    f.ratio = f.r.stopping_distance_m / f.base.stopping_distance_m;
    f.latency = (f.r.detect_time_s >= 0.0) ? f.r.detect_time_s - f.r.fault_time_s : -1.0;
    f.alert = (f.r.alert_time_s >= 0.0) ? f.r.alert_time_s - f.r.fault_time_s : -1.0;
    return f;
}

struct FaultCase {
    const char* file;
    double latency_bound_s;   // detection latency required (R-11: 0.1 s; deviations documented in FAULTS.md)
    bool detected;            // false: tolerated by design (brake-gain change)
    double alert_bound_s = kAlertBound_s;   // 1 s for every class
};

class FaultScenario : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultScenario, R11_R13_R14_DetectedAnnouncedAndStopsWithinBound) {
    const FaultCase fc = GetParam();
    const FaultRun f = run_with_baseline(sim_test::shipped_scenario(std::string("faults/") + fc.file));
    ASSERT_TRUE(f.r.reached_v_end);
    const sim::RunResult& base = f.base;
    const sim::RunResult& r = f.r;
    const double ratio = f.ratio, latency = f.latency, alert = f.alert;
    std::printf("FAULT %-22s latency %7.1f ms  alert %7.1f ms  distance %6.1f m / %6.1f m = %.3f  faults 0x%08x "
                "alerts 0x%04x mode %d\n",
                fc.file, latency * 1e3, alert * 1e3, r.stopping_distance_m, base.stopping_distance_m, ratio,
                r.final_faults, r.final_alerts, r.final_mode);
    EXPECT_LE(ratio, kDistanceBound);
    EXPECT_EQ(base.final_faults & ~((1U << 27U) | (1U << 28U)), 0U);   // fault-free: no false fault
    if (fc.detected) {
        ASSERT_GE(latency, 0.0) << "fault never detected";
        EXPECT_LE(latency, fc.latency_bound_s);
        ASSERT_GE(alert, 0.0) << "no crew alert";
        EXPECT_LE(alert, fc.alert_bound_s);
    } else {
        // Tolerated (not a failure): at 60 % gain the brake cannot reach the dry peak, so the loss is physical.
        EXPECT_LE(ratio, 1.35);
    }
}

INSTANTIATE_TEST_SUITE_P(
    AllClasses, FaultScenario,
    ::testing::Values(FaultCase{"sensor_open.ini", 0.1, true}, FaultCase{"sensor_stuck.ini", 0.1, true},
                      FaultCase{"sensor_noise.ini", 0.3, true}, FaultCase{"sensor_spikes.ini", 0.5, true},
                      FaultCase{"missing_teeth.ini", 0.1, true}, FaultCase{"valve_stuck.ini", 0.4, true},
                      FaultCase{"valve_slow.ini", 0.8, true}, FaultCase{"transducer_low.ini", 0.1, true},
                      FaultCase{"transducer_high.ini", 0.1, true}, FaultCase{"transducer_stuck.ini", 0.5, true},
                      FaultCase{"tick_overrun.ini", 0.1, true}, FaultCase{"brake_gain.ini", 0.0, false}),
    [](const ::testing::TestParamInfo<FaultCase>& i) {
        std::string n = i.param.file;
        return n.substr(0, n.find('.'));
    });

// Aircraft (4 braked wheels, wheel 0 faulty; wheels numbered left outer .. right outer): only the faulty wheel
// reverts, the other three keep antiskid (its mirror, wheel 3, with the alternate demand limit for symmetry), no
// braked wheel locks, and the distance stays within kAircraftDistanceBound of the fault-free aircraft dry RTO.
constexpr double kAircraftDistanceBound = 1.25;   // one of four wheels degraded (measured worst 1.07)
constexpr double kLockBound_s = 0.1;
constexpr double kTick_s = 0.007;
constexpr uint8_t kModeGround = 3U;
constexpr uint8_t kModeDegraded = 5U;
constexpr uint8_t kWheelAntiskid = 1U;
constexpr uint8_t kWheelReleased = 2U;
constexpr uint8_t kWheelMetered = 4U;
constexpr uint32_t kUnitFaultBits = 0x7F000000U & ~((1U << 27U) | (1U << 28U));

struct AircraftCase {
    const char* file;
    double latency_bound_s;   // R-11 (deviations measured and documented in FAULTS.md)
    bool detected;
    bool unit_reverts;        // tick overrun: the whole unit degrades by design
    double lock_bound_s = kLockBound_s;
    double alert_bound_s = kAlertBound_s;
    double ratio_bound = kAircraftDistanceBound;
};

class AircraftFault : public ::testing::TestWithParam<AircraftCase> {};

TEST_P(AircraftFault, R11_R13_R14_OnlyTheFaultyWheelRevertsNoLockDistanceBound) {
    const AircraftCase fc = GetParam();
    const sim::Scenario sc = sim_test::shipped_scenario(std::string("faults/aircraft/") + fc.file);
    ASSERT_EQ(sc.plant.model, sim::PlantConfig::Model::kAircraft);
    const FaultRun f = run_with_baseline(sc);
    ASSERT_TRUE(f.r.reached_v_end);
    ASSERT_EQ(f.r.wheels, 4);
    const sim::RunResult& base = f.base;
    const sim::RunResult& r = f.r;
    const double ratio = f.ratio, latency = f.latency, alert = f.alert;
    std::printf("AIRCRAFT %-20s latency %7.1f ms  alert %7.1f ms  lock %.3f s  distance %6.1f m / %6.1f m = %.3f  "
                "faults 0x%08x alerts 0x%04x\n",
                fc.file, latency * 1e3, alert * 1e3, r.max_lock_s, r.stopping_distance_m, base.stopping_distance_m,
                ratio, r.final_faults, r.final_alerts);
    EXPECT_EQ(base.final_faults & ~((1U << 27U) | (1U << 28U)), 0U);
    EXPECT_LE(base.max_lock_s, kLockBound_s);
    EXPECT_LE(r.max_lock_s, fc.lock_bound_s);
    EXPECT_LE(ratio, fc.ratio_bound);
    if (!fc.detected) {
        return;
    }
    ASSERT_GE(latency, 0.0) << "fault never detected";
    EXPECT_LE(latency, fc.latency_bound_s);
    ASSERT_GE(alert, 0.0) << "no crew alert";
    EXPECT_LE(alert, fc.alert_bound_s);
    int checked = 0;
    for (const sim::TraceRow& row : r.trace) {
        if (row.time_s < r.detect_time_s) continue;
        if (fc.unit_reverts) {
            EXPECT_EQ(row.mode, kModeDegraded) << row.time_s;
            for (int i = 0; i < 4; ++i) EXPECT_EQ(row.wheel[i].mode, kWheelMetered) << row.time_s << " wheel " << i;
            ++checked;
            continue;
        }
        EXPECT_EQ(row.faults & kUnitFaultBits, 0U) << row.time_s;   // the unit itself does not revert
        if (row.mode != kModeGround) continue;                      // below the cut-out: open loop, by design
        // a brake-chain fault (valve or transducer) shuts the normal path off and the wheel keeps slip
        // control on its alternate valve (hydraulic_selector.hpp); a speed fault reverts it to paired metering.
        // On the detection tick itself the wheel is still metered: the changeover acts from the next tick.
        const bool changed_over = row.time_s > r.detect_time_s + 0.5 * kTick_s;
        if (((row.wheel[0].faults & (bcu::fault::kTransducer | bcu::fault::kBrakeChain)) != 0U) && changed_over) {
            EXPECT_TRUE(row.wheel[0].mode == kWheelAntiskid || row.wheel[0].mode == kWheelReleased) << row.time_s;
        } else if ((row.wheel[0].faults & (bcu::fault::kTransducer | bcu::fault::kBrakeChain)) != 0U) {
            EXPECT_TRUE(row.wheel[0].mode == kWheelMetered || row.wheel[0].mode == kWheelAntiskid ||
                        row.wheel[0].mode == kWheelReleased) << row.time_s;
        } else {
            ASSERT_EQ(row.wheel[0].mode, kWheelMetered) << row.time_s;
        }
        for (int i = 1; i < 4; ++i) {
            EXPECT_EQ(row.wheel[i].faults, 0U) << row.time_s << " wheel " << i;
            EXPECT_TRUE(row.wheel[i].mode == kWheelAntiskid || row.wheel[i].mode == kWheelReleased)
                << row.time_s << " wheel " << i << " mode " << int(row.wheel[i].mode);
        }
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

INSTANTIATE_TEST_SUITE_P(
    AllClasses, AircraftFault,
    ::testing::Values(AircraftCase{"sensor_open.ini", 0.1, true, false},
                      AircraftCase{"sensor_stuck.ini", 0.1, true, false},
                      AircraftCase{"sensor_noise.ini", 0.3, true, false},   // level and dynamics dependent (FAULTS.md)
                      AircraftCase{"sensor_spikes.ini", 0.1, true, false},
                      AircraftCase{"missing_teeth.ini", 0.1, true, false},
                      AircraftCase{"valve_stuck.ini", 0.6, true, false},
                      // Deviations: valve slow 1.53 s, transducer stuck 1.37 s (FAULTS.md).
                      AircraftCase{"valve_slow.ini", 0.9, true, false},
                      AircraftCase{"transducer_low.ini", 0.1, true, false},
                      AircraftCase{"transducer_high.ini", 0.1, true, false},
                      AircraftCase{"transducer_stuck.ini", 0.9, true, false},   // found when the command moves (FAULTS.md)
                      AircraftCase{"tick_overrun.ini", 0.1, true, true, kLockBound_s, kAlertBound_s, 2.0},
                      // Tolerated by design (a 0.6 gain needs no alert, so none is required here);
                      // the brake-gain monitor may find it. Lock 0.049 s (0.994 s before main's
                      // estimator change).
                      AircraftCase{"brake_gain.ini", 0.0, false, false}),
    [](const ::testing::TestParamInfo<AircraftCase>& i) {
        std::string n = i.param.file;
        return n.substr(0, n.find('.'));
    });

// Zero false trips on the fault-free aircraft, every runway condition (R-10, R-11 robustness side).
TEST(AircraftFaultFree, NoFalseFaultNoLockOnEveryRunway) {
    for (const char* rw : {"dry", "wet", "very_wet", "snow", "ice"}) {
        const sim::Scenario sc = from_text(std::string("[scenario]\nname = ac\nmodel = aircraft\n[maneuver]\n"
                                                       "v0_mps = 70\nv_end_mps = 10\nmax_time_s = 600\n[runway]\n"
                                                       "segment = 0 ") + rw + "\n");
        const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
        ASSERT_TRUE(r.reached_v_end) << rw;
        std::printf("AIRCRAFT fault-free %-9s distance %7.1f m  lock %.3f s  faults 0x%08x alerts seen 0x%04x\n", rw,
                    r.stopping_distance_m, r.max_lock_s, r.final_faults, r.alerts_seen);
        EXPECT_EQ(r.final_faults & ~((1U << 27U) | (1U << 28U)), 0U) << rw;
        EXPECT_EQ(r.alerts_seen & ~((1U << 11U) | (1U << 5U)), 0U) << rw;
        EXPECT_LE(r.max_lock_s, kLockBound_s) << rw;
    }
}

std::string rto(const std::string& runway, const std::string& extra = "") {
    return "[scenario]\nname = inline\nmodel = single_wheel\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n"
           "max_time_s = 600\n[runway]\n" + runway + extra;
}

double max_ref_error_pct(const sim::RunResult& r, double v_end) {
    double e = 0.0;
    for (const sim::TraceRow& row : r.trace) {
        if (row.distance_m > 0.0 && row.v_true_mps > v_end) {
            e = std::max(e, std::fabs(row.v_ref_mps - row.v_true_mps) / row.v_true_mps * 100.0);
        }
    }
    return e;
}

struct RunwayCase {
    const char* name;
    const char* segments;
    double ref_error_bound_pct = 5.0;   // R-09; deviations (measured) documented in REQUIREMENTS.md
    double lock_bound_s = 0.1;
};

class Runway : public ::testing::TestWithParam<RunwayCase> {};

TEST_P(Runway, R08_R09_NoLockReferenceWithinFivePercentNoFalseFault) {
    const sim::Scenario sc = from_text(rto(GetParam().segments));
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.reached_v_end);
    const double err = max_ref_error_pct(r, sc.v_end_mps);
    double max_slip = 0.0;
    for (const auto& w : r.wheel) max_slip = std::max(max_slip, w.max_slip);
    std::printf("RUNWAY %-28s distance %6.1f m  e%% %5.1f  lock %.3f s  max slip %.2f  v_ref err %.2f %%\n",
                GetParam().name, r.stopping_distance_m, r.efficiency_pct, r.max_lock_s, max_slip, err);
    EXPECT_LE(r.max_lock_s, GetParam().lock_bound_s);
    EXPECT_LE(err, GetParam().ref_error_bound_pct);
    EXPECT_EQ(r.final_faults & ~((1U << 27U) | (1U << 28U)), 0U);
    expect_commands_valid(r);
}

INSTANTIATE_TEST_SUITE_P(
    Surfaces, Runway,
    ::testing::Values(RunwayCase{"ice", "segment = 0 ice\n"}, RunwayCase{"snow", "segment = 0 snow\n"},
                      RunwayCase{"wet", "segment = 0 wet\n"},
                      RunwayCase{"dry_to_very_wet_220m", "segment = 0 dry\nsegment = 220 very_wet\n"},
                      RunwayCase{"dry_to_ice_100m", "segment = 0 dry\nsegment = 100 ice\n"},
                      RunwayCase{"dry_to_snow_400m", "segment = 0 dry\nsegment = 400 snow\n", 15.0, 0.15},
                      RunwayCase{"very_wet_to_dry_100m", "segment = 0 very_wet\nsegment = 100 dry\n"},
                      RunwayCase{"ice_to_dry_300m", "segment = 0 ice\nsegment = 300 dry\n"},
                      RunwayCase{"snow_to_dry_600m", "segment = 0 snow\nsegment = 600 dry\n"}),
    [](const ::testing::TestParamInfo<RunwayCase>& i) { return std::string(i.param.name); });

TEST(Crew, R03_TouchdownWithPedalsPressedNoTorqueBeforeDelay) {
    // Weight on wheels at 1.0 s, pedals fully pressed from brake onset (0.5 s); the wheels roll above 70 kt
    // from the start. The spin-up delay (0.7 s) ends the protection only with weight on wheels seen (the strut
    // and wheel vote, mode_machine.hpp): at 1.0 s, before the spin-up alone would (1.5 s).
    const sim::Scenario sc = from_text(
        "[scenario]\nname = td\nmodel = single_wheel\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n"
        "max_time_s = 200\n[crew]\nbrake_enable = false\npedal_01 = 1.0\ntouchdown_s = 1.0\n");
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    ASSERT_TRUE(r.reached_v_end);
    double first = -1.0;
    for (const sim::TraceRow& row : r.trace) {
        if (row.wheel[0].torque_cmd_Nm > 0.0f && first < 0.0) first = row.time_s;
    }
    EXPECT_GE(first, 1.0 - 0.008);   // spun up above 70 kt since t = 0, weight at 1.0 s: brakes then, pedals or not
    EXPECT_LE(first, 1.0 + 0.03);
}

TEST(Crew, AutobrakeMedHoldsItsDeceleration) {
    sim::Scenario sc = from_text(
        "[scenario]\nname = ab\nmodel = single_wheel\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n"
        "max_time_s = 200\n[crew]\nbrake_enable = false\nautobrake = med\n");
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    ASSERT_TRUE(r.reached_v_end);
    // Mean deceleration once the autobrake has ramped in (t > 2 s delay + 1 s ramp + 0.5 s).
    double t0 = -1, v0 = 0, t1 = 0, v1 = 0;
    for (const sim::TraceRow& row : r.trace) {
        if (row.time_s >= 3.6 && t0 < 0) { t0 = row.time_s; v0 = row.v_true_mps; }
        if (row.v_true_mps > 15.0) { t1 = row.time_s; v1 = row.v_true_mps; }
    }
    const double decel = (v0 - v1) / (t1 - t0);
    std::printf("AUTOBRAKE MED mean deceleration %.2f m/s^2 (target 3.0)\n", decel);
    EXPECT_NEAR(decel, 3.0, 0.3);
    EXPECT_LE(r.max_lock_s, 0.1);
}

TEST(Crew, PedalBelowThePeakBrakesAsAsked) {
    sim::Scenario sc = from_text(
        "[scenario]\nname = pd\nmodel = single_wheel\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n"
        "max_time_s = 200\n[crew]\nbrake_enable = false\npedal_01 = 0.3\n");
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    ASSERT_TRUE(r.reached_v_end);
    // 0.3 x T_max = 27 kNm, below the dry peak grip (~36 kNm at 70 m/s): the slip controller must not cut it.
    const bcu::BcuParams p = bcu::default_params();
    const double demand_Nm = 0.3 * static_cast<double>(p.brake_gain_Nm_per_Pa * p.pressure_max_Pa);
    double n = 0, sum = 0;
    for (const sim::TraceRow& row : r.trace) {
        if (row.time_s > 1.5 && row.v_true_mps > 12.0) { sum += row.wheel[0].torque_cmd_Nm; n += 1; }
    }
    EXPECT_NEAR(sum / n, demand_Nm, 600.0);
}

TEST(Determinism, R15_FaultRunsAreBitIdentical) {
    const sim::Scenario sc = sim_test::shipped_scenario("faults/sensor_noise.ini");
    const sim::RunResult a = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    const sim::RunResult b = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (size_t i = 0; i < a.trace.size(); ++i) {
        ASSERT_EQ(a.trace[i].wheel[0].torque_cmd_Nm, b.trace[i].wheel[0].torque_cmd_Nm) << i;
        ASSERT_EQ(a.trace[i].alerts, b.trace[i].alerts) << i;
    }
}

}  // namespace
