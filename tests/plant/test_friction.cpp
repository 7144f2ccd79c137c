// Friction curves: the dry gamma fit of eq. 24, the peak finder, and the documented level of every condition.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/aircraft_params.hpp"
#include "plant/friction.hpp"
#include "plant/plant.hpp"

namespace sim {
namespace {

constexpr double kFitRadius_m = 0.55;     // eq. 24 fit conditions [ds 1]
constexpr double kFitLoad_N = 160.0e3;
constexpr double kGamma0_Nm = 1.11e6;     // eq. 24
constexpr double kGamma1_Nm = 1.48e7;

TEST(Friction, DryGammaFitMatchesEq24AtReferenceSpeed) {
    const FrictionCurve& dry = friction_curve(RunwayCondition::kDry);
    const double v = params::kFrictionRefSpeed_mps;
    const FrictionPeak pk = find_friction_peak(dry, v);
    // Least-squares line gamma ~ g0 - g1 lambda over [0, lambda_opt], gamma = r F_z dmu/dlambda (eq. 9).
    const int n = 2001;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < n; ++i) {
        const double l = pk.slip * i / (n - 1);
        const double g = kFitRadius_m * kFitLoad_N * dry.eval(l, dry.speed_factor(v)).dmu_dslip;
        sx += l;
        sy += g;
        sxx += l * l;
        sxy += l * g;
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double g0 = (sy - slope * sx) / n;
    const double g1 = -slope;
    RecordProperty("gamma0_Nm", std::to_string(g0));
    RecordProperty("gamma1_Nm", std::to_string(g1));
    EXPECT_NEAR(g0, kGamma0_Nm, 0.05 * kGamma0_Nm);
    EXPECT_NEAR(g1, kGamma1_Nm, 0.05 * kGamma1_Nm);
    EXPECT_NEAR(pk.slip, 0.10, 0.01);
    EXPECT_NEAR(pk.mu, 0.41, 0.01);
}

TEST(Friction, PeakFinderFindsAStationaryMaximumForEveryCondition) {
    for (RunwayCondition c : {RunwayCondition::kDry, RunwayCondition::kWet, RunwayCondition::kVeryWet,
                              RunwayCondition::kSnow, RunwayCondition::kIce}) {
        const FrictionCurve& curve = friction_curve(c);
        for (double v : {10.0, 40.0, 70.0}) {
            const FrictionPeak pk = find_friction_peak(curve, v);
            EXPECT_NEAR(curve.eval(pk.slip, curve.speed_factor(v)).dmu_dslip, 0.0, 1e-6) << runway_condition_name(c);
            EXPECT_GT(pk.mu, curve.mu(pk.slip - 0.005, v));
            EXPECT_GT(pk.mu, curve.mu(pk.slip + 0.005, v));
            EXPECT_NEAR(curve.peak(v).slip, pk.slip, 1e-7);  // a flat maximum: x resolves to ~sqrt(eps)
            EXPECT_NEAR(curve.peak(v).mu, pk.mu, 1e-12);
            EXPECT_GT(pk.slip, 0.01);  // aircraft tyres at ~200 psi peak at low slip [ds 3]
            EXPECT_LT(pk.slip, 0.15);
        }
    }
}

TEST(Friction, DocumentedPeakLevels) {
    const auto peak = [](RunwayCondition c, double v) { return friction_curve(c).peak(v); };
    EXPECT_NEAR(peak(RunwayCondition::kDry, 70.0).mu, 0.41, 0.01);
    EXPECT_NEAR(peak(RunwayCondition::kDry, 10.0).mu, 0.41 * std::exp(params::kDryC4_s_per_m * 60.0), 0.01);
    EXPECT_NEAR(peak(RunwayCondition::kWet, 70.0).mu, certification_wet_mu_max(70.0), 1e-9);
    EXPECT_NEAR(certification_wet_mu_max(136.0 * 0.514444), 0.18, 0.01);  // [ds 3]: ~0.18 at 136 kt
    EXPECT_NEAR(peak(RunwayCondition::kVeryWet, 40.0).mu,
                params::kVeryWetFactor * peak(RunwayCondition::kWet, 40.0).mu, 1e-12);
    EXPECT_NEAR(peak(RunwayCondition::kSnow, 30.0).mu, params::kSnowPeakMu, 1e-9);
    EXPECT_NEAR(peak(RunwayCondition::kIce, 30.0).mu, 0.05, 0.005);
    for (double v = 10.0; v <= 70.0; v += 5.0) {
        EXPECT_GT(peak(RunwayCondition::kDry, v).mu, peak(RunwayCondition::kWet, v).mu);
        EXPECT_GT(peak(RunwayCondition::kWet, v).mu, peak(RunwayCondition::kVeryWet, v).mu);
        EXPECT_GT(peak(RunwayCondition::kSnow, v).mu, peak(RunwayCondition::kIce, v).mu);
    }
}

TEST(Friction, CurveIsOddInSlipSoASpinningWheelPushesForward) {
    const FrictionCurve& dry = friction_curve(RunwayCondition::kDry);
    EXPECT_DOUBLE_EQ(dry.mu(-0.05, 50.0), -dry.mu(0.05, 50.0));
    EXPECT_EQ(dry.mu(0.0, 50.0), 0.0);
}

TEST(Friction, ConditionNamesRoundTrip) {
    for (RunwayCondition c : {RunwayCondition::kDry, RunwayCondition::kWet, RunwayCondition::kVeryWet,
                              RunwayCondition::kSnow, RunwayCondition::kIce}) {
        RunwayCondition out = RunwayCondition::kIce;
        ASSERT_TRUE(parse_runway_condition(runway_condition_name(c), out));
        EXPECT_EQ(out, c);
    }
    RunwayCondition out = RunwayCondition::kDry;
    EXPECT_FALSE(parse_runway_condition("slush", out));
    EXPECT_STREQ(runway_condition_name(RunwayCondition::kVeryWet), "very_wet");
}

}  // namespace
}  // namespace sim
