// Reference-speed probe (estimation/reference_probe.hpp): a mirror pair of braked wheels released from brake
// onset + first_s, then every period_s or when the estimate asks (no sooner than period_min_s after the last),
// until one reads free-rolling for two ticks or max_s; outer pair first, then inner; a group with a wheel off
// antiskid is skipped; none below min_speed_mps, none for a lone wheel.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/reference_probe.hpp"

namespace {

constexpr float kDt = 0.0078125f;   // 2^-7 s: the timer sums exactly, so the times below are whole tick counts
constexpr float kFirst_s = 0.5f;
constexpr float kPeriod_s = 2.0f;
constexpr float kPeriodMin_s = 0.25f;
constexpr float kMax_s = 0.125f;
constexpr float kMinSpeed_mps = 25.0f;

const bool kAll[bcu::kMaxWheels] = {true, true, true, true};
const bool kNone[bcu::kMaxWheels] = {false, false, false, false};

bcu::ReferenceProbe make_probe(uint8_t wheels = 4U) {
    bcu::ReferenceProbe probe;
    probe.configure(bcu::ReferenceProbeConfig{kFirst_s, kPeriod_s, kPeriodMin_s, kMax_s, kMinSpeed_mps}, kDt);
    probe.start(wheels);
    return probe;
}

// Ticks until the probe releases a group (or max_ticks), with no wheel reading free.
int ticks_to_probe(bcu::ReferenceProbe& probe, uint8_t& mask, bool wanted = false, int max_ticks = 1000,
                   const bool (&eligible)[bcu::kMaxWheels] = kAll) {
    for (int k = 1; k <= max_ticks; ++k) {
        mask = probe.update(50.0f, eligible, kNone, wanted);
        if (mask != 0U) return k;
    }
    mask = 0U;
    return -1;
}

TEST(ReferenceProbe, FirstProbeAtFirstSecondsReleasesTheOuterPairThenTheInner) {
    bcu::ReferenceProbe probe = make_probe();
    uint8_t mask = 0U;
    EXPECT_EQ(ticks_to_probe(probe, mask), static_cast<int>(std::lround(kFirst_s / kDt)));
    EXPECT_EQ(mask, 0x09U);   // wheels 0 and 3: left and right outer, no yaw
    // Held until max_s (no wheel free), then ended; the next probe comes period_s later on the inner pair.
    int held = 1;
    while (probe.update(50.0f, kAll, kNone, false) != 0U) ++held;
    EXPECT_EQ(held, static_cast<int>(std::lround(kMax_s / kDt)));
    EXPECT_EQ(probe.ended_mask(), 0x09U);
    EXPECT_EQ(ticks_to_probe(probe, mask), static_cast<int>(std::lround(kPeriod_s / kDt)));
    EXPECT_EQ(mask, 0x06U);
}

TEST(ReferenceProbe, EndsAfterTwoFreeRollingTicksOfAProbedWheel) {
    bcu::ReferenceProbe probe = make_probe();
    uint8_t mask = 0U;
    ticks_to_probe(probe, mask);
    const bool wheel3_free[bcu::kMaxWheels] = {false, false, false, true};
    const bool wheel1_free[bcu::kMaxWheels] = {false, true, false, false};   // not probed: does not count
    EXPECT_EQ(probe.update(50.0f, kAll, wheel1_free, false), 0x09U);
    EXPECT_EQ(probe.update(50.0f, kAll, wheel3_free, false), 0x09U);   // one free tick
    EXPECT_EQ(probe.update(50.0f, kAll, kNone, false), 0x09U);         // the run is broken
    EXPECT_EQ(probe.update(50.0f, kAll, wheel3_free, false), 0x09U);
    EXPECT_EQ(probe.update(50.0f, kAll, wheel3_free, false), 0U);      // second tick in a row: anchored
    EXPECT_EQ(probe.ended_mask(), 0x09U);
    EXPECT_EQ(probe.update(50.0f, kAll, kNone, false), 0U);
    EXPECT_EQ(probe.ended_mask(), 0U);                                 // reported on the ending tick only
}

TEST(ReferenceProbe, ARequestComesNoSoonerThanThePeriodMinAfterTheLastProbe) {
    bcu::ReferenceProbe probe = make_probe();
    uint8_t mask = 0U;
    // Before first_s nothing, whatever the estimate asks.
    EXPECT_EQ(ticks_to_probe(probe, mask, true), static_cast<int>(std::lround(kFirst_s / kDt)));
    while (probe.update(50.0f, kAll, kNone, true) != 0U) {
    }
    // Asked for at once: the next probe period_min_s after the end instead of period_s.
    EXPECT_EQ(ticks_to_probe(probe, mask, true), static_cast<int>(std::lround(kPeriodMin_s / kDt)));
    EXPECT_EQ(mask, 0x06U);
}

TEST(ReferenceProbe, AGroupWithAWheelOffAntiskidIsSkippedNotWaitedFor) {
    bcu::ReferenceProbe probe = make_probe();
    const bool wheel0_metered[bcu::kMaxWheels] = {false, true, true, true};
    uint8_t mask = 0U;
    EXPECT_EQ(ticks_to_probe(probe, mask, false, 1000, wheel0_metered),
              static_cast<int>(std::lround(kFirst_s / kDt)));
    EXPECT_EQ(mask, 0x06U);
    bcu::ReferenceProbe none = make_probe();
    const bool both_pairs_hit[bcu::kMaxWheels] = {false, true, false, true};
    EXPECT_EQ(ticks_to_probe(none, mask, true, 1000, both_pairs_hit), -1);
}

TEST(ReferenceProbe, NoProbeBelowTheMinimumSpeedAndAProbeEndsWhenTheSpeedFallsBelowIt) {
    bcu::ReferenceProbe probe = make_probe();
    for (int k = 0; k < 500; ++k) {
        ASSERT_EQ(probe.update(kMinSpeed_mps - 0.1f, kAll, kNone, true), 0U) << k;
    }
    EXPECT_EQ(probe.update(kMinSpeed_mps, kAll, kNone, false), 0x09U);   // due long ago: at once when fast enough
    EXPECT_EQ(probe.update(kMinSpeed_mps - 0.1f, kAll, kNone, false), 0U);
    EXPECT_EQ(probe.ended_mask(), 0x09U);
}

TEST(ReferenceProbe, FewerWheelsProbeOneAtATimeAndALoneWheelNever) {
    bcu::ReferenceProbe two = make_probe(2U);
    uint8_t mask = 0U;
    ticks_to_probe(two, mask);
    EXPECT_EQ(mask, 0x01U);
    while (two.update(50.0f, kAll, kNone, false) != 0U) {
    }
    ticks_to_probe(two, mask);
    EXPECT_EQ(mask, 0x02U);
    bcu::ReferenceProbe one = make_probe(1U);
    EXPECT_EQ(ticks_to_probe(one, mask, true, 2000), -1);
}

}  // namespace
