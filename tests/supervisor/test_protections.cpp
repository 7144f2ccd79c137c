// Wheel protections and the reference guard (supervisor/protections.hpp): the reference never falls faster than
// its limit nor below the fastest valid wheel and, in a collective skid, continues at the last trusted
// deceleration within its bounds; the locked wheel of a pair is released with hysteresis above 25 kt; a deep
// spin-down is released and re-applied once spun up; a wheel held off that does not spin up fails.
#include <gtest/gtest.h>

#include "config/bcu_params.hpp"
#include "supervisor/protections.hpp"

namespace {

constexpr float kDt = 0.007f;

bcu::ReferenceGuard make_guard() {
    bcu::ReferenceGuard g;
    g.configure(bcu::ReferenceGuardConfig{kDt, 10.0f, 1.7f, 0.3f, 0.3f});
    return g;
}

// Brakes at decel_mps2 from 60 m/s for 2 s (the trusted deceleration settles), then every wheel skids.
float held_decel(float decel_mps2) {
    bcu::ReferenceGuard g = make_guard();
    float v = 60.0f;
    for (int k = 0; k < 300; ++k) {
        v -= decel_mps2 * kDt;
        g.update(v, v, false, true);
    }
    const float before = g.speed_mps();
    for (int k = 0; k < 100; ++k) g.update(5.0f, 5.0f, true, true);   // the estimate collapses with the wheels
    EXPECT_TRUE(g.holding());
    return (before - g.speed_mps()) / (100.0f * kDt);
}

TEST(ReferenceGuard, FallsNoFasterThanItsLimitAndNeverBelowTheFastestWheel) {
    bcu::ReferenceGuard g = make_guard();
    g.update(50.0f, 50.0f, false, true);
    EXPECT_NEAR(g.update(40.0f, 30.0f, false, true), 50.0f - 10.0f * kDt, 1e-4f);
    EXPECT_FLOAT_EQ(g.update(40.0f, 49.99f, false, true), 49.99f);   // lifted to the fastest wheel
    EXPECT_FLOAT_EQ(g.update(20.0f, 30.0f, false, false), 30.0f);    // not braking: no limit, fastest-wheel floor
}

TEST(ReferenceGuard, ACollectiveSkidContinuesAtTheTrustedDecelerationWithinItsBounds) {
    EXPECT_NEAR(held_decel(1.0f), 1.0f, 0.01f);
    EXPECT_NEAR(held_decel(5.0f), 1.7f, 1e-3f);   // capped: a skid does not decelerate faster
    EXPECT_NEAR(held_decel(0.0f), 0.3f, 1e-3f);   // floored: erring low releases, the safe side
}

bcu::ProtectionInputs at(float omega, float partner, float slip, float v_ref = 30.0f, bool starved = false) {
    return bcu::ProtectionInputs{omega, partner, slip, v_ref, true, starved, false};
}

TEST(WheelProtection, TheLockedWheelOfAPairIsReleasedWithHysteresis) {
    const bcu::BcuParams p = bcu::default_params();
    bcu::WheelProtection w;
    w.reset();
    EXPECT_FALSE(w.update(at(0.31f * 100.0f, 100.0f, 0.1f), p));
    EXPECT_TRUE(w.update(at(0.29f * 100.0f, 100.0f, 0.1f), p));   // below locked_wheel_ratio of its partner
    EXPECT_TRUE(w.locked_release());
    EXPECT_TRUE(w.update(at(0.59f * 100.0f, 100.0f, 0.1f), p));   // inside the band: still released
    EXPECT_FALSE(w.update(at(0.61f * 100.0f, 100.0f, 0.1f), p));  // above locked_reapply_ratio: re-applied
    bcu::WheelProtection slow, alone;
    slow.reset();
    alone.reset();
    EXPECT_FALSE(slow.update(at(10.0f, 100.0f, 0.1f, p.locked_wheel_min_mps - 0.1f), p));   // below 25 kt
    EXPECT_FALSE(alone.update(at(10.0f, -1.0f, 0.1f), p));                                 // no valid partner
}

TEST(WheelProtection, ASpinDownIsReleasedAfterItsTicksAndReappliedOnceSpunUp) {
    const bcu::BcuParams p = bcu::default_params();
    bcu::WheelProtection w;
    w.reset();
    const float deep = p.spindown_slip + 0.05f;
    for (uint8_t k = 1U; k < p.spindown_ticks; ++k) EXPECT_FALSE(w.update(at(50.0f, 50.0f, deep), p));
    EXPECT_TRUE(w.update(at(50.0f, 50.0f, deep), p));
    EXPECT_TRUE(w.spindown_release());
    EXPECT_TRUE(w.update(at(50.0f, 50.0f, p.spinup_slip + 0.05f), p));   // spinning up: still released
    EXPECT_FALSE(w.update(at(50.0f, 50.0f, p.spinup_slip - 0.05f), p));
    // Off antiskid every release ends at once.
    w.update(at(50.0f, 50.0f, deep), p);
    w.update(at(50.0f, 50.0f, deep), p);
    w.update(at(50.0f, 50.0f, deep), p);
    bcu::ProtectionInputs metered = at(50.0f, 50.0f, deep);
    metered.antiskid_active = false;
    EXPECT_FALSE(w.update(metered, p));
}

// Below the antiskid cut-out the open loop has no slip law in front of the spin-down release: it releases from
// lowspeed_spindown_slip there (a wheel on ice at 10 m/s goes from 0.4 to a lock in 0.15 s), and from
// spindown_slip above.
TEST(WheelProtection, InTheOpenLoopTheSpinDownReleasesFromTheLowSpeedSlip) {
    const bcu::BcuParams p = bcu::default_params();
    ASSERT_LT(p.lowspeed_spindown_slip, p.spindown_slip);
    const float mid = 0.5f * (p.lowspeed_spindown_slip + p.spindown_slip);
    bcu::WheelProtection ground;
    ground.reset();
    for (uint8_t k = 0U; k < 2U * p.spindown_ticks; ++k) EXPECT_FALSE(ground.update(at(30.0f, 30.0f, mid, 9.0f), p));
    bcu::WheelProtection low;
    low.reset();
    bcu::ProtectionInputs in = at(30.0f, 30.0f, mid, 9.0f);
    in.open_loop = true;
    for (uint8_t k = 1U; k < p.spindown_ticks; ++k) EXPECT_FALSE(low.update(in, p));
    EXPECT_TRUE(low.update(in, p));
    in.slip = p.spinup_slip + 0.05f;     // spinning up: still released
    EXPECT_TRUE(low.update(in, p));
    in.slip = p.spinup_slip - 0.05f;
    EXPECT_FALSE(low.update(in, p));
    in.slip = p.lowspeed_spindown_slip - 0.05f;   // below the threshold: never released
    for (uint8_t k = 0U; k < 2U * p.spindown_ticks; ++k) EXPECT_FALSE(low.update(in, p));
}

TEST(WheelProtection, AWheelHeldOffThatDoesNotSpinUpFailsAfterTheRecoveryTime) {
    const bcu::BcuParams p = bcu::default_params();
    const float deep = p.spindown_slip + 0.1f;
    const int recovery = static_cast<int>(p.spinup_recovery_s / p.tick_s);
    bcu::WheelProtection dead, recovering;
    dead.reset();
    recovering.reset();
    float omega = 2.0f;
    for (int k = 0; k < recovery + 5; ++k) {
        dead.update(at(2.0f, -1.0f, deep, 30.0f, true), p);          // starved by the slip law, no spin-up
        omega += 2.0f * p.spinup_progress_rad_s * p.tick_s / p.spinup_recovery_s;   // twice the progress per window
        recovering.update(at(omega, -1.0f, deep, 30.0f, true), p);
        if (k < recovery - 2) ASSERT_FALSE(dead.no_spin_up()) << k;
    }
    EXPECT_TRUE(dead.no_spin_up());
    EXPECT_FALSE(recovering.no_spin_up());
}

}  // namespace
