#include "control/ndi_release.hpp"

#include "config/limits.hpp"

namespace bcu {

namespace {
constexpr Real kElapsedMax_s = limits::kNdiElapsedMax_s;
}

void NdiRelease::configure(const Real gamma_Nm_per_m, const Real transition_tau_s, const Real dump_slip,
                           const Real dump_decel_mps2, const Real torque_max_Nm, const Real dt_s) {
    dump_slip_ = clamp(dump_slip, limits::kNdiDumpSlipMin, 1.0f);
    gamma_Nm_per_m_ = clamp(gamma_Nm_per_m, 0.0f, limits::kNdiGammaMax_Nm_per_m);
    dt_s_ = clamp(dt_s, limits::kTickMin_s, limits::kTickMax_s);
    dump_decel_per_tick_mps_ = clamp(dump_decel_mps2, 0.0f, limits::kNdiDumpDecelMax_mps2) * dt_s_;
    torque_max_Nm_ = clamp(torque_max_Nm, 0.0f, limits::kTorqueMax_Nm);
    // exp(-x) by its [2/2] Pade approximant (no libm: same bits on host and target); x = dt / tau.
    const Real x = clamp(dt_s_ / clamp(transition_tau_s, limits::kTimeConstantMin_s, limits::kNdiTransitionTauMax_s),
                         0.0f, limits::kPadeStepMax);
    const Real num = 1.0f - (0.5f * x) + (x * x / 12.0f);
    const Real den = 1.0f + (0.5f * x) + (x * x / 12.0f);
    blend_decay_ = clamp(num / den, 0.0f, 1.0f);
    start(0.0f, -1.0f);
}

void NdiRelease::start(const Real torque_at_switch_Nm, const Real slip_before_switch) {
    u_k_Nm_ = clamp(torque_at_switch_Nm, 0.0f, torque_max_Nm_);
    blend_ = 1.0f;
    elapsed_s_ = 0.0f;
    u_Nm_ = u_k_Nm_;
    dumped_ = false;
    prev_slip_ = (slip_before_switch >= 0.0f) ? clamp(finite_or(slip_before_switch, 1.0f), 0.0f, 1.0f) : -1.0f;
}

bool NdiRelease::friction_drop(const Real slip_before, const Real slip, const Real speed_mps) const {
    const Real fall_mps = (clamp(finite_or(slip, 1.0f), 0.0f, 1.0f) - clamp(slip_before, 0.0f, 1.0f)) *
                          clamp(finite_or(speed_mps, 0.0f), 0.0f, kSpeedPlausibleMax_mps);
    return (dump_decel_per_tick_mps_ > 0.0f) && (fall_mps > dump_decel_per_tick_mps_);
}

Real NdiRelease::update(const Real psi_hat_Nm, const Real speed_mps, const Real torque_limit_Nm,
                        const Real slip_hat) {
    const Real slip = clamp(finite_or(slip_hat, 1.0f), 0.0f, 1.0f);
    // The slip's growth times the speed is how fast the wheel falls behind the aircraft (m/s per tick): a fall
    // faster than any grip curve gives is the friction itself dropping. Judged as a slip rate alone, the same
    // skid reads v0 / v times faster at low speed, so a threshold that caught a dry-to-ice step at 40 m/s
    // dumped ordinary skids near the cut-out.
    const bool dropping = (prev_slip_ >= 0.0f) && friction_drop(prev_slip_, slip, speed_mps);
    prev_slip_ = slip;
    dumped_ = dumped_ || !(slip < dump_slip_) || dropping;
    const Real u_max = clamp(torque_limit_Nm, 0.0f, torque_max_Nm_);
    elapsed_s_ = min_of(elapsed_s_ + dt_s_, kElapsedMax_s);
    blend_ *= blend_decay_;
    const Real psi = clamp(psi_hat_Nm, -torque_max_Nm_, torque_max_Nm_);
    const Real transition_Nm = (blend_ * u_k_Nm_) + ((1.0f - blend_) * psi);
    const Real k_Nm_per_s = gamma_Nm_per_m_ * clamp(speed_mps, 0.0f, kSpeedPlausibleMax_mps);   // K(v) = Gamma v (eq. 37)
    u_Nm_ = dumped_ ? 0.0f : clamp(transition_Nm - (k_Nm_per_s * elapsed_s_), 0.0f, u_max);
    return u_Nm_;
}

}  // namespace bcu
