// Per-wheel input monitors (supervisor/wheel_monitor.hpp, FAULTS.md): speed loss on a stuck counter or an
// implausible drop, rejected spikes held at the last good value and latched when repeated, an erratic signal, an
// out-of-range transducer, one-tick dips of a missing tooth, and the brake chain against eq. 11's valve model
// driven by the BCU's own command.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/mat2.hpp"
#include "config/bcu_params.hpp"
#include "supervisor/supervisor_types.hpp"
#include "supervisor/wheel_monitor.hpp"

namespace {

constexpr float kV_mps = 50.0f;

struct Wheel {
    bcu::BcuParams p = bcu::default_params();
    bcu::WheelMonitor m;
    uint32_t count = 0U;
    uint32_t time_us = 0U;
    Wheel() { m.configure(p); }
    // One tick at omega (raw reading), edges moving unless stuck, a pressure reading.
    bcu::WheelCheck tick(float omega, float pressure_Pa = 0.0f, bool stuck = false) {
        time_us += 7000U;
        if (!stuck) count += 11U;
        return m.check(bcu::WheelSample{omega, count, time_us, true, pressure_Pa}, kV_mps, p);
    }
    // Past the warm-up and the settle time at a steady speed.
    void settle(float omega) {
        for (int k = 0; k < 40; ++k) tick(omega);
    }
};

TEST(WheelMonitor, ASteadyWheelAndAPressureFollowingTheValveModelRaiseNothing) {
    Wheel w;
    // The measured pressure is eq. 11's response to the command, discretised like the monitor's model.
    const float w0 = w.p.servo_omega0_rad_s, z = w.p.servo_zeta;
    bcu::Mat2 phi{}, gamma{};
    bcu::zoh_discretise(bcu::Mat2{0.0f, 1.0f, -w0 * w0, -2.0f * z * w0}, bcu::Mat2{0.0f, 0.0f, w0 * w0, 0.0f},
                        w.p.tick_s, phi, gamma);
    float p = 0.0f, dp = 0.0f, cmd = 0.0f;
    for (int k = 0; k < 600; ++k) {
        const float p1 = phi.a11 * p + phi.a12 * dp + gamma.a11 * cmd;
        dp = phi.a21 * p + phi.a22 * dp + gamma.a21 * cmd;
        p = p1;
        const bcu::WheelCheck c = w.tick(100.0f, p);
        ASSERT_FALSE(c.sample_rejected) << k;
        cmd = 8.0e6f + 3.0e6f * std::sin(0.02f * static_cast<float>(k));   // a modulated braking command
        w.m.command_written(cmd, w.p);
    }
    EXPECT_EQ(w.m.faults(), 0U);
    EXPECT_TRUE(w.m.speed_valid());
}

TEST(WheelMonitor, EdgeTimesMovingWithAFrozenCountIsASpeedLossAfterTheStuckTicks) {
    Wheel w;
    w.settle(100.0f);
    for (uint8_t k = 1U; k < w.p.monitor_stuck_ticks; ++k) {
        w.tick(100.0f, 0.0f, true);
        EXPECT_EQ(w.m.faults(), 0U) << int(k);
    }
    w.tick(100.0f, 0.0f, true);
    EXPECT_EQ(w.m.faults(), bcu::fault::kSpeedLoss);
    EXPECT_FALSE(w.m.speed_valid());
}

TEST(WheelMonitor, AnImplausibleDropIsHeldAtTheLastGoodValueThenLatchedAsLoss) {
    Wheel w;
    w.settle(100.0f);
    // Faster than monitor_omega_rate_max x tick (21 rad/s at 3000 rad/s^2): no wheel decelerates so.
    const bcu::WheelCheck c = w.tick(100.0f - 1.5f * w.p.monitor_omega_rate_max_rad_s2 * w.p.tick_s);
    EXPECT_TRUE(c.sample_rejected);
    EXPECT_FLOAT_EQ(c.omega_rad_s, 100.0f);
    for (uint8_t k = 1U; k < w.p.monitor_drop_ticks; ++k) w.tick(0.0f);
    EXPECT_EQ(w.m.faults() & bcu::fault::kSpeedLoss, bcu::fault::kSpeedLoss);
    // A drop the wheel can make is no fault.
    Wheel ok;
    ok.settle(100.0f);
    float omega = 100.0f;
    for (int k = 0; k < 3; ++k) {
        omega -= 0.9f * ok.p.monitor_omega_rate_max_rad_s2 * ok.p.tick_s;
        EXPECT_FALSE(ok.tick(omega).sample_rejected);
    }
    EXPECT_EQ(ok.m.faults(), 0U);
}

TEST(WheelMonitor, RepeatedSpikesLatchOnlyWithinTheDecayTime) {
    const float spike = 100.0f + 2.0f * 1700.0f * 0.007f;   // twice the fastest spin-up in a tick
    Wheel w;
    w.settle(100.0f);
    const bcu::WheelCheck c = w.tick(spike);
    EXPECT_TRUE(c.sample_rejected);
    EXPECT_FLOAT_EQ(c.omega_rad_s, 100.0f);
    // Each rejected rise scores 1, the score decays at monitor_spike_decay_1_s: three within 140 ms latch.
    for (int n = 0; n < 2; ++n) {
        EXPECT_EQ(w.m.faults(), 0U) << n;
        for (int k = 0; k < 10; ++k) w.tick(100.0f);
        w.tick(spike);
    }
    EXPECT_EQ(w.m.faults(), bcu::fault::kSpeedSpikes);
    // The same three spikes 2.5 s apart: the score has decayed in between.
    Wheel slow;
    slow.settle(100.0f);
    for (int n = 0; n < 3; ++n) {
        slow.tick(spike);
        for (int k = 0; k < 360; ++k) slow.tick(100.0f);
    }
    EXPECT_EQ(slow.m.faults(), 0U);
}

TEST(WheelMonitor, AnErraticSignalIsFoundByItsFilteredSecondDifference) {
    Wheel w;
    w.settle(100.0f);
    // +-4 rad/s alternating: each step within the rate limits, |second difference| 16 rad/s against 3 + 3 % x 100.
    for (int k = 0; k < 60; ++k) EXPECT_FALSE(w.tick((k % 2 == 0) ? 104.0f : 96.0f).sample_rejected);
    EXPECT_EQ(w.m.faults(), bcu::fault::kSpeedErratic);
    Wheel quiet;
    quiet.settle(100.0f);
    for (int k = 0; k < 60; ++k) quiet.tick((k % 2 == 0) ? 100.5f : 99.5f);   // 4 rad/s: below the threshold
    EXPECT_EQ(quiet.m.faults(), 0U);
}

TEST(WheelMonitor, OneTickDipsOfAMissingToothLatchErraticByTheSpikeScore) {
    // One tooth of N = 100 missing at 100 rad/s: the interval over the gap holds one tooth fewer, the reading
    // dips by 2 pi / (N tick) = 9.0 rad/s for one tick, once a revolution (every 9 ticks). Too sparse for the
    // erratic filter; each dip scores 1, decaying at monitor_spike_decay_1_s: the third latches, not the second.
    const float tooth_dip = 2.0f * 3.14159265f / (100.0f * 0.007f);
    Wheel w;
    w.settle(100.0f);
    for (int n = 0; n < 3; ++n) {
        EXPECT_EQ(w.m.faults(), 0U) << n;
        EXPECT_FALSE(w.tick(100.0f - tooth_dip).sample_rejected);   // within the rate limits: not rejected
        for (int k = 0; k < 8; ++k) w.tick(100.0f);
    }
    EXPECT_EQ(w.m.faults(), bcu::fault::kSpeedErratic);
    EXPECT_FALSE(w.m.speed_valid());
    // The same dips 2.5 s apart: the score has decayed in between.
    Wheel slow;
    slow.settle(100.0f);
    for (int n = 0; n < 3; ++n) {
        slow.tick(100.0f - tooth_dip);
        for (int k = 0; k < 360; ++k) slow.tick(100.0f);
    }
    EXPECT_EQ(slow.m.faults(), 0U);
    // Dips just under monitor_dip_min_rad_s, once a revolution: nothing.
    Wheel shallow;
    shallow.settle(100.0f);
    for (int n = 0; n < 20; ++n) {
        shallow.tick(100.0f - 0.9f * shallow.p.monitor_dip_min_rad_s);
        for (int k = 0; k < 8; ++k) shallow.tick(100.0f);
    }
    EXPECT_EQ(shallow.m.faults(), 0U);
}

TEST(WheelMonitor, AnAntiskidCycleAtTheRateLimitsIsNoDip) {
    // A wheel decelerating at 1500 rad/s^2 whose brake is released: the deceleration turns into a spin-up of
    // 1500 rad/s^2 over the valve's response (four ticks, not one), repeatedly: a rounded bottom, no one-tick dip.
    const float step = 1500.0f * 0.007f;
    Wheel w;
    w.settle(100.0f);
    float omega = 100.0f;
    const float shape[] = {-1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -0.5f, 0.0f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 0.0f};
    for (int n = 0; n < 10; ++n) {
        for (const float s : shape) {
            omega += s * step;
            EXPECT_FALSE(w.tick(omega).sample_rejected);
        }
    }
    EXPECT_EQ(w.m.faults(), 0U);
}

TEST(WheelMonitor, AnOutOfRangeTransducerLatchesAndThePressureComesFromTheModel) {
    Wheel w;
    w.settle(100.0f);
    const float high_Pa = 1.1f * w.p.monitor_range_high_ratio * w.p.pressure_max_Pa;
    for (uint8_t k = 1U; k < w.p.monitor_range_ticks; ++k) w.tick(100.0f, high_Pa);
    EXPECT_EQ(w.m.faults(), 0U);
    const bcu::WheelCheck c = w.tick(100.0f, high_Pa);
    EXPECT_EQ(w.m.faults() & bcu::fault::kTransducer, bcu::fault::kTransducer);
    EXPECT_FLOAT_EQ(c.pressure_Pa, 0.0f);   // the model at zero command, not the full-scale reading
    Wheel nan;
    nan.settle(100.0f);
    for (int k = 0; k < 3; ++k) nan.tick(100.0f, std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(nan.m.faults() & bcu::fault::kTransducer, bcu::fault::kTransducer);
}

TEST(WheelMonitor, APressureThatDoesNotFollowTheCommandIsABrakeChainFault) {
    Wheel w;
    w.settle(100.0f);
    w.m.command_written(10.0e6f, w.p);
    int ticks = 0;
    while ((w.m.faults() & bcu::fault::kBrakeChain) == 0U && ticks < 100) {
        const bcu::WheelCheck c = w.tick(100.0f, 0.0f);   // a stuck-shut valve: nothing rises
        w.m.command_written(10.0e6f, w.p);
        ++ticks;
        if ((w.m.faults() & bcu::fault::kBrakeChain) != 0U) EXPECT_GT(c.pressure_Pa, 1.0e6f);   // now the model
    }
    EXPECT_LT(ticks * w.p.tick_s, 0.2f);   // eq. 11 rises within ~0.1 s; disagreement confirmed in a few ticks
}

}  // namespace
