// BCU core: one tick from a plain input record; commands always finite and in range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "core/bcu_core.hpp"

namespace {

bcu::BcuInput rolling_input(uint32_t tick, float omega_rad_s, bool brake) {
    bcu::BcuInput in{};
    in.tick = tick;
    in.time_us = tick * 7000U;
    const double teeth_per_s = omega_rad_s * 100.0 / (2.0 * M_PI);
    for (int i = 0; i < 4; ++i) {
        in.wheel[i].tooth_count = static_cast<uint32_t>(teeth_per_s * tick * 0.007);
        in.wheel[i].last_edge_time_us =
            static_cast<uint32_t>(in.wheel[i].tooth_count / teeth_per_s * 1e6);
        in.wheel[i].pressure_Pa = 0.0f;
    }
    in.weight_on_wheels = true;
    in.brake_enable = brake;
    in.gross_weight_kg = 64500.0f;
    in.program_pins_wheels = 4U;
    return in;
}

TEST(BcuCore, NoTorqueBeforeBrakeOnset) {
    bcu::BcuCore core;
    ASSERT_TRUE(core.configure(bcu::default_params()));
    bcu::BcuOutput out{};
    for (uint32_t k = 0; k < 100; ++k) {
        core.tick(rolling_input(k, 127.0f, false), out);
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(out.valve_cmd_Pa[i], 0.0f);
        }
    }
    EXPECT_NEAR(out.v_hat_mps, 127.0f * 0.55f, 0.05f);
}

TEST(BcuCore, BrakingStartsFromZeroAndRampsUp) {
    bcu::BcuCore core;
    core.configure(bcu::default_params());
    bcu::BcuOutput out{};
    uint32_t k = 0;
    for (; k < 50; ++k) {
        core.tick(rolling_input(k, 127.0f, false), out);
    }
    core.tick(rolling_input(k++, 127.0f, true), out);
    const float first = out.valve_cmd_Pa[0];
    EXPECT_LT(first, 0.1f * 20e6f);   // setpoint ramp: no pressure step at brake onset
    for (; k < 80; ++k) {
        core.tick(rolling_input(k, 127.0f, true), out);
    }
    EXPECT_GT(out.valve_cmd_Pa[0], first);
}

TEST(BcuCore, InvalidParametersFallBackToDefaults) {
    bcu::BcuCore core;
    bcu::BcuParams p = bcu::default_params();
    p.tick_s = NAN;
    EXPECT_FALSE(core.configure(p));
    EXPECT_FLOAT_EQ(core.params().tick_s, 0.007f);
}

// Under either antiskid law (the slip law of the flight set, the incumbent baseline of control/BASELINE.md).
class BcuCoreGarbage : public ::testing::TestWithParam<bcu::LawSelect> {};

TEST_P(BcuCoreGarbage, InputsNeverGiveANonFiniteOrOutOfRangeCommand) {
    bcu::BcuCore core;
    bcu::BcuParams p = bcu::default_params();
    p.law_select = static_cast<uint32_t>(GetParam());
    ASSERT_TRUE(core.configure(p));
    std::mt19937 rng(7);
    std::uniform_int_distribution<uint32_t> u32;
    const float specials[] = {NAN, INFINITY, -INFINITY, -1e30f, 1e30f, 0.0f, -0.0f, 1e-40f};
    bcu::BcuOutput out{};
    for (uint32_t k = 0; k < 20000; ++k) {
        bcu::BcuInput in{};
        in.tick = u32(rng);
        in.time_us = u32(rng);
        for (int i = 0; i < 4; ++i) {
            in.wheel[i].tooth_count = u32(rng);
            in.wheel[i].last_edge_time_us = u32(rng);
            in.wheel[i].pressure_Pa = specials[u32(rng) % 8U];
            in.pedal_01[i] = specials[u32(rng) % 8U];
        }
        in.brake_enable = (u32(rng) & 1U) != 0U;
        in.weight_on_wheels = (u32(rng) & 1U) != 0U;
        in.gross_weight_kg = specials[u32(rng) % 8U];
        in.program_pins_wheels = static_cast<uint8_t>(u32(rng));
        core.tick(in, out);
        for (int i = 0; i < 4; ++i) {
            ASSERT_TRUE(std::isfinite(out.valve_cmd_Pa[i]));
            ASSERT_GE(out.valve_cmd_Pa[i], 0.0f);
            ASSERT_LE(out.valve_cmd_Pa[i], 20e6f);
        }
        ASSERT_TRUE(std::isfinite(out.v_hat_mps));
    }
}

INSTANTIATE_TEST_SUITE_P(Law, BcuCoreGarbage, ::testing::Values(bcu::LawSelect::kSlip, bcu::LawSelect::kBaseline));

}  // namespace
