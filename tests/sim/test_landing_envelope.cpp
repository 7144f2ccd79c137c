// A modest sweep of the landing envelope in closed loop (a CI subset of sim_host/campaigns/landing.ini): masses
// over the aircraft model's whole documented range 30-100 t, light and firm touchdowns, MAX and full pedals on dry
// and wet, and MED with reverse thrust. Every landing reaches v_end, the weight-on-wheels vote takes the unit to its
// touchdown mode within 1 s of main-gear contact and never back to the air (campaign_landing_stats.hpp, wow_ok), no wheel locks
// longer than 0.1 s, and the speed estimate from spin-up to v_end stays within 15 % (the figures are printed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace {

struct EnvelopeLanding {
    double mass_kg;
    double v0_mps;
    double sink_mps;
    const char* runway;
    const char* crew;        // [crew] lines
    double reverse_N;
};

std::string scenario_text(const EnvelopeLanding& c) {
    return "[scenario]\nname = envelope_landing\nmodel = aircraft\n[maneuver]\nstart = touchdown\nv0_mps = " +
           std::to_string(c.v0_mps) + "\nv_end_mps = 10\nbrake_onset_s = 0.1\nmax_time_s = 240\nsink_rate_mps = " +
           std::to_string(c.sink_mps) + "\npitch_deg = 5\n[aircraft]\nmass_kg = " + std::to_string(c.mass_kg) +
           "\nreverse_thrust_N = " + std::to_string(c.reverse_N) + "\n[runway]\nsegment = 0 " + c.runway +
           "\n[crew]\nbrake_enable = false\n" + c.crew + "\n";
}

class LandingEnvelope : public ::testing::TestWithParam<EnvelopeLanding> {};

TEST_P(LandingEnvelope, WeightOnWheelsNoLockAndTheSpeedReferenceHolds) {
    const EnvelopeLanding c = GetParam();
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::parse_scenario_text("envelope_landing", scenario_text(c), sc, err)) << err;
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.reached_v_end);
    const sim::LandingMetrics& l = r.landing;
    ASSERT_GE(l.ground_mode_s, 0.0);
    EXPECT_LE(l.ground_mode_s - l.main_contact_s, 1.0) << "touchdown seen at " << c.mass_kg << " kg";
    EXPECT_GT(l.first_torque_s, 0.0) << "never braked";
    EXPECT_EQ(l.air_after_ground_s, 0.0) << "back in the air while rolling";
    EXPECT_LE(r.max_lock_s, 0.1);
    EXPECT_LE(r.max_speed_error_spinup_pct, 15.0);   // measured 5.0-12.0 % (the worst 80 t LO with reverse)
    RecordProperty("speed_err_spinup_pct", std::to_string(r.max_speed_error_spinup_pct));
    std::printf("landing %.0f kg: speed error from spin-up %.2f %%, ratio %.3f, touchdown seen %.2f s, first torque %.2f s\n", c.mass_kg,
                r.max_speed_error_spinup_pct, r.stopping_distance_m / std::max(sim::run_min_distance(sc), 1.0),
                l.ground_mode_s - l.main_contact_s, l.first_torque_s - l.main_contact_s);
}

// 30 t: the struts never compress to the discrete's stroke (the wheels' spin-up alone decides); 100 t: the heaviest
// the model documents.
INSTANTIATE_TEST_SUITE_P(
    MassRange, LandingEnvelope,
    ::testing::Values(EnvelopeLanding{30000, 65, 1.0, "dry", "autobrake = max", 0},
                      EnvelopeLanding{32000, 70, 0.4, "wet", "pedal_01 = 1", 0},
                      EnvelopeLanding{36000, 75, 2.0, "dry", "autobrake = med", 50000},
                      EnvelopeLanding{45000, 62, 0.5, "dry", "pedal_01 = 1", 0},
                      EnvelopeLanding{49400, 70.8, 0.55, "dry", "pedal_01 = 1", 0},
                      EnvelopeLanding{64500, 70, 1.0, "wet", "autobrake = max", 60000},
                      EnvelopeLanding{80000, 72, 1.5, "dry", "autobrake = lo", 40000},
                      EnvelopeLanding{100000, 78, 2.5, "wet", "autobrake = max", 0}));

// Landings of the landing campaign (sim_host/campaigns/landing.ini, seed 1; the run number in the name) that gave
// brake torque before every braked wheel had spun up (a bounce ended the touchdown protection in the air) or
// locked a wheel below the antiskid cut-out (the open loop's spin-down release came too late on ice).
struct CampaignLanding {
    const char* what;
    const char* ini;
};

class LandingCampaignReplay : public ::testing::TestWithParam<CampaignLanding> {};

TEST_P(LandingCampaignReplay, NoTorqueBeforeSpinUpAndNoLock) {
    const CampaignLanding c = GetParam();
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::parse_scenario_text(c.what, c.ini, sc, err)) << err;
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.reached_v_end) << c.what;
    const sim::LandingMetrics& l = r.landing;
    ASSERT_GE(l.spinup_s, 0.0) << c.what;
    EXPECT_GT(l.first_torque_s, l.spinup_s) << c.what;
    EXPECT_LE(r.max_lock_s, 0.1) << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    BouncesAndIce, LandingCampaignReplay,
    ::testing::Values(        CampaignLanding{"40.6 t, MAX on dry: bounces, the wheels held at 82 % of the aircraft speed in the air",
                    "[scenario]\n"
                    "name = landing_000332\n"
                    "model = aircraft\n"
                    "seed = 3326754478\n"
                    "[maneuver]\n"
                    "start = touchdown\n"
                    "v_end_mps = 10\n"
                    "brake_onset_s = 0.1\n"
                    "max_time_s = 240\n"
                    "v0_mps = 76.13\n"
                    "sink_rate_mps = 1.299\n"
                    "pitch_deg = 7.34\n"
                    "[aircraft]\n"
                    "mass_kg = 40626\n"
                    "reverse_thrust_N = 0\n"
                    "reverse_delay_s = 1.23\n"
                    "ground_spoilers = true\n"
                    "[runway]\n"
                    "segment = 0 dry\n"
                    "segment = 849 dry\n"
                    "segment = 889 dry\n"
                    "[crew]\n"
                    "brake_enable = false\n"
                    "autobrake = max\n"
                    "[bcu]\n"
                    "law = slip\n"},
        CampaignLanding{"78.3 t, full pedals on very wet: bounces after the first contact",
                    "[scenario]\n"
                    "name = landing_000555\n"
                    "model = aircraft\n"
                    "seed = 2195522990\n"
                    "[maneuver]\n"
                    "start = touchdown\n"
                    "v_end_mps = 10\n"
                    "brake_onset_s = 0.1\n"
                    "max_time_s = 240\n"
                    "v0_mps = 64.35\n"
                    "sink_rate_mps = 2.333\n"
                    "pitch_deg = 5.07\n"
                    "[aircraft]\n"
                    "mass_kg = 78345\n"
                    "reverse_thrust_N = 0\n"
                    "reverse_delay_s = 2.59\n"
                    "ground_spoilers = false\n"
                    "[runway]\n"
                    "segment = 0 very_wet\n"
                    "[crew]\n"
                    "brake_enable = false\n"
                    "pedal_01 = 1\n"
                    "[bcu]\n"
                    "law = slip\n"},
        CampaignLanding{"50.1 t, full pedals, dry then ice: braked at the re-contact on half-spun wheels",
                    "[scenario]\n"
                    "name = landing_000868\n"
                    "model = aircraft\n"
                    "seed = 3628371387\n"
                    "[maneuver]\n"
                    "start = touchdown\n"
                    "v_end_mps = 10\n"
                    "brake_onset_s = 0.1\n"
                    "max_time_s = 240\n"
                    "v0_mps = 76.06\n"
                    "sink_rate_mps = 0.91\n"
                    "pitch_deg = 5.94\n"
                    "[aircraft]\n"
                    "mass_kg = 50066\n"
                    "reverse_thrust_N = 0\n"
                    "reverse_delay_s = 2.67\n"
                    "ground_spoilers = true\n"
                    "[runway]\n"
                    "segment = 0 dry\n"
                    "segment = 68 ice\n"
                    "[crew]\n"
                    "brake_enable = false\n"
                    "pedal_01 = 1\n"
                    "[bcu]\n"
                    "law = slip\n"},
        CampaignLanding{"37.7 t, LO on ice: locked below the antiskid cut-out in the open loop",
                    "[scenario]\n"
                    "name = landing_000277\n"
                    "model = aircraft\n"
                    "seed = 1907766874\n"
                    "[maneuver]\n"
                    "start = touchdown\n"
                    "v_end_mps = 10\n"
                    "brake_onset_s = 0.1\n"
                    "max_time_s = 240\n"
                    "v0_mps = 63.84\n"
                    "sink_rate_mps = 2.058\n"
                    "pitch_deg = 5.8\n"
                    "[aircraft]\n"
                    "mass_kg = 37684\n"
                    "reverse_thrust_N = 0\n"
                    "reverse_delay_s = 2.23\n"
                    "ground_spoilers = false\n"
                    "[runway]\n"
                    "segment = 0 ice\n"
                    "[crew]\n"
                    "brake_enable = false\n"
                    "autobrake = lo\n"
                    "[bcu]\n"
                    "law = slip\n"}));

}  // namespace
