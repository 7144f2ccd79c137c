// Tyre-runway friction mu(lambda, v): Burckhardt curves (eq. 3) for the five runway conditions, their speed
// dependence, and a numeric peak finder (lambda_opt, mu_max) used for truth, peak hold and the gamma fit (eq. 9, 24).
#ifndef SIM_PLANT_FRICTION_HPP
#define SIM_PLANT_FRICTION_HPP

#include <cmath>

#include "plant/exp_fma.hpp"
#include "plant/plant.hpp"

namespace sim {

struct FrictionPeak {
    double slip;  // lambda_opt
    double mu;    // mu_max
};

struct MuSlope {
    double mu;         // mu(lambda, v)
    double dmu_dslip;  // d mu / d lambda (eq. 9 without r F_z)
};

// mu(lambda, v) = s(v) * (C1 (1 - exp(-C2 lambda)) - C3 lambda), odd in lambda (a wheel spinning faster than the
// ground pushes forward). The slip shape is speed independent, so lambda_opt does not depend on v.
class FrictionCurve {
public:
    enum class SpeedLaw { kExponential, kCertificationWet, kConstant };

    FrictionCurve(double c1, double c2, double c3, SpeedLaw law, double law_factor);

    // Speed factor s(v): the curve is multiplied by it.
    double speed_factor(double v_mps) const;
    double mu(double slip, double v_mps) const { return speed_factor(v_mps) * shape(slip); }
    // mu and its slip derivative for a given speed factor (hot path: one exp).
    MuSlope eval(double slip, double speed_factor) const {
        return eval_with(slip, speed_factor, [](double x) { return exp_same_bits(x); });
    }
    // The same with the exponential given (exp_fma in the wheel's FMA sub-steps: the same bits as std::exp).
    template <class Exp>
    [[gnu::always_inline]] MuSlope eval_with(double slip, double speed_factor, Exp exp_fn) const {
        const double a = std::fabs(slip);
        const double e = exp_fn(-c2_ * a);
        const double m = c1_ * (1.0 - e) - c3_ * a;
        const double d = c1_ * c2_ * e - c3_;  // even in lambda
        return MuSlope{speed_factor * (slip < 0.0 ? -m : m), speed_factor * d};
    }
    double shape(double slip) const {
        const double a = std::fabs(slip);
        const double m = c1_ * (1.0 - exp_same_bits(-c2_ * a)) - c3_ * a;
        return slip < 0.0 ? -m : m;
    }
    // Cached peak (computed numerically once); mu_max scales with s(v).
    FrictionPeak peak(double v_mps) const { return FrictionPeak{slip_opt_, shape_peak_ * speed_factor(v_mps)}; }
    double shape_peak() const { return shape_peak_; }
    double shape_locked() const { return shape_locked_; }  // shape(1): the locked wheel's sliding friction / s
    double c1() const { return c1_; }
    double c2() const { return c2_; }
    double c3() const { return c3_; }
    double slip_opt() const { return slip_opt_; }

private:
    double c1_;
    double c2_;
    double c3_;
    SpeedLaw law_;
    double law_factor_;
    double slip_opt_;
    double shape_peak_;
    double shape_locked_ = 0.0;
};

// Golden-section search for the maximum of mu(., v) on [0, 1].
FrictionPeak find_friction_peak(const FrictionCurve& curve, double v_mps);

// The calibrated curve of each runway condition (aircraft_params.hpp documents each source).
const FrictionCurve& friction_curve(RunwayCondition condition);

// CS 25.109(c)(1) maximum wet-runway braking coefficient for a ~200 psi tyre, V in m/s.
double certification_wet_mu_max(double v_mps);

}  // namespace sim

#endif  // SIM_PLANT_FRICTION_HPP
