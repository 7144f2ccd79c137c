// Runway segments: condition lookup by along-track distance and the next change point.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/plant.hpp"
#include "plant/runway.hpp"
#include "plant/single_wheel_model.hpp"

namespace sim {
namespace {

TEST(Runway, ConditionAtDistanceFromBrakeOnset) {
    const Runway r({RunwaySegment{0.0, RunwayCondition::kDry}, RunwaySegment{220.0, RunwayCondition::kVeryWet},
                    RunwaySegment{500.0, RunwayCondition::kIce}});
    EXPECT_EQ(r.condition_at(-50.0), RunwayCondition::kDry);  // before the first segment: the first condition
    EXPECT_EQ(r.condition_at(219.999), RunwayCondition::kDry);
    EXPECT_EQ(r.condition_at(220.0), RunwayCondition::kVeryWet);
    EXPECT_EQ(r.condition_at(1e4), RunwayCondition::kIce);
    EXPECT_EQ(r.next_change_after(100.0), 220.0);
    EXPECT_EQ(r.next_change_after(220.0), 500.0);
    EXPECT_TRUE(std::isinf(r.next_change_after(600.0)));
    EXPECT_EQ(Runway({}).condition_at(0.0), RunwayCondition::kDry);
}

TEST(Runway, SingleWheelMeetsTheMuStepWhereItCrossesIt) {
    PlantConfig c;
    c.runway = {RunwaySegment{0.0, RunwayCondition::kDry}, RunwaySegment{100.0, RunwayCondition::kWet}};
    auto p = make_plant(c);  // mass 0: the default 16310 kg
    for (int i = 0; i < 50; ++i) p->advance(0.007);
    p->mark_brake_onset();
    double step_at = -1.0;
    double last_peak = p->wheel(0).mu_peak;
    while (p->distance_since_onset_m() < 150.0) {
        p->advance(0.007);
        if (step_at < 0.0 && p->wheel(0).mu_peak < 0.8 * last_peak)
            step_at = p->distance_since_onset_m();
        last_peak = p->wheel(0).mu_peak;
    }
    EXPECT_NEAR(step_at, 100.0, 70.0 * 0.007 + 1e-6);  // within the tick in which it was crossed
    EXPECT_NEAR(p->wheel(0).normal_load_N, 16310.0 * 9.80665, 1e-6);
}

}  // namespace
}  // namespace sim
