// Table-driven mode machine (supervisor/mode_machine.hpp, transition_table.hpp): power-up test, air, touchdown
// protection, ground, low speed and the latched degraded mode, and a light touchdown without weight on wheels.
#include <gtest/gtest.h>

#include "supervisor/mode_machine.hpp"

namespace {

constexpr float kDt = 0.007f;

TEST(ModeMachine, R03_TableTransitionsTouchdownGroundLowSpeed) {
    bcu::ModeMachine m;
    m.configure(bcu::ModeConfig{kDt, 5.0f, 36.0f, 0.7f, 3.0f, 0.5f, 10.0f, 2.0f});
    bcu::ModeInputs in{false, false, false, 0.0f, 0.0f};
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kPowerUpTest);
    in.test_done = true;
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kAir);
    in.fastest_wheel_mps = 40.0f;
    in.v_ref_mps = 40.0f;
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kTouchdown);
    int ticks = 0;
    while (m.update(in) == bcu::BrakeMode::kTouchdown && ticks < 1000) ++ticks;
    EXPECT_NEAR(ticks * kDt, 0.7f, 2.0f * kDt);   // 0.7 s after spin-up to 70 kt
    EXPECT_EQ(m.mode(), bcu::BrakeMode::kGround);
    in.weight_on_wheels = true;
    in.v_ref_mps = 9.0f;
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kLowSpeed);
    in.v_ref_mps = 11.0f;   // inside the hysteresis band
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kLowSpeed);
    in.v_ref_mps = 12.5f;
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kGround);
    in.unit_fault = true;
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kDegraded);
    in.unit_fault = false;
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kDegraded);   // latched: no row leaves kDegraded
}

TEST(ModeMachine, R03_ThreeSecondsOnGroundWithoutSpinUp) {
    bcu::ModeMachine m;
    m.configure(bcu::ModeConfig{kDt, 5.0f, 36.0f, 0.7f, 3.0f, 0.5f, 10.0f, 2.0f});
    bcu::ModeInputs in{true, false, false, 0.0f, 20.0f};
    m.update(in);
    in.weight_on_wheels = true;
    in.fastest_wheel_mps = 20.0f;   // slow landing: never 70 kt
    EXPECT_EQ(m.update(in), bcu::BrakeMode::kTouchdown);
    int ticks = 0;
    while (m.update(in) == bcu::BrakeMode::kTouchdown && ticks < 1000) ++ticks;
    EXPECT_NEAR(ticks * kDt, 3.0f, 2.0f * kDt);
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

}  // namespace
