// Aircraft speed (eqs. 43-44), drag constant (eq. 46) and slip (eq. 45) estimates.
#include <gtest/gtest.h>

#include <cmath>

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
    e.start_braking(0.0f);
    EXPECT_NEAR(e.drag_over_mass_1_m(), kd_over_m, 0.03 * kd_over_m);
}

TEST(AircraftSpeedEstimator, IntegratesEquation43FromV0) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    for (int k = 0; k < 20; ++k) {
        e.update_free_rolling(70.0f);
    }
    e.start_braking(4.0f * 127.0f);
    EXPECT_FLOAT_EQ(e.speed_mps(), 70.0f);
    // Four wheels at 36 kNm brake torque on 64.5 t, wheels decelerating with the aircraft: the grip moments are
    // T + J omega' (eq. 2); over 2 s the speed falls by (int T dt + J d omega) / (r m) per eq. 44.
    const double J = 40.0, d_omega_per_tick = -0.05;
    double omega = 127.0;
    for (int k = 0; k < 286; ++k) {
        omega += d_omega_per_tick;
        e.update_braking(4.0f * 36000.0f, static_cast<float>(4.0 * omega), static_cast<float>(J), 64500.0f, 0.0f);
    }
    const double expected = 70.0 - (4.0 * 36000.0 * 286 * kDt + 4.0 * J * d_omega_per_tick * 286) / (kR * 64500.0);
    EXPECT_NEAR(e.speed_mps(), expected, 0.01);
}

TEST(AircraftSpeedEstimator, NeverBelowTheFastestWheel) {
    bcu::AircraftSpeedEstimator e;
    e.configure(kDt, kR, 0.07f, 1.0f);
    e.update_free_rolling(50.0f);
    e.start_braking(0.0f);
    e.update_braking(1.0e6f, 0.0f, 40.0f, 64500.0f, 49.9f);   // absurd grip moment would collapse the estimate
    EXPECT_FLOAT_EQ(e.speed_mps(), 49.9f);
}

TEST(SlipEstimate, Equation45AndItsBounds) {
    EXPECT_FLOAT_EQ(bcu::slip_estimate(63.0f, 70.0f, 1.0f), 0.1f);
    EXPECT_FLOAT_EQ(bcu::slip_estimate(80.0f, 70.0f, 1.0f), 0.0f);
    EXPECT_FLOAT_EQ(bcu::slip_estimate(0.0f, 0.0f, 1.0f), 1.0f);
    EXPECT_FLOAT_EQ(bcu::slip_estimate(NAN, 70.0f, 1.0f), 1.0f);
    EXPECT_FLOAT_EQ(bcu::slip_estimate(10.0f, NAN, 1.0f), 0.0f);
}

}  // namespace
