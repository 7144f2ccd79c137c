// Servo-valve (eq. 11), brake and pressure transducer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant/aircraft_params.hpp"
#include "plant/brake.hpp"
#include "plant/pressure_transducer.hpp"
#include "plant/servo_valve.hpp"

namespace sim {
namespace {

constexpr double kH_s = params::kTick_s / params::kWheelSubsteps;
constexpr double kStep_Pa = 10.0e6;

// Unit step response of eq. 11.
double analytic_step(double t, double w0, double xi) {
    const double s = xi * w0;
    const double wd = w0 * std::sqrt(1.0 - xi * xi);
    return 1.0 - std::exp(-s * t) * (std::cos(wd * t) + s / wd * std::sin(wd * t));
}

TEST(ServoValve, StepResponseMatchesAnalyticSecondOrder) {
    ServoValve valve;
    valve.set_step(kH_s);
    valve.set_command(kStep_Pa);
    double peak = 0.0;
    for (int k = 1; k <= 4000; ++k) {
        valve.step();
        const double t = k * kH_s;
        ASSERT_NEAR(valve.pressure_Pa(), kStep_Pa * analytic_step(t, 30.0, 0.6), 1e-6 * kStep_Pa) << t;
        peak = std::max(peak, valve.pressure_Pa());
    }
    const double overshoot = peak / kStep_Pa - 1.0;
    EXPECT_NEAR(overshoot, std::exp(-0.6 * params::kPi / std::sqrt(1.0 - 0.36)), 1e-4);  // 9.48 %
    EXPECT_NEAR(overshoot, 0.095, 0.001);
}

TEST(ServoValve, SlowFaultDividesNaturalFrequency) {
    ServoValve valve;
    valve.set_step(kH_s);
    valve.set_fault(ServoValve::Mode::kSlow, 3.0);
    valve.set_command(kStep_Pa);
    for (int k = 1; k <= 2000; ++k) {
        valve.step();
        ASSERT_NEAR(valve.pressure_Pa(), kStep_Pa * analytic_step(k * kH_s, 10.0, 0.6), 1e-6 * kStep_Pa);
    }
}

TEST(ServoValve, StuckFreezesOutputAndLimitsClamp) {
    ServoValve valve;
    valve.set_step(kH_s);
    valve.set_command(40.0e6);  // above supply
    for (int k = 0; k < 4000; ++k) {
        valve.step();
        ASSERT_LE(valve.pressure_Pa(), params::kPressureMax_Pa);
    }
    EXPECT_EQ(valve.pressure_Pa(), params::kPressureMax_Pa);
    valve.set_fault(ServoValve::Mode::kStuck, 1.0);
    valve.set_command(0.0);
    for (int k = 0; k < 100; ++k) {
        valve.step();
    }
    EXPECT_EQ(valve.pressure_Pa(), params::kPressureMax_Pa);
    valve.set_fault(ServoValve::Mode::kOk, 1.0);
    valve.set_command(-5.0e6);
    for (int k = 0; k < 4000; ++k) {
        valve.step();
        ASSERT_GE(valve.pressure_Pa(), 0.0);
    }
    EXPECT_EQ(valve.pressure_Pa(), 0.0);
}

TEST(Brake, TorqueIsGainTimesPressure) {
    Brake brake(1.0);
    EXPECT_DOUBLE_EQ(brake.torque_Nm(params::kPressureMax_Pa), 90.0e3);  // 90 kNm at 20 MPa
    // The nominal gain is fixed at construction; a fault's gain multiplies it, and a healthy fault gain restores it.
    Brake weak(0.8);
    EXPECT_DOUBLE_EQ(weak.torque_Nm(10.0e6), 4.5e-3 * 0.8 * 10.0e6);
    weak.set_fault_gain_factor(0.5);
    EXPECT_DOUBLE_EQ(weak.torque_Nm(10.0e6), 4.5e-3 * 0.4 * 10.0e6);
    weak.set_fault_gain_factor(1.0);
    EXPECT_DOUBLE_EQ(weak.torque_Nm(10.0e6), 4.5e-3 * 0.8 * 10.0e6);
}

TEST(PressureTransducer, QuantisesTo12BitsAndHonoursFaults) {
    const double lsb = 25.0e6 / 4095.0;
    PressureTransducer pt;
    EXPECT_DOUBLE_EQ(pt.sample(0.0), 0.0);
    EXPECT_NEAR(pt.sample(10.0e6), 10.0e6, 0.5 * lsb);
    EXPECT_DOUBLE_EQ(std::fmod(pt.sample(12.345e6) / lsb + 1e-9, 1.0) < 1e-6 ? 0.0 : 1.0, 0.0);
    EXPECT_DOUBLE_EQ(pt.sample(30.0e6), 25.0e6);
    EXPECT_DOUBLE_EQ(pt.sample(-1.0e6), 0.0);
    const double held = pt.sample(7.0e6);
    pt.set_fault(PressureTransducer::Mode::kStuck);
    EXPECT_DOUBLE_EQ(pt.sample(15.0e6), held);
    pt.set_fault(PressureTransducer::Mode::kFailedLow);
    EXPECT_DOUBLE_EQ(pt.sample(15.0e6), 0.0);
    pt.set_fault(PressureTransducer::Mode::kFailedHigh);
    EXPECT_DOUBLE_EQ(pt.sample(1.0e6), 25.0e6);
}

}  // namespace
}  // namespace sim
