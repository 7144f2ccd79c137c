// Brake-chain test pulse (supervisor/chain_test_pulse.hpp): every chain_test_period_ticks the command of every
// antiskid wheel above chain_test_min_cmd_Pa dips by chain_test_dip_Pa for chain_test_ticks, while braking at or
// above probe_min_speed_mps; the result stays within [0, pressure_max_Pa].
#include <gtest/gtest.h>

#include "config/bcu_params.hpp"
#include "supervisor/chain_test_pulse.hpp"

namespace {

constexpr float kCmd_Pa = 5.0e6f;

bool dipped(const bcu::ChainTestPulse& pulse, const bcu::BcuParams& p) { return pulse.apply(kCmd_Pa, true, p) < kCmd_Pa; }

TEST(ChainTestPulse, DipsForChainTestTicksOfEveryPeriod) {
    const bcu::BcuParams p = bcu::default_params();
    bcu::ChainTestPulse pulse;
    pulse.reset();
    const int period = static_cast<int>(p.chain_test_period_ticks);
    int active = 0, last_start = -1, starts = 0;
    bool prev = false;
    for (int k = 0; k < 10 * period; ++k) {
        pulse.update(true, 50.0f, p);
        const bool now = dipped(pulse, p);
        if (now) ++active;
        if (now && !prev) {
            if (starts >= 2) EXPECT_EQ(k - last_start, period) << k;   // evenly spaced (the first is cut by the reset)
            last_start = k;
            ++starts;
        }
        prev = now;
    }
    EXPECT_EQ(active, 10 * static_cast<int>(p.chain_test_ticks));
    EXPECT_GE(starts, 10);
}

TEST(ChainTestPulse, TheDipIsTheConfiguredDepthOnAnAntiskidCommandAboveTheFloorOnly) {
    const bcu::BcuParams p = bcu::default_params();
    bcu::ChainTestPulse pulse;
    pulse.reset();
    pulse.update(true, 50.0f, p);   // first tick of the period: active
    ASSERT_TRUE(dipped(pulse, p));
    EXPECT_FLOAT_EQ(pulse.apply(kCmd_Pa, true, p), kCmd_Pa - p.chain_test_dip_Pa);
    EXPECT_FLOAT_EQ(pulse.apply(kCmd_Pa, false, p), kCmd_Pa);                       // metered wheel: untouched
    const float low_Pa = 0.9f * p.chain_test_min_cmd_Pa;
    EXPECT_FLOAT_EQ(pulse.apply(low_Pa, true, p), low_Pa);                          // a light command: untouched
    EXPECT_FLOAT_EQ(pulse.apply(2.0f * p.pressure_max_Pa, true, p), p.pressure_max_Pa);   // clamped
    EXPECT_FLOAT_EQ(pulse.apply(-1.0e6f, true, p), 0.0f);
}

TEST(ChainTestPulse, NoDipWhenNotBrakingOrBelowTheProbeSpeed) {
    const bcu::BcuParams p = bcu::default_params();
    bcu::ChainTestPulse idle, slow;
    idle.reset();
    slow.reset();
    for (int k = 0; k < 3 * static_cast<int>(p.chain_test_period_ticks); ++k) {
        idle.update(false, 50.0f, p);
        slow.update(true, p.probe_min_speed_mps - 0.1f, p);
        ASSERT_FALSE(dipped(idle, p)) << k;
        ASSERT_FALSE(dipped(slow, p)) << k;
        ASSERT_FLOAT_EQ(slow.apply(2.0f * p.pressure_max_Pa, true, p), p.pressure_max_Pa);
    }
}

}  // namespace
