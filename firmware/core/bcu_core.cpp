#include "core/bcu_core.hpp"

#include "config/param_table.hpp"

namespace bcu {

bool BcuCore::configure(const BcuParams& p, const uint32_t tick_budget_cycles) {
    const bool ok = params_valid(p) && param_count_valid(&BcuParams::tick_budget_cycles, tick_budget_cycles);
    p_ = ok ? p : kDefaultParams;   // both lvalues: copied in place, no temporary on the stack
    p_.tick_budget_cycles = ok ? tick_budget_cycles : kDefaultParams.tick_budget_cycles;
    n_wheels_ = 0U;   // latched from the program pins on the first tick
    braking_ = false;
    torque_max_Nm_ = p_.brake_gain_Nm_per_Pa * p_.pressure_max_Pa;
    torque_per_pa_ = p_.brake_gain_Nm_per_Pa;   // the nominal gain until the brakes-too-strong rule finds another
    gain_ratio_ = 1.0f;
    gain_suspected_ = false;
    trusted_mask_ = 0U;
    trusted_now_ = 0U;
    SlipPi pi{};
    pi.configure(p_.pi_alpha_1_s, p_.gamma0_Nm, p_.gamma1_Nm, p_.wheel_inertia_kgm2, p_.rolling_radius_m,
                 torque_max_Nm_, p_.tick_s);
    NdiRelease ndi{};
    ndi.configure(p_.ndi_gamma_Nm_per_m, p_.ndi_transition_tau_s, p_.ndi_dump_slip, p_.ndi_dump_decel_mps2,
                  torque_max_Nm_, p_.tick_s);
    const SlipSetpointConfig sp = slip_setpoint_config(p_);
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        WheelChannel& w = wheel_[i];
        w.speedometer.configure(p_.teeth_per_rev, p_.wheel_speed_max_rad_s, p_.tooth_interval_max_us);
        w.observer.configure(p_.eso_l1_1_s, p_.eso_l2_over_j_1_s2, p_.wheel_inertia_kgm2, p_.tick_s);
        w.momentum.configure(p_.wheel_inertia_kgm2, p_.tick_s, 2.0f * torque_max_Nm_, p_.grip_trust_tau_s);
        w.control.configure(pi, ndi, p_.pi_exit_grip_share);
        w.baseline.configure(baseline_config(p_, torque_max_Nm_));
        w.baseline_ref.configure(BaselineReferenceConfig{p_.bl_ref_decel_mps2, p_.bl_ref_margin_mps2,
                                                         p_.bl_ref_allowance, p_.rolling_radius_m, p_.tick_s});
        w.setpoint.configure(sp, p_.tick_s);
        w.reset_run();
        free_rolling_[i] = false;
        psi_wheel_Nm_[i] = 0.0f;
    }
    probe_.configure(ReferenceProbeConfig{p_.probe_first_s, p_.probe_period_s, p_.probe_period_min_s, p_.probe_max_s,
                                          p_.probe_min_speed_mps},
                     p_.tick_s);
    grip_peak_decay_ = 1.0f - clamp(p_.tick_s / p_.grip_peak_tau_s, 0.0f, 1.0f);
    spinup_max_Nm_ = (p_.wheel_inertia_kgm2 * p_.free_spinup_max_mps2) / p_.rolling_radius_m;
    speed_.configure(p_.tick_s, p_.rolling_radius_m, p_.kd_window_s, p_.speed_est_min_mps, speed_anchor_config(p_));
    // An invalid table fails the power-up test (the defaults then run in the degraded mode).
    supervisor_.configure(p_, ok, torque_max_Nm_, wheel_[0].observer.phi());
    hydraulics_.reset();
    return ok;
}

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

void BcuCore::apply_probe(const Real v_ref_mps, WheelPlan (&plan)[kMaxWheels]) {
    bool eligible[kMaxWheels] = {false, false, false, false};
    // A wheel that receives its whole deceleration-regulated autobrake demand is far below its friction peak, and
    // the fastest-wheel bound keeps the reference within its slip: it is not probed (a release would dent the
    // regulated deceleration). Once the slip controller limits it (low friction), it is probed again.
    const bool regulated = supervisor_.autobrake().regulating();
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        const bool full_demand = regulated && (wheel_[i].torque_cmd_Nm >= (p_.probe_autobrake_share * plan[i].demand_Nm));
        const bool antiskid_law = (wheel_[i].law == ActiveLaw::kPiLaw) || (wheel_[i].law == ActiveLaw::kBaseline);
        eligible[i] = braking_ && (plan[i].mode == WheelMode::kAntiskid) && antiskid_law && !full_demand;
    }
    const uint8_t mask = braking_ ? probe_.update(v_ref_mps, eligible, free_rolling_, probe_wanted(v_ref_mps)) : static_cast<uint8_t>(0U);
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        WheelChannel& w = wheel_[i];
        const bool probed = bit_set(mask, i) && (plan[i].mode == WheelMode::kAntiskid);
        if (probed && !w.probing) {
            w.probe_resume_Nm = w.torque_cmd_Nm;
        }
        if (bit_set(probe_.ended_mask(), i) && (plan[i].mode == WheelMode::kAntiskid)) {
            // Resume from the torque held before the probe, the setpoint re-approached from the slip now, so the
            // PI error stays small and the re-application does not overshoot into a skid.
            w.control.engage(p_.probe_resume_share * w.probe_resume_Nm);
            w.setpoint.resume_from(w.slip_hat);
            w.resume_lead_Nm = max_of(p_.probe_resume_lead_ratio - 1.0f, 0.0f) * p_.probe_resume_share * w.probe_resume_Nm;
        }
        w.probing = probed;
        if (probed) {
            plan[i].demand_Nm = 0.0f;
        }
    }
}

void BcuCore::start_braking() {
    braking_ = true;
    // After a touchdown k_d / m has the data-sheet floor, the airframe's share per braked wheel (one division a stop).
    const Real kd_Ns2pm2 = p_.landing_kd_prior_Ns2pm2 * (static_cast<Real>(n_wheels_) / static_cast<Real>(kMaxWheels));
    speed_.start_braking(supervisor_.landed() ? p_.touchdown_ground_s : 0.0f, kd_Ns2pm2 / max_of(supervisor_.mass_kg(), 1.0f));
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

void BcuCore::estimate_speed(const bool brake_request, const Real sum_psi_Nm, const Real fastest_mps) {
    // Aircraft speed (eqs. 43-46).
    if (brake_request && !braking_) {
        start_braking();
    } else if (!brake_request && braking_) {
        braking_ = false;
    } else {
        // no transition
    }
    if (trusted_now_ != trusted_mask_) {
        speed_.trusted_wheels_changed();
    }
    trusted_mask_ = trusted_now_;
    if (braking_) {
        speed_.update_braking(sum_psi_Nm, supervisor_.mass_kg(), fastest_mps, free_wheel_speed_mps());
    } else {
        speed_.update_free_rolling(fastest_mps);
    }
    if (!is_finite(speed_.speed_mps())) {
        speed_.reset();
        supervisor_.report_non_finite();
    }
}

void BcuCore::control_baseline(WheelChannel& w, const WheelPlan& plan, const bool engaging) {
    const BaselineInput bi{w.baseline_ref.speed_mps(), w.omega_rad_s * p_.rolling_radius_m, plan.demand_Nm,
                           w.torque_applied_Nm, engaging, w.torque_cmd_Nm};
    w.torque_cmd_Nm = w.baseline.update(bi);
    w.law = ActiveLaw::kBaseline;
}

void BcuCore::control_wheel(const uint8_t i, const WheelPlan& plan, const Real v_ref_mps, const Real band_share) {
    WheelChannel& w = wheel_[i];
    const WheelMode previous = w.mode;
    w.mode = plan.mode;
    w.lambda_c = 0.0f;
    const Real lead_Nm = w.resume_lead_Nm;   // one tick only, and only under slip control
    w.resume_lead_Nm = 0.0f;
    switch (plan.mode) {
        case WheelMode::kAntiskid: {
            if (baseline_selected(p_)) {
                control_baseline(w, plan, previous != WheelMode::kAntiskid);
                break;
            }
            if (previous != WheelMode::kAntiskid) {
                w.control.engage(w.torque_cmd_Nm);   // bumpless hand-over from the torque commanded now
                w.setpoint.drop_pending_skid();
            }
            w.lambda_c = w.setpoint.update(w.momentum.trusted_psi_Nm());
            const Real grip_scale = clamp(w.grip_peak_Nm / p_.fit_peak_grip_Nm, p_.grip_scale_min, p_.grip_scale_max);
            const SlipControlInput ci{w.lambda_c, w.slip_hat, v_ref_mps, w.observer.psi_hat_Nm(), plan.demand_Nm,
                                      w.setpoint.hysteresis() * band_share, grip_scale};
            const ActiveLaw before = w.control.law();
            // The servo valve (eq. 11) lags a step of the command by several ticks: on the first tick of a probe's
            // re-application the command leads it by probe_resume_lead_ratio, within the demand.
            w.torque_cmd_Nm = clamp(w.control.update(ci) + lead_Nm, 0.0f, max_of(plan.demand_Nm, 0.0f));
            w.law = w.control.law();
            w.setpoint.observe_switch((before == ActiveLaw::kPiLaw) && (w.law == ActiveLaw::kNdiLaw));
            break;
        }
        case WheelMode::kOpenLoop:
        case WheelMode::kMetered: {
            // Metered (antiskid inoperative): pilot-metered demand with the alternate limit, faded in (no torque
            // step). Open loop below the cut-out, where the slip dynamics is too fast to control (section 2.1):
            // faded in from the torque antiskid held at the cut-out, at a rate scaled by the wheel's grip level (a
            // step, or the dry fade rate, locks a wheel on ice within a few ticks, before the aircraft is slower
            // than v_end and faster than the spin-down release can act through the valve).
            const Real grip_level = clamp(w.grip_peak_Nm / p_.fit_peak_grip_Nm, p_.grip_scale_min, 1.0f);
            const Real rate = (plan.mode == WheelMode::kOpenLoop) ? (p_.fade_rate_Nm_s * grip_level) : p_.fade_rate_Nm_s;
            const Real up = rate * p_.tick_s;
            const Real step = clamp(plan.demand_Nm - w.torque_cmd_Nm, -p_.fade_down_ratio * up, up);
            w.torque_cmd_Nm = clamp(w.torque_cmd_Nm + step, 0.0f, torque_max_Nm_);
            w.law = ActiveLaw::kOpenLoop;
            break;
        }
        case WheelMode::kReleased:
        case WheelMode::kOff:
        default:
            w.torque_cmd_Nm = 0.0f;
            w.law = ActiveLaw::kOff;
            break;
    }
    if (!is_finite(w.torque_cmd_Nm)) {
        w.control.engage(0.0f);
        w.torque_cmd_Nm = 0.0f;
        supervisor_.report_non_finite();
    }
}

void BcuCore::sense_wheels(const BcuInput& in) {
    // Sensing, input monitors and grip-moment observation (eq. 41). The observer is driven by the measured
    // brake pressure times the nominal brake gain (the applied torque: the valve lags the command, and a lag read
    // as torque would show as a grip change), or by the monitor's valve model once the transducer is distrusted;
    // on the active path's piston set (hydraulic_selector).
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        WheelChannel& w = wheel_[i];
        const WheelInput& wi = in.wheel[i];
        const Real omega_raw = w.speedometer.update(wi.tooth_count, wi.last_edge_time_us, in.time_us);
        const Real p_raw = hydraulics_.alternate() ? in.hydraulics.alt_pressure_Pa[i] : wi.pressure_Pa;
        const WheelCheck c = supervisor_.check_wheel(
            i, WheelSample{omega_raw, wi.tooth_count, wi.last_edge_time_us, w.speedometer.has_reference(), p_raw}, p_);
        w.omega_rad_s = c.omega_rad_s;
        const Real torque_Nm = c.pressure_Pa * torque_per_pa_;
        w.torque_applied_Nm = torque_Nm;
        if (!w.observer_started && (c.omega_rad_s > 0.0f)) {
            // Start the ESO on the first speed reading rather than from rest: no power-up transient in Psi_hat.
            w.observer.reset(c.omega_rad_s, 0.0f);
            w.observer_started = true;
        }
        w.observer.update(torque_Nm, c.omega_rad_s);
        if (!is_finite(w.observer.psi_hat_Nm()) || !is_finite(w.observer.omega_hat_rad_s())) {
            w.observer.reset(c.omega_rad_s, 0.0f);
            supervisor_.report_non_finite();
        }
        const Real psi_Nm = w.momentum.update(torque_Nm, c.omega_rad_s, w.slip_hat >= p_.skid_slip);
        w.grip_peak_Nm = max_of(w.grip_peak_Nm * grip_peak_decay_, w.momentum.trusted_psi_Nm());
        w.grip_seen_Nm = max_of(w.grip_seen_Nm * grip_peak_decay_, w.momentum.trusted_psi_Nm());
        psi_wheel_Nm_[i] = psi_Nm;
    }
}

uint8_t BcuCore::trusted_wheels() const {
    uint8_t mask = 0U;
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        mask = supervisor_.wheel_antiskid_ok(i) ? static_cast<uint8_t>(mask | (1U << i)) : mask;
    }
    return mask;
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

void BcuCore::estimate(const bool brake_request) {
    trusted_now_ = trusted_wheels();
    // Which wheels roll free this tick: read by the speed estimate's anchor and by the reference probe.
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        free_rolling_[i] = (i < n_wheels_) && wheel_free(i);
    }
    speed_.set_aircraft_motion(supervisor_.aircraft_motion());
    estimate_speed(brake_request, grip_sum_Nm(), supervisor_.fastest_valid_mps());
    supervisor_.judge_inertial(speed_.inertial_innovation_mps2(), p_);
    supervisor_.set_drag_over_mass(speed_.drag_over_mass_1_m());
    if (baseline_selected(p_)) {
        update_baseline_references();
    }
}

void BcuCore::update_baseline_references() {
    // The baseline's per-wheel velocity references, slope-limited by the deceleration the applied torques give.
    Real sum_applied_Nm = 0.0f;
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        sum_applied_Nm += wheel_[i].torque_applied_Nm;
    }
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        static_cast<void>(wheel_[i].baseline_ref.update(wheel_[i].omega_rad_s * p_.rolling_radius_m, braking_,
                                                        sum_applied_Nm, supervisor_.mass_kg()));
    }
}

Real BcuCore::plan(WheelPlan (&plan)[kMaxWheels]) {
    WheelState state[kMaxWheels]{};
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        const WheelChannel& w = wheel_[i];
        const bool antiskid = (w.mode == WheelMode::kAntiskid) && !w.probing;
        state[i] = WheelState{w.omega_rad_s, w.torque_cmd_Nm, antiskid && (w.law == ActiveLaw::kPiLaw),
                              antiskid && ((w.law == ActiveLaw::kPiLaw) || (w.law == ActiveLaw::kNdiLaw))};
    }
    const Real v_ref = supervisor_.plan_wheels(speed_.speed_mps(), state, plan, p_);
    adapt_brake_gain();
    apply_probe(v_ref, plan);
    return v_ref;
}

void BcuCore::control(const WheelPlan (&plan)[kMaxWheels], const Real v_ref_mps) {
    // The PI -> NDI band narrows towards low speed, where the slip outruns the NDI's eq. 37 ramp (K(v) = Gamma v)
    // and a skid begun deep in a wide band ran on to the dump at ndi_dump_slip near the cut-out.
    const Real band_share = clamp(v_ref_mps / p_.hysteresis_full_speed_mps, p_.hysteresis_low_speed_share, 1.0f);
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        WheelChannel& w = wheel_[i];
        w.slip_hat = slip_estimate(w.omega_rad_s * p_.rolling_radius_m, v_ref_mps, p_.speed_est_min_mps);   // eq. 45
        control_wheel(i, plan[i], v_ref_mps, band_share);
    }
}

void BcuCore::tick(const BcuInput& in, BcuOutput& out) {
    if (n_wheels_ == 0U) {
        const uint8_t pins = in.program_pins_wheels;
        n_wheels_ = ((pins >= 1U) && (pins <= kMaxWheels)) ? pins : static_cast<uint8_t>(p_.braked_wheels);
    }
    // One pass: hydraulic path -> sense and monitor -> modes and demand -> estimate -> plan -> control -> command.
    if (hydraulics_.update(in.hydraulics, p_)) {
        supervisor_.change_path(p_);
    }
    supervisor_.set_source_limit_Nm(hydraulics_.pressure_limit_Pa(p_) * torque_per_pa_);
    sense_wheels(in);
    const bool brake_request = supervisor_.update_modes(in, n_wheels_, p_);
    estimate(brake_request);
    WheelPlan wheel_plan[kMaxWheels]{};
    const Real v_ref_mps = plan(wheel_plan);
    control(wheel_plan, v_ref_mps);
    command(out);
}

void BcuCore::command(BcuOutput& out) {
    const bool alternate = hydraulics_.alternate();
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        const WheelChannel& w = wheel_[i];
        const bool used = i < n_wheels_;
        WheelDiag& d = out.wheel[i];
        const Real torque = used ? clamp(w.torque_cmd_Nm, 0.0f, torque_max_Nm_) : 0.0f;
        // The one place a command leaves the core: finite and within [0, p_max] whatever happened upstream, to the
        // servo valve of the active path (the other held at zero).
        const Real cmd_Pa = supervisor_.valve_command(i, torque / torque_per_pa_, w.mode == WheelMode::kAntiskid, p_);
        out.valve_cmd_Pa[i] = alternate ? 0.0f : cmd_Pa;
        out.hydraulics.alt_valve_cmd_Pa[i] = alternate ? cmd_Pa : 0.0f;
        d.omega_meas_rad_s = used ? w.omega_rad_s : 0.0f;
        d.omega_hat_rad_s = used ? w.observer.omega_hat_rad_s() : 0.0f;
        d.psi_hat_Nm = used ? w.observer.psi_hat_Nm() : 0.0f;
        d.slip_hat = used ? w.slip_hat : 0.0f;
        d.slip_setpoint = used ? w.lambda_c : 0.0f;
        d.torque_cmd_Nm = torque;
        d.law = used ? w.law : ActiveLaw::kOff;
        d.mode = used ? static_cast<uint8_t>(w.mode) : 0U;
    }
    out.v_hat_mps = speed_.speed_mps();
    out.drag_over_mass_1_m = speed_.drag_over_mass_1_m();
    supervisor_.report(out);   // alerts, faults, unit mode, autobrake state, v_ref and the wheels' fault bits
    hydraulics_.note_faults(out.faults);
    out.hydraulics.normal_shutoff = alternate;
    out.hydraulics.faults = hydraulics_.faults();
    out.alerts |= hydraulics_.alerts();
}

}  // namespace bcu
