// The reference stops the distance ratio is judged against: the minimum (every braked wheel at its friction peak)
// and the uniform-efficiency stop (the grip held at a share of the peak throughout; campaign column
// uniform_share_ratio). On one surface the share costs at most 1 / share in distance (less: drag does not scale
// with it); where a slippery stretch begins just past the minimum stop the same share costs far more.
#include <gtest/gtest.h>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

constexpr double kShare = 0.98;

TEST(ReferenceStop, OnOneSurfaceAUniformShareOfThePeakCostsAtMostItsInverse) {
    const sim::Scenario sc = sim_test::shipped_scenario("rto_dry.ini");
    const double min_m = sim::run_min_distance(sc);
    const double ratio = sim::run_uniform_share_distance(sc, kShare) / min_m;
    EXPECT_GT(ratio, 1.0 + 0.5 * (1.0 / kShare - 1.0));
    EXPECT_LE(ratio, 1.0 / kShare);
    EXPECT_DOUBLE_EQ(sim::run_uniform_share_distance(sc, 1.0), min_m);
}

TEST(ReferenceStop, AnIcePatchJustPastTheMinimumStopAmplifiesTheSameShare) {
    sim::Scenario sc = sim_test::shipped_scenario("rto_dry.ini");
    const double min_m = sim::run_min_distance(sc);
    sc.plant.runway = {sim::RunwaySegment{0.0, sim::RunwayCondition::kDry, false, sim::RunwayCondition::kDry},
                       sim::RunwaySegment{0.99 * min_m, sim::RunwayCondition::kIce, false, sim::RunwayCondition::kDry}};
    const double ratio = sim::run_uniform_share_distance(sc, kShare) / sim::run_min_distance(sc);
    EXPECT_GT(ratio, 1.1);   // 2 % less grip on the dry reaches the ice at speed
}

}  // namespace
