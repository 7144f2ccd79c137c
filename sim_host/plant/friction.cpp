#include "plant/friction.hpp"

#include <algorithm>
#include <cmath>

#include "plant/aircraft_params.hpp"
#include "plant/exp_fma.hpp"

namespace sim {

namespace {
constexpr double kKnotsPerMps = 1.0 / 0.514444;
}

double certification_wet_mu_max(double v_mps) {
    // CS/14 CFR 25.109(c)(1), x = V / 100 kt, valid for tyre pressures around 200 psi [ds 3].
    const double x = std::max(v_mps, 0.0) * kKnotsPerMps / 100.0;
    return ((-0.0331 * x + 0.252) * x - 0.658) * x + 0.692;
}

FrictionCurve::FrictionCurve(double c1, double c2, double c3, SpeedLaw law, double law_factor)
    : c1_(c1), c2_(c2), c3_(c3), law_(law), law_factor_(law_factor), slip_opt_(0.0), shape_peak_(1.0) {
    const FrictionPeak p = find_friction_peak(*this, params::kFrictionRefSpeed_mps);
    slip_opt_ = p.slip;
    shape_peak_ = shape(p.slip);
    shape_locked_ = shape(1.0);
}

double FrictionCurve::speed_factor(double v_mps) const {
    const double v = std::max(v_mps, params::kFrictionSpeedFloor_mps);
    switch (law_) {
        case SpeedLaw::kExponential:  // Burckhardt e^(-c4 v), normalised to 1 at v_ref
            return exp_same_bits(law_factor_ * (params::kFrictionRefSpeed_mps - v));
        case SpeedLaw::kCertificationWet:  // peak follows law_factor x the CS 25.109 curve
            return law_factor_ * certification_wet_mu_max(v);
        case SpeedLaw::kConstant:
        default:
            return law_factor_;
    }
}

FrictionPeak find_friction_peak(const FrictionCurve& curve, double v_mps) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = 0.0;
    double b = 1.0;
    double x1 = b - g * (b - a);
    double x2 = a + g * (b - a);
    double f1 = curve.mu(x1, v_mps);
    double f2 = curve.mu(x2, v_mps);
    for (int i = 0; i < 80; ++i) {  // (0.618)^80 ~ 2e-17: converged to double precision
        if (f1 < f2) {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = curve.mu(x2, v_mps);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = curve.mu(x1, v_mps);
        }
    }
    const double slip = 0.5 * (a + b);
    return FrictionPeak{slip, curve.mu(slip, v_mps)};
}

namespace {

// A car curve [ds 3] moved to an aircraft tyre: the adhesion term's slip axis scaled by sigma (peak at lower
// slip), the sliding term c3 lambda kept (so the locked-wheel to peak ratio stays the car curve's, not an
// extrapolation beyond the car's lambda = 1), and the amplitude set so that the shape peaks at `peak`
// (peak <= 0: the car curve's own amplitude).
FrictionCurve scaled_car_curve(double c1, double c2, double c3, double peak, FrictionCurve::SpeedLaw law,
                               double factor) {
    const double c2_scaled = c2 / params::kCarToAircraftSlipScale;
    const double own_peak = FrictionCurve(c1, c2_scaled, c3, FrictionCurve::SpeedLaw::kConstant, 1.0).shape_peak();
    const double k = peak > 0.0 ? peak / own_peak : 1.0;
    return FrictionCurve(k * c1, c2_scaled, k * c3, law, factor);
}

struct CurveTable {
    FrictionCurve dry;
    FrictionCurve wet;
    FrictionCurve very_wet;
    FrictionCurve snow;
    FrictionCurve ice;
};

CurveTable make_table() {
    using params::kWetC1;
    using params::kWetC2;
    using params::kWetC3;
    using Law = FrictionCurve::SpeedLaw;
    return CurveTable{
        FrictionCurve(params::kDryC1, params::kDryC2, params::kDryC3, Law::kExponential, params::kDryC4_s_per_m),
        // wet shapes peak at 1: the CS 25.109 speed law gives mu_max
        scaled_car_curve(kWetC1, kWetC2, kWetC3, 1.0, Law::kCertificationWet, 1.0),
        scaled_car_curve(kWetC1, kWetC2, kWetC3, 1.0, Law::kCertificationWet, params::kVeryWetFactor),
        scaled_car_curve(params::kSnowC1, params::kSnowC2, params::kSnowC3, params::kSnowPeakMu, Law::kConstant, 1.0),
        scaled_car_curve(params::kIceC1, params::kIceC2, params::kIceC3, 0.0, Law::kConstant, 1.0),
    };
}

}  // namespace

const FrictionCurve& friction_curve(RunwayCondition condition) {
    static const CurveTable table = make_table();
    switch (condition) {
        case RunwayCondition::kWet:
            return table.wet;
        case RunwayCondition::kVeryWet:
            return table.very_wet;
        case RunwayCondition::kSnow:
            return table.snow;
        case RunwayCondition::kIce:
            return table.ice;
        case RunwayCondition::kDry:
        default:
            return table.dry;
    }
}

}  // namespace sim
