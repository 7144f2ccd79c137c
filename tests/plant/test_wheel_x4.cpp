// The four-wheel AVX2 sub-steps (braked_wheel_x4.cpp) must give every bit of the one-wheel sub-steps: four wheels
// stepped together and the same four stepped one by one, over braking, release, lock-up, creep, standstill, surface
// changes under the wheels, a stuck and a slow valve and pressure at the supply limit; and the same for the
// kinematic peak-hold wheels of the minimum-distance reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "plant/aircraft_params.hpp"
#include "plant/braked_wheel.hpp"
#include "plant/exp_fma.hpp"
#include "plant/runway.hpp"

namespace sim {
namespace {

uint64_t bits_of(double x) {
    uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

struct Case {
    double v0_mps;
    double decel_mps2;
    uint32_t seed;
    bool peak_hold = false;
};

void expect_same(const BrakedWheel& a, const BrakedWheel& b, int step, int wheel) {
    const WheelTruth& ta = a.truth();
    const WheelTruth& tb = b.truth();
    const double pa[] = {a.omega_rad_s(), a.v_mps(), ta.slip, ta.mu, ta.grip_moment_Nm, ta.pressure_Pa,
                         ta.torque_Nm, a.valve().rate_Pa_s()};
    const double pb[] = {b.omega_rad_s(), b.v_mps(), tb.slip, tb.mu, tb.grip_moment_Nm, tb.pressure_Pa,
                         tb.torque_Nm, b.valve().rate_Pa_s()};
    for (size_t k = 0; k < sizeof pa / sizeof pa[0]; ++k) {
        ASSERT_EQ(bits_of(pa[k]), bits_of(pb[k])) << "step " << step << " wheel " << wheel << " value " << k;
    }
    ASSERT_EQ(a.tooth_edges().edge_count, b.tooth_edges().edge_count) << step;
    ASSERT_EQ(a.tooth_edges().last_edge_time_us, b.tooth_edges().last_edge_time_us) << step;
}

void run_case(const Case& c) {
    // Surface changes in the first 400 m (each wheel crosses them at its own sub-step), split at 150 m.
    RunwaySegment split{150.0, RunwayCondition::kWet};
    split.split = true;
    split.condition_right = RunwayCondition::kIce;
    const Runway runway({RunwaySegment{0.0, RunwayCondition::kDry}, RunwaySegment{60.0, RunwayCondition::kSnow},
                         split, RunwaySegment{260.0, RunwayCondition::kVeryWet},
                         RunwaySegment{400.0, RunwayCondition::kDry}});
    std::vector<BrakedWheel> together;
    for (int i = 0; i < kMaxBrakedWheels; ++i) {
        together.emplace_back(c.seed + static_cast<uint32_t>(i), i == 2 ? 1.2 : 1.0);   // one brake 20 % strong
        together.back().set_side(i < 2 ? RunwaySide::kLeft : RunwaySide::kRight);
        together.back().reset(c.v0_mps, params::kRollingRadius_m, 140e3, runway, 1.5 * i);
        together.back().set_peak_hold(c.peak_hold, 1.0);
    }
    WheelFaults stuck;
    stuck.valve = WheelFaults::Valve::kStuck;
    WheelFaults slow;
    slow.valve = WheelFaults::Valve::kSlow;
    slow.valve_slow_factor = 3.0;
    together[1].set_faults(stuck, 0.0);
    together[2].set_faults(slow, 0.0);
    std::vector<BrakedWheel> alone = together;
    std::mt19937 rng(c.seed);
    std::uniform_real_distribution<double> cmd(-2e6, 24e6);  // beyond both hydraulic limits
    const int n = params::kWheelSubsteps / params::kAirframeSubsteps;
    const double h = params::kTick_s / params::kWheelSubsteps;
    double x_m = 0.0;
    for (int step = 0; step < 6000; ++step) {
        const double t = step * n * h;
        const double v = std::max(c.v0_mps - c.decel_mps2 * t, 0.0);
        const double v_next = std::max(c.v0_mps - c.decel_mps2 * (t + n * h), 0.0);
        if (step % 4 == 0) {
            for (int i = 0; i < kMaxBrakedWheels; ++i) {
                const double p = cmd(rng);
                together[i].set_command(p);
                alone[i].set_command(p);
            }
        }
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            const WheelStepInputs in{v,   (v_next - v) / (n * h), 140e3 + 2e3 * i, -500.0, params::kRollingRadius_m,
                                     0.0, x_m + 1.5 * i,         0.0,             0.0};
            together[i].begin_step(in, runway, n, h, t * 1e9);
            alone[i].begin_step(in, runway, n, h, t * 1e9);
        }
        BrakedWheel::substeps(together.data(), kMaxBrakedWheels, n);
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            BrakedWheel::substeps(&alone[i], 1, n);
        }
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            ASSERT_EQ(bits_of(together[i].end_step()), bits_of(alone[i].end_step())) << step;
            expect_same(together[i], alone[i], step, i);
        }
        x_m += 0.5 * (v + v_next) * n * h;
    }
}

TEST(WheelX4, FourLanesGiveTheBitsOfOneWheelAtATime) {
    if (!cpu_has_avx2_fma()) {
        GTEST_SKIP() << "CPU without AVX2 and FMA: the four-wheel path is not used";
    }
    run_case(Case{70.0, 3.0, 1U});   // braking from 70 m/s to creep and standstill in 6000 steps (21 s)
    run_case(Case{30.0, 1.0, 7U});
    run_case(Case{5.0, 0.2, 11U});   // creep and the locked-wheel branch
}

TEST(WheelX4, FourPeakHoldLanesGiveTheBitsOfOneWheelAtATime) {
    if (!cpu_has_avx2_fma()) {
        GTEST_SKIP() << "CPU without AVX2 and FMA: the four-wheel path is not used";
    }
    run_case(Case{70.0, 3.0, 1U, true});   // the minimum-distance reference's kinematic wheels
    run_case(Case{12.0, 0.5, 5U, true});
}

}  // namespace
}  // namespace sim
