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

}  // namespace
