#include "supervisor/protections.hpp"

#include "config/limits.hpp"

#include "common/counter.hpp"

namespace bcu {

void ReferenceGuard::configure(const ReferenceGuardConfig& c) {
    c_ = c;
    c_.tick_s = clamp(c.tick_s, limits::kTickMin_s, limits::kTickMax_s);
    c_.decel_max_mps2 = clamp(c.decel_max_mps2, limits::kRefDecelMin_mps2, limits::kRefDecelMax_mps2);
    c_.hold_decel_min_mps2 = clamp(c.hold_decel_min_mps2, 0.0f, c_.decel_max_mps2);
    c_.hold_decel_max_mps2 = clamp(c.hold_decel_max_mps2, c_.hold_decel_min_mps2, c_.decel_max_mps2);
    reset();
}

void ReferenceGuard::reset() {
    v_ref_mps_ = 0.0f;
    decel_trusted_mps2_ = 0.0f;
    holding_ = false;
}

Real ReferenceGuard::update(const Real v_est_mps, const Real fastest_valid_mps, const bool collective_skid,
                            const bool braking) {
    const Real v_est = clamp(finite_or(v_est_mps, 0.0f), 0.0f, kSpeedPlausibleMax_mps);
    const Real fastest = clamp(finite_or(fastest_valid_mps, 0.0f), 0.0f, kSpeedPlausibleMax_mps);
    const Real prev = v_ref_mps_;
    Real v = v_est;
    if (!braking) {
        holding_ = false;
    } else {
        holding_ = collective_skid;
        if (holding_) {
            // Every wheel is skidding: the estimate has lost its reference. Continue at the last trusted
            // deceleration, bounded by ref_hold_decel_mps2 (a skid lowers the friction, so the true deceleration
            // is not larger; erring low over-estimates the slip, which releases: the safe side).
            v = prev - (clamp(decel_trusted_mps2_, c_.hold_decel_min_mps2, c_.hold_decel_max_mps2) * c_.tick_s);
        } else {
            v = max_of(v_est, prev - (c_.decel_max_mps2 * c_.tick_s));
        }
    }
    v = clamp(max_of(v, fastest), 0.0f, kSpeedPlausibleMax_mps);
    if (braking && !holding_) {
        const Real decel = clamp((prev - v) / c_.tick_s, 0.0f, c_.decel_max_mps2);
        decel_trusted_mps2_ += (c_.tick_s / c_.trusted_tau_s) * (decel - decel_trusted_mps2_);
    }
    v_ref_mps_ = v;
    return v_ref_mps_;
}

void WheelProtection::reset() {
    locked_ = false;
    spindown_ = false;
    spindown_ticks_ = 0U;
    released_s_ = 0.0f;
    omega_min_rad_s_ = 0.0f;
    no_spin_up_ = false;
}

bool WheelProtection::update(const ProtectionInputs& in, const BcuParams& p) {
    const Real v_ref = finite_or(in.v_ref_mps, 0.0f);
    const Real omega = finite_or(in.omega_rad_s, 0.0f);
    const Real partner = finite_or(in.partner_omega_rad_s, -1.0f);
    const Real slip = finite_or(in.slip, 0.0f);
    if (!in.antiskid_active) {
        locked_ = false;
        spindown_ = false;
        spindown_ticks_ = 0U;
    } else {
        // Locked wheel of a pair (above locked_wheel_min_mps only).
        const bool pair_ok = (partner > 0.0f) && (v_ref >= p.locked_wheel_min_mps);
        if (pair_ok && (omega < (p.locked_wheel_ratio * partner))) {
            locked_ = true;
        } else if (!pair_ok || (omega > (p.locked_reapply_ratio * partner))) {
            locked_ = false;
        } else {
            // hysteresis band: keep
        }
        // Spin-down: far below the reference for spindown_ticks; re-applied once spun back up.
        const Real spindown_slip = in.open_loop ? p.lowspeed_spindown_slip : p.spindown_slip;
        spindown_ticks_ = count_run(slip > spindown_slip, spindown_ticks_, kTickRunMax);
        if (spindown_ticks_ >= p.spindown_ticks) {
            spindown_ = true;
        } else if (slip < p.spinup_slip) {
            spindown_ = false;
        } else {
            // keep
        }
    }
    const bool release = locked_ || spindown_;
    // a wheel held off (by a protection or by the slip law) that does not spin up is a failure.
    const bool held_off = in.antiskid_active && (v_ref > p.antiskid_cutout_mps) && (slip > p.spindown_slip) &&
                          (release || in.starved);
    if (!held_off) {
        released_s_ = 0.0f;
        omega_min_rad_s_ = omega;
    } else {
        released_s_ = min_of(released_s_ + p.tick_s, limits::kTimerMax_s);
        omega_min_rad_s_ = min_of(omega_min_rad_s_, omega);
        if ((released_s_ >= p.spinup_recovery_s) && (omega < (omega_min_rad_s_ + p.spinup_progress_rad_s))) {
            no_spin_up_ = true;
        } else if ((omega - omega_min_rad_s_) >= p.spinup_progress_rad_s) {
            // spinning up: restart the recovery window from here
            released_s_ = 0.0f;
            omega_min_rad_s_ = omega;
        } else {
            // waiting
        }
    }
    return release;
}

}  // namespace bcu
