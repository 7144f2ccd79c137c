// Single wheel model (eqs. 1-4): free rolling, a constant-torque stop against a fine RK4 reference, lock handling,
// determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "plant/aircraft_params.hpp"
#include "plant/friction.hpp"
#include "plant/plant.hpp"
#include "plant/single_wheel_model.hpp"

namespace sim {
namespace {

constexpr double kMass_kg = params::kSingleWheelMass_kg;  // default scenario: F_z ~ 160 kN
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
    // Tooth edges through the plant: edge k at k 2 pi / (N w).
    const double period_s = 2.0 * params::kPi / (params::kTeethPerRev * 70.0 / 0.55);
    const double edges = std::floor(14.0 / period_s);
    EXPECT_EQ(p.tooth_edges(0).edge_count, static_cast<uint32_t>(edges));
    EXPECT_NEAR(p.tooth_edges(0).last_edge_time_us, std::floor(edges * period_s * 1e6), 1.0);
}

TEST(SingleWheel, PeakHoldStopMatchesDirectIntegrationOfMuMax) {
    // Peak hold: m dv/dt = -m g mu_max(v) - k_d v^2; reference by RK4 in v with 10 us steps.
    PlantConfig c = dry_config();
    SingleWheelModel p(c, params::kSingleWheelDrag_Ns2pm2);
    p.mark_brake_onset();
    p.set_peak_hold(true, 1.0);
    const FrictionCurve& dry = friction_curve(RunwayCondition::kDry);
    const auto accel = [&](double v) {
        return -params::kGravity_mps2 * dry.peak(v).mu - params::kSingleWheelDrag_Ns2pm2 * v * v / kMass_kg;
    };
    double v = 70.0, x = 0.0, max_dv = 0.0;
    const double h = 1e-5;
    for (int tick = 0; tick < 3000 && v >= 10.0; ++tick) {
        for (int i = 0; i < 700; ++i) {
            const double k1 = accel(v), k2 = accel(v + 0.5 * h * k1), k3 = accel(v + 0.5 * h * k2);
            const double k4 = accel(v + h * k3);
            x += h * (v + h * (k1 + k2 + k3) / 6.0);
            v += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
        }
        p.advance(kTick);
        // mu_max(v) is ramped linearly over each 3.5 ms step from a predicted end speed: ~1e-6 m/s per step.
        max_dv = std::max(max_dv, std::fabs(p.speed_mps() - v));
        ASSERT_NEAR(p.wheel(0).slip, dry.peak(v).slip, 1e-9);
    }
    EXPECT_LT(v, 10.0);
    std::printf("peak-hold single wheel: %.2f m (reference %.2f m), max speed error %.2g m/s\n",
                p.distance_since_onset_m(), x, max_dv);
    EXPECT_LT(max_dv, 1e-4);
    EXPECT_NEAR(p.distance_since_onset_m(), x, 1e-2);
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
    const double cmd = 30.0e3 / params::kBrakeGain_NmPerPa;  // 30 kNm: below the peak grip moment, slip ~0.04-0.02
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
    std::printf("constant-torque stop vs 1 us RK4: max speed error %.3g m/s, max wheel speed error %.3g rad/s\n",
                max_dv, max_dw);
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

TEST(SingleWheel, FaultsReachTheChainThroughThePlant) {
    auto p = make_plant(dry_config());
    p->set_valve_command(0, 10.0e6);
    for (int i = 0; i < 200; ++i) p->advance(kTick);
    const double p_settled = p->wheel(0).pressure_Pa;
    EXPECT_NEAR(p_settled, 10.0e6, 1e3);
    EXPECT_NEAR(p->pressure_transducer_Pa(0), 10.0e6, 25.0e6 / 4095.0);
    EXPECT_DOUBLE_EQ(p->wheel(0).torque_Nm, params::kBrakeGain_NmPerPa * p_settled);

    WheelFaults f;
    f.valve = WheelFaults::Valve::kStuck;
    f.transducer = WheelFaults::Transducer::kFailedHigh;
    f.brake_gain_factor = 0.5;
    f.speedometer = WheelFaults::Speedometer::kOpen;
    p->set_faults(0, f);
    const uint32_t edges = p->tooth_edges(0).edge_count;
    p->set_valve_command(0, 0.0);
    for (int i = 0; i < 100; ++i) p->advance(kTick);
    EXPECT_EQ(p->wheel(0).pressure_Pa, p_settled);  // frozen spool
    EXPECT_EQ(p->pressure_transducer_Pa(0), 25.0e6);
    EXPECT_DOUBLE_EQ(p->wheel(0).torque_Nm, 0.5 * params::kBrakeGain_NmPerPa * p_settled);
    EXPECT_EQ(p->tooth_edges(0).edge_count, edges);

    f = WheelFaults{};
    f.valve = WheelFaults::Valve::kSlow;
    f.valve_slow_factor = 4.0;
    p->set_faults(0, f);
    p->advance(kTick);
    EXPECT_GT(p->tooth_edges(0).edge_count, edges);
    for (int i = 0; i < 14; ++i) p->advance(kTick);
    // Release from rest at w0 = 30 / 4 rad/s, xi = 0.6 (eq. 11), 0.105 s after the fault: p = p0 (1 - step(t)).
    const double t = 15 * kTick;
    const double w0 = 7.5, s = 0.6 * w0, wd = w0 * 0.8;
    const double step = 1.0 - std::exp(-s * t) * (std::cos(wd * t) + s / wd * std::sin(wd * t));
    EXPECT_NEAR(p->wheel(0).pressure_Pa, p_settled * (1.0 - step), 1e-3 * p_settled);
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
// The scenario's brake gain_factor is the brakes' nominal gain, given at construction; an injected brake_gain fault
// multiplies it and clearing the fault restores it, on either model and every wheel.
TEST(BrakeGain, NominalGainAtConstructionTimesTheFaultGain) {
    for (const PlantConfig::Model model : {PlantConfig::Model::kSingleWheel, PlantConfig::Model::kAircraft}) {
        PlantConfig c = dry_config();
        c.model = model;
        c.mass_kg = 0.0;  // the model's default mass
        c.brake_gain_factor = 0.8;
        std::unique_ptr<Plant> p = make_plant(c);
        const auto gain_of = [&p](int i) { return p->wheel(i).torque_Nm / p->wheel(i).pressure_Pa; };
        for (int i = 0; i < p->braked_wheels(); ++i) {
            p->set_valve_command(i, 2.0e6);
        }
        for (int k = 0; k < 20; ++k) {
            p->advance(kTick);
        }
        for (int i = 0; i < p->braked_wheels(); ++i) {
            EXPECT_DOUBLE_EQ(gain_of(i), params::kBrakeGain_NmPerPa * 0.8) << i;
        }
        WheelFaults weak;
        weak.brake_gain_factor = 0.5;
        p->set_faults(0, weak);
        p->advance(kTick);
        EXPECT_DOUBLE_EQ(gain_of(0), params::kBrakeGain_NmPerPa * 0.8 * 0.5);
        if (p->braked_wheels() > 1) {
            EXPECT_DOUBLE_EQ(gain_of(1), params::kBrakeGain_NmPerPa * 0.8);
        }
        p->set_faults(0, WheelFaults{});
        p->advance(kTick);
        EXPECT_DOUBLE_EQ(gain_of(0), params::kBrakeGain_NmPerPa * 0.8);
    }
}

}  // namespace sim
