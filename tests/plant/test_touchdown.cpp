// Touchdown in the aircraft model: wheel spin-up from rest through tyre friction against the analytic time, the
// static load split once the nose is down, momentum closing through the touchdown, weight-on-wheels from the
// strut stroke, ground spoilers and the reverse-thrust schedule, split-friction runway halves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "plant/aircraft_model.hpp"
#include "plant/aircraft_params.hpp"
#include "plant/braked_wheel.hpp"
#include "plant/friction.hpp"
#include "plant/runway.hpp"

namespace sim {
namespace {

constexpr double kTick = params::kTick_s;
constexpr double kMass_kg = 64500.0;

PlantConfig landing_config(RunwayCondition c = RunwayCondition::kDry, double reverse_N = 0.0) {
    PlantConfig p;
    p.model = PlantConfig::Model::kAircraft;
    p.mass_kg = kMass_kg;
    p.v0_mps = 70.0;
    p.runway = {RunwaySegment{0.0, c}};
    p.landing.airborne = true;
    p.landing.reverse_thrust_N = reverse_N;
    return p;
}

// Isolated wheel at rest touching a runway moving at v under a constant load: J d omega/dt = r F_z mu(lambda),
// lambda = 1 - r omega / v, so d lambda/dt = -(r^2 F_z / (J v)) mu(lambda) and the time from lambda = 1 to
// lambda_end is t = (J v / (r^2 F_z)) * integral_{lambda_end}^{1} d lambda / mu(lambda) (Simpson, 2000 panels).
double analytic_spinup_s(const FrictionCurve& curve, double v, double fz, double r, double slip_end) {
    const double s = curve.speed_factor(v);
    const int n = 2000;
    const double h = (1.0 - slip_end) / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double lam = slip_end + k * h;
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        sum += w / (s * curve.shape(lam));
    }
    return params::kWheelInertia_kgm2 * v / (r * r * fz) * sum * h / 3.0;
}

TEST(Touchdown, WheelSpinUpTimeMatchesAnalyticEstimate) {
    for (RunwayCondition c : {RunwayCondition::kDry, RunwayCondition::kWet, RunwayCondition::kIce}) {
        for (double fz : {40e3, 140e3}) {
            const Runway runway({RunwaySegment{0.0, c}});
            BrakedWheel w(1U, 1.0);
            const double v = 70.0, r = params::kRollingRadius_m, slip_end = 0.05;
            w.reset(v, r, fz, runway, 0.0, false);
            WheelFaults none;
            w.set_faults(none, 0.0);
            double t = 0.0;
            const int n = params::kWheelSubsteps / params::kAirframeSubsteps;
            const double h = kTick / params::kAirframeSubsteps / n;
            double slip = 1.0, prev_slip = 1.0;
            while (slip > slip_end && t < 30.0) {
                w.begin_step(WheelStepInputs{v, 0.0, fz, 0.0, r, 0.0, 0.0, 0.0, 0.0}, runway, n, h, t * 1e9);
                BrakedWheel::substeps(&w, 1, n);
                w.end_step();
                prev_slip = slip;
                slip = w.truth().slip;
                t += n * h;
            }
            // Crossing interpolated inside the last outer step.
            const double t_cross = t - n * h * (slip_end - slip) / (prev_slip - slip);
            const double t_ref = analytic_spinup_s(friction_curve(c), v, fz, r, slip_end);
            std::printf("%s F_z %.0f kN: spin-up to slip %.2f in %.4f s (analytic %.4f s)\n", runway_condition_name(c),
                        fz / 1e3, slip_end, t_cross, t_ref);
            EXPECT_NEAR(t_cross, t_ref, 0.02 * t_ref + 0.5e-3) << runway_condition_name(c) << " " << fz;
        }
    }
}

// The minimum-distance reference holds its kinematic wheels at lambda_opt from the first touch; what the aircraft's
// systems read of them (the ground spoilers' wheel-speed vote) is the same wheel rolling free, which spins up in
// the analytic time, not at once.
TEST(Touchdown, PeakHoldWheelReadsAFreeWheelSpinningUp) {
    for (RunwayCondition c : {RunwayCondition::kDry, RunwayCondition::kIce}) {
        const Runway runway({RunwaySegment{0.0, c}});
        BrakedWheel w(1U, 1.0);
        const double v = 70.0, r = params::kRollingRadius_m, fz = 60e3, slip_end = 0.05;
        w.reset(v, r, fz, runway, 0.0, false);
        w.set_free_twin(true);
        w.set_peak_hold(true, 1.0);
        const int n = params::kWheelSubsteps / params::kAirframeSubsteps;
        const double h = kTick / params::kAirframeSubsteps / n;
        double t = 0.0;
        double rim = 0.0;
        while (rim < v * (1.0 - slip_end) && t < 30.0) {
            w.begin_step(WheelStepInputs{v, 0.0, fz, 0.0, r, 0.0, 0.0, 0.0, 0.0}, runway, n, h, t * 1e9);
            BrakedWheel::substeps(&w, 1, n);
            w.end_step();
            rim = w.systems_rim_mps();
            t += n * h;
            EXPECT_LE(rim, v + 1e-9);
        }
        EXPECT_NEAR(w.truth().omega_rad_s * r, v * (1.0 - friction_curve(c).slip_opt()), 1e-6);  // kinematic
        const double t_ref = analytic_spinup_s(friction_curve(c), v, fz, r, slip_end);
        EXPECT_NEAR(t, t_ref, 0.03 * t_ref + n * h) << runway_condition_name(c);
        w.set_peak_hold(false, 1.0);
        EXPECT_DOUBLE_EQ(w.systems_rim_mps(), w.truth().omega_rad_s * w.truth().rolling_radius_m);
    }
}

TEST(Touchdown, MainGearFirstThenNoseWithSpoilersAndWeightOnWheels) {
    AircraftModel p(landing_config());
    EXPECT_FALSE(p.weight_on_wheels());
    for (int i = 0; i < 4; ++i) EXPECT_EQ(p.wheel(i).omega_rad_s, 0.0);
    double main_s = -1.0, nose_s = -1.0, wow_s = -1.0, spoilers_s = -1.0;
    while (p.time_s() < 12.0) {
        p.advance(kTick);
        const LandingTruth t = p.landing_truth();
        if (main_s < 0.0 && t.main_contact) main_s = p.time_s();
        if (nose_s < 0.0 && t.nose_contact) nose_s = p.time_s();
        if (wow_s < 0.0 && p.weight_on_wheels()) wow_s = p.time_s();
        if (spoilers_s < 0.0 && t.spoilers_01 >= 1.0) spoilers_s = p.time_s();
        if (main_s < 0.0) {
            EXPECT_FALSE(t.nose_contact);
        }
    }
    // Start: main gear sink x lead above the runway.
    EXPECT_NEAR(main_s, params::kTouchdownLead_s, 2 * kTick);
    EXPECT_GT(nose_s, main_s + params::kDerotationDelay_s);
    EXPECT_GE(wow_s, main_s);
    EXPECT_LT(wow_s, main_s + 1.0);
    EXPECT_GT(spoilers_s, main_s + params::kSpoilerDelay_s + params::kSpoilerDeploy_s - 2 * kTick);
    EXPECT_LT(spoilers_s, main_s + 2.0);
    EXPECT_TRUE(p.weight_on_wheels());
    std::printf("main gear %.3f s, WOW %.3f s, spoilers out %.3f s, nose gear %.3f s\n", main_s, wow_s, spoilers_s,
                nose_s);
}

TEST(Touchdown, StaticLoadSplitAfterDerotationMatchesMomentBalance) {
    AircraftModel p(landing_config());
    while (p.time_s() < 15.0) p.advance(kTick);  // nose down, elevator released, spoilers out
    const Airframe& a = p.airframe();
    const double u = a.state()[Airframe::kU];
    const double load = kMass_kg * params::kGravity_mps2 - a.aero_now().lift_N;
    const double nose = a.gear(Airframe::kNose).normal_N;
    const double mains = a.gear(Airframe::kLeft).normal_N + a.gear(Airframe::kRight).normal_N;
    // Lift through the CG, no elevator: the nose carries -x_main / wheelbase of the weight less lift (10.4 %).
    const double share = -params::kMainGearX_m / (params::kNoseGearX_m - params::kMainGearX_m);
    EXPECT_NEAR(nose + mains, load, 0.005 * load);
    EXPECT_NEAR(nose / (nose + mains), share, 0.01) << "u " << u;
    EXPECT_NEAR(a.gear(Airframe::kLeft).normal_N, a.gear(Airframe::kRight).normal_N, 1.0);
    EXPECT_NEAR(a.state()[Airframe::kQ], 0.0, 1e-3);
}

TEST(Touchdown, MomentumClosesThroughTouchdownAndBraking) {
    AircraftModel p(landing_config(RunwayCondition::kDry, 60000.0));
    const double m = kMass_kg;
    const double u0 = p.airframe().state()[Airframe::kU];
    const double w0 = p.airframe().state()[Airframe::kHdot];
    double impulse_x = 0.0, impulse_z = 0.0;
    auto forces = [&](double& fx, double& fz) {
        const Airframe& a = p.airframe();
        const Airframe::Aero aero = a.aero_now();
        double wheels = 0.0;
        for (int i = 0; i < 4; ++i) wheels += p.wheel(i).mu * p.wheel(i).normal_load_N;
        const double nose_N = a.gear(Airframe::kNose).normal_N;
        fx = aero.thrust_N - aero.drag_N - wheels - params::kNoseRollingResistance * nose_N;
        fz = a.gear(Airframe::kNose).normal_N + a.gear(Airframe::kLeft).normal_N + a.gear(Airframe::kRight).normal_N +
             aero.lift_N - m * params::kGravity_mps2;
    };
    double fx0 = 0.0, fz0 = 0.0;
    forces(fx0, fz0);
    for (int k = 0; k < 1200; ++k) {  // 8.4 s: touchdown, spin-up, spoilers, reverse, brakes from 3 s
        if (p.time_s() >= 3.0) {
            for (int i = 0; i < 4; ++i) p.set_valve_command(i, 6.0e6);
        }
        p.advance(kTick);
        double fx1 = 0.0, fz1 = 0.0;
        forces(fx1, fz1);
        impulse_x += 0.5 * (fx0 + fx1) * kTick;
        impulse_z += 0.5 * (fz0 + fz1) * kTick;
        fx0 = fx1;
        fz0 = fz1;
    }
    const double du = p.airframe().state()[Airframe::kU] - u0;
    const double dw = p.airframe().state()[Airframe::kHdot] - w0;
    std::printf("m du %.0f N s vs impulse %.0f N s; m dw %.0f N s vs impulse %.0f N s\n", m * du, impulse_x, m * dw,
                impulse_z);
    EXPECT_NEAR(m * du, impulse_x, 0.01 * std::fabs(impulse_x));
    // Vertical: the gear spikes are short against the 7 ms sampling of the check, hence 2 % of the sink momentum.
    EXPECT_NEAR(m * dw, impulse_z, 0.02 * m * 1.0);
}

TEST(Touchdown, ReverseThrustScheduleAndStow) {
    AircraftModel p(landing_config(RunwayCondition::kDry, 50000.0));
    double min_thrust = 0.0, thrust_at_stow = 0.0;
    bool stowed = false;
    while (p.time_s() < 60.0 && p.speed_mps() > 20.0) {
        for (int i = 0; i < 4; ++i) p.set_valve_command(i, p.time_s() > 3.0 ? 5.0e6 : 0.0);
        p.advance(kTick);
        const double t = p.landing_truth().thrust_N;
        min_thrust = std::min(min_thrust, t);
        if (!stowed && p.airframe().state()[Airframe::kU] < params::kReverseStow_mps - 3.0) {
            stowed = true;
            thrust_at_stow = t;
        }
    }
    EXPECT_NEAR(min_thrust, -50000.0, 1.0);
    EXPECT_GT(thrust_at_stow, -50000.0);  // spooling down below 70 kt
    EXPECT_NEAR(p.landing_truth().thrust_N, 0.0, 1.0);
}

TEST(Touchdown, SplitRunwayGivesEachSideItsSurface) {
    PlantConfig c = landing_config();
    c.runway = {RunwaySegment{0.0, RunwayCondition::kDry, true, RunwayCondition::kIce}};
    AircraftModel p(c);
    while (p.time_s() < 6.0) p.advance(kTick);
    // Same surface on each side (the axle speeds differ a little with the yaw rate, and mu_max with the speed).
    EXPECT_NEAR(p.wheel(0).mu_peak, p.wheel(1).mu_peak, 1e-3 * p.wheel(0).mu_peak);
    EXPECT_NEAR(p.wheel(2).mu_peak, p.wheel(3).mu_peak, 1e-3 * p.wheel(2).mu_peak);
    EXPECT_GT(p.wheel(0).mu_peak, 5.0 * p.wheel(3).mu_peak);
    const Runway r(c.runway);
    EXPECT_TRUE(r.split());
    EXPECT_EQ(r.condition_at(10.0, RunwaySide::kRight), RunwayCondition::kIce);
    EXPECT_EQ(r.condition_at(10.0), RunwayCondition::kDry);
    EXPECT_FALSE(Runway({RunwaySegment{0.0, RunwayCondition::kWet}}).split());
}

TEST(Touchdown, GroundStartKeepsTheWeightOnWheelsAndNoLandingAero) {
    PlantConfig c = landing_config();
    c.landing.airborne = false;
    AircraftModel p(c);
    EXPECT_TRUE(p.weight_on_wheels());
    EXPECT_FALSE(p.airframe().landing());
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.wheel(i).slip, 0.0, 1e-12);
}

}  // namespace
}  // namespace sim
