// Grip moment from the wheel's momentum balance (eq. 2, estimation/grip_momentum.hpp), held while the wheel skids.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/grip_momentum.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kR = 0.55f;

TEST(GripMomentum, MomentumBalanceOfEquation2) {
    bcu::GripMomentum g;
    g.configure(40.0f, kDt, 120000.0f, 0.05f);
    g.start(100.0f);
    // Wheel decelerating at 50 rad/s^2 under 30 kNm: Psi = T + J omega' = 30000 - 40 * 50 = 28 kNm.
    float omega = 100.0f;
    for (int k = 0; k < 50; ++k) {
        omega -= 50.0f * kDt;
        g.update(30000.0f, omega, false);
    }
    EXPECT_NEAR(g.psi_Nm(), 28000.0f, 5.0f);
    EXPECT_NEAR(g.trusted_psi_Nm(), 28000.0f, 50.0f);
}

TEST(GripMomentum, ASkiddingWheelHoldsTheLastTrustedValue) {
    bcu::GripMomentum g;
    g.configure(40.0f, kDt, 120000.0f, 0.05f);
    g.start(100.0f);
    for (int k = 0; k < 50; ++k) {
        g.update(30000.0f, 100.0f, false);
    }
    // Locked: omega 0 and full brake torque; the balance would claim 60 kNm of grip.
    for (int k = 0; k < 20; ++k) {
        EXPECT_NEAR(g.update(60000.0f, 0.0f, true), 30000.0f, 50.0f);
    }
}

}  // namespace
