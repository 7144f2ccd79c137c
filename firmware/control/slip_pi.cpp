#include "control/slip_pi.hpp"

#include "config/limits.hpp"

namespace bcu {

void SlipPi::configure(const Real alpha_1_s, const Real gamma0_Nm, const Real gamma1_Nm, const Real inertia_kgm2,
                       const Real radius_m, const Real torque_max_Nm, const Real dt_s) {
    alpha_1_s_ = clamp(alpha_1_s, limits::kPiAlphaMin_1_s, limits::kPiAlphaMax_1_s);
    gamma0_Nm_ = clamp(gamma0_Nm, 0.0f, limits::kSlipGainMax_Nm);
    gamma1_Nm_ = clamp(gamma1_Nm, 0.0f, limits::kSlipGainSlopeMax_Nm);
    j_over_r_ = clamp(inertia_kgm2, limits::kInertiaMin_kgm2, limits::kInertiaMax_kgm2) /
                clamp(radius_m, limits::kRadiusMin_m, limits::kRadiusMax_m);
    torque_max_Nm_ = clamp(torque_max_Nm, 0.0f, limits::kTorqueMax_Nm);
    dt_s_ = clamp(dt_s, limits::kTickMin_s, limits::kTickMax_s);
    start(0.0f);
}

SlipPiGains SlipPi::gains(const Real slip, const Real speed_mps, const Real grip_scale) const {
    const Real v = clamp(speed_mps, 0.0f, kSpeedPlausibleMax_mps);
    const Real lam = clamp(slip, 0.0f, 1.0f);
    const Real jv_over_r = j_over_r_ * v;
    const Real gamma_Nm = clamp(grip_scale, 0.0f, limits::kGripScaleMax) * max_of(gamma0_Nm_ - (gamma1_Nm_ * lam), 0.0f);  // eq. 24
    const Real kp = jv_over_r * alpha_1_s_;                                              // eq. 23
    const Real ki = 0.5f * alpha_1_s_ * (gamma_Nm + (jv_over_r * alpha_1_s_));           // eq. 27
    return SlipPiGains{kp, ki};
}

void SlipPi::start(const Real torque_at_switch_Nm) {
    u_k_Nm_ = clamp(torque_at_switch_Nm, 0.0f, torque_max_Nm_);
    hold_Nm_ = u_k_Nm_;
    blend_decay_ = 1.0f;
    integral_Nm_ = 0.0f;
    u_Nm_ = u_k_Nm_;
}

void SlipPi::start_towards(const Real torque_at_switch_Nm, const Real hold_Nm, const Real blend_decay) {
    start(torque_at_switch_Nm);
    hold_Nm_ = clamp(finite_or(hold_Nm, u_k_Nm_), 0.0f, torque_max_Nm_);
    blend_decay_ = clamp(finite_or(blend_decay, 1.0f), 0.0f, 1.0f);
}

Real SlipPi::update(const Real slip_setpoint, const Real slip, const Real speed_mps, const Real torque_limit_Nm,
                    const Real grip_scale) {
    const Real u_max = clamp(torque_limit_Nm, 0.0f, torque_max_Nm_);
    const Real lam = clamp(slip, 0.0f, 1.0f);
    const Real err = clamp(slip_setpoint, 0.0f, 1.0f) - lam;
    const SlipPiGains k = gains(lam, speed_mps, grip_scale);
    const Real proportional = k.kp_Nm * err;
    // Eq. 38: u = u(t_k) + K_p e + integral of K_i e. Anti-windup: the integral is clamped to the range that
    // keeps the sum within [0, T_max], so it never winds beyond what the actuator can follow.
    // start_towards(): u(t_k) itself relaxes towards hold_Nm (after start() the two are equal and it stays put).
    u_k_Nm_ = hold_Nm_ + ((u_k_Nm_ - hold_Nm_) * blend_decay_);
    const Real base = u_k_Nm_ + proportional;
    integral_Nm_ = clamp(integral_Nm_ + (k.ki_Nm_s * err * dt_s_), -base, u_max - base);
    u_Nm_ = clamp(base + integral_Nm_, 0.0f, u_max);
    return u_Nm_;
}

}  // namespace bcu
