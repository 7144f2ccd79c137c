// Tooth-wheel speedometer: exact edge times at constant speed, the eq. 12 delay of the fixed-position estimator,
// and the fault modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "plant/aircraft_params.hpp"
#include "plant/speedometer.hpp"

namespace sim {
namespace {

constexpr double kN = params::kTeethPerRev;
constexpr int kSubstepsPerTick = params::kWheelSubsteps;
constexpr double kH_ns = params::kTick_s * 1e9 / kSubstepsPerTick;  // the plant's wheel sub-step

// Drives a speedometer with omega(t) = w0 - alpha t (exact angle increments per sub-step).
struct Drive {
    double w0;
    double alpha;
    double angle(double t_s) const { return w0 * t_s - 0.5 * alpha * t_s * t_s; }
    void step(Speedometer& s, int k) const {
        const double t0 = k * kH_ns * 1e-9;
        const double dphase = (angle(t0 + kH_ns * 1e-9) - angle(t0)) * kN / (2.0 * params::kPi);
        s.advance(dphase, k * kH_ns, kH_ns);
    }
};

TEST(Speedometer, EdgeCountAndTimeExactAtConstantSpeed) {
    const double w = 101.3;  // rad/s: tooth period 620.3 us, not a multiple of 1 us or of the sub-step
    const Drive d{w, 0.0};
    Speedometer s(1U);
    const double period_s = 2.0 * params::kPi / (kN * w);
    for (int k = 0; k < static_cast<int>(10.0e9 / kH_ns); ++k) {  // 10 s
        d.step(s, k);
        const ToothEdges e = s.edges();
        const double t_end_s = (k + 1) * kH_ns * 1e-9;
        ASSERT_EQ(e.edge_count, static_cast<uint32_t>(std::floor(t_end_s / period_s + 1e-9)));
        if (e.edge_count > 0) {
            const double exact_us = e.edge_count * period_s * 1e6;
            ASSERT_NEAR(static_cast<double>(e.last_edge_time_us), std::floor(exact_us), exact_us - std::floor(exact_us) < 1e-6 ? 1.0 : 0.0);
        }
    }
}

TEST(Speedometer, FixedPositionEstimatorSeesTheDelayOfEq12) {
    // Decelerating wheel; the estimator of the firmware: speed = 2 pi dcount / (N dt) between the latest edges of
    // consecutive 7 ms samples. Its delay d = (omega_est - omega(t_s)) / alpha averages half a tooth period plus
    // Ts / 2 and stays below eq. 12's one tooth period plus Ts / 2 on average.
    const double alpha = 20.0;  // rad/s^2, ~ 11 m/s^2 ground deceleration at r = 0.55 m
    const Drive d{127.0, alpha};
    Speedometer s(1U);
    ToothEdges prev{0U, 0U};
    double sum_delay = 0.0;
    double sum_model = 0.0;
    double sum_eq12 = 0.0;
    int samples = 0;
    for (int tick = 1; tick <= 700; ++tick) {  // 4.9 s: omega from 127 to 29 rad/s
        for (int j = 0; j < kSubstepsPerTick; ++j) {
            d.step(s, (tick - 1) * kSubstepsPerTick + j);
        }
        const ToothEdges e = s.edges();
        const double ts = tick * params::kTick_s;
        if (tick > 1 && e.edge_count != prev.edge_count) {
            const double dt = (e.last_edge_time_us - prev.last_edge_time_us) * 1e-6;
            const double w_est = 2.0 * params::kPi * (e.edge_count - prev.edge_count) / (kN * dt);
            const double w_true = d.w0 - alpha * ts;
            const double delay = (w_est - w_true) / alpha;  // the estimate is an older, higher speed
            const double tooth_s = 2.0 * params::kPi / (w_true * kN);
            const double eq12 = tooth_s + params::kTick_s / 2.0;
            // Latest edge at most one tooth before the sample, the window at most Ts + one tooth long.
            // plus the 1 us latch resolution, which moves the speed by up to w (1 us / dt).
            const double latch_slack_s = 1e-6 / dt * w_est / alpha;
            ASSERT_LT(delay, 1.5 * tooth_s + params::kTick_s / 2.0 + latch_slack_s) << "t = " << ts;
            ASSERT_GT(delay, 0.0);
            sum_delay += delay;
            sum_model += 0.5 * tooth_s + params::kTick_s / 2.0;  // mean: the latest edge half a tooth old
            sum_eq12 += eq12;
            ++samples;
        }
        prev = e;
    }
    ASSERT_GT(samples, 600);
    EXPECT_NEAR(sum_delay / samples, sum_model / samples, 0.05 * sum_model / samples);
    EXPECT_LT(sum_delay, sum_eq12);  // eq. 12 is the paper's conservative (one full tooth) delay
}

TEST(Speedometer, OpenAndStuckFaults) {
    const Drive d{100.0, 0.0};
    Speedometer s(1U);
    for (int k = 0; k < 400; ++k) d.step(s, k);
    const ToothEdges before = s.edges();
    s.set_fault(WheelFaults::Speedometer::kOpen, 0.0, 400 * kH_ns);
    for (int k = 400; k < 800; ++k) d.step(s, k);
    EXPECT_EQ(s.edges().edge_count, before.edge_count);
    EXPECT_EQ(s.edges().last_edge_time_us, before.last_edge_time_us);
    s.set_fault(WheelFaults::Speedometer::kStuck, 0.0, 800 * kH_ns);
    for (int k = 800; k < 1200; ++k) d.step(s, k);
    EXPECT_EQ(s.edges().edge_count, before.edge_count);
    EXPECT_GT(s.edges().last_edge_time_us, before.last_edge_time_us);  // the capture timer still runs
}

TEST(Speedometer, MissingTeethDropTheConfiguredFraction) {
    const Drive d{100.0, 0.0};
    Speedometer s(1U);
    s.set_fault(WheelFaults::Speedometer::kMissingTeeth, 0.1, 0.0);
    for (int k = 0; k < static_cast<int>(10.0e9 / kH_ns); ++k) d.step(s, k);
    EXPECT_NEAR(static_cast<double>(s.edges().edge_count), 0.9 * static_cast<double>(s.true_edges()), 10.0);
}

TEST(Speedometer, NoiseIsSeededAndSpikesAddEdges) {
    const Drive d{100.0, 0.0};
    Speedometer a(7U), b(7U), c(8U), clean(7U);
    a.set_fault(WheelFaults::Speedometer::kNoise, 20e-6, 0.0);
    b.set_fault(WheelFaults::Speedometer::kNoise, 20e-6, 0.0);
    c.set_fault(WheelFaults::Speedometer::kNoise, 20e-6, 0.0);
    bool differs = false;
    for (int k = 0; k < static_cast<int>(1.0e9 / kH_ns); ++k) {
        d.step(a, k);
        d.step(b, k);
        d.step(c, k);
        d.step(clean, k);
        ASSERT_EQ(a.edges().last_edge_time_us, b.edges().last_edge_time_us);
        differs = differs || a.edges().last_edge_time_us != c.edges().last_edge_time_us;
    }
    EXPECT_TRUE(differs);
    EXPECT_EQ(a.edges().edge_count, clean.edges().edge_count);

    Speedometer sp(3U), ref(3U);
    sp.set_fault(WheelFaults::Speedometer::kSpikes, 5.0, 0.0);  // 5 bursts per second
    for (int k = 0; k < static_cast<int>(10.0e9 / kH_ns); ++k) {  // 10 s
        d.step(sp, k);
        d.step(ref, k);
    }
    const double extra = static_cast<double>(sp.edges().edge_count) - ref.edges().edge_count;
    EXPECT_NEAR(extra, 5.0 * 10.0 * 3.0, 45.0);  // Poisson: 50 +- 3 sigma bursts of 3 edges
}

}  // namespace
}  // namespace sim
