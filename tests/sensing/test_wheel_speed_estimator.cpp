// Fixed-position speed estimator (paper ref. 20, eq. 12) on exact tooth sequences.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "sensing/wheel_speed_estimator.hpp"

namespace {

constexpr double kTick_s = 0.007;
constexpr int kTeeth = 100;

// Ideal tooth wheel at constant speed: edge k at k * 2 pi / (N omega), floored to microseconds.
struct ToothWheel {
    double omega_rad_s;
    double phase_s;
    uint32_t count_at(double t) const {
        const double period = 2.0 * M_PI / (kTeeth * omega_rad_s);
        return (t < phase_s) ? 0U : static_cast<uint32_t>(std::floor((t - phase_s) / period)) + 1U;
    }
    uint32_t last_edge_us(double t) const {
        const double period = 2.0 * M_PI / (kTeeth * omega_rad_s);
        const uint32_t n = count_at(t);
        return (n == 0U) ? 0U : static_cast<uint32_t>(std::floor((phase_s + (n - 1) * period) * 1e6));
    }
};

TEST(WheelSpeedEstimator, ConstantSpeedIsExactToTimerResolution) {
    bcu::WheelSpeedEstimator e;
    e.configure(kTeeth, 250.0f, 500000U);
    const ToothWheel w{127.0, 0.0003};
    for (int k = 1; k < 200; ++k) {
        const double t = k * kTick_s;
        e.update(w.count_at(t), w.last_edge_us(t), static_cast<uint32_t>(t * 1e6));
    }
    EXPECT_NEAR(e.speed_rad_s(), 127.0f, 127.0f * 2e-4f);
}

TEST(WheelSpeedEstimator, DelayMatchesEquation12) {
    // Decelerating wheel: the estimate is the mean speed between the latest edges, i.e. the speed about half a
    // tooth period + half the time since the last edge earlier; the worst case is eq. 12's 2 pi/(omega N) + Ts/2.
    bcu::WheelSpeedEstimator e;
    e.configure(kTeeth, 250.0f, 500000U);
    const double decel = 80.0;  // rad/s^2
    double angle = 0.0, omega = 120.0, t = 0.0;
    uint32_t count = 0, last_us = 0;
    const double dt = 1e-6;
    double max_lag_s = 0.0, sum_lag_s = 0.0, sum_eq12_s = 0.0;
    for (int k = 1; k < 100; ++k) {
        while (t < k * kTick_s) {
            angle += omega * dt;
            omega -= decel * dt;
            t += dt;
            if (angle >= (count + 1) * 2.0 * M_PI / kTeeth) {
                ++count;
                last_us = static_cast<uint32_t>(t * 1e6);
            }
        }
        const float est = e.update(count, last_us, static_cast<uint32_t>(t * 1e6));
        if (k > 3) {
            const double lag_s = (static_cast<double>(est) - omega) / decel;
            const double tooth_s = 2.0 * M_PI / (omega * kTeeth);
            const double eq12_s = tooth_s + kTick_s / 2.0;
            // The averaging interval spans up to one tick plus one tooth, and the latest edge is up to one tooth
            // old: lag <= Ts/2 + 1.5 tooth periods. Eq. 12 is the conservative mean.
            EXPECT_GT(lag_s, 0.0);
            EXPECT_LT(lag_s, eq12_s + tooth_s / 2.0 + 1e-5) << "tick " << k;
            max_lag_s = std::max(max_lag_s, lag_s);
            sum_lag_s += lag_s;
            sum_eq12_s += eq12_s;
        }
    }
    EXPECT_GT(max_lag_s, 0.001);
    EXPECT_LT(sum_lag_s, sum_eq12_s);
    EXPECT_GT(sum_lag_s, 0.6 * sum_eq12_s);
}

TEST(WheelSpeedEstimator, SlowWheelWithoutEdgesInATickIsBoundedByOneTooth) {
    bcu::WheelSpeedEstimator e;
    e.configure(kTeeth, 250.0f, 500000U);
    // One edge every 20 ms: omega = 2 pi / (100 * 0.02) = 3.14 rad/s; most ticks see no edge.
    const ToothWheel w{M_PI, 0.001};
    for (int k = 1; k < 40; ++k) {
        const double t = k * kTick_s;
        const float est = e.update(w.count_at(t), w.last_edge_us(t), static_cast<uint32_t>(t * 1e6));
        const double since = t - w.last_edge_us(t) * 1e-6;
        if (k > 10) {
            EXPECT_LE(est, 2.0 * M_PI / kTeeth / std::max(since, 1e-6) + 1e-3);
            EXPECT_LE(est, M_PI * 1.01);
            EXPECT_GE(est, M_PI * 0.3);
        }
    }
}

TEST(WheelSpeedEstimator, StoppedWheelReadsZero) {
    bcu::WheelSpeedEstimator e;
    e.configure(kTeeth, 250.0f, 500000U);
    const ToothWheel w{50.0, 0.0};
    int k = 1;
    for (; k < 20; ++k) {
        const double t = k * kTick_s;
        e.update(w.count_at(t), w.last_edge_us(t), static_cast<uint32_t>(t * 1e6));
    }
    EXPECT_NEAR(e.speed_rad_s(), 50.0f, 0.1f);
    const uint32_t frozen_count = w.count_at(19 * kTick_s);
    const uint32_t frozen_time = w.last_edge_us(19 * kTick_s);
    float prev = e.speed_rad_s();
    for (; k < 120; ++k) {  // wheel locks: no more edges
        const float est = e.update(frozen_count, frozen_time, static_cast<uint32_t>(k * kTick_s * 1e6));
        EXPECT_LE(est, prev);
        prev = est;
    }
    EXPECT_EQ(e.speed_rad_s(), 0.0f);
}

TEST(WheelSpeedEstimator, CounterAndTimerWrapAround) {
    bcu::WheelSpeedEstimator e;
    e.configure(kTeeth, 250.0f, 500000U);
    const uint32_t count0 = 0xFFFFFFF0U;
    const uint32_t time0 = 0xFFFFF000U;
    // 10 teeth per tick at 7 ms: omega = 2 pi * 10 / (100 * 0.007) = 89.76 rad/s.
    for (uint32_t k = 0; k < 10; ++k) {
        e.update(count0 + 10U * k, time0 + 7000U * k, time0 + 7000U * k + 100U);
    }
    EXPECT_NEAR(e.speed_rad_s(), 89.76f, 0.01f);
}

TEST(WheelSpeedEstimator, ImplausibleBurstIsClampedToTheSpeedLimit) {
    bcu::WheelSpeedEstimator e;
    e.configure(kTeeth, 250.0f, 500000U);
    e.update(1U, 1000U, 1000U);
    e.update(100001U, 1001U, 7000U);
    EXPECT_LE(e.speed_rad_s(), 250.0f);
    EXPECT_TRUE(std::isfinite(e.speed_rad_s()));
}

}  // namespace
