#include "estimation/grip_momentum.hpp"

#include "config/limits.hpp"

namespace bcu {

void GripMomentum::configure(const Real inertia_kgm2, const Real dt_s, const Real psi_limit_Nm, const Real trust_tau_s) {
    inertia_kgm2_ = clamp(inertia_kgm2, limits::kInertiaMin_kgm2, limits::kInertiaMax_kgm2);
    dt_s_ = clamp(dt_s, limits::kTickMin_s, limits::kTickMax_s);
    psi_limit_Nm_ = clamp(psi_limit_Nm, 1.0f, limits::kGripLimitMax_Nm);
    trust_gain_ = clamp(dt_s_ / clamp(trust_tau_s, limits::kTimeConstantMin_s, limits::kTimeConstantMax_s), 0.0f, 1.0f);
    start(0.0f);
}

void GripMomentum::start(const Real omega_meas_rad_s) {
    prev_omega_rad_s_ = clamp(finite_or(omega_meas_rad_s, 0.0f), 0.0f, limits::kWheelSpeedMax_rad_s);
    psi_Nm_ = 0.0f;
    trusted_Nm_ = 0.0f;
    skid_min_Nm_ = psi_limit_Nm_;
}

Real GripMomentum::update(const Real torque_applied_Nm, const Real omega_meas_rad_s, const bool skidding) {
    const Real omega = clamp(finite_or(omega_meas_rad_s, prev_omega_rad_s_), 0.0f, limits::kWheelSpeedMax_rad_s);
    const Real torque = clamp(finite_or(torque_applied_Nm, 0.0f), 0.0f, psi_limit_Nm_);
    const Real balance_Nm = torque + ((inertia_kgm2_ * (omega - prev_omega_rad_s_)) / dt_s_);
    prev_omega_rad_s_ = omega;
    if (skidding) {
        // The grip during a skid is at most what the balance showed while the wheel was still turning: a wheel
        // that skids because the friction dropped (a dry-to-ice step) decelerates under the new, low grip, and
        // holding the dry value would make v_hat fall at the dry deceleration through the whole release. A
        // balance below zero is no grip reading at all (the speed reading dropped out as the wheel locked).
        if (balance_Nm > 0.0f) {
            skid_min_Nm_ = min_of(skid_min_Nm_, balance_Nm);
        }
        psi_Nm_ = min_of(trusted_Nm_, skid_min_Nm_);
    } else {
        skid_min_Nm_ = psi_limit_Nm_;
        psi_Nm_ = clamp(balance_Nm, -psi_limit_Nm_, psi_limit_Nm_);
        trusted_Nm_ += (clamp(psi_Nm_, 0.0f, psi_limit_Nm_) - trusted_Nm_) * trust_gain_;
    }
    return psi_Nm_;
}

}  // namespace bcu
