// Supervisor requirements at the core level (firmware only, synthetic wheel-speed inputs): touchdown and
// power-up, locked-wheel and spin-down protections, the low-speed cut-out, the reference guard and the autobrake
// arming. Test names carry the requirement IDs of firmware/supervisor/REQUIREMENTS.md; the fault reversions are in
// test_supervisor_faults.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "supervisor/protections.hpp"
#include "supervisor_rig.hpp"

namespace {

using supervisor_rig::kDt;
using supervisor_rig::kR;
using supervisor_rig::Rig;

TEST(Supervisor, R03_TouchdownWithPedalsPressedNoTorqueUntilSpinUpPlusDelay) {
    Rig rig(0.0, false);
    for (float& p : rig.in.pedal_01) p = 1.0f;
    rig.step(100);   // airborne, pedals pressed
    for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.out.valve_cmd_Pa[i], 0.0f);
    EXPECT_EQ(rig.out.mode, static_cast<uint8_t>(bcu::BrakeMode::kAir));
    // Touchdown: wheels spin up to 70 m/s within 0.1 s, weight on wheels.
    rig.in.weight_on_wheels = true;
    float peak_before = 0.0f;
    int first_torque_tick = -1;
    for (int k = 0; k < 300; ++k) {
        rig.set_all(std::min(70.0, 70.0 * (k + 1) / 14.0));
        rig.step();
        const float c = rig.out.valve_cmd_Pa[0];
        if (k * kDt < 0.7f + 5.0f * kDt) peak_before = std::max(peak_before, c);
        if (c > 0.0f && first_torque_tick < 0) first_torque_tick = k;
    }
    EXPECT_EQ(peak_before, 0.0f) << std::hex << rig.out.faults;
    ASSERT_GE(first_torque_tick, 0);
    // Spin-up to 70 kt (36 m/s) is reached at ~k = 7; brakes 0.7 s later.
    EXPECT_NEAR(first_torque_tick * kDt, 7 * kDt + 0.7f, 3 * kDt);
    EXPECT_GT(rig.out.valve_cmd_Pa[0], 0.0f);
}

TEST(Supervisor, R03_NoTorqueDuringPowerUpTest) {
    Rig rig(60.0);
    rig.in.brake_enable = true;
    for (int k = 0; k + 1 < static_cast<int>(bcu::default_params().bit_test_ticks); ++k) {
        rig.step();
        for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.out.valve_cmd_Pa[i], 0.0f) << k;
    }
    rig.step(20);
    EXPECT_GT(rig.out.valve_cmd_Pa[0], 0.0f);
}

TEST(Supervisor, R04_LockedWheelOfAPairReleasedWithinTwoTicks) {
    Rig rig(60.0);
    rig.in.brake_enable = true;
    rig.step(100);
    EXPECT_EQ(rig.mode(1), bcu::WheelMode::kAntiskid) << std::hex << rig.out.faults << " " << rig.out.alerts;
    // The wheel decelerates at 2400 rad/s^2 (a physical lock-up); count from the tick it falls below 30 %.
    int ticks = -1;
    for (int k = 0; k < 20 && rig.mode(1) != bcu::WheelMode::kReleased; ++k) {
        rig.omega[1] = std::max(0.2 * rig.omega[0], rig.omega[1] - 2400.0 * kDt);
        rig.step();
        if (ticks >= 0 || rig.omega[1] < 0.3 * rig.omega[0]) ++ticks;
    }
    EXPECT_EQ(rig.mode(1), bcu::WheelMode::kReleased) << std::hex << rig.out.faults;
    EXPECT_LE(ticks, 2);
    EXPECT_EQ(rig.out.valve_cmd_Pa[1], 0.0f);
    EXPECT_EQ(rig.mode(0), bcu::WheelMode::kAntiskid);
    EXPECT_NE(rig.out.alerts & bcu::alert::kReleaseActive, 0U);
    for (int k = 0; k < 30; ++k) {   // spins back up (1200 rad/s^2): re-applied
        rig.omega[1] = std::min(rig.omega[0], rig.omega[1] + 1200.0 * kDt);
        rig.step();
    }
    EXPECT_EQ(rig.mode(1), bcu::WheelMode::kAntiskid) << std::hex << rig.out.faults;
}

TEST(Supervisor, R04_NoFalseTripOnSymmetricDecelerationWithJitter) {
    Rig rig(70.0);
    rig.in.brake_enable = true;
    std::mt19937 rng(3);
    std::normal_distribution<double> jitter(0.0, 0.003);
    for (int k = 0; k < 2500; ++k) {
        const double v = std::max(10.5, 70.0 - 4.0 * k * kDt);
        for (double& w : rig.omega) w = v * (1.0 - 0.07 + jitter(rng)) / kR;
        rig.step();
        for (int i = 0; i < 4; ++i) ASSERT_NE(rig.mode(i), bcu::WheelMode::kReleased) << k;
        // no false fault. The rig's wheels decelerate at 4 m/s^2 under full pressure, far less than the
        // torque gives: the loss-of-braking alert is right here (and tested against the plant elsewhere).
        ASSERT_EQ(rig.out.faults & ~(bcu::fault::kWeightInvalid | bcu::fault::kDecelLow), 0U) << k;
    }
}

TEST(Supervisor, R05_WheelThatDoesNotSpinUpIsDeclaredFailedAndAnnounced) {
    Rig rig(60.0);
    rig.in.brake_enable = true;
    rig.step(100);
    // Wheel 2 slows gradually (no rate fault) to a stop and stays there.
    // Released, it does not spin up: the silent-wheel rule (decel_monitor.hpp: stopped with the brake released,
    // 0.12 s) declares the sensor lost before the R-05 window (0.5 s) ends; either is the failure.
    const uint32_t failed = bcu::fault::kNoSpinUp | bcu::fault::kSpeedLoss;
    int k = 0;
    for (; k < 400 && (rig.out.wheel[2].faults & failed) == 0U; ++k) {
        rig.omega[2] = std::max(0.0, rig.omega[2] - 1000.0 * kDt);
        rig.step();
    }
    EXPECT_NE(rig.out.wheel[2].faults & failed, 0U) << std::hex << rig.out.faults << " mode "
                                                     << int(rig.out.wheel[2].mode);
    EXPECT_LT(k * kDt, 1.0f);   // released at slip 0.5 after ~0.08 s, declared 0.12-0.5 s later
    EXPECT_NE(rig.out.alerts & (bcu::alert::kAntiskidWheel0 << 2U), 0U);
    rig.step(5);
    EXPECT_EQ(rig.mode(2), bcu::WheelMode::kMetered);
    EXPECT_EQ(rig.mode(0), bcu::WheelMode::kAntiskid);   // the other wheels keep antiskid
    EXPECT_EQ(rig.mode(3), bcu::WheelMode::kAntiskid);
    EXPECT_LE(rig.out.valve_cmd_Pa[2], rig.core.params().alternate_pressure_max_Pa + 1.0f);
}

TEST(Supervisor, R06_OpenLoopBelowTheCutoutWithTheSpinDownReleaseArmed) {
    Rig rig(9.0);
    rig.in.brake_enable = true;
    // Below the cut-out: open loop, faded in to the full demand at fade_rate_Nm_s scaled by the wheel's grip
    // level (no step, no slip control).
    rig.step(2);
    float last = rig.out.valve_cmd_Pa[1];
    int k = 0;
    for (; k < 3000 && rig.out.valve_cmd_Pa[1] < rig.core.params().pressure_max_Pa; ++k) {
        rig.step();
        ASSERT_GE(rig.out.valve_cmd_Pa[1], last) << k;   // monotonic fade-in
        last = rig.out.valve_cmd_Pa[1];
    }
    EXPECT_EQ(rig.mode(1), bcu::WheelMode::kOpenLoop);
    EXPECT_FLOAT_EQ(rig.out.valve_cmd_Pa[1], rig.core.params().pressure_max_Pa);
    EXPECT_GT(k, 10);   // not a step
    // A wheel that spins down far below the reference (a lock starting before standstill) is released ...
    rig.omega[1] = 0.1 * rig.omega[0];
    rig.step(10);
    EXPECT_EQ(rig.mode(1), bcu::WheelMode::kReleased);
    EXPECT_EQ(rig.mode(0), bcu::WheelMode::kOpenLoop);
    // ... and a slip short of the spin-down threshold is not: no antiskid modulation below the cut-out.
    Rig mild(9.0);
    mild.in.brake_enable = true;
    mild.step(100);
    mild.omega[1] = 0.6 * mild.omega[0];
    mild.step(10);
    EXPECT_EQ(mild.mode(1), bcu::WheelMode::kOpenLoop);
}

TEST(Supervisor, R06_CutoutJustifiedByToothResolution) {
    // At the cut-out every tick holds at least two tooth edges (one full interval), so the speed estimate never
    // falls back on the one-tooth bound: N v Ts / (2 pi r) >= 2.
    const bcu::BcuParams p = bcu::default_params();
    const float edges_per_tick = static_cast<float>(p.teeth_per_rev) * p.antiskid_cutout_mps * p.tick_s /
                                 (bcu::kTwoPi * p.rolling_radius_m);
    EXPECT_NEAR(edges_per_tick, 2.03f, 0.01f);
    EXPECT_GE(edges_per_tick, 2.0f);
}

TEST(Supervisor, R09_ReferenceGuardBoundsCollapseDuringCollectiveSkid) {
    bcu::ReferenceGuard g;
    g.configure(bcu::ReferenceGuardConfig{kDt, 10.0f, 1.7f, 0.3f, 0.3f});
    float v = 60.0f;
    for (int k = 0; k < 200; ++k) {   // 1.4 s of braking at 0.5 m/s^2, trusted
        v -= 0.5f * kDt;
        g.update(v, v * 0.93f, false, true);
    }
    // Every wheel skids; the estimate collapses at 30 m/s^2.
    float v_est = v;
    for (int k = 0; k < 100; ++k) {
        v -= 0.5f * kDt;
        v_est = std::max(0.0f, v_est - 30.0f * kDt);
        g.update(v_est, 0.0f, true, true);
    }
    EXPECT_TRUE(g.holding());
    EXPECT_LT(std::fabs(g.speed_mps() - v) / v, 0.05f);
}

TEST(Supervisor, AutobrakePedalDisarmsAndIsAnnounced) {
    Rig rig(60.0);
    rig.in.autobrake = bcu::AutobrakeSelect::kMed;
    rig.step(10 + static_cast<int>(2.0f / kDt) + 5);
    EXPECT_EQ(rig.out.autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kActive));
    EXPECT_GT(rig.out.valve_cmd_Pa[0], 0.0f);
    for (float& p : rig.in.pedal_01) p = 0.3f;
    rig.step(1);
    EXPECT_EQ(rig.out.autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kDisarmed));
    EXPECT_NE(rig.out.alerts & bcu::alert::kAutobrakeOff, 0U);
    // Re-arming needs the selector cycled through off.
    for (float& p : rig.in.pedal_01) p = 0.0f;
    rig.step(5);
    EXPECT_EQ(rig.out.autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kDisarmed));
    rig.in.autobrake = bcu::AutobrakeSelect::kOff;
    rig.step(1);
    EXPECT_EQ(rig.out.autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kOff));
}

TEST(Supervisor, AutobrakeRtoActivatesOnTheTrigger) {
    Rig rig(60.0);
    rig.in.autobrake = bcu::AutobrakeSelect::kRto;
    rig.step(30);
    EXPECT_EQ(rig.out.autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kArmed));
    EXPECT_EQ(rig.out.valve_cmd_Pa[0], 0.0f);
    rig.in.brake_enable = true;
    rig.step(1);
    EXPECT_EQ(rig.out.autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kActive));
}

}  // namespace
