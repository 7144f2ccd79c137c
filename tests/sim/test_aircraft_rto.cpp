// The paper's two rejected take-offs on the validation aircraft, firmware in the loop with BCU signals only:
// efficiency (eq. 47) at least the paper's, distance ratio to the minimum at most the paper's (Table 1), no lock.
#include <gtest/gtest.h>

#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace {

struct PaperRow {
    const char* file;
    double efficiency_pct;
    double distance_m;
    double min_distance_m;
};

class AircraftRto : public ::testing::TestWithParam<PaperRow> {};

TEST_P(AircraftRto, BeatsTable1) {
    const PaperRow row = GetParam();
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::load_scenario(std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios/" + row.file, sc, err)) << err;
    sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.reached_v_end);
    r.min_distance_m = sim::run_min_distance(sc);
    // The plant reproduces the paper's minimum attainable distance within 5 %.
    EXPECT_NEAR(r.min_distance_m, row.min_distance_m, 0.05 * row.min_distance_m);
    EXPECT_GE(r.efficiency_pct, row.efficiency_pct);
    EXPECT_LE(r.stopping_distance_m / r.min_distance_m, row.distance_m / row.min_distance_m);
    EXPECT_LE(r.max_lock_s, 0.1);
    RecordProperty("efficiency_pct", std::to_string(r.efficiency_pct));
    RecordProperty("stopping_distance_m", std::to_string(r.stopping_distance_m));
}

INSTANTIATE_TEST_SUITE_P(Table1, AircraftRto,
                         ::testing::Values(PaperRow{"rto_dry.ini", 95.67, 571.0, 535.0},
                                           PaperRow{"rto_dry_to_very_wet.ini", 94.51, 1095.0, 1000.0}));

}  // namespace
