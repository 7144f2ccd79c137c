// One firmware parameter set for the family of conditions: masses 55 and 75 t, brake gain -/+10 %,
// dry, wet and snow runways (sim_host/scenarios/family/). The bounds are the measured worst cases with margin,
// stated here and in the README: e% >= 85 %, distance <= 1.10 x minimum, wheel lock <= 0.25 s.
#include <gtest/gtest.h>

#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace {

class Family : public ::testing::TestWithParam<const char*> {};

TEST_P(Family, BrakesEfficientlyWithTheSameParameterSet) {
    sim::Scenario sc;
    std::string err;
    const std::string path = std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios/family/" + GetParam();
    ASSERT_TRUE(sim::load_scenario(path, sc, err)) << err;
    sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.reached_v_end);
    r.min_distance_m = sim::run_min_distance(sc);
    EXPECT_GE(r.efficiency_pct, 85.0);
    EXPECT_LE(r.stopping_distance_m / r.min_distance_m, 1.10);
    EXPECT_LE(r.max_lock_s, 0.25);
    RecordProperty("efficiency_pct", std::to_string(r.efficiency_pct));
}

INSTANTIATE_TEST_SUITE_P(
    MassGainRunway, Family,
    ::testing::Values("rto_m55t_g0.9_dry.ini", "rto_m55t_g0.9_wet.ini", "rto_m55t_g0.9_snow.ini",
                      "rto_m55t_g1.1_dry.ini", "rto_m55t_g1.1_wet.ini", "rto_m55t_g1.1_snow.ini",
                      "rto_m75t_g0.9_dry.ini", "rto_m75t_g0.9_wet.ini", "rto_m75t_g0.9_snow.ini",
                      "rto_m75t_g1.1_dry.ini", "rto_m75t_g1.1_wet.ini", "rto_m75t_g1.1_snow.ini"));

}  // namespace
