// The speed estimate with the inertial reference's word (aircraft_speed_estimator.hpp, set_aircraft_motion): the
// word integrated instead of eq. 43, the stop's first anchor a level and later ones the word's innovation, the
// fallback to eq. 43 with an anchor wanted, and the reversers' share of eq. 43 without the word.
#include <gtest/gtest.h>

#include <cmath>

#include "config/param_table.hpp"
#include "estimation/aircraft_speed_estimator.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kR = 0.55f;
constexpr float kMass_kg = 64500.0f;
constexpr float kSumPsi_Nm = 4.0f * 30000.0f;   // 3.4 m/s^2 of grip on 64.5 t

bcu::AircraftSpeedEstimator braking_at(const float v_mps) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.2f, 1.0f, bcu::speed_anchor_config(bcu::kDefaultParams));
    for (int k = 0; k < 40; ++k) {
        e.update_free_rolling(v_mps);
    }
    e.start_braking();
    return e;
}

bcu::AircraftMotion word(const float accel_mps2) { return bcu::AircraftMotion{true, accel_mps2, 0.0f}; }

TEST(InertialSpeedReference, TheWordIsIntegratedInsteadOfTheModel) {
    // The grip term says 3.4 m/s^2, the word 2.0 (a brake-gain error, a lift the model lacks): v_hat follows the
    // word; the fastest wheel (slipping 10 %) never bounds it.
    bcu::AircraftSpeedEstimator e = braking_at(60.0f);
    float v = 60.0f;
    for (int k = 0; k < 500; ++k) {
        e.set_aircraft_motion(word(-2.0f));
        v -= 2.0f * kDt;
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.9f * v, -1.0f);
    }
    EXPECT_NEAR(e.speed_mps(), v, 1.0e-3f * v);
    EXPECT_FLOAT_EQ(e.inertial_innovation_mps2(), 0.0f);
}

TEST(InertialSpeedReference, FirstAnchorIsALevelAndALaterOneMeasuresTheWord) {
    // The word reads 0.6 m/s^2 high. Anchors (a free-rolling wheel at the true speed) every 5 s: the first sets the
    // level, the next finds the word off by the drift over the window.
    const bcu::BcuParams p = bcu::kDefaultParams;
    bcu::AircraftSpeedEstimator e = braking_at(60.0f);
    float v = 60.0f;
    float innovation_after_first = -1.0f;
    const int every = static_cast<int>(5.0f / kDt);
    for (int k = 1; k <= 3 * every + 10; ++k) {
        e.set_aircraft_motion(word(-2.0f + 0.6f));
        v -= 2.0f * kDt;
        const bool free = (k % every) < 3;
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.9f * v, free ? v / (1.0f + p.free_wheel_slip) : -1.0f);
        if (k == every + 10) {
            innovation_after_first = e.inertial_innovation_mps2();
        }
    }
    EXPECT_FLOAT_EQ(innovation_after_first, 0.0f);   // the first anchor: a level, nothing judged
    // Later: the word read high (a correction down), about 0.6 m/s^2 once the correction is spread over the window.
    EXPECT_GT(e.inertial_innovation_mps2(), 0.3f);
    EXPECT_LT(e.inertial_innovation_mps2(), 0.9f);
}

// Seconds from the last of `anchors` free-rolling anchors (every 3 s from the onset) until the estimate asks for
// another at a 0.5 m/s budget (-1: not within 20 s).
float seconds_to_wanted_after(const int anchors) {
    const bcu::BcuParams p = bcu::kDefaultParams;
    bcu::AircraftSpeedEstimator e = braking_at(60.0f);
    float v = 60.0f;
    const int every = static_cast<int>(3.0f / kDt);
    const int last = anchors * every;
    for (int k = 1; k <= last + static_cast<int>(20.0f / kDt); ++k) {
        e.set_aircraft_motion(word(-2.0f));
        v -= 2.0f * kDt;
        const bool free = (k <= last + 2) && ((k % every) < 3) && (k >= every);
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.9f * v, free ? v / (1.0f + p.free_wheel_slip) : -1.0f);
        if ((k > last + 2) && e.anchor_wanted(0.5f)) {
            return static_cast<float>(k - last) * kDt;
        }
    }
    return -1.0f;
}

TEST(InertialSpeedReference, TheProbeScheduleTrustsTheWordMoreOnceAnAnchorHasJudgedIt) {
    // Before a judgement the word's likely error is inertial_drift_sigma_mps2 (0.1): 0.5 m/s in 5 s. A judged
    // window (3 s, spread over inertial_window_s 4 s) leaves half of it, but no less than it resolves, 0.3 / 4:
    // 0.5 m/s in 6.7 s.
    const bcu::BcuParams p = bcu::kDefaultParams;
    const float level_only_s = seconds_to_wanted_after(1);
    EXPECT_NEAR(level_only_s, 0.5f / p.inertial_drift_sigma_mps2, 0.1f);
    const float judged_s = seconds_to_wanted_after(2);
    EXPECT_NEAR(judged_s, 0.5f / (p.anchor_noise_mps / p.inertial_window_s), 0.1f);
    EXPECT_GT(judged_s, level_only_s + 1.0f);
}

TEST(InertialSpeedReference, FallbackToTheModelWantsAnAnchorAndKeepsOnlyAPositiveResidual) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.2f, 1.0f, bcu::speed_anchor_config(bcu::kDefaultParams));
    for (int k = 0; k < 40; ++k) {
        e.update_free_rolling(60.0f);
    }
    e.start_braking(3.0f, 4.9f / kMass_kg);   // a landing: eq. 43's residual b is learnt against the word
    float v = 60.0f;
    for (int k = 0; k < 700; ++k) {
        e.set_aircraft_motion(word(-2.0f));   // less than the grip term says: b learnt negative
        v -= 2.0f * kDt;
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.9f * v, -1.0f);
    }
    EXPECT_LT(e.residual_decel_mps2(), 0.0f);
    EXPECT_FALSE(e.anchor_wanted(1.5f));
    e.set_aircraft_motion(bcu::AircraftMotion{false, 0.0f, 0.0f});
    EXPECT_TRUE(e.anchor_wanted(1.5f));
    EXPECT_EQ(e.residual_decel_mps2(), 0.0f);
}

TEST(InertialSpeedReference, WithoutTheWordTheReversersShareIsInEquationFortyThree) {
    // No word, no anchor: eq. 43 alone; 1.2 m/s^2 of reverse thrust told by the engines adds to the grip term.
    bcu::AircraftSpeedEstimator with_reverse = braking_at(60.0f);
    bcu::AircraftSpeedEstimator without = braking_at(60.0f);
    for (int k = 0; k < 143; ++k) {   // 1 s
        with_reverse.set_aircraft_motion(bcu::AircraftMotion{false, 0.0f, 1.2f});
        without.set_aircraft_motion(bcu::AircraftMotion{false, 0.0f, 0.0f});
        with_reverse.update_braking(kSumPsi_Nm, kMass_kg, 0.0f, -1.0f);
        without.update_braking(kSumPsi_Nm, kMass_kg, 0.0f, -1.0f);
    }
    EXPECT_NEAR(without.speed_mps() - with_reverse.speed_mps(), 1.2f * 143.0f * kDt, 0.01f);
}

}  // namespace
