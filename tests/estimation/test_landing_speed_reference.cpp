// The speed estimate of a stop that begins on a landing (aircraft_speed_estimator.hpp, start_braking with a
// landing window): the eq. 46 drag floor, the spin-up as a level (the stop's first anchor is the spin-up's end), and
// the residual deceleration b learnt from the anchors (reverse thrust is not in eq. 43). An RTO's stop is unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "config/param_table.hpp"
#include "estimation/aircraft_speed_estimator.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kR = 0.55f;
constexpr float kMass_kg = 49400.0f;
constexpr float kSumPsi_Nm = 4.0f * 23000.0f;            // 1.85 m/s^2 on 49.4 t (dry, MAX after the PI settles)
constexpr float kGripDecel_mps2 = kSumPsi_Nm / (kR * kMass_kg);
constexpr float kLandingWindow_s = 3.0f;
constexpr float kDragPrior_1_m = 4.9f / kMass_kg;

// One braked landing roll: the truth decelerates by the grip term plus `extra_mps2` (reverse thrust); the wheels
// slip 5 % (the fastest-wheel bound holds v_hat above 0.95 v), one is read free-rolling on the ticks asked for.
struct LandingRoll {
    bcu::AircraftSpeedEstimator e;
    float v = 60.0f;
    float extra_mps2 = 0.0f;
    LandingRoll() {
        e.configure(kDt, kR, 0.2f, 1.0f, bcu::speed_anchor_config(bcu::kDefaultParams));
        for (int k = 0; k < 40; ++k) {
            e.update_free_rolling(v);   // free rolling at a constant speed: nothing for eq. 46 to see (a bounce)
        }
        e.start_braking(kLandingWindow_s, kDragPrior_1_m);
    }
    void tick(bool free_wheel) {
        v -= (kGripDecel_mps2 + extra_mps2) * kDt;
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.95f * v, free_wheel ? v : -1.0f);
    }
    void roll(float seconds, float anchor_every_s) {
        const int n = static_cast<int>(seconds / kDt);
        const int every = static_cast<int>(anchor_every_s / kDt);
        for (int k = 1; k <= n; ++k) {
            tick((every > 0) && ((k % every) < 3));   // a probe: 3 ticks free rolling
        }
    }
};

TEST(LandingSpeedReference, EquationFortySixWindowWithoutDecelerationTakesTheDragFloor) {
    LandingRoll r;
    EXPECT_FLOAT_EQ(r.e.drag_over_mass_1_m(), kDragPrior_1_m);
    bcu::AircraftSpeedEstimator rto;
    rto.configure(kDt, kR, 0.2f, 1.0f);
    for (int k = 0; k < 40; ++k) {
        rto.update_free_rolling(60.0f);
    }
    rto.start_braking();   // a ground start: eq. 46 alone
    EXPECT_FLOAT_EQ(rto.drag_over_mass_1_m(), 0.0f);
}

TEST(LandingSpeedReference, TheSpinUpIsALevelNotAModelErrorToLearnFrom) {
    // Braking begins with the wheels at 40 m/s (spun up in a bounce, the aircraft at 60): the fastest wheel then
    // lifts v_hat to 60 within 0.2 s. Learnt as a model error, that 20 m/s lift would drive the grip scale (or b)
    // to its bound; as a level, the first anchor afterwards finds v_hat right.
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.2f, 1.0f, bcu::speed_anchor_config(bcu::kDefaultParams));
    for (int k = 0; k < 40; ++k) {
        e.update_free_rolling(40.0f);
    }
    e.start_braking(kLandingWindow_s, kDragPrior_1_m);
    float v = 60.0f;
    for (int k = 0; k < 30; ++k) {   // spin-up: the braked wheels rise to 0.95 v
        v -= kGripDecel_mps2 * kDt;
        const float wheel = 40.0f + (0.95f * v - 40.0f) * static_cast<float>(k) / 29.0f;
        e.update_braking(kSumPsi_Nm, kMass_kg, wheel, -1.0f);
    }
    for (int k = 0; k < 300; ++k) {
        v -= (kGripDecel_mps2 + kDragPrior_1_m * v * v) * kDt;
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.95f * v, ((k % 140) < 3) ? v : -1.0f);
    }
    EXPECT_NEAR(e.residual_decel_mps2(), 0.0f, 0.1f);
    EXPECT_NEAR(e.speed_mps(), v, 0.3f);
}

TEST(LandingSpeedReference, TheResidualLearnsReverseThrustFromTheAnchors) {
    // 1.2 m/s^2 of reverse thrust (60 kN on 49.4 t), not in eq. 43, probes every 1.5 s.
    LandingRoll r;
    r.extra_mps2 = 1.2f;
    r.roll(6.0f, 1.5f);
    EXPECT_NEAR(r.e.residual_decel_mps2(), 1.2f, 0.25f);
    // Between anchors the estimate then holds: 1.4 s without one.
    float worst = 0.0f;
    for (int k = 0; k < 200; ++k) {
        r.tick(false);
        worst = std::max(worst, std::abs(r.e.speed_mps() - r.v));
    }
    EXPECT_LT(worst, 0.4f) << "an unlearnt 1.2 m/s^2 drifts 1.7 m/s in 1.4 s";
}

TEST(LandingSpeedReference, TheResidualFollowsTheReverseStowing) {
    LandingRoll r;
    r.extra_mps2 = 1.2f;
    r.roll(6.0f, 1.5f);
    r.extra_mps2 = 0.0f;   // stowed at 70 kt
    r.roll(6.0f, 1.5f);
    EXPECT_NEAR(r.e.residual_decel_mps2(), 0.0f, 0.25f);
}

TEST(LandingSpeedReference, AnUnanchoredResidualAsksForAProbe) {
    LandingRoll r;
    const float budget_mps = 1.0f;
    EXPECT_FALSE(r.e.anchor_wanted(budget_mps));
    r.roll(1.5f, 0.0f);   // the prior spread (1 m/s^2) over 1.5 s is more than 1 m/s of likely error
    EXPECT_TRUE(r.e.anchor_wanted(budget_mps));
}

TEST(LandingSpeedReference, AGroundStartHasNoResidual) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.2f, 1.0f, bcu::speed_anchor_config(bcu::kDefaultParams));
    e.update_free_rolling(60.0f);
    e.start_braking();
    float v = 60.0f;
    for (int k = 0; k < 1000; ++k) {
        v -= (kGripDecel_mps2 + 1.2f) * kDt;
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.95f * v, ((k % 200) < 3) ? v : -1.0f);
    }
    EXPECT_FLOAT_EQ(e.residual_decel_mps2(), 0.0f);
}

}  // namespace
