// Landing functions of the supervisor (firmware only): the autobrake's jerk-limited demand and conditional
// integration, the split-friction yaw limit (supervisor/yaw_limit.hpp, LANDING.md) and the light-touchdown mode
// sequence (spin-up without weight on wheels stays on the ground).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "config/bcu_params.hpp"
#include "config/param_table.hpp"
#include "supervisor/autobrake.hpp"
#include "supervisor/mode_machine.hpp"
#include "supervisor/yaw_limit.hpp"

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

TEST(YawLimit, HighSideHeldToTheLowSidePlusTheAllowedDifference) {
    const float allowed = bcu::yaw_torque_difference_max_Nm(10000.0f, 0.0f);
    EXPECT_FLOAT_EQ(allowed, 10000.0f);
    EXPECT_FLOAT_EQ(bcu::yaw_torque_difference_max_Nm(10000.0f, 70.0f), 20000.0f);  // rudder authority ~ v^2
    const float cmd[4] = {20000.0f, 20000.0f, 3000.0f, 3000.0f};  // left dry, right ice
    float demand[4] = {60000.0f, 60000.0f, 60000.0f, 60000.0f};
    EXPECT_TRUE(bcu::limit_side_torque_difference(cmd, demand, 4U, allowed));
    EXPECT_FLOAT_EQ(demand[0], (6000.0f + allowed) / 2.0f);
    EXPECT_FLOAT_EQ(demand[1], (6000.0f + allowed) / 2.0f);
    EXPECT_FLOAT_EQ(demand[2], 60000.0f);  // the low side keeps its antiskid demand
    EXPECT_FLOAT_EQ(demand[3], 60000.0f);
    // Right high, two wheels.
    const float cmd2[4] = {1000.0f, 30000.0f, 0.0f, 0.0f};
    float demand2[4] = {50000.0f, 50000.0f, 0.0f, 0.0f};
    EXPECT_TRUE(bcu::limit_side_torque_difference(cmd2, demand2, 2U, allowed));
    EXPECT_FLOAT_EQ(demand2[0], 50000.0f);
    EXPECT_FLOAT_EQ(demand2[1], 1000.0f + allowed);
}

TEST(YawLimit, ASideTotalIsHeldNotEachWheelToAnEqualShare) {
    // A reference probe releases the outer pair (wheels 0 and 3): with jitter the sides differ by a little, and
    // the limit must not halve the inner wheels' torque. Each high-side wheel may take what its side partner
    // leaves of the allowance (low side + allowed difference), never less than an equal share of it.
    const float allowed = 11700.0f;
    const float cmd[4] = {0.0f, 46000.0f, 45000.0f, 0.0f};
    float demand[4] = {90000.0f, 90000.0f, 90000.0f, 90000.0f};
    static_cast<void>(bcu::limit_side_torque_difference(cmd, demand, 4U, allowed));
    EXPECT_FLOAT_EQ(demand[1], 45000.0f + allowed);  // not (45000 + allowed) / 2
    // The released wheel may come back to an equal share at once; the next tick sees its partner's torque.
    EXPECT_FLOAT_EQ(demand[0], (45000.0f + allowed) / 2.0f);
    EXPECT_FLOAT_EQ(demand[2], 90000.0f);  // the low side is never capped
    EXPECT_FLOAT_EQ(demand[3], 90000.0f);
}

TEST(YawLimit, SymmetricAndOddInstallationsAreNeverTouched) {
    const float cmd[4] = {25000.0f, 21000.0f, 21000.0f, 25000.0f};
    float demand[4] = {90000.0f, 90000.0f, 90000.0f, 90000.0f};
    EXPECT_FALSE(bcu::limit_side_torque_difference(cmd, demand, 4U, 1.0f));
    for (float d : demand) EXPECT_EQ(d, 90000.0f);
    const float asym[4] = {40000.0f, 0.0f, 0.0f, 0.0f};
    EXPECT_FALSE(bcu::limit_side_torque_difference(asym, demand, 3U, 1.0f));
    EXPECT_FALSE(bcu::limit_side_torque_difference(asym, demand, 1U, 1.0f));
}

TEST(ModeMachineLanding, LightTouchdownSpunUpWithoutWeightStaysOnTheGround) {
    bcu::ModeMachine m;
    m.configure(bcu::ModeConfig{kDt, 5.0f, 36.0f, 0.7f, 3.0f, 0.5f, 10.0f, 2.0f});
    bcu::ModeInputs in{true, false, false, 0.0f, 60.0f};
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kAir);
    in.fastest_wheel_mps = 60.0f;  // spun up, struts not yet compressed (the wing still carries the weight)
    int ticks = 0;
    while (m.update(in) != bcu::BrakeMode::kGround && ticks < 1000) ++ticks;
    EXPECT_NEAR(ticks * kDt, 0.7f, 2.0f * kDt);
    for (int k = 0; k < 700; ++k) {
        ASSERT_EQ(m.update(in), bcu::BrakeMode::kGround) << k;  // no air -> touchdown -> ground cycling
    }
    in.fastest_wheel_mps = 0.0f;  // a real lift-off: weight off and the wheels stopped
    ticks = 0;
    while (m.update(in) == bcu::BrakeMode::kGround && ticks < 1000) ++ticks;
    EXPECT_EQ(m.mode(), bcu::BrakeMode::kAir);
    EXPECT_LE(ticks, 2);
}

// The strut discretes and the wheels vote (mode_machine.hpp), with the flight set's values.
bcu::ModeMachine voting_machine() {
    bcu::ModeMachine m;
    const bcu::BcuParams& p = bcu::kDefaultParams;
    m.configure(bcu::ModeConfig{kDt, p.spinup_detect_mps, p.touchdown_spinup_mps, p.touchdown_delay_s,
                                p.touchdown_ground_s, p.liftoff_delay_s, p.antiskid_cutout_mps, p.cutout_hyst_mps,
                                p.touchdown_spinup_alone_s, p.liftoff_min_mps, p.spinup_settle_s});
    return m;
}

float seconds_to_ground(bcu::ModeMachine& m, bcu::ModeInputs& in, bool wow_after_first_tick) {
    int ticks = 0;
    while (m.update(in) != bcu::BrakeMode::kGround && ticks < 5000) {
        in.weight_on_wheels = wow_after_first_tick && in.weight_on_wheels;
        ++ticks;
    }
    return static_cast<float>(ticks) * kDt;
}

TEST(ModeMachineVote, SpinUpWithWeightSeenEndsTheProtectionAfterTheDelayWithoutAfterLonger) {
    const bcu::BcuParams& p = bcu::kDefaultParams;
    {   // weight on wheels seen at the impact, then the struts extend again (a light aircraft): 0.7 s
        bcu::ModeMachine m = voting_machine();
        bcu::ModeInputs in{true, false, false, 0.0f, 60.0f};
        m.update(in);
        in.fastest_wheel_mps = 60.0f;
        in.weight_on_wheels = true;
        EXPECT_NEAR(seconds_to_ground(m, in, false), p.touchdown_delay_s, 2.0f * kDt);
    }
    {   // spun up to 40 m/s in a bounce, never weight on wheels: the spin-up alone, later
        bcu::ModeMachine m = voting_machine();
        bcu::ModeInputs in{true, false, false, 0.0f, 60.0f};
        m.update(in);
        in.fastest_wheel_mps = 40.0f;
        EXPECT_NEAR(seconds_to_ground(m, in, false), p.touchdown_spinup_alone_s, 2.0f * kDt);
    }
}

TEST(ModeMachineVote, NoProtectionEndsWhileTheFastestWheelStillSpinsUp) {
    // Ice: the wheels gain speed for 2.5 s after contact; the struts compressed at once.
    const bcu::BcuParams& p = bcu::kDefaultParams;
    bcu::ModeMachine m = voting_machine();
    bcu::ModeInputs in{true, false, false, 0.0f, 60.0f};
    m.update(in);
    in.weight_on_wheels = true;
    float t = 0.0f;
    while (m.update(in) != bcu::BrakeMode::kGround && t < 10.0f) {
        t += kDt;
        in.fastest_wheel_mps = std::min(60.0f, 24.0f * t);   // 24 m/s^2 of spin-up
    }
    EXPECT_GE(t, 2.5f + p.spinup_settle_s - 2.0f * kDt);
    EXPECT_LE(t, p.touchdown_ground_s + kDt) << "weight on wheels for 3 s ends it anyway (737NG rule)";
}

TEST(ModeMachineVote, WheelsSpinningWithoutWeightForTheGroundDelayAreOnTheGround) {
    // Struts never compressed, wheels never at 70 kt (a slow touchdown of a light aircraft): 3 s of spinning.
    const bcu::BcuParams& p = bcu::kDefaultParams;
    bcu::ModeMachine m = voting_machine();
    bcu::ModeInputs in{true, false, false, 0.0f, 30.0f};
    m.update(in);
    in.fastest_wheel_mps = 30.0f;
    EXPECT_NEAR(seconds_to_ground(m, in, false), p.touchdown_ground_s, 2.0f * kDt);
}

TEST(ModeMachineVote, StoppedWheelsBelowFlyingSpeedAreALockNotALiftOff) {
    bcu::ModeMachine m = voting_machine();
    bcu::ModeInputs in{true, false, false, 0.0f, 60.0f};
    m.update(in);
    in.fastest_wheel_mps = 60.0f;
    in.weight_on_wheels = true;
    seconds_to_ground(m, in, false);   // weight seen, then the struts extend (a light aircraft)
    in.fastest_wheel_mps = 0.0f;       // every wheel locked on ice, the estimate at 20 m/s
    in.v_ref_mps = 20.0f;
    for (int k = 0; k < 1000; ++k) {
        ASSERT_EQ(m.update(in), bcu::BrakeMode::kGround) << k;
    }
    in.v_ref_mps = 70.0f;   // the same at a flying speed: a lift-off
    int ticks = 0;
    while (m.update(in) == bcu::BrakeMode::kGround && ticks < 1000) ++ticks;
    EXPECT_EQ(m.mode(), bcu::BrakeMode::kAir);
}

}  // namespace
