// Aircraft speed (eqs. 43-44), drag constant (eq. 46) and slip (eq. 45) estimates.
#include <gtest/gtest.h>

#include <cmath>

#include "config/bcu_params.hpp"
#include "estimation/aircraft_speed_estimator.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kR = 0.55f;

TEST(AircraftSpeedEstimator, DragConstantFromFreeRollingDecelerationEq46) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    const double kd_over_m = 1.1e-4;   // A320: 7 N s^2/m^2 / 64.5 t
    double v = 70.0;
    for (int k = 0; k < 30; ++k) {
        e.update_free_rolling(static_cast<float>(v));
        v -= kd_over_m * v * v * kDt;
    }
    e.start_braking();
    EXPECT_NEAR(e.drag_over_mass_1_m(), kd_over_m, 0.03 * kd_over_m);
}

TEST(AircraftSpeedEstimator, IntegratesEquation43FromV0) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    for (int k = 0; k < 20; ++k) {
        e.update_free_rolling(70.0f);
    }
    e.start_braking();
    EXPECT_FLOAT_EQ(e.speed_mps(), 70.0f);
    // Four wheels at 36 kNm grip moment each on 64.5 t: decel = 4 * 36e3 / (0.55 * 64500) = 4.06 m/s^2, 2 s.
    for (int k = 0; k < 286; ++k) {
        e.update_braking(4.0f * 36000.0f, 64500.0f, 0.0f, -1.0f);
    }
    EXPECT_NEAR(e.speed_mps(), 70.0 - 4.0 * 36000.0 / (kR * 64500.0) * 286 * kDt, 0.01);
}

TEST(AircraftSpeedEstimator, PullsTowardsTheLinearTyreAnchorAtItsTimeConstant) {
    // No grip, no drag: v_hat holds 70 m/s; an anchor at 69 m/s pulls it by 1 - exp(-t / tau) of the 1 m/s gap
    // (tau = linear_anchor_tau_s, 2 s), and the fastest-wheel bound still holds it above a wheel at 69.5 m/s.
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    for (int k = 0; k < 20; ++k) {
        e.update_free_rolling(70.0f);
    }
    e.start_braking();
    const int ticks = 286;   // 2.0 s
    for (int k = 0; k < ticks; ++k) {
        e.set_linear_anchor(69.0f);
        e.update_braking(0.0f, 64500.0f, 0.0f, -1.0f);
    }
    const double tau_s = bcu::kDefaultParams.linear_anchor_tau_s;
    EXPECT_NEAR(e.speed_mps(), 69.0 + std::pow(1.0 - kDt / tau_s, ticks), 0.01);
    for (int k = 0; k < 2000; ++k) {
        e.set_linear_anchor(69.0f);
        e.update_braking(0.0f, 64500.0f, 69.5f, -1.0f);
    }
    EXPECT_FLOAT_EQ(e.speed_mps(), 69.5f);
    e.set_linear_anchor(-1.0f);   // none: the estimate holds
    e.update_braking(0.0f, 64500.0f, 0.0f, -1.0f);
    EXPECT_FLOAT_EQ(e.speed_mps(), 69.5f);
}

TEST(AircraftSpeedEstimator, GroundSpeedIsVHatOnTheLoadedRadius) {
    // v_hat is in the wheels' nominal-radius units; at the reference mass the ratio is 1, heavier tyres roll on a
    // smaller radius: the ground speed is v_hat (1 - radius_share_per_kg (m - m_ref)), bounded to 5 %.
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    e.update_free_rolling(60.0f);
    const float m_ref = bcu::kDefaultParams.radius_reference_mass_kg;
    const double share = bcu::kDefaultParams.radius_share_per_kg;
    EXPECT_FLOAT_EQ(e.ground_speed_mps(m_ref), 60.0f);
    EXPECT_NEAR(e.ground_speed_mps(m_ref + 30000.0f), 60.0 * (1.0 - share * 30000.0), 1e-3);
    EXPECT_NEAR(e.ground_speed_mps(m_ref - 30000.0f), 60.0 * (1.0 + share * 30000.0), 1e-3);
    EXPECT_NEAR(e.ground_speed_mps(1.0e6f), 60.0 * 0.95, 1e-3);
    EXPECT_TRUE(std::isfinite(e.ground_speed_mps(std::nanf(""))));
}

TEST(AircraftSpeedEstimator, DecelerationIsBoundedByWhatFrictionCanGive) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    e.update_free_rolling(50.0f);
    e.start_braking();
    for (int k = 0; k < 100; ++k) {   // 0.7 s of an absurd grip moment
        e.update_braking(1.0e6f, 10000.0f, 0.0f, -1.0f);
    }
    EXPECT_NEAR(e.speed_mps(), 50.0f - 1.7f * 9.80665f * 0.7f, 0.05f);
}

TEST(AircraftSpeedEstimator, NeverBelowTheFastestWheel) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    e.update_free_rolling(50.0f);
    e.start_braking();
    e.update_braking(1.0e6f, 64500.0f, 49.9f, -1.0f);   // absurd grip moment would collapse the estimate
    EXPECT_FLOAT_EQ(e.speed_mps(), 49.9f);
}

TEST(AircraftSpeedEstimator, ARequestedAnchorIsWantedUntilAFreeRollingWheelGivesOne) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    e.update_free_rolling(60.0f);
    e.start_braking();
    e.update_braking(4.0f * 30000.0f, 64500.0f, 0.0f, -1.0f);
    const float budget_mps = 100.0f;   // far above what the scale spread can build up in one tick
    EXPECT_FALSE(e.anchor_wanted(budget_mps));
    e.trusted_wheels_changed();
    for (int k = 0; k < 50; ++k) {
        e.update_braking(4.0f * 30000.0f, 64500.0f, 0.0f, -1.0f);   // fastest-wheel bound inactive, no free wheel
        EXPECT_TRUE(e.anchor_wanted(budget_mps)) << k;
    }
    e.update_braking(4.0f * 30000.0f, 64500.0f, 0.0f, e.speed_mps());   // a free-rolling wheel anchors
    EXPECT_FALSE(e.anchor_wanted(budget_mps));
    e.trusted_wheels_changed();
    e.reset();
    EXPECT_FALSE(e.anchor_wanted(budget_mps)) << "a power-up starts with no request";
    e.update_free_rolling(60.0f);
    e.trusted_wheels_changed();   // before braking: the stop's first probe anchors anyway
    e.start_braking();
    e.update_braking(4.0f * 30000.0f, 64500.0f, 0.0f, -1.0f);
    EXPECT_FALSE(e.anchor_wanted(budget_mps)) << "a new stop starts with no request";
}

// A brake gain of 0.7: the model's deceleration is 1 / 0.7 of the truth, so v_hat rides the fastest wheel, which
// slips 5 %. Its lifts must neither restart the comparison window nor go unlearnt.
struct LowGainStop {
    static constexpr float kSumPsi_Nm = 4.0f * 30000.0f;
    static constexpr float kMass_kg = 64500.0f;
    bcu::AircraftSpeedEstimator e;
    float v = 60.0f;
    explicit LowGainStop(const bcu::SpeedAnchorConfig& a) {
        e.configure(kDt, kR, 0.07f, 1.0f, a);
        e.update_free_rolling(v);
        e.start_braking();
    }
    void tick(bool free_wheel, bool bound = true) {
        v -= 0.7f * kSumPsi_Nm / (kR * kMass_kg) * kDt;
        e.update_braking(kSumPsi_Nm, kMass_kg, bound ? (0.95f * v) : 0.0f, free_wheel ? v : -1.0f);
    }
    void free_episode() {
        for (int k = 0; k < 3; ++k) {
            tick(true);
        }
        tick(false);
    }
};

TEST(AircraftSpeedEstimator, FastestWheelLiftsPastTheBudgetAskForAProbe) {
    // No scale spread: only the bound's lifts can ask.
    bcu::SpeedAnchorConfig a = bcu::speed_anchor_config(bcu::kDefaultParams);
    a.scale_prior_sigma = 0.001f;
    a.scale_sigma_min = 0.0f;
    a.scale_drift_sigma = 0.0f;
    LowGainStop s(a);
    const float budget_mps = 1.0f;
    int asked_at = -1;
    for (int k = 0; (k < 2000) && (asked_at < 0); ++k) {
        s.tick(false);
        asked_at = s.e.anchor_wanted(budget_mps) ? k : -1;
    }
    ASSERT_GE(asked_at, 0) << "the bound's lifts never asked for a probe";
    EXPECT_NEAR(s.e.speed_mps(), 0.95f * s.v, 0.05f) << "v_hat rides the slipping wheel";
    // It reached the bound when the model error was 5 % of the speed, then the lifts took ~1 s to pass the budget.
    const float a_err_mps2 = 0.3f * LowGainStop::kSumPsi_Nm / (kR * LowGainStop::kMass_kg);
    EXPECT_NEAR(static_cast<float>(asked_at) * kDt, (3.0f + budget_mps) / a_err_mps2, 0.5f);
}

TEST(AircraftSpeedEstimator, TheBoundsLiftsTeachTheScaleWithTheNextFreeAnchor) {
    LowGainStop s(bcu::speed_anchor_config(bcu::kDefaultParams));
    for (int k = 0; k < 214; ++k) {   // 1.5 s to the first probe: a predicted drop worth an episode
        s.tick(false);
    }
    s.free_episode();                  // the stop's first free-rolling episode (it teaches the scale too)
    for (int k = 0; k < 700; ++k) {    // 4.9 s: v_hat reaches the bound and rides it
        s.tick(false);
    }
    s.free_episode();                  // this one closes the window: lifts + anchor teach the scale
    const float v_start = s.v;
    const float vhat_start = s.e.speed_mps();
    for (int k = 0; k < 286; ++k) {    // 2 s without an anchor and with the bound out of reach
        s.tick(false, false);
    }
    const float model_drop = vhat_start - s.e.speed_mps();
    const float true_drop = v_start - s.v;
    EXPECT_NEAR(model_drop / true_drop, 1.0f, 0.05f) << "the learnt scale predicts the true deceleration";
}

TEST(AircraftSpeedEstimator, ABrakeGainRescaleDividesTheLearntScaleAndAsksForAnAnchor) {
    // Learn a scale on a low-gain stop, then the torque model's gain is multiplied by 1.2: the same pressures now
    // give 1.2 x the grip moments, so the scale is divided by 1.2 and the model's deceleration is unchanged.
    LowGainStop s(bcu::speed_anchor_config(bcu::kDefaultParams));
    for (int k = 0; k < 214; ++k) {
        s.tick(false);
    }
    s.free_episode();
    const float c = s.e.grip_scale();
    EXPECT_LT(c, 0.95f);   // it learnt the 0.7
    EXPECT_FALSE(s.e.anchor_wanted(10.0f));
    s.e.brake_gain_rescaled(1.2f);
    EXPECT_NEAR(s.e.grip_scale(), c / 1.2f, 1e-6f);
    s.e.brake_gain_rescaled(4.0f);   // within the scale's range whatever the ratio
    EXPECT_NEAR(s.e.grip_scale(), bcu::kDefaultParams.grip_scale_est_min, 1e-6f);
    EXPECT_TRUE(s.e.anchor_wanted(10.0f));   // v_hat may have drifted while the old gain drove it
    // A request alone keeps the learnt scale.
    LowGainStop r(bcu::speed_anchor_config(bcu::kDefaultParams));
    for (int k = 0; k < 214; ++k) {
        r.tick(false);
    }
    r.free_episode();
    const float c2 = r.e.grip_scale();
    r.e.request_anchor();
    EXPECT_TRUE(r.e.anchor_wanted(10.0f));
    EXPECT_FLOAT_EQ(r.e.grip_scale(), c2);
}

TEST(SlipEstimate, Equation45AndItsBounds) {
    EXPECT_FLOAT_EQ(bcu::slip_estimate(63.0f, 70.0f, 1.0f), 0.1f);
    EXPECT_FLOAT_EQ(bcu::slip_estimate(80.0f, 70.0f, 1.0f), 0.0f);
    EXPECT_FLOAT_EQ(bcu::slip_estimate(0.0f, 0.0f, 1.0f), 0.0f);   // standstill / no reading: undefined, none
    EXPECT_FLOAT_EQ(bcu::slip_estimate(0.0f, 5.0f, 1.0f), 1.0f);   // locked wheel
    EXPECT_FLOAT_EQ(bcu::slip_estimate(NAN, 70.0f, 1.0f), 1.0f);
    EXPECT_FLOAT_EQ(bcu::slip_estimate(10.0f, NAN, 1.0f), 0.0f);
}

TEST(AircraftSpeedEstimator, TheFirstAnchorOfAStopTeachesTheScaleSoNoSecondProbeIsAskedAtOnce) {
    // A brake gain of 0.7 without the fastest-wheel bound: only the first probe's anchor can show the model error.
    LowGainStop s(bcu::speed_anchor_config(bcu::kDefaultParams));
    for (int k = 0; k < 214; ++k) {   // 1.5 s to the first probe
        s.tick(false, false);
    }
    s.free_episode();
    const float budget_mps = 0.03f * s.v;   // probe_error_budget of the speed
    const float v_start = s.v;
    const float vhat_start = s.e.speed_mps();
    for (int k = 0; k < 143; ++k) {   // probe_period_min_s later, when a second probe could come
        s.tick(false, false);
        EXPECT_FALSE(s.e.anchor_wanted(budget_mps)) << k;
    }
    const float model_drop = vhat_start - s.e.speed_mps();
    EXPECT_NEAR(model_drop / (v_start - s.v), 1.0f, 0.05f) << "the learnt scale predicts the true deceleration";
}

TEST(AircraftSpeedEstimator, AProbedWheelIsReadOnTheRadiusTheLoadTransferGivesIt) {
    // Braking moves load to the nose gear: a main wheel rolls on a larger radius, so its r omega on the nominal r
    // reads low by anchor_radius_share_per_N x m a. The anchor takes that off; without it v_hat follows the low
    // reading.
    const float mass_kg = 64500.0f;
    const float sum_psi_Nm = 4.0f * 36000.0f;
    const float decel_mps2 = sum_psi_Nm / (kR * mass_kg);
    for (const bool corrected : {true, false}) {
        bcu::SpeedAnchorConfig a = bcu::speed_anchor_config(bcu::kDefaultParams);
        a.radius_share_per_N = corrected ? bcu::kDefaultParams.anchor_radius_share_per_N : 0.0f;
        bcu::AircraftSpeedEstimator e;
        e.configure(kDt, kR, 0.07f, 1.0f, a);
        e.update_free_rolling(60.0f);
        e.start_braking();
        float v = 60.0f;
        const float read_low = bcu::kDefaultParams.anchor_radius_share_per_N * mass_kg * decel_mps2;
        for (int k = 0; k < 10; ++k) {
            v -= decel_mps2 * kDt;
            const float wheel_mps = v * (1.0f - read_low) / (1.0f + a.free_wheel_slip);
            e.update_braking(sum_psi_Nm, mass_kg, 0.0f, wheel_mps);
        }
        if (corrected) {
            EXPECT_NEAR(e.speed_mps(), v, 0.01f);
        } else {
            EXPECT_NEAR(e.speed_mps(), v * (1.0f - read_low), 0.01f);
            EXPECT_GT(v * read_low, 0.25f);   // ~0.5 % of the speed at a dry deceleration
        }
    }
}

// The model right (brake gain 1), the scale learnt from a first probe: a "free" wheel reading a quarter below the
// aircraft (a probed wheel caught slipping by a step onto ice) is refused; an anchor a little low is taken, and after
// a change of the trusted wheels even the far one is.
float speed_after_low_anchor(float read_share, bool trusted_changed, float gate_sigmas, float& v_true) {
    constexpr float kSumPsi_Nm = 4.0f * 30000.0f;
    constexpr float kMass_kg = 64500.0f;
    bcu::SpeedAnchorConfig a = bcu::speed_anchor_config(bcu::kDefaultParams);
    a.gate_sigmas = gate_sigmas;
    a.radius_share_per_N = 0.0f;
    a.free_wheel_slip = 0.0f;
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f, a);
    e.update_free_rolling(60.0f);
    e.start_braking();
    float v = 60.0f;
    auto tick = [&](float free_mps) {
        v -= kSumPsi_Nm / (kR * kMass_kg) * kDt;
        e.update_braking(kSumPsi_Nm, kMass_kg, 0.0f, free_mps < 0.0f ? -1.0f : free_mps);
    };
    for (int k = 0; k < 214; ++k) tick(-1.0f);
    for (int k = 0; k < 3; ++k) tick(v - kSumPsi_Nm / (kR * kMass_kg) * kDt);   // the first probe, read true
    for (int k = 0; k < 100; ++k) tick(-1.0f);
    if (trusted_changed) e.trusted_wheels_changed();
    for (int k = 0; k < 3; ++k) tick(read_share * (v - kSumPsi_Nm / (kR * kMass_kg) * kDt));
    v_true = v;
    return e.speed_mps();
}

TEST(AircraftSpeedEstimator, AFreeWheelFarBelowWhatTheEstimateCanHaveDriftedByIsRefused) {
    const float gate = 6.0f;   // anchor_gate_sigmas is off by default (estimation/DESIGN.md)
    float v = 0.0f;
    float vhat = speed_after_low_anchor(0.75f, false, gate, v);
    EXPECT_NEAR(vhat, v, 0.2f);
    vhat = speed_after_low_anchor(0.75f, false, 0.0f, v);
    EXPECT_NEAR(vhat, 0.75f * v, 0.2f) << "without the gate it is taken";
    vhat = speed_after_low_anchor(0.75f, true, gate, v);
    EXPECT_NEAR(vhat, 0.75f * v, 0.2f) << "after a change of the trusted wheels the model is in doubt: taken";
    const float small_low = 1.0f - (1.0f / 50.0f);   // 1 m/s at ~50 m/s, inside what the estimate can drift by
    vhat = speed_after_low_anchor(small_low, false, gate, v);
    EXPECT_NEAR(vhat, small_low * v, 0.05f);
    vhat = speed_after_low_anchor(1.2f, false, gate, v);
    EXPECT_NEAR(vhat, 1.2f * v, 0.2f) << "a free wheel never reads above the aircraft: a high anchor is always taken";
}

}  // namespace
