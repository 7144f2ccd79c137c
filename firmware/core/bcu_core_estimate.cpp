// The core's estimate stage (bcu_core.hpp): which wheels roll free, the aircraft speed (eqs. 43-46) on the
// trusted wheels' grip moments, the baseline law's references, then the reference speed for the slip and each
// wheel's slip against it (eq. 45), computed once a tick and handed on in the ReferenceRecord.
#include "core/bcu_core.hpp"

namespace bcu {

bool BcuCore::wheel_free(const uint8_t i) const {
    // A wheel whose momentum balance shows (almost) no grip moment, not skidding, rolls at the aircraft speed.
    const WheelChannel& w = wheel_[i];
    // Against the grip this wheel has itself transmitted since brake onset: the fit-curve start value of
    // grip_peak_Nm is a dry peak, against which a wheel skidding on ice would pass for free.
    const Real free_Nm = p_.free_grip_share * max_of(w.grip_seen_Nm, p_.free_grip_floor_Nm);
    // Its command is low too: a braked wheel whose transducer failed low reads no torque and no grip, and would
    // anchor v_hat at its own slipping speed for the monitor's latency. Nor is it released by the spin-down
    // protection: such a wheel spins back up on a slippery strip under a grip below the free threshold, far below
    // the aircraft speed. Nor does it still spin up (J omega' = Psi - T_b): after a skid on ice the sliding grip
    // is itself below the free share of the dry grip seen before the step. Nor was its brake dumped by the NDI,
    // unless the estimate asks for an anchor: dumped at a step onto ice it slides at ~0.2 slip while the valve
    // vents, the vent torque hiding the spin-up; with v_hat lifted high by a noisy wheel the dumped wheels are the
    // ones that roll free, and are needed.
    return (abs_of(w.momentum.psi_Nm()) < free_Nm) && (w.torque_applied_Nm < free_Nm) && (w.torque_cmd_Nm < free_Nm) &&
           ((w.momentum.psi_Nm() - w.torque_applied_Nm) <= spinup_max_Nm_) &&
           (w.mode != WheelMode::kReleased) && (!w.control.dumped() || probe_wanted(speed_.speed_mps())) && (w.slip_hat < p_.skid_slip) &&
           (w.omega_rad_s > 0.0f) && bit_set(trusted_now_, i);
}

Real BcuCore::free_wheel_speed_mps() const {
    Real fastest_free_rad_s = -1.0f;
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        if (free_rolling_[i]) {
            fastest_free_rad_s = max_of(fastest_free_rad_s, wheel_[i].omega_rad_s);
        }
    }
    return (fastest_free_rad_s > 0.0f) ? (fastest_free_rad_s * p_.rolling_radius_m) : -1.0f;
}

void BcuCore::start_braking(const ModeRecord& modes) {
    braking_ = true;
    // After a touchdown k_d / m has the data-sheet floor, the airframe's share per braked wheel (one division a stop).
    const Real kd_Ns2pm2 = p_.landing_kd_prior_Ns2pm2 * (static_cast<Real>(n_wheels_) / static_cast<Real>(kMaxWheels));
    speed_.start_braking(modes.landed ? p_.touchdown_ground_s : 0.0f, kd_Ns2pm2 / max_of(modes.mass_kg, 1.0f));
    probe_.start(n_wheels_);
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        wheel_[i].control.engage(0.0f);
        wheel_[i].setpoint.start();
        wheel_[i].grip_peak_Nm = p_.fit_peak_grip_Nm;
        wheel_[i].grip_seen_Nm = 0.0f;
        wheel_[i].probing = false;
        wheel_[i].probe_resume_Nm = 0.0f;
        wheel_[i].resume_lead_Nm = 0.0f;
    }
}

void BcuCore::estimate_speed(const ModeRecord& modes, const Real sum_psi_Nm) {
    // Aircraft speed (eqs. 43-46).
    const Real fastest_mps = modes.fastest_valid_mps;
    if (modes.brake_request && !braking_) {
        start_braking(modes);
    } else if (!modes.brake_request && braking_) {
        braking_ = false;
    } else {
        // no transition
    }
    if (trusted_now_ != trusted_mask_) {
        speed_.trusted_wheels_changed();
    }
    trusted_mask_ = trusted_now_;
    if (braking_) {
        speed_.update_braking(sum_psi_Nm, modes.mass_kg, fastest_mps, free_wheel_speed_mps());
    } else {
        speed_.update_free_rolling(fastest_mps);
    }
    if (!is_finite(speed_.speed_mps())) {
        speed_.reset();
        supervisor_.report_non_finite();
    }
}

Real BcuCore::grip_sum_Nm() const {
    // A wheel whose antiskid is inoperative has no trusted grip moment: its brake torque may far exceed what the
    // runway gives it (a metered wheel on a wet runway skids), so it would make the eq. 43 deceleration far too
    // large and v_hat collapse. On one gear and one runway its grip is taken as the mean of the trusted wheels';
    // its brake torque stands in only when no wheel is trusted.
    const uint8_t mask = trusted_now_;
    Real trusted_Nm = 0.0f;
    uint8_t trusted = 0U;
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        if (bit_set(mask, i)) {
            trusted_Nm += psi_wheel_Nm_[i];
            ++trusted;
        }
    }
    const Real mean_Nm = (trusted > 0U) ? (trusted_Nm / static_cast<Real>(trusted)) : 0.0f;
    Real sum_Nm = trusted_Nm;
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        if (!bit_set(mask, i)) {
            sum_Nm += (trusted > 0U) ? mean_Nm : wheel_[i].torque_applied_Nm;
        }
    }
    return sum_Nm;
}

bool BcuCore::probe_wanted(const Real v_ref_mps) const {
    // The error the speed estimate may have built up, against a budget relative to the speed (the slip error it
    // makes is error / speed) and capped where a larger error would already cost braking at high speed.
    return speed_.anchor_wanted(min_of(p_.probe_error_budget * v_ref_mps, p_.probe_error_budget_max_mps));
}

SpeedRecord BcuCore::estimate(const ModeRecord& modes) {
    trusted_now_ = modes.trusted_mask;
    // Which wheels roll free this tick: read by the speed estimate's anchor and by the reference probe.
    // Through a changeover's transfer none does: a wheel whose alternate pistons have not filled yet reads free while
    // its normal pistons still brake it (a 0.09 slip taken for the aircraft's speed sets v_hat 9 % low).
    const bool transfer = path_settle_ticks_ > 0U;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        free_rolling_[i] = (i < n_wheels_) && !transfer && wheel_free(i);
    }
    speed_.set_aircraft_motion(modes.motion);
    // The tyre models (linear start, loaded radius) are the installation's: the single-wheel design model has none.
    // The linear start is read only under a regulated autobrake, the one stop whose wheels are not probed.
    const uint8_t gear_wheels = (n_wheels_ >= 2U) ? n_wheels_ : static_cast<uint8_t>(0U);
    Real linear_mps = -1.0f;
    if (modes.autobrake_regulating) {
        static_assert(kMaxWheels == 4U, "one entry per wheel below");
        const LinearTyreWheel linear[kMaxWheels]{linear_wheel(0U, gear_wheels), linear_wheel(1U, gear_wheels),
                                                 linear_wheel(2U, gear_wheels), linear_wheel(3U, gear_wheels)};
        linear_mps = linear_tyre_anchor_mps(linear, gear_wheels, modes.mass_kg, speed_.speed_mps(), linear_tyre_config(p_));
    }
    speed_.set_linear_anchor(linear_mps);
    // Through a changeover's transfer no transducer reads the torque a wheel has (the normal pistons venting, the
    // alternate ones filling): the grip moments of eq. 41 are wrong by the torque model's error, up to several
    // times the grip on ice. Eq. 43 is driven by the grip sum of the tick before the transfer until it is over.
    const Real grip_now_Nm = grip_sum_Nm();
    held_grip_Nm_ = transfer ? held_grip_Nm_ : grip_now_Nm;
    // Nor is anything learnt from the window spanning it.
    if (transfer) {
        speed_.torque_model_in_transfer();
    }
    estimate_speed(modes, held_grip_Nm_);
    path_settle_ticks_ = transfer ? (path_settle_ticks_ - 1U) : 0U;
    ground_speed_mps_ = speed_.ground_speed_mps((gear_wheels > 0U) ? modes.mass_kg : p_.radius_reference_mass_kg);
    if (baseline_selected(p_)) {
        update_baseline_references(modes.mass_kg);
    }
    return SpeedRecord{speed_.speed_mps(), speed_.inertial_innovation_mps2(), speed_.drag_over_mass_1_m()};
}

void BcuCore::update_baseline_references(const Real mass_kg) {
    // The baseline's per-wheel velocity references, slope-limited by the deceleration the applied torques give.
    Real sum_applied_Nm = 0.0f;
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        sum_applied_Nm += wheel_[i].torque_applied_Nm;
    }
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        static_cast<void>(wheel_[i].baseline_ref.update(wheel_[i].omega_rad_s * p_.rolling_radius_m, braking_,
                                                        sum_applied_Nm, mass_kg));
    }
}

WheelState BcuCore::wheel_state(const uint8_t i) const {
    const WheelChannel& w = wheel_[i];
    const bool antiskid = (w.mode == WheelMode::kAntiskid) && !w.probing;
    return WheelState{w.omega_rad_s, w.torque_cmd_Nm, antiskid && (w.law == ActiveLaw::kPiLaw),
                      antiskid && ((w.law == ActiveLaw::kPiLaw) || (w.law == ActiveLaw::kNdiLaw))};
}

// Built in place, not zero-filled first (the tick's worst path pays for every memset).
LinearTyreWheel BcuCore::linear_wheel(const uint8_t i, const uint8_t gear_wheels) const {
    const WheelChannel& w = wheel_[i];
    return (i < gear_wheels) ? LinearTyreWheel{w.omega_rad_s, w.observer.psi_hat_Nm(), w.demand_met && bit_set(trusted_now_, i)}
                             : LinearTyreWheel{0.0f, 0.0f, false};
}

Real BcuCore::slip_of(const uint8_t i, const Real v_div_mps) const {
    const Real wheel_mps = finite_or(wheel_[i].omega_rad_s * p_.rolling_radius_m, 0.0f);
    return clamp(1.0f - (wheel_mps / v_div_mps), 0.0f, 1.0f);
}

ReferenceRecord BcuCore::reference(const Real v_hat_mps, const WheelState (&state)[kMaxWheels]) {
    // The guard's reference speed, and each wheel's slip against it (eq. 45), once: the protections take it as it
    // is, the slip controller only where the reference is above the estimate's minimum speed (slip_estimate()).
    const Real v_ref_mps = supervisor_.reference(v_hat_mps, state, p_);
    const Real v_mps = finite_or(v_ref_mps, 0.0f);
    const Real v_div_mps = max_of(v_mps, p_.speed_est_min_mps);
    static_assert(kMaxWheels == 4U, "one slip per wheel below");
    return ReferenceRecord{v_ref_mps, v_mps >= p_.speed_est_min_mps,
                           {slip_of(0U, v_div_mps), slip_of(1U, v_div_mps), slip_of(2U, v_div_mps),
                            slip_of(3U, v_div_mps)}};
}

}  // namespace bcu
