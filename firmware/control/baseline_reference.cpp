#include "control/baseline_reference.hpp"

#include "config/limits.hpp"

namespace bcu {

namespace {
// Lightest aircraft mass the slope division accepts (the BCU's weight range starts far above).
constexpr Real kMassMin_kg = limits::kMassDivisorMin_kg;

}  // namespace

void BaselineReference::configure(const BaselineReferenceConfig& c) {
    c_ = c;
    speed_mps_ = 0.0f;
    slope_mps2_ = c.slope_max_mps2;
    ramping_ = false;
}

Real BaselineReference::update(const Real wheel_speed_mps, const bool braking, const Real applied_Nm,
                               const Real mass_kg) {
    const Real wheel_mps = max_of(finite_or(wheel_speed_mps, 0.0f), 0.0f);
    const Real brake_decel_mps2 =
        safe_div(max_of(finite_or(applied_Nm, 0.0f), 0.0f), c_.radius_m * max_of(finite_or(mass_kg, 0.0f), kMassMin_kg),
                 1.0f, c_.slope_max_mps2);
    slope_mps2_ = clamp(c_.slope_margin_mps2 + (c_.torque_allowance * brake_decel_mps2), c_.slope_margin_mps2,
                        c_.slope_max_mps2);
    const Real ramped_mps = max_of(speed_mps_ - (slope_mps2_ * c_.dt_s), 0.0f);
    ramping_ = braking && (wheel_mps < ramped_mps);
    speed_mps_ = ramping_ ? ramped_mps : wheel_mps;
    return speed_mps_;
}

}  // namespace bcu
