// Autobrake deceleration loop (supervisor/autobrake.hpp, LANDING.md): the jerk-limited demand build-up and the
// integral held while the antiskid limits.
#include <gtest/gtest.h>

#include <cmath>

#include "config/bcu_params.hpp"
#include "supervisor/autobrake.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kMass_kg = 64500.0f;
constexpr float kR_m = 0.55f;
constexpr float kJerk_mps3 = 3.0f;  // supervisor.cpp kJerk_mps3, LANDING.md

bcu::Autobrake med_autobrake() {
    const bcu::BcuParams p = bcu::default_params();
    bcu::Autobrake a;
    a.configure(bcu::AutobrakeConfig{kDt, p.autobrake_lo_mps2, p.autobrake_med_mps2, p.autobrake_lo_delay_s,
                                     p.autobrake_med_delay_s, p.autobrake_disarm_pedal_01, kJerk_mps3, 1.0f, 1.0f,
                                     0.1f});
    return a;
}

bcu::AutobrakeInputs ground(float v_mps, bool limited) {
    return bcu::AutobrakeInputs{bcu::AutobrakeSelect::kMed, bcu::BrakeMode::kGround, 10.0f, 0.0f, false, v_mps,
                                kMass_kg, kR_m, 4U, 90000.0f, limited};
}

TEST(AutobrakeLanding, DemandBuildsUpNoFasterThanTheJerkLimit) {
    bcu::Autobrake a = med_autobrake();
    // Torque per wheel per m/s^2 (a m r / n) times the jerk limit: the largest demand step of one tick.
    const float slew_Nm = kMass_kg * kR_m / 4.0f * kJerk_mps3 * kDt;
    float prev = 0.0f;
    float largest = 0.0f;
    for (int k = 0; k < 600; ++k) {
        const float d = a.update(ground(60.0f, false));  // speed held: the loop sees no deceleration
        largest = std::max(largest, std::fabs(d - prev));
        prev = d;
    }
    EXPECT_EQ(a.state(), bcu::AutobrakeState::kActive);
    EXPECT_LE(largest, slew_Nm * 1.0001f);
    EXPECT_GT(largest, 0.5f * slew_Nm);
    EXPECT_GT(prev, 3.0f * kMass_kg * kR_m / 4.0f);  // integral wound past the feed-forward of the target
}

TEST(AutobrakeLanding, IntegralHeldWhileTheAntiskidLimits) {
    bcu::Autobrake free_run = med_autobrake();
    bcu::Autobrake limited = med_autobrake();
    float d_free = 0.0f;
    float d_limited = 0.0f;
    for (int k = 0; k < 1500; ++k) {  // 10.5 s with no deceleration: only a limit on the integral can hold it
        d_free = free_run.update(ground(60.0f, false));
        d_limited = limited.update(ground(60.0f, k > 100));
    }
    // Free: the integral winds up to the torque limit. Limited: it stays where it was at the hold, so the demand
    // is the feed-forward and proportional terms, a m r / n (target + K_p error), plus that small integral.
    EXPECT_FLOAT_EQ(d_free, 90000.0f);
    const float nm = kMass_kg * kR_m / 4.0f;
    EXPECT_LT(d_limited, nm * 2.0f * 3.0f + 0.1f * d_free);
    EXPECT_LT(d_limited, d_free - 20000.0f);
    EXPECT_TRUE(limited.regulating());
}

}  // namespace
