#include <gtest/gtest.h>

#include "runner/metrics.hpp"

namespace {

TEST(Metrics, EfficiencyIsTheRatioOfFrictionIntegralsEq47) {
    sim::MetricsAccumulator m(1);
    m.add(0, 1.0, 0.4, 0.4, 0.08, false);
    m.add(0, 1.0, 0.2, 0.4, 0.2, true);
    EXPECT_DOUBLE_EQ(m.wheel(0).efficiency_pct, 75.0);
    EXPECT_DOUBLE_EQ(m.wheel(0).ndi_share, 0.5);
    EXPECT_DOUBLE_EQ(m.wheel(0).max_slip, 0.2);
}

TEST(Metrics, LockTimeIsTheLongestContinuousRunAtSlipAbove09) {
    sim::MetricsAccumulator m(2);
    for (int k = 0; k < 3; ++k) m.add(0, 0.007, 0.1, 0.4, 0.95, true);
    m.add(0, 0.007, 0.3, 0.4, 0.1, true);
    for (int k = 0; k < 5; ++k) m.add(0, 0.007, 0.1, 0.4, 1.0, true);
    m.add(1, 0.007, 0.4, 0.4, 0.89, false);
    EXPECT_NEAR(m.wheel(0).max_lock_s, 0.035, 1e-12);
    EXPECT_DOUBLE_EQ(m.wheel(1).max_lock_s, 0.0);
    EXPECT_NEAR(m.overall_max_lock_s(), 0.035, 1e-12);
}

TEST(Metrics, TheLongestLockIsTimedFromTheWheelsLastFrictionStepDown) {
    sim::MetricsAccumulator m(3);
    const double dt = 0.007;
    // Wheel 0: dry, then a step onto ice; the lock starts three ticks after the step.
    for (int k = 0; k < 10; ++k) m.add(0, dt, 0.8, 0.8, 0.1, false);
    for (int k = 0; k < 3; ++k) m.add(0, dt, 0.05, 0.05, 0.5, true);
    for (int k = 0; k < 20; ++k) m.add(0, dt, 0.04, 0.05, 1.0, true);
    EXPECT_NEAR(m.wheel(0).lock_after_step_s, 3 * dt, 1e-9);
    // Wheel 1: the peak drifts down 1 % a tick (the speed dependence of one curve), no step: none.
    double peak = 0.8;
    for (int k = 0; k < 30; ++k, peak *= 0.99) m.add(1, dt, peak, peak, 0.1, false);
    for (int k = 0; k < 5; ++k) m.add(1, dt, 0.1, peak, 1.0, true);
    EXPECT_LT(m.wheel(1).lock_after_step_s, 0.0);
    // Wheel 2 never locks: none; the overall figure is that of the wheel with the longest lock (wheel 0).
    m.add(2, dt, 0.8, 0.8, 0.1, false);
    m.add(2, dt, 0.05, 0.05, 0.1, false);
    EXPECT_LT(m.wheel(2).lock_after_step_s, 0.0);
    EXPECT_NEAR(m.overall_lock_after_step_s(), 3 * dt, 1e-9);
}

}  // namespace
