// Hydraulic brake system (hydraulic_system.hpp): selector travel, automatic selector, supply loss, the alternate
// servo valves against eq. 11, the accumulator's gas law and its application count, and the supply clamp of a
// normal servo valve (stuck or not).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "plant/aircraft_params.hpp"
#include "plant/hydraulic_system.hpp"
#include "plant/servo_valve.hpp"

namespace sim {
namespace {

constexpr double kTick_s = params::kTick_s;
constexpr int kInner = params::kWheelSubsteps / params::kAirframeSubsteps;
constexpr double kH_s = kTick_s / params::kWheelSubsteps;

// One tick of the plant's sequence (aircraft_model.cpp): begin_tick, two outer steps, sample.
std::array<double, kMaxBrakedWheels> tick(HydraulicSystem& h) {
    std::array<double, kMaxBrakedWheels> mean{};
    h.begin_tick(kTick_s);
    for (int j = 0; j < params::kAirframeSubsteps; ++j) {
        h.step_alternate(kInner, kH_s, mean);
    }
    h.sample_transducers();
    return mean;
}

TEST(HydraulicSystem, FullNormalSupplyIsTheOnePathValveLimit) {
    HydraulicSystem h;
    for (int k = 0; k < 100; ++k) {
        const auto alt = tick(h);
        ASSERT_EQ(h.normal_valve_supply_Pa(), params::kPressureMax_Pa);
        ASSERT_EQ(alt[0], 0.0);
    }
    const HydraulicReadings r = h.readings();
    EXPECT_TRUE(r.alternate_installed);
    EXPECT_NEAR(r.normal_supply_Pa, 20.0e6, 7e3);
    EXPECT_NEAR(r.alternate_supply_Pa, 20.0e6, 7e3);
    EXPECT_NEAR(r.accumulator_Pa, 20.0e6, 7e3);
    EXPECT_NEAR(h.truth().applications_left, 7.0, 1e-9);
}

TEST(HydraulicSystem, ShutOffClosesInSelectorTravelAndTheAutomaticSelectorOpens) {
    HydraulicSystem h;
    h.set_shutoff(true);
    int closed_tick = -1;
    int auto_tick = -1;
    for (int k = 1; k <= 40; ++k) {
        tick(h);
        if (closed_tick < 0 && h.normal_valve_supply_Pa() <= 0.0) closed_tick = k;
        if (auto_tick < 0 && h.truth().auto_selector_open >= 1.0) auto_tick = k;
    }
    // 50 ms full travel: shut after ceil(0.05 / 0.007) = 8 ticks; the automatic selector starts when the normal
    // supply passes 7 MPa (0.65 of the travel, tick 5) and travels 50 ms itself.
    EXPECT_EQ(closed_tick, 8);
    EXPECT_EQ(auto_tick, 12);
}

TEST(HydraulicSystem, AlternateValveFollowsEquation11OnceConnected) {
    HydraulicSystem h;
    h.set_shutoff(true);
    for (int k = 0; k < 20; ++k) tick(h);  // alternate connected
    ServoValve ref;
    ref.set_step(kH_s);
    ref.set_command(10.0e6);
    for (int i = 0; i < kMaxBrakedWheels; ++i) h.set_alt_command(i, 10.0e6);
    for (int k = 0; k < 100; ++k) {
        tick(h);
        for (int s = 0; s < params::kWheelSubsteps; ++s) ref.step();
        ASSERT_NEAR(h.alt_pressure_Pa(2), ref.pressure_Pa(), 1e-3) << k;
    }
    EXPECT_NEAR(h.readings().alt_brake_Pa[2], 10.0e6, 7e3);
}

TEST(HydraulicSystem, NormalSupplyLossDecaysWithItsTimeConstant) {
    HydraulicSystem h;
    HydraulicFaults f;
    f.normal_supply_loss = true;
    h.set_faults(f);
    const int n = 30;
    for (int k = 0; k < n; ++k) tick(h);
    EXPECT_NEAR(h.normal_valve_supply_Pa(), 20.0e6 * std::exp(-n * kTick_s / params::kSupplyLossTau_s), 1.0);
    EXPECT_EQ(h.truth().auto_selector_open, 1.0);  // low normal supply connects the alternate by itself
}

// Full accumulator-only applications (4 brakes to the 1000 psi limit and released) until the accumulator can no
// longer give the limit.
int applications(double precharge_factor) {
    HydraulicSystem h;
    HydraulicFaults f;
    f.alternate_supply_loss = true;
    f.precharge_factor = precharge_factor;
    h.set_faults(f);
    h.set_shutoff(true);
    for (int k = 0; k < 200; ++k) tick(h);  // yellow gone, alternate connected
    int full = 0;
    for (int a = 0; a < 20; ++a) {
        for (int i = 0; i < kMaxBrakedWheels; ++i) h.set_alt_command(i, params::kAccuOnlyLimit_Pa);
        double peak = 0.0;
        for (int k = 0; k < 150; ++k) {
            tick(h);
            peak = std::max(peak, h.alt_pressure_Pa(0));
        }
        if (peak < 0.99 * params::kAccuOnlyLimit_Pa) break;
        ++full;
        for (int i = 0; i < kMaxBrakedWheels; ++i) h.set_alt_command(i, 0.0);
        for (int k = 0; k < 150; ++k) tick(h);
    }
    return full;
}

TEST(HydraulicSystem, AccumulatorGivesSevenFullApplicationsAndFewerWithALowPrecharge) {
    // The valve's 9.5 % overshoot draws a little more than the 6.9 MPa volume: 6 full, the 7th reaches ~99 %.
    const int nominal = applications(1.0);
    std::printf("HYDRAULIC full accumulator-only applications: nominal %d, precharge 0.5: %d\n", nominal, applications(0.5));
    EXPECT_GE(nominal, 6);
    EXPECT_LE(nominal, 7);
    EXPECT_LT(applications(0.5), nominal);
}

TEST(HydraulicSystem, AccumulatorPressureFollowsTheGasLaw) {
    HydraulicSystem h;
    const double v0 = HydraulicSystem::gas_volume_m3();
    EXPECT_NEAR(v0, 821e-6, 1e-6);  // aircraft_params.hpp: 0.821 l
    const double fluid = 0.25 * v0;
    EXPECT_NEAR(h.accumulator_pressure_Pa(fluid), params::kAccuPrecharge_Pa * std::pow(1.0 / 0.75, 1.2), 1.0);
    EXPECT_EQ(h.accumulator_pressure_Pa(0.0), 0.0);
}

TEST(ServoValveSupply, StuckSpoolVentsWhenItsSupplyIsShut) {
    ServoValve v;
    v.set_step(kH_s);
    v.set_command(15.0e6);
    for (int k = 0; k < 2000; ++k) v.step();
    v.set_fault(ServoValve::Mode::kStuck, 1.0);
    v.set_supply_Pa(20.0e6);
    v.step();
    const double held = v.pressure_Pa();
    EXPECT_NEAR(held, 15.0e6, 1e3);
    v.set_supply_Pa(3.0e6);
    v.step();
    EXPECT_EQ(v.pressure_Pa(), 3.0e6);
    v.set_supply_Pa(0.0);
    v.step();
    EXPECT_EQ(v.pressure_Pa(), 0.0);
}

}  // namespace
}  // namespace sim
