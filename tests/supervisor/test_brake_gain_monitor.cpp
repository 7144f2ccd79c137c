// BrakeGainMonitor (supervisor/brake_gain_monitor.hpp) against its rule: a wheel's command per unit of speed
// deficit over its same-side partner's, with the deficit counted only where the yaw limit holds the side.
#include <gtest/gtest.h>

#include "config/param_table.hpp"
#include "supervisor/brake_gain_monitor.hpp"

namespace {

using bcu::BrakeGainInputs;
using bcu::BrakeGainMonitor;
using bcu::kMaxWheels;

const bcu::BcuParams& P = bcu::kDefaultParams;

// Wheels 0-1 (left) and 2-3 (right); wheel 0 is the one under test, every other wheel alike.
struct Pair {
    float cmd0_Nm;
    float cmd_Nm;        // wheels 1-3
    float deficit0_mps;
    float deficit_mps;   // wheels 1-3
    bool held;           // the yaw limit holds the left side
};

void tick(BrakeGainMonitor& m, const Pair& s, bool steady = true) {
    const float cmd[kMaxWheels] = {s.cmd0_Nm, s.cmd_Nm, s.cmd_Nm, s.cmd_Nm};
    const float deficit[kMaxWheels] = {s.deficit0_mps, s.deficit_mps, s.deficit_mps, s.deficit_mps};
    // The yaw limit holds the left side's demands; wheel 0's command reached the cap, its partner's did not.
    const uint8_t held = s.held ? static_cast<uint8_t>(0x03U) : static_cast<uint8_t>(0U);
    const uint8_t at_cap = s.held ? static_cast<uint8_t>(0x01U) : static_cast<uint8_t>(0U);
    const uint8_t all = steady ? static_cast<uint8_t>(0x0FU) : static_cast<uint8_t>(0U);
    m.update(BrakeGainInputs{cmd, deficit, all, all, held, at_cap}, 4U, P);
}

// Ticks until the finding latched, or -1 within `ticks`.
int latch_tick(const Pair& s, int ticks = 1000) {
    BrakeGainMonitor m;
    m.reset();
    for (int k = 0; k < ticks; ++k) {
        tick(m, s);
        if (m.low_mask() != 0U) {
            EXPECT_EQ(m.low_mask(), 0x01U) << "only the weak wheel is found";
            return k;
        }
    }
    return -1;
}

TEST(BrakeGainMonitor, TwiceThePartnersCommandAtTheSameDeficitIsALowGain) {
    EXPECT_GE(latch_tick(Pair{40.0e3f, 20.0e3f, 3.0f, 3.0f, false}), static_cast<int>(P.brake_gain_low_ticks));
}

TEST(BrakeGainMonitor, HeldByTheYawLimitTheWeakBrakeShowsAsHalfTheDeficitAtTheSameCommand) {
    // The yaw limit holds wheel 0 at 1.28 x its partner's command, under the command ratio: only the deficit
    // tells the half-gain brake.
    EXPECT_GE(latch_tick(Pair{32.0e3f, 25.0e3f, 1.5f, 3.0f, true}), static_cast<int>(P.brake_gain_low_ticks));
    // The same deficits without the hold are the friction curve's business, not the brake's: not judged on them.
    EXPECT_EQ(latch_tick(Pair{32.0e3f, 25.0e3f, 1.5f, 3.0f, false}), -1);
    // Nor with about equal commands at the hold (a split runway's flat peak).
    EXPECT_EQ(latch_tick(Pair{25.0e3f, 25.0e3f, 1.5f, 3.0f, true}), -1);
}

// Findings after 2000 steady ticks of four wheels at fixed commands and deficits.
uint8_t low_mask_after(const float (&cmd)[kMaxWheels], const float (&deficit)[kMaxWheels], uint8_t yaw_held,
                       uint8_t at_cap) {
    BrakeGainMonitor m;
    m.reset();
    for (int k = 0; k < 2000; ++k) {
        m.update(BrakeGainInputs{cmd, deficit, 0x0FU, 0x0FU, yaw_held, at_cap}, 4U, P);
    }
    return m.low_mask();
}

TEST(BrakeGainMonitor, APartnerHeldBelowItsPeakIsNoReference) {
    // Wheel 1 held at a mirror's command (a metered wheel across): wheel 0, at its peak, needs more than wheel 1
    // gets, which says nothing about wheel 0's brake.
    const float cmd[kMaxWheels] = {40.0e3f, 20.0e3f, 40.0e3f, 40.0e3f};
    const float deficit[kMaxWheels] = {3.0f, 3.0f, 3.0f, 3.0f};
    EXPECT_EQ(low_mask_after(cmd, deficit, 0U, 0x02U), 0U);
    EXPECT_EQ(low_mask_after(cmd, deficit, 0U, 0U), 0x01U) << "uncapped, the same commands are a finding";
}

TEST(BrakeGainMonitor, TwoWheelsAtOneCapAreNotJudgedOnTheirDeficits) {
    // A split runway: the yaw limit holds both left wheels at one command near a flat peak, where their slips
    // differ for no fault of either brake.
    const float cmd[kMaxWheels] = {10.0e3f, 10.0e3f, 4.0e3f, 4.0e3f};
    const float deficit[kMaxWheels] = {4.0f, 6.4f, 1.5f, 1.5f};
    EXPECT_EQ(low_mask_after(cmd, deficit, 0x03U, 0x03U), 0U);
}

TEST(BrakeGainMonitor, EqualBrakesAreNeverFoundWhateverTheDeficitNoise) {
    // Wheel 0's deficit jumps between half and one and a half times its partner's every tick (tooth-edge noise):
    // the deficits are filtered before their ratio, so the noise does not bias it over the threshold.
    BrakeGainMonitor m;
    m.reset();
    for (int k = 0; k < 5000; ++k) {
        const float d0 = ((k % 2) == 0) ? 1.0f : 3.0f;
        tick(m, Pair{30.0e3f, 25.0e3f, d0, 2.0f, true});
    }
    EXPECT_EQ(m.low_mask(), 0U);
}

TEST(BrakeGainMonitor, SmallCommandsAreNotJudgedOnDeficits) {
    // Grip moments of a few kNm are ice, where the curve is flat past the peak and deficits do not follow grip.
    const float cmd = 0.5f * P.brake_gain_firm_cmd_Nm;
    EXPECT_EQ(latch_tick(Pair{1.3f * cmd, cmd, 1.0f, 3.0f, true}), -1);
}

TEST(BrakeGainMonitor, JudgedTicksCountAcrossUnsettledOnes) {
    BrakeGainMonitor m;
    m.reset();
    const Pair weak{40.0e3f, 20.0e3f, 3.0f, 3.0f, false};
    // Settle the filtered ratio above the threshold, then alternate judged and unjudged ticks (PI/NDI cycles).
    int judged = 0;
    for (int k = 0; (k < 2000) && (m.low_mask() == 0U); ++k) {
        const bool steady = (k % 3) == 0;
        tick(m, weak, steady);
        judged += steady ? 1 : 0;
    }
    EXPECT_EQ(m.low_mask(), 0x01U) << "the unsettled ticks between judged ones hold the count";
    EXPECT_GE(judged, static_cast<int>(P.brake_gain_low_ticks));
}

TEST(BrakeGainMonitor, OnIceAnInterruptedRunIsFoundByTheAveragedCommandsNotTheSettledRatio) {
    // Commands of a few kNm, judged ticks interrupted every brake_gain_low_ticks: the settled ratio's run starts
    // again each time, so only the commands averaged over the PI ticks can find it, after brake_gain_avg_ticks
    // judged ticks.
    const float partner_Nm = 0.5f * P.brake_gain_firm_cmd_Nm;
    ASSERT_GE(partner_Nm, P.brake_gain_min_cmd_Nm);
    ASSERT_GT(P.brake_gain_avg_ticks, P.brake_gain_low_ticks);
    BrakeGainMonitor m;
    m.reset();
    int judged = 0;
    int k = 0;
    for (; (k < 5000) && (m.low_mask() == 0U); ++k) {
        const bool steady = (k % static_cast<int>(P.brake_gain_low_ticks)) != 0;
        judged += steady ? 1 : 0;
        tick(m, Pair{2.0f * partner_Nm, partner_Nm, 1.0f, 1.0f, false}, steady);
    }
    EXPECT_EQ(m.low_mask(), 1U);
    // No sooner than brake_gain_avg_ticks judged ticks, and no later than that plus the averages' rise past
    // brake_gain_min_cmd_Nm (about one brake_gain_avg_tau_s).
    EXPECT_GE(judged, static_cast<int>(P.brake_gain_avg_ticks));
    EXPECT_LE(judged, static_cast<int>(P.brake_gain_avg_ticks) + static_cast<int>(P.brake_gain_avg_tau_s / P.tick_s));
}

TEST(BrakeGainMonitor, AWeakBrakeCyclingOnIceIsFoundAndHealthyCyclesAreNot) {
    // The weak wheel's command rises from 4 to 13.5 kNm under the PI law and falls back to 0.5 kNm under NDI in
    // cycles of about 0.55 s, its partner holds 3.8 kNm (matrix_ice_brake_gain.ini, wheel 0 at half gain).
    const int cycle = 78;
    auto cmd_at = [cycle](int k, float lo_Nm, float hi_Nm) {
        const float x = static_cast<float>(k % cycle) / static_cast<float>(cycle);
        return lo_Nm + ((hi_Nm - lo_Nm) * x);
    };
    BrakeGainMonitor weak;
    weak.reset();
    BrakeGainMonitor healthy;
    healthy.reset();
    for (int k = 0; k < 1500; ++k) {
        const int phase = k % cycle;
        const int rise = (2 * cycle) / 3;
        const bool pi = phase < rise;
        const float cmd0 = pi ? (4000.0f + ((9500.0f * static_cast<float>(phase)) / static_cast<float>(rise)))
                              : (13500.0f - ((13000.0f * static_cast<float>(phase - rise)) /
                                             static_cast<float>(cycle - rise)));
        const float cmd[kMaxWheels] = {cmd0, 3800.0f, 3800.0f, 3800.0f};
        const float deficit[kMaxWheels] = {1.0f, 1.0f, 1.0f, 1.0f};
        const uint8_t pi_mask = pi ? static_cast<uint8_t>(0x0FU) : static_cast<uint8_t>(0x0EU);   // wheel 0 cycles
        weak.update(BrakeGainInputs{cmd, deficit, pi_mask, 0x0FU, 0U, 0U}, 4U, P);
        // A healthy wheel cycling beside a steady partner on ice (envelope seed 3, run 826: 0.2-6.5 kNm against
        // 2.5 kNm): over whole cycles it takes the grip's torque too, so the averages agree.
        const float a = pi ? (1000.0f + ((5500.0f * static_cast<float>(phase)) / static_cast<float>(rise)))
                           : (6500.0f - ((6300.0f * static_cast<float>(phase - rise)) / static_cast<float>(cycle - rise)));
        const float a_mean_Nm = 0.5f * ((2.0f * (1000.0f + 6500.0f) / 3.0f) + ((6500.0f + 200.0f) / 3.0f));
        const float cmd_h[kMaxWheels] = {a, a_mean_Nm, a, a_mean_Nm};
        const uint8_t pi_mask_h = pi ? static_cast<uint8_t>(0x0FU) : static_cast<uint8_t>(0x0AU);   // wheels 0, 2 cycle
        healthy.update(BrakeGainInputs{cmd_h, deficit, pi_mask_h, 0x0FU, 0U, 0U}, 4U, P);
    }
    EXPECT_EQ(weak.low_mask(), 1U);
    EXPECT_EQ(healthy.low_mask(), 0U);
}

}  // namespace
