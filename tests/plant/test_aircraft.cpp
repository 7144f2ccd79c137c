// A320-class aircraft model: static gear loads and strut deflections against hand calculation, braking pitch and
// load transfer, symmetry, mu-step crossing per wheel, the Table 1 peak-hold calibration, determinism, cost.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "plant/aircraft_model.hpp"
#include "plant/aircraft_params.hpp"
#include "plant/friction.hpp"
#include "plant/plant.hpp"

namespace sim {
namespace {

using params::kGravity_mps2;
constexpr double kMass_kg = 64500.0;
constexpr double kTick = params::kTick_s;
constexpr double kWheelbase_m = params::kNoseGearX_m - params::kMainGearX_m;

PlantConfig aircraft_config(std::vector<RunwaySegment> runway, double v0 = 70.0, double mass = kMass_kg) {
    PlantConfig c;
    c.model = PlantConfig::Model::kAircraft;
    c.mass_kg = mass;
    c.v0_mps = v0;
    c.runway = std::move(runway);
    return c;
}

const std::vector<RunwaySegment> kDry = {RunwaySegment{0.0, RunwayCondition::kDry}};
const std::vector<RunwaySegment> kDryThenVeryWet = {RunwaySegment{0.0, RunwayCondition::kDry},
                                                    RunwaySegment{220.0, RunwayCondition::kVeryWet}};

// Hand calculation of the static loads: moment balance about the CG.
struct HandLoads {
    double nose_N;
    double main_gear_N;
};
HandLoads hand_loads(double mass) {
    const double w = mass * kGravity_mps2;
    const double nose = w * (-params::kMainGearX_m) / kWheelbase_m;  // 1.3 / 12.5 = 10.4 %
    return HandLoads{nose, 0.5 * (w - nose)};
}

// Static stroke of a polytropic strut by hand: F_pre (L / (L - s))^n = F  ->  s = L (1 - (F_pre / F)^(1/n)),
// with L - s_st = n F_st / k_st and F_pre = F_st ((L - s_st) / L)^n at the design mass.
double hand_stroke(double load_N, double design_load_N, double s_st, double k_st) {
    const double n = params::kPolytropicExponent;
    const double gap = n * design_load_N / k_st;
    const double length = s_st + gap;
    const double preload = design_load_N * std::pow(gap / length, n);
    return length * (1.0 - std::pow(preload / load_N, 1.0 / n));
}

TEST(Aircraft, StaticLoadSplitMatchesHandCalculation) {
    for (double mass : {kMass_kg, 50000.0}) {
        AircraftModel p(aircraft_config(kDry, 0.0, mass));
        const HandLoads hand = hand_loads(mass);
        const Airframe& a = p.airframe();
        EXPECT_NEAR(a.gear(Airframe::kNose).normal_N, hand.nose_N, 1e-3 * hand.nose_N);
        EXPECT_NEAR(a.gear(Airframe::kLeft).normal_N, hand.main_gear_N, 1e-3 * hand.main_gear_N);
        EXPECT_NEAR(a.gear(Airframe::kRight).normal_N, hand.main_gear_N, 1e-3 * hand.main_gear_N);
        EXPECT_NEAR(hand.nose_N / (mass * kGravity_mps2), 0.104, 1e-3);
        for (int i = 0; i < 4; ++i) {
            EXPECT_NEAR(p.wheel(i).normal_load_N, 0.5 * hand.main_gear_N, 1e-3 * hand.main_gear_N);
        }
    }
}

// The trim used to divide by zero below ~32.6 t at 70 m/s (the nose gear lifted on the first Newton step) and
// start every light run in NaN: it must balance over the whole documented range of the aircraft model, 30..100 t
// (the parser refuses lighter aircraft: the A320-class gear would barely compress, and at 1 t the lift exceeds the
// weight at 70 m/s).
TEST(Aircraft, TrimIsFiniteAndBalancedForEveryMass) {
    for (double mass : {30000.0, 31000.0, 32600.0, 40000.0, 45000.0, 79000.0, 100000.0}) {
        AircraftModel p(aircraft_config(kDry, 70.0, mass));
        const Airframe& a = p.airframe();
        const double load = mass * kGravity_mps2 - params::kLift_Ns2pm2 * 70.0 * 70.0;
        const double fz = a.gear(Airframe::kNose).normal_N + a.gear(Airframe::kLeft).normal_N +
                          a.gear(Airframe::kRight).normal_N;
        ASSERT_TRUE(std::isfinite(fz)) << mass;
        EXPECT_NEAR(fz, load, 1e-3 * load) << mass;
        EXPECT_GT(a.gear(Airframe::kNose).normal_N, 0.05 * load) << mass;   // every gear on the ground
        for (int i = 0; i < 4; ++i) EXPECT_GT(p.wheel(i).normal_load_N, 0.1 * load) << mass << " wheel " << i;
        for (int k = 0; k < 100; ++k) p.advance(kTick);
        EXPECT_TRUE(std::isfinite(p.speed_mps())) << mass;
        for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isfinite(p.wheel(i).normal_load_N)) << mass << " wheel " << i;
    }
}

TEST(Aircraft, StaticStrutAndTyreDeflectionMatchHandCalculation) {
    const HandLoads design = hand_loads(kMass_kg);
    for (double mass : {kMass_kg, 50000.0}) {
        AircraftModel p(aircraft_config(kDry, 0.0, mass));
        const HandLoads hand = hand_loads(mass);
        const Airframe::State& x = p.airframe().state();
        const double main_stroke = hand_stroke(hand.main_gear_N, design.main_gear_N, params::kMainStaticStroke_m,
                                               params::kMainStrutStiffness_Npm);
        const double nose_stroke =
            hand_stroke(hand.nose_N, design.nose_N, params::kNoseStaticStroke_m, params::kNoseStrutStiffness_Npm);
        EXPECT_NEAR(x[Airframe::kStrokeLeft], main_stroke, 1e-3 * main_stroke);
        EXPECT_NEAR(x[Airframe::kStrokeRight], main_stroke, 1e-3 * main_stroke);
        EXPECT_NEAR(x[Airframe::kStrokeNose], nose_stroke, 1e-3 * nose_stroke);
        const double tyre = hand.main_gear_N / (2.0 * params::kMainTyreStiffness_Npm);
        EXPECT_NEAR(p.airframe().gear(Airframe::kLeft).tyre_deflection_m, tyre, 1e-3 * tyre);
        if (mass == kMass_kg) {
            EXPECT_NEAR(main_stroke, params::kMainStaticStroke_m, 1e-12);
            EXPECT_NEAR(x[Airframe::kH], params::kCgHeight_m, 1e-3);  // ~ 3.2 m, level
            EXPECT_NEAR(x[Airframe::kTheta], 0.0, 1e-4);
            EXPECT_NEAR(p.wheel(0).rolling_radius_m, 0.55, 1e-3);  // effective radius at static load
        }
    }
}

TEST(Aircraft, FreeRollStaysLevelAndSymmetric) {
    AircraftModel p(aircraft_config(kDry));
    const double h0 = p.airframe().state()[Airframe::kH];
    for (int i = 0; i < 1000; ++i) p.advance(kTick);  // 7 s, drag only
    const Airframe::State& x = p.airframe().state();
    EXPECT_NEAR(x[Airframe::kH], h0, 0.02);  // lift changes slowly with speed
    EXPECT_NEAR(x[Airframe::kTheta], 0.0, 2e-3);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.wheel(i).slip, 0.0, 1e-4);
    EXPECT_LT(p.speed_mps(), 70.0);
    for (Airframe::Index k : {Airframe::kY, Airframe::kPsi, Airframe::kV, Airframe::kR, Airframe::kPhi, Airframe::kP}) {
        EXPECT_EQ(x[k], 0.0) << k;
    }
}

struct StopResult {
    double distance_m;
    double min_pitch_rad;
    double max_nose_load_N;
    double min_main_load_N;
    double mains_step_m;  // CG distance since onset at which the main wheels' available mu dropped
    bool symmetric;
};

StopResult peak_hold_stop(const std::vector<RunwaySegment>& runway) {
    AircraftModel p(aircraft_config(runway));
    p.mark_brake_onset();
    p.set_peak_hold(true, 1.0);
    StopResult r{0.0, 0.0, 0.0, 1e9, -1.0, true};
    double last_mu = p.wheel(0).mu_peak;
    double prev_d = 0.0;
    double prev_v = p.speed_mps();
    while (p.speed_mps() > 10.0 && p.time_s() < 120.0) {
        prev_d = p.distance_since_onset_m();
        prev_v = p.speed_mps();
        p.advance(kTick);
        const Airframe::State& x = p.airframe().state();
        r.min_pitch_rad = std::min(r.min_pitch_rad, p.pitch_rad());
        r.max_nose_load_N = std::max(r.max_nose_load_N, p.airframe().gear(Airframe::kNose).normal_N);
        r.min_main_load_N = std::min(r.min_main_load_N, p.wheel(0).normal_load_N);
        if (r.mains_step_m < 0.0 && p.wheel(0).mu_peak < 0.8 * last_mu)
            r.mains_step_m = p.distance_since_onset_m();
        last_mu = p.wheel(0).mu_peak;
        r.symmetric = r.symmetric && x[Airframe::kV] == 0.0 && x[Airframe::kR] == 0.0 && x[Airframe::kPhi] == 0.0 &&
                      p.wheel(0).omega_rad_s == p.wheel(3).omega_rad_s;
    }
    // 10 m/s crossing interpolated inside the last tick.
    const double d = p.distance_since_onset_m();
    r.distance_m = prev_d + (d - prev_d) * (prev_v - 10.0) / (prev_v - p.speed_mps());
    std::printf("  min pitch %.4f rad, max nose load %.0f N, min main wheel load %.0f N, mains step at %.2f m\n",
                r.min_pitch_rad, r.max_nose_load_N, r.min_main_load_N, r.mains_step_m);
    return r;
}

// Peak-hold stop from brake onset at 70 m/s to 10 m/s, checked against a Table 1 minimum distance (+-5 %).
StopResult expect_table1_stop(const std::vector<RunwaySegment>& runway, double table1_m, const char* name) {
    const StopResult r = peak_hold_stop(runway);
    std::printf("%s peak-hold 70->10 m/s: %.1f m (paper minimum %.0f m)\n", name, r.distance_m, table1_m);
    ::testing::Test::RecordProperty(std::string(name) + "_peak_hold_m", std::to_string(r.distance_m));
    EXPECT_NEAR(r.distance_m, table1_m, 0.05 * table1_m);
    EXPECT_TRUE(r.symmetric);
    return r;
}

TEST(AircraftCalibration, DryPeakHoldStopMatchesTable1Minimum) {
    const StopResult r = expect_table1_stop(kDry, 535.0, "dry");
    // Braking pitches nose-down and transfers load from the mains to the nose.
    const HandLoads s = hand_loads(kMass_kg);
    EXPECT_LT(r.min_pitch_rad, -0.002);
    EXPECT_GT(r.max_nose_load_N, 1.5 * s.nose_N);
    EXPECT_LT(r.min_main_load_N, 0.5 * s.main_gear_N);  // below the static load of one main wheel
}

TEST(AircraftCalibration, DryThenVeryWetPeakHoldStopMatchesTable1Minimum) {
    const StopResult r = expect_table1_stop(kDryThenVeryWet, 1000.0, "dry_then_very_wet");
    // The mains (1.3 m aft of the CG) meet the mu step when the CG is 1.3 m past it.
    EXPECT_NEAR(r.mains_step_m, 220.0 - params::kMainGearX_m, 0.3);
}

TEST(Aircraft, RightBrakingYawsRightAndSlipsTheRightWheels) {
    AircraftModel p(aircraft_config(kDry));
    p.mark_brake_onset();
    for (int i = 0; i < 300; ++i) {
        p.set_valve_command(2, 8.0e6);
        p.set_valve_command(3, 8.0e6);
        p.advance(kTick);
    }
    const Airframe::State& x = p.airframe().state();
    EXPECT_GT(x[Airframe::kR], 0.0);
    EXPECT_GT(x[Airframe::kPsi], 0.0);
    EXPECT_NE(x[Airframe::kV], 0.0);
    EXPECT_GT(p.wheel(3).slip, p.wheel(0).slip);
}

TEST(Aircraft, StopsAndStaysStoppedWithBrakesOn) {
    // 60 s with a constant 12 MPa (36 kNm, below the dry locking torque) on all wheels: the aircraft stops,
    // nothing goes negative or non-finite. (Locked wheels on the very wet part would still slide after 60 s.)
    AircraftModel p(aircraft_config(kDry));
    p.mark_brake_onset();
    for (int w = 0; w < 4; ++w) p.set_valve_command(w, 12.0e6);
    for (int i = 0; i < 8572; ++i) {
        p.advance(kTick);
        for (int w = 0; w < 4; ++w) {
            ASSERT_GE(p.wheel(w).omega_rad_s, 0.0);
            ASSERT_TRUE(std::isfinite(p.wheel(w).slip));
        }
        ASSERT_GE(p.speed_mps(), 0.0);
        ASSERT_TRUE(std::isfinite(p.pitch_rad()));
    }
    EXPECT_LT(p.speed_mps(), 0.05);
    EXPECT_LT(p.wheel(0).omega_rad_s, 0.1);
    EXPECT_NEAR(p.pitch_rad(), 0.0, 0.01);
    const double d = p.distance_m();
    for (int i = 0; i < 500; ++i) p.advance(kTick);
    EXPECT_NEAR(p.distance_m(), d, 0.05);
}

TEST(Aircraft, LowSpeedBrakePulsesStayStable) {
    // 6 m/s on a very wet runway, the brakes banged between 0 and 20 MPa every 0.5 s: locks, spin-ups and the
    // hand-over to creep below 3 m/s must not excite the airframe.
    AircraftModel p(aircraft_config({RunwaySegment{0.0, RunwayCondition::kVeryWet}}, 6.0));
    p.mark_brake_onset();
    double max_rate = 0.0;
    for (int i = 0; i < 3000; ++i) {
        const double cmd = (i / 71) % 2 == 0 ? 0.0 : params::kPressureMax_Pa;
        for (int w = 0; w < 4; ++w) p.set_valve_command(w, cmd);
        p.advance(kTick);
        max_rate = std::max(max_rate, std::fabs(p.airframe().state()[Airframe::kQ]));
        for (int w = 0; w < 4; ++w) ASSERT_GE(p.wheel(w).omega_rad_s, 0.0);
        ASSERT_TRUE(std::isfinite(p.speed_mps()));
    }
    EXPECT_LT(max_rate, 0.1);  // rad/s
    EXPECT_LT(p.speed_mps(), 0.05);
}

double controlled_run_checksum(uint32_t seed) {
    PlantConfig c = aircraft_config(kDryThenVeryWet);
    c.seed = seed;
    AircraftModel p(c);
    WheelFaults noisy;
    noisy.speedometer = WheelFaults::Speedometer::kNoise;
    noisy.speedometer_level = 20e-6;
    p.set_faults(1, noisy);
    p.mark_brake_onset();
    double acc = 0.0;
    for (int i = 0; i < 2000; ++i) {
        for (int w = 0; w < 4; ++w) p.set_valve_command(w, 9.0e6 + 3.0e6 * std::sin(0.03 * i + w));
        p.advance(kTick);
        for (int w = 0; w < 4; ++w) acc += p.wheel(w).omega_rad_s + p.tooth_edges(w).last_edge_time_us;
        acc += p.pitch_rad() + p.distance_m();
    }
    return acc;
}

TEST(Aircraft, IdenticalRunsAreBitwiseIdentical) {
    const double a = controlled_run_checksum(5U);
    const double b = controlled_run_checksum(5U);
    EXPECT_EQ(a, b);
}

TEST(AircraftPerformance, TickCostIsReported) {
    // A 40 s run (5714 ticks) with the brakes modulated; wall time per 7 ms tick.
    AircraftModel p(aircraft_config(kDry));
    p.mark_brake_onset();
    const int ticks = 5714;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < ticks; ++i) {
        for (int w = 0; w < 4; ++w) p.set_valve_command(w, 6.0e6 + 2.0e6 * std::sin(0.05 * i));
        p.advance(kTick);
    }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / ticks;
    std::printf("aircraft plant: %.2f us per 7 ms tick (%.0fx real time)\n", us, 7000.0 / us);
    RecordProperty("us_per_tick", std::to_string(us));
#ifdef NDEBUG
    EXPECT_LT(us, 35.0);  // loose guard (10x the 3.5 us target) against gross regressions on a loaded machine
#endif
}

}  // namespace
}  // namespace sim
