// Single wheel model (eqs. 1-4): free rolling, a constant-torque stop against a fine RK4 reference, lock handling,
// determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plant/aircraft_params.hpp"
#include "plant/friction.hpp"
#include "plant/plant.hpp"
#include "plant/single_wheel_model.hpp"

namespace sim {
namespace {

constexpr double kMass_kg = 16310.0;  // default scenario: F_z ~ 160 kN
constexpr double kTick = params::kTick_s;

PlantConfig dry_config() {
    PlantConfig c;
    c.model = PlantConfig::Model::kSingleWheel;
    c.mass_kg = kMass_kg;
    c.v0_mps = 70.0;
    c.runway = {RunwaySegment{0.0, RunwayCondition::kDry}};
    return c;
}

TEST(SingleWheel, FreeRollingKeepsZeroSlipAndConstantSpeedWithoutDrag) {
    SingleWheelModel p(dry_config(), 0.0);
    for (int i = 0; i < 2000; ++i) {  // 14 s
        p.advance(kTick);
    }
    EXPECT_NEAR(p.speed_mps(), 70.0, 1e-9);
    EXPECT_NEAR(p.wheel(0).slip, 0.0, 1e-12);
    EXPECT_NEAR(p.wheel(0).omega_rad_s, 70.0 / 0.55, 1e-9);
    EXPECT_NEAR(p.distance_m(), 70.0 * 14.0, 1e-6);
    EXPECT_NEAR(p.time_s(), 14.0, 1e-12);
}

// Fine reference: the same equations (eq. 1-4, eq. 11 valve, drag), classic RK4 with a 1 us step.
struct Reference {
    double v, w, p, dp;
    double s_ref;
    void rates(const double y[4], double cmd, double out[4]) const {
        const FrictionCurve& dry = friction_curve(RunwayCondition::kDry);
        const double vm = std::max(y[0], params::kSlipSpeedFloor_mps);
        const double slip = (y[0] - params::kRollingRadius_m * y[1]) / vm;
        const double fx = kMass_kg * params::kGravity_mps2 * dry.mu(slip, y[0]);
        const double tb = params::kBrakeGain_NmPerPa * std::clamp(y[2], 0.0, params::kPressureMax_Pa);
        out[0] = (-fx - params::kSingleWheelDrag_Ns2pm2 * y[0] * y[0]) / kMass_kg;
        out[1] = (params::kRollingRadius_m * fx - tb) / params::kWheelInertia_kgm2;
        out[2] = y[3];
        out[3] = 900.0 * (cmd - y[2]) - 2.0 * 0.6 * 30.0 * y[3];
    }
};

TEST(SingleWheel, ConstantTorqueStopMatchesFineReference) {
    const double cmd = 10.0e6;  // 30 kNm: below the peak grip moment, slip settles at ~0.04-0.02
    PlantConfig c = dry_config();
    SingleWheelModel p(c, params::kSingleWheelDrag_Ns2pm2);
    p.set_valve_command(0, cmd);
    Reference ref{};
    double y[4] = {70.0, 70.0 / 0.55, 0.0, 0.0};
    const double h = 1e-6;
    const int per_tick = static_cast<int>(std::lround(kTick / h));
    double max_dw = 0.0;
    double max_dv = 0.0;
    for (int tick = 0; tick < 3000 && y[0] > 2.0; ++tick) {  // down to 2 m/s, where r gamma / (J v) is largest
        for (int i = 0; i < per_tick; ++i) {
            double k1[4], k2[4], k3[4], k4[4], t[4];
            ref.rates(y, cmd, k1);
            for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k1[j];
            ref.rates(t, cmd, k2);
            for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k2[j];
            ref.rates(t, cmd, k3);
            for (int j = 0; j < 4; ++j) t[j] = y[j] + h * k3[j];
            ref.rates(t, cmd, k4);
            for (int j = 0; j < 4; ++j) y[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        }
        p.advance(kTick);
        max_dv = std::max(max_dv, std::fabs(p.speed_mps() - y[0]));
        max_dw = std::max(max_dw, std::fabs(p.wheel(0).omega_rad_s - y[1]));
    }
    std::printf("constant-torque stop vs 1 us RK4: max speed error %.3g m/s, max wheel speed error %.3g rad/s\n", max_dv,
                max_dw);
    RecordProperty("max_speed_error_mps", std::to_string(max_dv));
    RecordProperty("max_wheel_speed_error_rad_s", std::to_string(max_dw));
    EXPECT_LT(y[0], 2.5);
    EXPECT_LT(max_dv, 1e-3);
    EXPECT_LT(max_dw, 1e-2);  // 1e-2 rad/s = 5.5 mm/s at the tyre
}

TEST(SingleWheel, LockedWheelStaysAtZeroAndNeverTurnsBackwards) {
    PlantConfig c = dry_config();
    c.brake_gain_factor = 1.5;  // 90 kNm: above the locked-wheel grip moment r F_z mu(1, v) down to 10 m/s (76 kNm)
    SingleWheelModel p(c, params::kSingleWheelDrag_Ns2pm2);
    p.set_valve_command(0, params::kPressureMax_Pa);
    bool locked = false;
    int steps_locked = 0;
    for (int i = 0; i < 3000 && p.speed_mps() > 10.0; ++i) {
        p.advance(kTick);
        const WheelTruth w = p.wheel(0);
        ASSERT_GE(w.omega_rad_s, 0.0);
        if (locked) {
            ASSERT_EQ(w.omega_rad_s, 0.0) << "t = " << p.time_s();  // no chattering while T_b > r F_x
            ASSERT_NEAR(w.slip, 1.0, 1e-12);
            ++steps_locked;
        }
        locked = locked || w.omega_rad_s == 0.0;
    }
    EXPECT_TRUE(locked);
    EXPECT_GT(steps_locked, 100);
    // Releasing the brake spins the wheel back up.
    p.set_valve_command(0, 0.0);
    for (int i = 0; i < 100; ++i) p.advance(kTick);
    EXPECT_NEAR(p.wheel(0).slip, 0.0, 0.01);
}

TEST(SingleWheel, IdenticalRunsAreBitwiseIdentical) {
    auto run = []() {
        PlantConfig c = dry_config();
        c.seed = 42U;
        auto p = make_plant(c);
        WheelFaults f;
        f.speedometer = WheelFaults::Speedometer::kNoise;
        f.speedometer_level = 30e-6;
        p->set_faults(0, f);
        p->mark_brake_onset();
        double acc = 0.0;
        for (int i = 0; i < 1000; ++i) {
            p->set_valve_command(0, 8.0e6 + 4.0e6 * std::sin(i * 0.05));
            p->advance(kTick);
            acc += p->wheel(0).omega_rad_s + p->tooth_edges(0).last_edge_time_us;
        }
        return std::make_pair(acc, p->speed_mps());
    };
    const auto a = run();
    const auto b = run();
    EXPECT_EQ(a.first, b.first);
    EXPECT_EQ(a.second, b.second);
}

}  // namespace
}  // namespace sim
