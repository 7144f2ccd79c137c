// The incumbent baseline's reference speed (control/baseline_reference.hpp, control/BASELINE.md): it follows
// the wheel when not braking, falls at most at the slope the brakes can give, and a spinning-up wheel lifts it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "config/bcu_params.hpp"
#include "control/baseline_reference.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kR = 0.55f;
constexpr float kMass = 64500.0f;
constexpr float kTmax = 90000.0f;

bcu::BaselineReference make_reference() {
    bcu::BaselineReference ref;
    ref.configure(bcu::BaselineReferenceConfig{12.0f, 1.0f, 1.3f, kR, kDt});
    return ref;
}

TEST(BaselineReference, FollowsTheWheelWithoutLimitWhenNotBraking) {
    bcu::BaselineReference ref = make_reference();
    EXPECT_FLOAT_EQ(ref.update(70.0f, false, 0.0f, kMass), 70.0f);
    EXPECT_FLOAT_EQ(ref.update(40.0f, false, 0.0f, kMass), 40.0f);
    EXPECT_FALSE(ref.ramping());
}

TEST(BaselineReference, FallsAtMostAtTheSlopeTheBrakesCanGive) {
    // Slope = margin + allowance x sum(T) / (r m): 1.0 + 1.3 x 120 kNm / (0.55 m x 64.5 t) = 5.40 m/s^2.
    bcu::BaselineReference ref = make_reference();
    ref.update(70.0f, false, 0.0f, kMass);
    const float applied_Nm = 120000.0f;
    const float slope = 1.0f + 1.3f * applied_Nm / (kR * kMass);
    float v = 70.0f;
    for (int k = 0; k < 20; ++k) {
        v = ref.update(30.0f, true, applied_Nm, kMass);   // the wheel skids far below
        EXPECT_TRUE(ref.ramping());
    }
    EXPECT_NEAR(ref.slope_mps2(), slope, 1e-4);
    EXPECT_NEAR(v, 70.0f - 20.0f * slope * kDt, 1e-3);
    // A wheel decelerating slower than the slope is followed exactly.
    EXPECT_FLOAT_EQ(ref.update(v - 0.01f, true, applied_Nm, kMass), v - 0.01f);
    EXPECT_FALSE(ref.ramping());
}

TEST(BaselineReference, SlopeIsBoundedBelowByTheMarginAndAboveByTheMaximum) {
    bcu::BaselineReference ref = make_reference();
    ref.update(50.0f, false, 0.0f, kMass);
    ref.update(0.0f, true, 0.0f, kMass);            // released brakes: drag margin only
    EXPECT_FLOAT_EQ(ref.slope_mps2(), 1.0f);
    ref.update(0.0f, true, 1.0e7f, kMass);          // absurd torque: the upper bound
    EXPECT_FLOAT_EQ(ref.slope_mps2(), 12.0f);
    ref.update(0.0f, true, 1.0e5f, 0.0f);           // invalid weight: no division blow-up
    EXPECT_FLOAT_EQ(ref.slope_mps2(), 12.0f);
}

TEST(BaselineReference, ASpinningUpWheelTakesTheReferenceWithIt) {
    // After a skid the wheel spins back up to the aircraft speed: the reference is re-anchored on it at once.
    bcu::BaselineReference ref = make_reference();
    ref.update(50.0f, false, 0.0f, kMass);
    for (int k = 0; k < 30; ++k) {
        ref.update(20.0f, true, 0.0f, kMass);
    }
    EXPECT_NEAR(ref.speed_mps(), 50.0f - 30.0f * 1.0f * kDt, 1e-3);
    EXPECT_FLOAT_EQ(ref.update(49.9f, true, 0.0f, kMass), 49.9f);
    EXPECT_FALSE(ref.ramping());
}

TEST(BaselineReference, NonFiniteInputsGiveAFiniteReference) {
    bcu::BaselineReference ref = make_reference();
    ref.update(50.0f, false, 0.0f, kMass);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float v = ref.update(nan, true, nan, nan);
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_TRUE(std::isfinite(ref.slope_mps2()));
    EXPECT_GE(v, 0.0f);
}

}  // namespace
