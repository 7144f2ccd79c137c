// Core-level rig of the supervisor tests: synthetic tone wheels (exact edge counts and times from per-wheel
// speeds) and eq. 11 servo-valves driven by the commands, around one BcuCore with the flight parameter set.
#ifndef TESTS_SUPERVISOR_SUPERVISOR_RIG_HPP
#define TESTS_SUPERVISOR_SUPERVISOR_RIG_HPP

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "config/bcu_params.hpp"
#include "core/bcu_core.hpp"

namespace supervisor_rig {

constexpr float kDt = 0.007f;
constexpr float kR = 0.55f;
constexpr uint32_t kTeeth = 100U;

// Synthetic tone wheels: exact edge counts and edge times from per-wheel speeds.
struct ToothWheels {
    double angle_teeth[4] = {0, 0, 0, 0};
    double time_s = 0.0;
    double last_edge_s[4] = {0, 0, 0, 0};
    void step(const double omega_rad_s[4]) {
        for (int i = 0; i < 4; ++i) {
            const double rate = omega_rad_s[i] * kTeeth / (2.0 * M_PI);
            const double a0 = angle_teeth[i];
            const double a1 = a0 + rate * kDt;
            if (std::floor(a1) > std::floor(a0) && rate > 0.0) {
                last_edge_s[i] = time_s + (std::floor(a1) - a0) / rate;
            }
            angle_teeth[i] = a1;
        }
        time_s += kDt;
    }
    void fill(bcu::BcuInput& in, uint32_t tick) const {
        in.tick = tick;
        in.time_us = static_cast<uint32_t>(std::llround(time_s * 1e6));
        for (int i = 0; i < 4; ++i) {
            in.wheel[i].tooth_count = static_cast<uint32_t>(std::floor(angle_teeth[i]));
            in.wheel[i].last_edge_time_us = static_cast<uint32_t>(std::llround(last_edge_s[i] * 1e6));
        }
    }
};

struct Rig {
    bcu::BcuCore core;
    ToothWheels wheels;
    bcu::BcuOutput out{};
    bcu::BcuInput in{};
    uint32_t tick = 0;
    double omega[4] = {0, 0, 0, 0};
    double p_Pa[4] = {0, 0, 0, 0};      // eq. 11 servo-valves driven by the commands (pressure feedback)
    double dp_Pa_s[4] = {0, 0, 0, 0};
    bool valves = true;
    explicit Rig(double v_mps, bool wow = true) {
        EXPECT_TRUE(core.configure(bcu::default_params()));
        set_all(v_mps);
        in.weight_on_wheels = wow;
        in.gross_weight_kg = 64500.0f;
        in.program_pins_wheels = 4U;
    }
    void set_all(double v_mps) {
        for (double& w : omega) w = v_mps / kR;
    }
    void step(int n = 1) {
        for (int k = 0; k < n; ++k) {
            wheels.step(omega);
            wheels.fill(in, tick++);
            if (valves) {
                for (int i = 0; i < 4; ++i) in.wheel[i].pressure_Pa = static_cast<float>(p_Pa[i]);
            }
            core.tick(in, out);
            for (int i = 0; i < 4 && valves; ++i) {
                const double h = kDt / 50.0;
                for (int j = 0; j < 50; ++j) {
                    const double acc = 900.0 * (out.valve_cmd_Pa[i] - p_Pa[i]) - 36.0 * dp_Pa_s[i];
                    dp_Pa_s[i] += acc * h;
                    p_Pa[i] += dp_Pa_s[i] * h;
                    if (p_Pa[i] < 0.0) {   // return-pressure limit, as the plant's valve
                        p_Pa[i] = 0.0;
                        dp_Pa_s[i] = std::max(dp_Pa_s[i], 0.0);
                    }
                }
            }
        }
    }
    bcu::WheelMode mode(int i) const { return static_cast<bcu::WheelMode>(out.wheel[i].mode); }
};

}  // namespace supervisor_rig

#endif  // TESTS_SUPERVISOR_SUPERVISOR_RIG_HPP
