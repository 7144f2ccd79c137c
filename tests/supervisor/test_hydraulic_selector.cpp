// Hydraulic selector (supervisor/hydraulic_selector.hpp): the changeover triggers, the one-path installation,
// accumulator-only limit, the alerts and their bits, and readings out of range.
#include <gtest/gtest.h>

#include <limits>

#include "config/param_table.hpp"
#include "supervisor/hydraulic_selector.hpp"
#include "supervisor/supervisor_types.hpp"

namespace bcu {
namespace {

HydraulicInput healthy() {
    HydraulicInput in{};
    in.alternate_installed = true;
    in.normal_supply_Pa = 20.0e6f;
    in.alternate_supply_Pa = 20.0e6f;
    in.accumulator_Pa = 20.0e6f;
    return in;
}

// One tick after a tick whose fault word held a brake-chain fault on wheel 2.
bool chain_fault_tick(HydraulicSelector& s, const HydraulicInput& in, const BcuParams& p) {
    s.note_faults(fault::kBrakeChain << (2U * fault::kWheelFaultBits));
    return s.update(in, p);
}

TEST(HydraulicSelector, HealthySystemStaysOnNormalWithoutAlert) {
    const BcuParams p = kDefaultParams;
    HydraulicSelector s;
    s.reset();
    for (int k = 0; k < 1000; ++k) {
        ASSERT_FALSE(s.update(healthy(), p));
    }
    EXPECT_FALSE(s.alternate());
    EXPECT_EQ(s.faults(), 0U);
    EXPECT_EQ(s.alerts(), 0U);
    EXPECT_EQ(s.pressure_limit_Pa(p), p.pressure_max_Pa);
}

TEST(HydraulicSelector, ValveFaultChangesOverOnTheNextTick) {
    const BcuParams p = kDefaultParams;
    HydraulicSelector s;
    s.reset();
    EXPECT_TRUE(chain_fault_tick(s, healthy(), p));
    EXPECT_TRUE(s.alternate());
    EXPECT_FALSE(chain_fault_tick(s, healthy(), p));  // latched: the changeover tick is reported once
    EXPECT_EQ(s.faults() & hyd_fault::kChangeover, hyd_fault::kChangeover);
    EXPECT_EQ(s.alerts() & alert::kBrakesAltn, alert::kBrakesAltn);
    s.reset();   // a new power-up forgets the last run's fault word
    EXPECT_FALSE(s.update(healthy(), p));
    EXPECT_FALSE(s.alternate());
}

TEST(HydraulicSelector, LowNormalSupplyChangesOverAfterItsTicks) {
    const BcuParams p = kDefaultParams;
    HydraulicSelector s;
    s.reset();
    HydraulicInput in = healthy();
    in.normal_supply_Pa = 0.9f * p.hyd_supply_low_Pa;
    uint32_t k = 1U;
    while (!s.update(in, p)) {
        ++k;
        ASSERT_LT(k, 100U);
    }
    EXPECT_EQ(k, p.hyd_supply_low_ticks);
    EXPECT_NE(s.faults() & hyd_fault::kNormalSupplyLow, 0U);
    EXPECT_NE(s.alerts() & alert::kBrakeSystem, 0U);
    // On alternate the shut selector reads low by design: no selector disagreement.
    for (int j = 0; j < 100; ++j) s.update(in, p);
    EXPECT_EQ(s.faults() & hyd_fault::kSelectorDisagree, 0U);
}

TEST(HydraulicSelector, SelectorThatDoesNotShutIsReported) {
    const BcuParams p = kDefaultParams;
    HydraulicSelector s;
    s.reset();
    chain_fault_tick(s, healthy(), p);
    for (uint32_t j = 1U; j < p.hyd_disagree_ticks; ++j) {
        chain_fault_tick(s, healthy(), p);
        ASSERT_EQ(s.faults() & hyd_fault::kSelectorDisagree, 0U) << j;
    }
    chain_fault_tick(s, healthy(), p);
    EXPECT_NE(s.faults() & hyd_fault::kSelectorDisagree, 0U);
}

TEST(HydraulicSelector, AccumulatorOnlyLimitsPressureAndAccuLowAlerts) {
    const BcuParams p = kDefaultParams;
    HydraulicSelector s;
    s.reset();
    HydraulicInput in = healthy();
    in.alternate_supply_Pa = 0.0f;
    in.accumulator_Pa = 15.0e6f;
    for (int j = 0; j < 5; ++j) s.update(in, p);
    EXPECT_FALSE(s.accumulator_only());  // yellow lost while on normal: reported, no limit on the normal path
    EXPECT_NE(s.alerts() & alert::kBrakeSource, 0U);
    EXPECT_EQ(s.pressure_limit_Pa(p), p.pressure_max_Pa);
    chain_fault_tick(s, in, p);
    EXPECT_TRUE(s.accumulator_only());
    EXPECT_EQ(s.pressure_limit_Pa(p), p.hyd_accu_only_pressure_max_Pa);
    EXPECT_EQ(s.alerts() & alert::kAccuLow, 0U);
    in.accumulator_Pa = 0.9f * p.hyd_accu_low_Pa;
    s.update(in, p);
    EXPECT_NE(s.alerts() & alert::kAccuLow, 0U);
}

TEST(HydraulicSelector, OnePathInstallationNeverChangesOver) {
    const BcuParams p = kDefaultParams;
    HydraulicSelector s;
    s.reset();
    HydraulicInput in{};  // pin false, every reading 0
    for (int j = 0; j < 100; ++j) {
        ASSERT_FALSE(chain_fault_tick(s, in, p));
    }
    EXPECT_EQ(s.faults(), 0U);
    EXPECT_EQ(s.alerts(), 0U);
}

TEST(HydraulicSelector, ReadingOutOfRangeIsReportedAndNotActedOn) {
    const BcuParams p = kDefaultParams;
    HydraulicSelector s;
    s.reset();
    HydraulicInput in = healthy();
    in.normal_supply_Pa = -5.0e6f;  // below the range window: a failed transducer, not a low supply
    for (int j = 0; j < 10; ++j) ASSERT_FALSE(s.update(in, p));
    in.normal_supply_Pa = std::numeric_limits<float>::infinity();
    ASSERT_FALSE(s.update(in, p));
    EXPECT_NE(s.faults() & hyd_fault::kSupplySensor, 0U);
    EXPECT_NE(s.alerts() & alert::kBrakeSystem, 0U);
    EXPECT_FALSE(s.alternate());
}

}  // namespace
}  // namespace bcu
