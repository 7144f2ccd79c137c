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
    path_settle_ticks_ = 0U;
    held_grip_Nm_ = 0.0f;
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

void BcuCore::apply_probe(const Real v_ref_mps, const bool autobrake_regulating, WheelPlan (&plan)[kMaxWheels]) {
    bool eligible[kMaxWheels] = {false, false, false, false};
    // A wheel that receives its whole deceleration-regulated autobrake demand is far below its friction peak, and
    // the fastest-wheel bound keeps the reference within its slip: it is not probed (a release would dent the
    // regulated deceleration). Once the slip controller limits it (low friction), it is probed again.
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        const bool met = (plan[i].demand_Nm > 0.0f) && (wheel_[i].torque_cmd_Nm >= (p_.probe_autobrake_share * plan[i].demand_Nm));
        const bool antiskid_law = (wheel_[i].law == ActiveLaw::kPiLaw) || (wheel_[i].law == ActiveLaw::kBaseline);
        const bool slip_loop = braking_ && (plan[i].mode == WheelMode::kAntiskid) && antiskid_law;
        eligible[i] = slip_loop && !(autobrake_regulating && met);
        // Such a wheel is not probed, so the speed estimate has no free-rolling anchor: it takes the wheel's linear
        // start instead (estimation/linear_tyre_anchor.hpp, next tick). Elsewhere the probes anchor it.
        wheel_[i].demand_met = autobrake_regulating && slip_loop && met && !wheel_[i].probing && bit_set(trusted_now_, i);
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

WheelSpeeds BcuCore::sense_wheels(const BcuInput& in) {
    // Sensing, input monitors and grip-moment observation (eq. 41). The observer is driven by the measured
    // brake pressure times the nominal brake gain (the applied torque: the valve lags the command, and a lag read
    // as torque would show as a grip change), or by the monitor's valve model once the transducer is distrusted;
    // on the active path's piston set (hydraulic_selector).
    WheelSpeeds sensed{};
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        WheelChannel& w = wheel_[i];
        const WheelInput& wi = in.wheel[i];
        const Real omega_raw = w.speedometer.update(wi.tooth_count, wi.last_edge_time_us, in.time_us);
        const Real p_raw = hydraulics_.alternate() ? in.hydraulics.alt_pressure_Pa[i] : wi.pressure_Pa;
        const WheelCheck c = supervisor_.check_wheel(
            i, WheelSample{omega_raw, wi.tooth_count, wi.last_edge_time_us, w.speedometer.has_reference(), p_raw}, p_);
        w.omega_rad_s = c.omega_rad_s;
        sensed.omega_rad_s[i] = c.omega_rad_s;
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
    return sensed;
}

void BcuCore::plan(const ModeRecord& modes, const ReferenceRecord& ref, const BrakeMonitorRecord& monitors,
                   const WheelState (&state)[kMaxWheels], WheelPlan (&plan)[kMaxWheels]) {
    supervisor_.plan_wheels(ref, state, plan, p_);
    adapt_brake_gain(monitors);
    apply_probe(ref.v_ref_mps, modes.autobrake_regulating, plan);
}

void BcuCore::control(const WheelPlan (&plan)[kMaxWheels], const ReferenceRecord& ref) {
    // The PI -> NDI band narrows towards low speed, where the slip outruns the NDI's eq. 37 ramp (K(v) = Gamma v)
    // and a skid begun deep in a wide band ran on to the dump at ndi_dump_slip near the cut-out.
    const Real v_ref_mps = ref.v_ref_mps;
    const Real band_share = clamp(v_ref_mps / p_.hysteresis_full_speed_mps, p_.hysteresis_low_speed_share, 1.0f);
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        wheel_[i].slip_hat = ref.slip_defined ? ref.slip[i] : 0.0f;   // eq. 45
        control_wheel(i, plan[i], v_ref_mps, band_share);
    }
}

void BcuCore::tick(const BcuInput& in, BcuOutput& out) {
    if (n_wheels_ == 0U) {
        const uint8_t pins = in.program_pins_wheels;
        n_wheels_ = ((pins >= 1U) && (pins <= kMaxWheels)) ? pins : static_cast<uint8_t>(p_.braked_wheels);
    }
    // One pass, each stage handing the next its record: hydraulic path -> sense -> modes and demand -> estimate
    // -> monitor -> plan -> control -> command.
    if (hydraulics_.update(in.hydraulics, p_)) {
        supervisor_.change_path(p_);
        path_settle_ticks_ = p_.hyd_changeover_blank_ticks + 1U;   // the transfer, as the pressure checks blank it
    }
    supervisor_.set_source_limit_Nm(hydraulics_.pressure_limit_Pa(p_) * torque_per_pa_);
    const WheelSpeeds sensed = sense_wheels(in);                                  // sense
    const ModeRecord modes = supervisor_.update_modes(in, sensed, n_wheels_, p_);  // modes and demand
    const SpeedRecord speed = estimate(modes);                                     // estimate ...
    // Each record built in place: a zero fill of the whole array first would cost the tick a memset.
    static_assert(kMaxWheels == 4U, "one state per wheel below");
    const WheelState state[kMaxWheels]{wheel_state(0U), wheel_state(1U), wheel_state(2U), wheel_state(3U)};
    const ReferenceRecord ref = reference(speed.v_hat_mps, state);                // ... reference and slip
    const BrakeMonitorRecord monitors = supervisor_.monitor_brakes(speed, ref.v_ref_mps, state, p_);   // monitor
    // The plan stage writes every wheel's entry of plan_ (Supervisor::plan_wheels): it lives in the core's static
    // storage, not zero-filled on the stack each tick.
    plan(modes, ref, monitors, state, plan_);                                      // plan
    control(plan_, ref);                                                           // control
    command(out);                                                                  // command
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
    out.v_hat_mps = ground_speed_mps_;
    out.drag_over_mass_1_m = speed_.drag_over_mass_1_m();
    supervisor_.report(out);   // alerts, faults, unit mode, autobrake state, v_ref and the wheels' fault bits
    hydraulics_.note_faults(out.faults);
    out.hydraulics.normal_shutoff = alternate;
    out.hydraulics.faults = hydraulics_.faults();
    out.alerts |= hydraulics_.alerts();
}

}  // namespace bcu
