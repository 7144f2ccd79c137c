// Application layer (app/bcu_app.hpp) against a HAL whose inputs the test writes and whose commands it reads: one
// app_step reads every input, runs the core once and writes every valve command and the crew alert; the left
// pedal meters wheels 0-1 and the right pedal wheels 2-3; the autobrake selector reaches the core; a parameter set
// that fails params_valid() is refused and the unit reverts.
#include <gtest/gtest.h>

#include <cmath>

#include "app/bcu_app.hpp"
#include "fuzz/fuzz_hal.hpp"
#include "supervisor/supervisor_types.hpp"

namespace {

constexpr double kTick_s = 0.007;
constexpr double kTeeth = 100.0;

// Four tone wheels rolling at v_mps on the nominal radius: exact edge counts and edge times.
struct Rolling {
    double angle_teeth = 0.0;
    double time_s = 0.0;
    double last_edge_s = 0.0;
    uint32_t tick = 0U;
    void step(double v_mps) {
        const double rate = v_mps / 0.55 * kTeeth / (2.0 * M_PI);
        const double a1 = angle_teeth + rate * kTick_s;
        if (std::floor(a1) > std::floor(angle_teeth) && rate > 0.0) {
            last_edge_s = time_s + (std::floor(a1) - angle_teeth) / rate;
        }
        angle_teeth = a1;
        time_s += kTick_s;
        hal::SensorFrame& in = fuzz_hal::bus().in;
        in.tick = tick++;
        in.timer_us = static_cast<uint32_t>(std::llround(time_s * 1e6));
        for (hal::ToothCapture& c : in.wheel) {
            c = hal::ToothCapture{static_cast<uint32_t>(std::floor(angle_teeth)),
                                  static_cast<uint32_t>(std::llround(last_edge_s * 1e6))};
        }
    }
};

void ground_roll(float left_01, float right_01, hal::AutobrakeSelector ab = hal::AutobrakeSelector::kOff) {
    fuzz_hal::Bus& b = fuzz_hal::bus();
    b = fuzz_hal::Bus{};
    b.in.discretes = hal::Discretes{true, false, 64500.0f, 4U};
    b.in.pilot = hal::PilotDemand{left_01, right_01, ab};
}

TEST(BcuApp, EveryStepWritesEachValveOnceAndTheAlertItComputed) {
    ground_roll(0.5f, 0.5f);
    bcu::app_init();
    Rolling r;
    for (int k = 0; k < 300; ++k) {
        r.step(30.0);
        fuzz_hal::bus().valve_writes = 0U;
        bcu::app_step();
        ASSERT_EQ(fuzz_hal::bus().valve_writes, hal::kWheelChannels) << k;
        const bcu::BcuOutput& out = bcu::app_last_output();
        for (uint8_t i = 0U; i < hal::kWheelChannels; ++i) {
            ASSERT_EQ(fuzz_hal::bus().valve_cmd_Pa[i], bcu::real_to_hal(out.valve_cmd_Pa[i])) << k;
        }
        ASSERT_EQ(fuzz_hal::bus().alerts, out.alerts) << k;
    }
}

TEST(BcuApp, TheLeftPedalMetersWheels01AndTheRightPedalWheels23) {
    ground_roll(0.6f, 0.0f);
    bcu::app_init();
    Rolling r;
    for (int k = 0; k < 600; ++k) {   // past the power-up test and the touchdown protection
        r.step(30.0);
        bcu::app_step();
    }
    const float* cmd = fuzz_hal::bus().valve_cmd_Pa;
    EXPECT_GT(cmd[0], 1.0e6f);
    EXPECT_FLOAT_EQ(cmd[0], cmd[1]);
    EXPECT_FLOAT_EQ(cmd[2], 0.0f);
    EXPECT_FLOAT_EQ(cmd[3], 0.0f);
    EXPECT_EQ(bcu::app_last_output().mode, static_cast<uint8_t>(bcu::BrakeMode::kGround));
}

TEST(BcuApp, TheAutobrakeSelectorReachesTheCore) {
    for (const hal::AutobrakeSelector s : {hal::AutobrakeSelector::kLo, hal::AutobrakeSelector::kMed,
                                           hal::AutobrakeSelector::kMax, hal::AutobrakeSelector::kRto}) {
        ground_roll(0.0f, 0.0f, s);
        bcu::app_init();
        Rolling r;
        for (int k = 0; k < 30; ++k) {
            r.step(0.0);
            bcu::app_step();
        }
        EXPECT_NE(bcu::app_last_output().autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kOff))
            << static_cast<int>(s);
    }
    ground_roll(0.0f, 0.0f, hal::AutobrakeSelector::kOff);
    bcu::app_init();
    Rolling r;
    for (int k = 0; k < 30; ++k) {
        r.step(0.0);
        bcu::app_step();
    }
    EXPECT_EQ(bcu::app_last_output().autobrake_state, static_cast<uint8_t>(bcu::AutobrakeState::kOff));
}

TEST(BcuApp, AnInvalidParameterSetIsRefusedAndTheUnitReverts) {
    ground_roll(0.0f, 0.0f);
    bcu::BcuParams p = bcu::default_params();
    p.tick_s = -1.0f;
    EXPECT_FALSE(bcu::app_init(p));
    Rolling r;
    for (int k = 0; k < 30; ++k) {
        r.step(0.0);
        bcu::app_step();
    }
    EXPECT_EQ(bcu::app_last_output().mode, static_cast<uint8_t>(bcu::BrakeMode::kDegraded));
    EXPECT_NE(fuzz_hal::bus().alerts & bcu::alert::kBitFail, 0U);
    EXPECT_TRUE(bcu::app_init(bcu::default_params()));
}

}  // namespace
