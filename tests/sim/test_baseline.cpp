// The incumbent baseline antiskid in closed loop ([bcu] law = baseline, firmware/control/BASELINE.md): the
// credibility bar on the paper's two RTOs (no lock over 0.1 s, e% >= 80 % on dry; the distance ratio held beside
// it), the single-surface aircraft runs and the mass / brake-gain family, the law selection reaching the firmware
// through the parameter table, and the scenario key. Bounds are the measured figures (BASELINE.md) with margin.
#include <gtest/gtest.h>

#include <string>

#include "common/bcu_io.hpp"
#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

struct Bar {
    const char* file;          // under sim_host/scenarios/
    double efficiency_min_pct;
    double ratio_max;
    double lock_max_s;
};

class BaselineClosedLoop : public ::testing::TestWithParam<Bar> {};

TEST_P(BaselineClosedLoop, BrakesWithoutLockAtItsEfficiencyAndDistance) {
    const Bar bar = GetParam();
    sim::Scenario sc = sim_test::shipped_scenario(bar.file);
    sc.law = sim::BcuLaw::kBaseline;
    sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(sc), false);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.reached_v_end);
    r.min_distance_m = sim::run_min_distance(sc);
    const double ratio = r.stopping_distance_m / r.min_distance_m;
    EXPECT_LE(r.max_lock_s, bar.lock_max_s);
    EXPECT_GE(r.efficiency_pct, bar.efficiency_min_pct) << "distance ratio " << ratio;
    EXPECT_LE(ratio, bar.ratio_max) << "e% " << r.efficiency_pct;
    RecordProperty("efficiency_pct", std::to_string(r.efficiency_pct));
    RecordProperty("distance_ratio", std::to_string(ratio));
}

// The paper's RTOs: the credibility bar (e% >= 80 %, lock <= 0.1 s); measured 95.4 % / 1.048 and
// 95.3 % / 1.066.
INSTANTIATE_TEST_SUITE_P(PaperRto, BaselineClosedLoop,
                         ::testing::Values(Bar{"rto_dry.ini", 80.0, 1.08, 0.1},
                                           Bar{"rto_dry_to_very_wet.ini", 80.0, 1.09, 0.1}));
// One surface each (measured 92.7-96.6 %, ratio <= 1.047).
INSTANTIATE_TEST_SUITE_P(Surfaces, BaselineClosedLoop,
                         ::testing::Values(Bar{"surfaces/rto_wet.ini", 90.0, 1.06, 0.1},
                                           Bar{"surfaces/rto_very_wet.ini", 90.0, 1.06, 0.1},
                                           Bar{"surfaces/rto_snow.ini", 90.0, 1.06, 0.1},
                                           Bar{"surfaces/rto_ice.ini", 90.0, 1.06, 0.1}));
// The mass / brake-gain family with the same parameter set (measured 92.7-96.3 %, ratio <= 1.055, lock <= 0.007 s).
// The lock bound is test_family.cpp's: the longest locks of either law come in the last tenth of a second above
// v_end, after the supervisor's 10 m/s cut-out has handed the wheels to open-loop braking (slip law 0.238 s on
// rto_m55t_g0.9_snow; baseline up to 0.2 s there with single parameters moved, tools/baseline_sweep.py).
INSTANTIATE_TEST_SUITE_P(
    Family, BaselineClosedLoop,
    ::testing::Values(
        Bar{"family/rto_m55t_g0.9_dry.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m55t_g0.9_wet.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m55t_g0.9_snow.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m55t_g1.1_dry.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m55t_g1.1_wet.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m55t_g1.1_snow.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m75t_g0.9_dry.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m75t_g0.9_wet.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m75t_g0.9_snow.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m75t_g1.1_dry.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m75t_g1.1_wet.ini", 90.0, 1.08, 0.25},
        Bar{"family/rto_m75t_g1.1_snow.ini", 90.0, 1.08, 0.25}));

TEST(BaselineSelection, TheScenarioLawReachesTheFirmwareAndOnlyWhenAsked) {
    sim::Scenario sc = sim_test::shipped_scenario("rto_dry.ini");
    ASSERT_EQ(sc.law, sim::BcuLaw::kSlip);
    EXPECT_FALSE(bcu::baseline_selected(sim::scenario_firmware_params(sc)));
    const sim::RunResult slip = sim::run_closed_loop(sc, sim::make_host_firmware_step(sc), true);
    sc.law = sim::BcuLaw::kBaseline;
    EXPECT_TRUE(bcu::baseline_selected(sim::scenario_firmware_params(sc)));
    const sim::RunResult base = sim::run_closed_loop(sc, sim::make_host_firmware_step(sc), true);
    int slip_pi = 0, slip_base = 0, base_base = 0, base_pi_or_ndi = 0;
    for (const sim::TraceRow& row : slip.trace) {
        for (int i = 0; i < slip.wheels; ++i) {
            slip_pi += (row.wheel[i].law == static_cast<uint8_t>(bcu::ActiveLaw::kPiLaw)) ? 1 : 0;
            slip_base += (row.wheel[i].law == static_cast<uint8_t>(bcu::ActiveLaw::kBaseline)) ? 1 : 0;
        }
    }
    for (const sim::TraceRow& row : base.trace) {
        for (int i = 0; i < base.wheels; ++i) {
            const uint8_t law = row.wheel[i].law;
            base_base += (law == static_cast<uint8_t>(bcu::ActiveLaw::kBaseline)) ? 1 : 0;
            base_pi_or_ndi += (law == static_cast<uint8_t>(bcu::ActiveLaw::kPiLaw) ||
                               law == static_cast<uint8_t>(bcu::ActiveLaw::kNdiLaw)) ? 1 : 0;
        }
    }
    EXPECT_GT(slip_pi, 1000);
    EXPECT_EQ(slip_base, 0);
    EXPECT_GT(base_base, 1000);
    EXPECT_EQ(base_pi_or_ndi, 0);
    EXPECT_NE(slip.stopping_distance_m, base.stopping_distance_m);
    // The supervisor is the same: the unit's speed estimate stays within R-09's 5 % under either law.
    EXPECT_LE(base.max_speed_error_pct, 5.0);
}

TEST(BaselineScenarioKey, ParsesTheLawAndRejectsAnythingElseWithFileAndLine) {
    const std::string head = "[scenario]\nname = t\nmodel = aircraft\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n";
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::parse_scenario_text("t.ini", head, sc, err)) << err;
    EXPECT_EQ(sc.law, sim::BcuLaw::kSlip);
    ASSERT_TRUE(sim::parse_scenario_text("t.ini", head + "[bcu]\nlaw = baseline\n", sc, err)) << err;
    EXPECT_EQ(sc.law, sim::BcuLaw::kBaseline);
    EXPECT_STREQ(sim::bcu_law_name(sc.law), "baseline");
    ASSERT_TRUE(sim::parse_scenario_text("t.ini", head + "[bcu]\nlaw = slip\n", sc, err)) << err;
    EXPECT_EQ(sc.law, sim::BcuLaw::kSlip);
    EXPECT_FALSE(sim::parse_scenario_text("t.ini", head + "[bcu]\nlaw = pbm\n", sc, err));
    EXPECT_EQ(err, "t.ini:8: expected bcu.law = slip | baseline, got 'pbm'");
    EXPECT_FALSE(sim::parse_scenario_text("t.ini", head + "[bcu]\nlaw = slip\nlaw = baseline\n", sc, err));
    EXPECT_EQ(err.rfind("t.ini:9: key bcu.law given twice", 0), 0U) << err;
    bool documented = false;
    for (const sim::ScenarioKey& k : sim::scenario_keys()) {
        documented = documented || (std::string(k.section) == "bcu" && std::string(k.key) == "law");
    }
    EXPECT_TRUE(documented) << "bcu_sim --keys lists [bcu] law";
}

}  // namespace
