// DecelMonitor (supervisor/decel_monitor.hpp) against its rules: the deceleration the reference shows against
// sum (T_i + J dw_i/dt) / (r m) (eq. 1 solved for the tyre force), the silent-wheel and the under-reading rules.
#include <gtest/gtest.h>

#include "config/param_table.hpp"
#include "supervisor/decel_monitor.hpp"

namespace {

using bcu::DecelInputs;
using bcu::DecelMonitor;
using bcu::DecelWheel;

constexpr float kTick_s = bcu::kDefaultParams.tick_s;        // the flight set's 7 ms tick ...
constexpr float kRadius_m = bcu::kDefaultParams.rolling_radius_m;   // ... and 0.55 m rolling radius
constexpr float kMass_kg = 64500.0f;

// Steady braking: every brake at torque_Nm while the reference falls at achieved_mps2.
struct Steady {
    float torque_Nm;
    float achieved_mps2;
};

DecelMonitor configured() {
    DecelMonitor m;
    m.configure(bcu::kDefaultParams);
    return m;
}

DecelInputs rolling(float v_mps, float torque_Nm) {
    DecelInputs in{true, v_mps, kMass_kg, 0.0f, true, false, 0.0f, false, 4U, {}};
    for (auto& w : in.wheel) w = DecelWheel{v_mps / kRadius_m, torque_Nm, true, true};
    return in;
}

// Four wheels rolling with the aircraft (no slip) under s; the tick (from 0) at which the rule latched, or -1.
int latch_tick(DecelMonitor& m, const Steady& s, int ticks, float v0 = 60.0f) {
    float v = v0;
    for (int k = 0; k < ticks; ++k) {
        m.update(rolling(v, s.torque_Nm), bcu::kDefaultParams);
        if (m.decel_low()) return k;
        v -= s.achieved_mps2 * kTick_s;
    }
    return -1;
}

// Expected deceleration of four brakes at torque T, wheels rolling: 4 T / (r m) minus the wheels' own inertia share.
float expected_mps2(float torque_Nm) { return 4.0f * torque_Nm / (kRadius_m * kMass_kg); }

TEST(DecelMonitor, BrakesGivingWhatTheyShouldNeverAlert) {
    DecelMonitor m = configured();
    const float t = 40000.0f;
    EXPECT_EQ(latch_tick(m, Steady{t, expected_mps2(t)}, 1500), -1);
    EXPECT_GT(m.expected_mps2(), 0.9f * expected_mps2(t));
    EXPECT_LT(m.expected_mps2(), 1.05f * expected_mps2(t));
}

TEST(DecelMonitor, TwoThirdsOfTheExpectedDecelerationDoesNotAlert) {
    DecelMonitor m = configured();
    const float t = 40000.0f;
    EXPECT_EQ(latch_tick(m, Steady{t, 0.66f * expected_mps2(t)}, 1500), -1);
}

TEST(DecelMonitor, HalfTheExpectedDecelerationAlertsAfterTheConfirmationTime) {
    DecelMonitor m = configured();
    const float t = 80000.0f;
    const int k = latch_tick(m, Steady{t, 0.5f * expected_mps2(t)}, 1500);
    ASSERT_GE(k, 0);
    // Settle (0.3 s) + window fall below the ratio + 0.5 s of confirmation: not before 0.8 s, within 2 s.
    EXPECT_GE(k * kTick_s, 0.8f);
    EXPECT_LE(k * kTick_s, 2.0f);
}

TEST(DecelMonitor, AReleasedOrSkiddingWheelFreezesTheWindow) {
    DecelMonitor m = configured();
    const float t = 80000.0f;
    float v = 60.0f;
    for (int k = 0; k < 1500; ++k) {
        DecelInputs in = rolling(v, t);
        in.wheel[k % 4].torque_Nm = 0.0f;   // one wheel always released: never steady
        m.update(in, bcu::kDefaultParams);
        v -= 0.3f * expected_mps2(t) * kTick_s;
    }
    EXPECT_FALSE(m.decel_low());
}

TEST(DecelMonitor, ARiseOfTheReferenceCountsAsNoDeceleration) {
    DecelMonitor m = configured();
    const float t = 40000.0f;
    float v = 60.0f;
    for (int k = 0; k < 1500; ++k) {
        m.update(rolling(v, t), bcu::kDefaultParams);
        // Steady at the expected deceleration, with a 1.5 m/s re-anchoring jump up every 2 s.
        v -= expected_mps2(t) * kTick_s - (((k % 286) == 285) ? 1.5f : 0.0f);
    }
    EXPECT_FALSE(m.decel_low());
}

TEST(DecelMonitor, NotJudgedOffTheGroundOrAtLowSpeed) {
    DecelMonitor m = configured();
    float v = 60.0f;
    for (int k = 0; k < 1500; ++k) {
        DecelInputs in = rolling(v, 80000.0f);
        in.judge = false;
        m.update(in, bcu::kDefaultParams);
        v -= 0.1f * kTick_s;
    }
    EXPECT_FALSE(m.decel_low());
    EXPECT_EQ(latch_tick(m, Steady{80000.0f, 0.0f}, 1500, 4.9f), -1);
}

TEST(DecelMonitor, SilentWheelLatchesAfterTheWindowWithTheBrakeReleased) {
    DecelMonitor m = configured();
    int latched = -1;
    for (int k = 0; k < 100 && latched < 0; ++k) {
        DecelInputs in = rolling(12.0f, 50000.0f);
        in.wheel[2] = DecelWheel{0.5f, 0.0f, true, true};   // reads stopped, brake released
        m.update(in, bcu::kDefaultParams);
        if (m.silent_wheels() != 0U) latched = k;
    }
    EXPECT_EQ(m.silent_wheels(), 1U << 2U);
    // 0.12 s of watching after the first (reference) tick.
    EXPECT_NEAR(latched * kTick_s, 0.12f, 1.5f * kTick_s);
}

TEST(DecelMonitor, LockedWheelUnderPressureOrSpinningUpIsNotSilent) {
    DecelMonitor m = configured();
    for (int k = 0; k < 200; ++k) {
        DecelInputs in = rolling(12.0f, 50000.0f);
        in.wheel[0] = DecelWheel{0.0f, 50000.0f, true, true};                      // locked under pressure
        in.wheel[1] = DecelWheel{0.3f * static_cast<float>(k % 40), 0.0f, true, true};   // released, spinning up
        m.update(in, bcu::kDefaultParams);
    }
    EXPECT_EQ(m.silent_wheels(), 0U);
}

// Wheel 2 released at `share` of the others' speed (v = 50 m/s, the others braking at 50 kNm); every
// `true_every`-th tick it reads right (a tick whose edge interval misses the gaps). The tick it latched, or -1.
// The wheel first reads the others' speed for `rolled_ticks` (it has touched down and spun up), then `share` of it.
int under_latch_tick(float share, int true_every, float torque_Nm = 0.0f, int ticks = 200, int rolled_ticks = 3) {
    DecelMonitor m = configured();
    for (int k = 0; k < rolled_ticks; ++k) {
        m.update(rolling(50.0f, 50000.0f), bcu::kDefaultParams);
    }
    for (int k = 0; k < ticks; ++k) {
        DecelInputs in = rolling(50.0f, 50000.0f);
        const bool right = (true_every > 0) && (k % true_every == 0);
        in.wheel[2] = DecelWheel{(right ? 1.0f : share) * 50.0f / kRadius_m, torque_Nm, true, true};
        m.update(in, bcu::kDefaultParams);
        if (m.silent_wheels() != 0U) return k;
    }
    return -1;
}

TEST(DecelMonitor, AReleasedWheelReadingSteadilyBelowTheOthersIsUnderReading) {
    // Missing teeth, one in nearly every tick's interval: 10 % low, steadily, brake released. A released wheel's
    // grip brings it to the ground speed within ~0.05 s: 0.25 s below 0.95 x the fastest other wheel is its sensor.
    const int k = under_latch_tick(0.90f, 0);
    ASSERT_GE(k, 0);
    EXPECT_NEAR(static_cast<float>(k) * kTick_s, bcu::kDefaultParams.silent_under_time_s, 2.5f * kTick_s);
    // Right on every 9th tick: the window holds over the odd tick (it restarts after 3 in a row).
    const int odd = under_latch_tick(0.90f, 9);
    ASSERT_GE(odd, 0);
    EXPECT_LE(static_cast<float>(odd) * kTick_s, bcu::kDefaultParams.silent_under_time_s + 0.05f);
    // Right on every other tick (no wheel moves 10 % and back within a tick): the low ticks count, the right ones
    // hold the window, so it latches after about twice the time.
    const int half = under_latch_tick(0.90f, 2);
    ASSERT_GE(half, 0);
    EXPECT_NEAR(static_cast<float>(half) * kTick_s, 2.0f * bcu::kDefaultParams.silent_under_time_s, 3.0f * kTick_s);
    // 4 % low (within silent_under_slip), or braked (a skid under torque, the slip loop's business): nothing.
    EXPECT_EQ(under_latch_tick(0.96f, 0), -1);
    EXPECT_EQ(under_latch_tick(0.90f, 0, 5000.0f), -1);
}

TEST(DecelMonitor, AWheelThatNeverCameUpToTheOthersIsNotUnderReading) {
    // A short first contact on a slippery half, then a bounce: that side's wheels turn at a quarter of the others'
    // speed in the air, released, and never gain. Their shortfall is not a sensor's (it was latched as one, and the
    // wheels were metered into a lock on snow); once a wheel has read the others' speed the rule judges it.
    EXPECT_EQ(under_latch_tick(0.26f, 0, 0.0f, 200, 0), -1);
    EXPECT_GE(under_latch_tick(0.26f, 0, 0.0f, 200, 1), 0);
    DecelMonitor m = configured();   // rolled at tick 0, off the ground at 1 (forgotten), then under-reading
    for (int k = 0; k < 202; ++k) {
        DecelInputs in = rolling(50.0f, 50000.0f);
        in.judge = k != 1;
        in.wheel[2] = DecelWheel{((k > 1) ? 0.26f : 1.0f) * 50.0f / kRadius_m, 0.0f, true, true};
        m.update(in, bcu::kDefaultParams);
    }
    EXPECT_EQ(m.silent_wheels(), 0U);
}

TEST(DecelMonitor, AReleasedWheelSpinningUpOrAllWheelsBelowTheReferenceIsNotUnderReading) {
    // A healthy wheel released at 0.7 of the ground speed spins up with tau 0.05 s: nothing.
    DecelMonitor m = configured();
    float share = 0.7f;
    for (int k = 0; k < 200; ++k) {
        DecelInputs in = rolling(50.0f, 50000.0f);
        in.wheel[1] = DecelWheel{share * 50.0f / kRadius_m, 0.0f, true, true};
        share += (1.0f - share) * (kTick_s / 0.05f);
        m.update(in, bcu::kDefaultParams);
    }
    EXPECT_EQ(m.silent_wheels(), 0U);
    // Every wheel released and 10 % under the reference (the estimate reads high): compared with the fastest
    // other wheel, not the reference, so no wheel is under-reading.
    DecelMonitor all = configured();
    for (int k = 0; k < 200; ++k) {
        DecelInputs in = rolling(50.0f, 0.0f);
        for (auto& w : in.wheel) w.omega_rad_s = 0.9f * 50.0f / kRadius_m;
        all.update(in, bcu::kDefaultParams);
    }
    EXPECT_EQ(all.silent_wheels(), 0U);
}

TEST(DecelMonitor, InvalidSpeedOrLowReferenceIsNotJudged) {
    DecelMonitor m = configured();
    for (int k = 0; k < 200; ++k) {
        DecelInputs in = rolling(4.0f, 50000.0f);   // below the judging speed
        in.wheel[0] = DecelWheel{0.0f, 0.0f, true, true};
        m.update(in, bcu::kDefaultParams);
        DecelInputs in2 = rolling(12.0f, 50000.0f);
        in2.wheel[1] = DecelWheel{0.0f, 0.0f, false, true};   // already faulted by the wheel monitor
        m.update(in2, bcu::kDefaultParams);
    }
    EXPECT_EQ(m.silent_wheels(), 0U);
}

// A stuck valve read through a distrusted transducer: the BCU's torque for that wheel is the valve model's, not a
// measurement. With every brake's torque unknown nothing is expected, so a shortfall against the model never alerts.
TEST(DecelMonitor, UncheckedPressureAddsNothingToTheExpectedDeceleration) {
    DecelMonitor m = configured();
    float v = 60.0f;
    for (int k = 0; k < 1000; ++k) {
        DecelInputs in = rolling(v, 20000.0f);
        for (auto& w : in.wheel) w.torque_known = false;
        m.update(in, bcu::kDefaultParams);
        v -= 0.2f * expected_mps2(20000.0f) * kTick_s;
    }
    EXPECT_FALSE(m.decel_low());
    EXPECT_LT(m.expected_mps2(), bcu::kDefaultParams.decel_expected_min_mps2);
}

}  // namespace

// --- Brakes too strong: the wheels' deceleration (less the drag) against the same expected deceleration ---

struct HighRun {
    int suspect_tick = -1;   // first tick with high_suspect() (the anchor request), or -1
    int suspects = 0;        // ticks with it (a one-tick request each time the confirmation count fills)
};

// Four wheels rolling with the aircraft, all under the PI law unless all_pi is false, decelerating at
// ratio x the expected deceleration of brakes at torque_Nm, with drag_mps2 of drag given to the monitor.
HighRun run_high(DecelMonitor& m, float torque_Nm, float ratio, int ticks, float v0 = 70.0f, float drag_mps2 = 0.0f,
                 bool all_pi = true) {
    HighRun r;
    float v = v0;
    for (int k = 0; k < ticks; ++k) {
        DecelInputs in = rolling(v, torque_Nm);
        in.drag_mps2 = drag_mps2;
        in.all_pi = all_pi;
        m.update(in, bcu::kDefaultParams);
        if (m.high_suspect()) {
            ++r.suspects;
            if (r.suspect_tick < 0) r.suspect_tick = k;
        }
        v -= (ratio * expected_mps2(torque_Nm) + drag_mps2) * kTick_s;
    }
    return r;
}

TEST(DecelMonitorHigh, WheelsFallingThreeTimesTooFastAskForAnAnchorAfterAWindow) {
    DecelMonitor m = configured();
    const HighRun r = run_high(m, 15000.0f, 3.0f, 600);
    ASSERT_GE(r.suspect_tick, 0);
    // Settle (0.3 s) + a full window before judging (1 s) + the confirmation (0.3 s): 1.6 s, within 2.2 s.
    EXPECT_GE(r.suspect_tick * kTick_s, 1.55f);
    EXPECT_LE(r.suspect_tick * kTick_s, 2.2f);
    // One tick per confirmation period (decel_high_ticks) while it lasts, never every tick.
    EXPECT_LE(r.suspects, 600 / static_cast<int>(bcu::kDefaultParams.decel_high_ticks));
    EXPECT_GE(r.suspects, 2);
    // The window alone is no finding: the speed estimate's anchors make it (raise_high).
    EXPECT_FALSE(m.decel_high());
    EXPECT_FALSE(m.decel_low());
}

TEST(DecelMonitorHigh, BelowTheRatioNothing) {
    DecelMonitor m = configured();
    EXPECT_EQ(run_high(m, 15000.0f, 1.9f, 600).suspect_tick, -1);   // decel_high_ratio 2.0
}

TEST(DecelMonitorHigh, TheDragIsNotTheBrakes) {
    // The wheels fall at 3 x expected, but 2 x expected of it is drag: the brakes give what they should.
    DecelMonitor m = configured();
    const float t = 15000.0f;
    EXPECT_EQ(run_high(m, t, 1.0f, 600, 70.0f, 2.0f * expected_mps2(t)).suspect_tick, -1);
}

TEST(DecelMonitorHigh, JudgedOnlyUnderThePiLawAndAboveItsSpeed) {
    DecelMonitor a = configured();
    EXPECT_EQ(run_high(a, 15000.0f, 3.0f, 600, 70.0f, 0.0f, false).suspect_tick, -1);   // a wheel in the NDI throughout
    DecelMonitor b = configured();
    EXPECT_EQ(run_high(b, 15000.0f, 3.0f, 600, 29.0f).suspect_tick, -1);   // below decel_high_min_mps (30 m/s)
}

TEST(DecelMonitorHigh, TheFindingLatchesOnlyRisesAndMovesTheWindowsReference) {
    DecelMonitor m = configured();
    EXPECT_FALSE(m.decel_high());
    EXPECT_NEAR(m.high_gain(), 0.0f, 0.0f);
    m.raise_high(2.2f, bcu::kDefaultParams);
    EXPECT_TRUE(m.decel_high());
    EXPECT_NEAR(m.high_gain(), 2.2f, 1e-6f);
    m.raise_high(1.5f, bcu::kDefaultParams);   // never lowered
    EXPECT_NEAR(m.high_gain(), 2.2f, 1e-6f);
    m.raise_high(100.0f, bcu::kDefaultParams);  // capped at decel_high_gain_max
    EXPECT_NEAR(m.high_gain(), bcu::kDefaultParams.decel_high_gain_max, 1e-6f);
    m.reset(bcu::kDefaultParams);
    EXPECT_FALSE(m.decel_high());
    // Found at 2.2: the window now asks for an anchor only past 2.0 x 2.2 = 4.4 x the nominal expectation.
    DecelMonitor s = configured();
    s.raise_high(2.2f, bcu::kDefaultParams);
    EXPECT_EQ(run_high(s, 15000.0f, 4.0f, 600).suspect_tick, -1);
    DecelMonitor u = configured();
    u.raise_high(2.2f, bcu::kDefaultParams);
    EXPECT_GE(run_high(u, 15000.0f, 5.0f, 600).suspect_tick, 0);
}

// Brakes too strong, with the inertial word: every wheel at torque_Nm while the aircraft decelerates at
// factor x what the torques give, plus extra_mps2 that eq. 43 does not model; the word reads that deceleration.
struct WordRun {
    int latch_tick;   // the tick the multiple latched, or -1
    float multiple;
};

WordRun run_word(float torque_Nm, float factor, float extra_mps2, int ticks, bool word_ok = true, bool landed = false) {
    DecelMonitor m = configured();
    const float decel = (factor * expected_mps2(torque_Nm)) + extra_mps2;
    float v = 60.0f;
    for (int k = 0; k < ticks; ++k) {
        DecelInputs in = rolling(v, torque_Nm);
        in.word_ok = word_ok;
        in.word_decel_mps2 = word_ok ? decel : 0.0f;
        in.landed = landed;
        in.all_pi = (k % 3) != 0;   // PI/NDI cycling: the word's window runs through it
        m.update(in, bcu::kDefaultParams);
        if (m.decel_high()) return WordRun{k, m.high_gain()};
        v -= decel * kTick_s;
    }
    return WordRun{-1, 0.0f};
}

TEST(DecelMonitorWord, ThreeTimesTheTorquesDecelerationLatchesThreeWithinASecond) {
    const WordRun r = run_word(30000.0f, 3.0f, 0.0f, 600);
    ASSERT_GE(r.latch_tick, 0);
    // The window must have run decel_word_tau_s, then decel_high_ticks: 0.5 s + 0.3 s.
    EXPECT_GE(r.latch_tick * kTick_s, 0.75f);
    EXPECT_LE(r.latch_tick * kTick_s, 1.0f);
    // The wheels decelerate with the aircraft: J dw/dt takes 2.5 % off eq. 1's force, the ratio reads 3.08.
    EXPECT_NEAR(r.multiple, 3.0f, 0.1f);
}

TEST(DecelMonitorWord, OnIceTheSmallTorquesStillShowTheMultiple) {
    // 0.13 m/s^2 of brake deceleration at three times: 0.26 m/s^2 of excess, above decel_word_excess_min_mps2.
    const float t = 0.13f * kRadius_m * kMass_kg / 4.0f;
    const WordRun r = run_word(t, 3.0f, 0.0f, 600);
    ASSERT_GE(r.latch_tick, 0);
    EXPECT_NEAR(r.multiple, 3.0f, 0.1f);
}

TEST(DecelMonitorWord, HealthySpreadAndUnmodelledForcesDoNotLatch) {
    // The healthy envelope's brake gain x bus-weight error (1.43) ...
    EXPECT_EQ(run_word(30000.0f, 1.43f, 0.0f, 1500).latch_tick, -1);
    // ... an unmodelled 0.15 m/s^2 (rolling resistance, slope) over small torques ...
    EXPECT_EQ(run_word(1500.0f, 1.0f, 0.15f, 1500).latch_tick, -1);
    // ... and after a touchdown the wing's induced drag (0.7 m/s^2) over the torques of ice.
    const float ice_Nm = 0.13f * kRadius_m * kMass_kg / 4.0f;
    EXPECT_EQ(run_word(ice_Nm, 1.0f, 0.7f, 1500, true, true).latch_tick, -1);
    EXPECT_GE(run_word(ice_Nm, 1.0f, 0.7f, 1500, true, false).latch_tick, 0);   // the same in an RTO is a finding
}

TEST(DecelMonitorWord, WithoutAUsableWordOrBelowTheTorqueFloorNothingIsJudged) {
    EXPECT_EQ(run_word(30000.0f, 3.0f, 0.0f, 1500, false).latch_tick, -1);
    // Torques giving less than decel_word_expected_min_mps2 (0.1 m/s^2): their ratio is noise.
    const float t = 0.05f * kRadius_m * kMass_kg / 4.0f;
    EXPECT_EQ(run_word(t, 5.0f, 0.0f, 1500).latch_tick, -1);
}

TEST(DecelMonitorWord, OnceLatchedAHigherRatioRaisesTheMultiple) {
    DecelMonitor m = configured();
    m.raise_high(2.0f, bcu::kDefaultParams);
    const float t = 30000.0f;
    const float decel = 3.0f * expected_mps2(t);
    float v = 60.0f;
    for (int k = 0; k < 600; ++k) {
        DecelInputs in = rolling(v, t);
        in.word_ok = true;
        in.word_decel_mps2 = decel;
        m.update(in, bcu::kDefaultParams);
        v -= decel * kTick_s;
    }
    EXPECT_NEAR(m.high_gain(), 3.0f, 0.1f);
}
