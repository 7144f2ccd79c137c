#include "supervisor/wheel_monitor.hpp"

#include "config/limits.hpp"

#include "common/counter.hpp"
#include "supervisor/supervisor_types.hpp"

namespace bcu {

void WheelMonitor::configure(const BcuParams& p) {
    // Eq. 11 as x' = F x + G u with x = (p, p'), exact zero-order-hold discretisation.
    const Real w0 = clamp(p.servo_omega0_rad_s, 1.0f, limits::kServoOmegaMax_rad_s);
    const Real z = clamp(p.servo_zeta, limits::kServoZetaMin, limits::kServoZetaMax);
    const Mat2 f{0.0f, 1.0f, -(w0 * w0), -(2.0f * z * w0)};
    const Mat2 g{0.0f, 0.0f, w0 * w0, 0.0f};
    zoh_discretise(f, g, p.tick_s, servo_phi_, servo_gamma_);
    inv_tick_1_s_ = 1.0f / p.tick_s;
    reset();
}

void WheelMonitor::change_path(const uint32_t blank_ticks) {
    blank_ticks_ = blank_ticks;
    on_alternate_ = true;
    constexpr uint32_t kChainFaults = fault::kTransducer | fault::kBrakeChain;
    report_only_faults_ |= faults_ & kChainFaults;
    faults_ &= ~kChainFaults;
    reset_chain();   // the alternate piston set starts vented
}

void WheelMonitor::reset_chain() {
    range_ticks_ = 0U;
    p_model_Pa_ = 0.0f;
    dp_model_Pa_s_ = 0.0f;
    residual_f_Pa_ = 0.0f;
    chain_ticks_ = 0U;
    rest_ticks_ = 0U;
    rest_bad_ticks_ = 0U;
    p_last_good_Pa_ = 0.0f;
    frozen_ticks_ = 0U;
    p_model_at_freeze_Pa_ = 0.0f;
    prev_model_Pa_ = 0.0f;
    track_move_Pa_ = 0.0f;
    track_err_Pa_ = 0.0f;
    track_ticks_ = 0U;
}

void WheelMonitor::latch_chain(const uint32_t bits) {
    faults_ |= bits;
    // On the alternate path nothing is left to change over to: a chain disagreement there leaves the wheel
    // metered even when its transducer is also suspect (the transducer bit is then reported only).
    if (on_alternate_ && ((faults_ & fault::kBrakeChain) != 0U)) {
        report_only_faults_ |= faults_ & fault::kTransducer;
        faults_ &= ~fault::kTransducer;
    }
}

void WheelMonitor::reset() {
    faults_ = 0U;
    report_only_faults_ = 0U;
    blank_ticks_ = 0U;
    on_alternate_ = false;
    prev_count_ = 0U;
    prev_edge_us_ = 0U;
    warmup_ = 0U;
    settle_ticks_ = 0U;
    stuck_ticks_ = 0U;
    drop_ticks_ = 0U;
    reject_run_ = 0U;
    omega_valid_ = 0.0f;
    omega_1_ = 0.0f;
    omega_2_ = 0.0f;
    erratic_f_ = 0.0f;
    erratic_ticks_ = 0U;
    spike_score_ = 0.0f;
    raw_1_ = 0.0f;
    raw_2_ = 0.0f;
    raw_3_ = 0.0f;
    dip_score_ = 0.0f;
    cmd_Pa_ = 0.0f;
    reset_chain();
}

void WheelMonitor::check_speed(const WheelSample& s, const Real v_ref_mps, const BcuParams& p, WheelCheck& out) {
    const Real raw = clamp(finite_or(s.omega_raw_rad_s, 0.0f), 0.0f, p.wheel_speed_max_rad_s);
    const bool count_moved = s.edge_count != prev_count_;
    const bool time_moved = s.last_edge_time_us != prev_edge_us_;
    prev_count_ = s.edge_count;
    prev_edge_us_ = s.last_edge_time_us;
    out.sample_rejected = false;
    if (!s.has_reference || (warmup_ < p.monitor_warmup_ticks)) {
        warmup_ = count_run(s.has_reference, warmup_, kTickRunMax);
        omega_valid_ = raw;
        omega_1_ = raw;
        omega_2_ = raw;
        raw_1_ = raw;
        raw_2_ = raw;
        raw_3_ = raw;
        out.omega_rad_s = raw;
        return;
    }

    // Stuck counter: the capture register latches new edge times while the count does not move.
    stuck_ticks_ = count_run(time_moved && !count_moved, stuck_ticks_, kTickRunMax);
    if (stuck_ticks_ >= p.monitor_stuck_ticks) {
        faults_ |= fault::kSpeedLoss;
    }
    // Rate and erratic checks run once the wheel has turned steadily above the monitor speed for
    // monitor_settle_ticks, so a touchdown spin-up (and the tooth estimator's lag through it) is not taken for a
    // sensor fault.
    settle_ticks_ = count_run(omega_valid_ >= p.monitor_omega_min_rad_s, settle_ticks_, kTickRunMax);
    const bool watch = settle_ticks_ >= p.monitor_settle_ticks;
    out.sample_rejected = check_speed_rate(raw, watch, v_ref_mps, p);
    check_speed_erratic(watch, p);
    check_speed_dips(raw, watch, p);
    out.omega_rad_s = omega_valid_;
}

bool WheelMonitor::check_speed_rate(const Real raw, const bool watch, const Real v_ref_mps, const BcuParams& p) {
    const Real step_max = p.monitor_omega_rate_max_rad_s2 * p.tick_s;
    const Real v_ref_rad_s =
        clamp(finite_or(v_ref_mps, 0.0f), 0.0f, kSpeedPlausibleMax_mps) / clamp(p.rolling_radius_m, limits::kRadiusMin_m, limits::kRadiusMax_m);
    // Implausible drop (open circuit, connector): the reading falls faster than any wheel can and stays down.
    const bool drop = watch && ((omega_valid_ - raw) > step_max);
    // Implausible rise or over-speed (spurious edges): the sample is rejected, the previous one held.
    const bool rise = watch && ((raw - omega_valid_) > (p.monitor_omega_rise_max_rad_s2 * p.tick_s));
    const Real over_limit_rad_s =
        (p.monitor_overspeed_ratio * v_ref_rad_s) + (p.monitor_overspeed_margin_mps / p.rolling_radius_m);
    const bool over = watch && (v_ref_rad_s > p.monitor_omega_min_rad_s) && (raw > over_limit_rad_s);
    drop_ticks_ = count_run(drop, drop_ticks_, kTickRunMax);
    if (drop_ticks_ >= p.monitor_drop_ticks) {
        faults_ |= fault::kSpeedLoss;
    }
    spike_score_ = max_of(spike_score_ - (p.monitor_spike_decay_1_s * p.tick_s), 0.0f);
    const bool reject = (drop || rise || over) && (reject_run_ < p.monitor_reject_run_max);
    if (reject) {
        reject_run_ = count_up_to(reject_run_, kTickRunMax);
        if (rise || over) {
            spike_score_ += 1.0f;
        }
    } else {
        reject_run_ = 0U;
        omega_valid_ = raw;
    }
    if (spike_score_ >= p.monitor_spike_score_latch) {
        faults_ |= fault::kSpeedSpikes;
    }
    return reject;
}

void WheelMonitor::check_speed_erratic(const bool watch, const BcuParams& p) {
    // Erratic signal (edge jitter, missing teeth): filtered |second difference| of the validated speed.
    const Real d2 = abs_of((omega_valid_ - (2.0f * omega_1_)) + omega_2_);
    omega_2_ = omega_1_;
    omega_1_ = omega_valid_;
    erratic_f_ += (p.tick_s / p.monitor_erratic_tau_s) * (min_of(d2, p.wheel_speed_max_rad_s) - erratic_f_);
    const Real limit_rad_s = p.monitor_erratic_abs_rad_s + (p.monitor_erratic_rel * omega_valid_);
    const bool erratic = watch && (erratic_f_ > limit_rad_s);
    erratic_ticks_ = count_run(erratic, erratic_ticks_, kTickRunMax);
    if (erratic_ticks_ >= p.monitor_erratic_ticks) {
        faults_ |= fault::kSpeedErratic;
    }
}

void WheelMonitor::check_speed_dips(const Real raw, const bool watch, const BcuParams& p) {
    // Missing tooth: the edge interval spanning the gap holds one tooth fewer than its angle, so the reading falls
    // for exactly one tick and comes back the next (by 2 pi / (N tick) above one tooth per tick, to about half the
    // speed below). A wheel cannot reverse its deceleration within a tick (the brake torque falls at the valve's
    // eq. 11 rate): a healthy reading's one-tick dip stays under 0.2 rad/s over every shipped scenario. Sparse
    // dips (one damaged tooth of N) average out of the erratic filter, so each dip scores here; the score decays
    // like the spike score and latches at monitor_dip_score_latch (1: the first dip). A reading already distrusted (another speed
    // rule latched) is left to that rule: its reaction is the same.
    const Real dip_min_rad_s = p.monitor_dip_min_rad_s;
    // Out of a reading that did not fall the tick before: a dip, not the V-shaped bottom of a lock-up (a fall
    // over several ticks) turning into a spin-up.
    const bool sudden = (raw_3_ - raw_2_) <= dip_min_rad_s;
    const bool dip = watch && speed_valid() && ((raw_2_ - raw_1_) > dip_min_rad_s) && ((raw - raw_1_) > dip_min_rad_s) &&
                     sudden;
    raw_3_ = raw_2_;
    raw_2_ = raw_1_;
    raw_1_ = raw;
    // The score is zero on a healthy wheel: decayed only while it holds a dip, judged only when it rises.
    if (dip_score_ > 0.0f) {
        dip_score_ = max_of(dip_score_ - (p.monitor_spike_decay_1_s * p.tick_s), 0.0f);
    }
    if (dip) {
        dip_score_ += 1.0f;
        if (dip_score_ >= p.monitor_dip_score_latch) {
            faults_ |= fault::kSpeedErratic;
        }
    }
}

void WheelMonitor::step_servo_model(const BcuParams& p) {
    // Servo model one tick ahead from the command written last tick (eq. 11, ZOH).
    const Real p0 = p_model_Pa_;
    const Real d0 = dp_model_Pa_s_;
    p_model_Pa_ = (servo_phi_.a11 * p0) + (servo_phi_.a12 * d0) + (servo_gamma_.a11 * cmd_Pa_);
    dp_model_Pa_s_ = (servo_phi_.a21 * p0) + (servo_phi_.a22 * d0) + (servo_gamma_.a21 * cmd_Pa_);
    p_model_Pa_ = clamp(finite_or(p_model_Pa_, 0.0f), 0.0f, p.pressure_max_Pa);
    dp_model_Pa_s_ = clamp(finite_or(dp_model_Pa_s_, 0.0f), -limits::kPressureRateMax_Pa_s,
                          limits::kPressureRateMax_Pa_s);
}

Real WheelMonitor::check_transducer(const Real p_raw_Pa, const bool in_range, const BcuParams& p) {
    range_ticks_ = count_run(!in_range, range_ticks_, kTickRunMax);
    if (range_ticks_ >= p.monitor_range_ticks) {
        latch_chain(fault::kTransducer);
    }
    const Real p_Pa = in_range ? clamp(p_raw_Pa, 0.0f, p.pressure_max_Pa) : p_last_good_Pa_;
    // Frozen transducer: a live 12-bit reading of a modulated pressure does not stay bit-identical.
    if (in_range && (p_Pa == p_last_good_Pa_) && (frozen_ticks_ > 0U)) {
        frozen_ticks_ = count_up_to(frozen_ticks_, kTickRunMax);
    } else {
        frozen_ticks_ = 1U;
        p_model_at_freeze_Pa_ = p_model_Pa_;
    }
    const Real move_Pa = p.monitor_frozen_model_move_Pa;
    if ((frozen_ticks_ >= p.monitor_frozen_ticks) && (abs_of(p_model_Pa_ - p_model_at_freeze_Pa_) > move_Pa) &&
        (abs_of(p_model_Pa_ - p_Pa) > move_Pa)) {
        latch_chain(fault::kTransducer);
    }
    return p_Pa;
}

void WheelMonitor::check_tracking(const Real p_Pa, const bool in_range, const BcuParams& p) {
    // Brake-chain tracking test: while the modelled pressure moves (steps above monitor_track_step_min_Pa, away
    // from the 0 / p_max limits by monitor_track_edge_Pa), the measured pressure must move with it. Leaky sums of
    // |model step| and of |measured step - model step|: a slow or stuck valve, or a frozen transducer, leaves most
    // of the model's movement unmatched (ratio -> 1; a healthy chain with the same eq. 11 model stays far below
    // monitor_track_ratio, transducer quantisation).
    const Real dm = p_model_Pa_ - prev_model_Pa_;
    const Real dmeas = p_Pa - p_last_good_Pa_;
    const Real lo_Pa = p.monitor_track_edge_Pa;
    const Real hi_Pa = p.pressure_max_Pa - p.monitor_track_edge_Pa;
    const bool interior = (p_model_Pa_ > lo_Pa) && (p_model_Pa_ < hi_Pa) && (prev_model_Pa_ > lo_Pa) &&
                          (prev_model_Pa_ < hi_Pa);
    const Real decay = 1.0f - clamp(p.tick_s / p.monitor_track_tau_s, 0.0f, 1.0f);
    track_move_Pa_ *= decay;
    track_err_Pa_ *= decay;
    if (in_range && interior && (abs_of(dm) > p.monitor_track_step_min_Pa)) {
        track_move_Pa_ += abs_of(dm);
        track_err_Pa_ += abs_of(dmeas - dm);
    }
    const bool untracked = (track_move_Pa_ > p.monitor_track_move_enough_Pa) &&
                           (track_err_Pa_ > (p.monitor_track_ratio * track_move_Pa_));
    track_ticks_ = count_run(untracked, track_ticks_, kTickRunMax);
    if (track_ticks_ >= p.monitor_track_ticks) {
        latch_chain(fault::kBrakeChain);
    }
    prev_model_Pa_ = p_model_Pa_;
    p_last_good_Pa_ = p_Pa;
}

void WheelMonitor::check_residual(const Real p_Pa, const BcuParams& p) {
    // Brake chain: measured pressure against the model of what the command should have produced.
    const Real residual = p_Pa - p_model_Pa_;
    residual_f_Pa_ += (p.tick_s / p.monitor_chain_tau_s) * (residual - residual_f_Pa_);
    residual_f_Pa_ = clamp(residual_f_Pa_, -limits::kPressureResidualMax_Pa, limits::kPressureResidualMax_Pa);
    const bool disagree = abs_of(residual_f_Pa_) > (p.monitor_chain_abs_Pa + (p.monitor_chain_rel * p_model_Pa_));
    chain_ticks_ = count_run(disagree, chain_ticks_, kTickRunMax);
    // At rest (the model within monitor_settled_band_Pa of the command for monitor_settled_ticks) eq. 11's
    // equilibrium is p = u and the model's transient error is gone (healthy residual < 0.03 MPa over the envelope),
    // so a much tighter band holds: a transducer failed low or stuck, or a stuck spool, at the low pressures of ice
    // and snow (~1 MPa) stays inside the transient band above and is found here.
    // A reading bit-identical for monitor_frozen_ticks away from the vent and from p_max (where the plant's return
    // pressure or the command range holds it) while the resting model has moved monitor_settled_frozen_Pa since
    // the reading last changed: the pressure a live transducer reads would have changed code (the model's steady
    // error is gone), so the valve (stuck) or the transducer (frozen) no longer answers. Against the model's own
    // movement, not the residual: a healthy reading with an offset follows it.
    rest_ticks_ = count_run(abs_of(cmd_Pa_ - p_model_Pa_) < p.monitor_settled_band_Pa, rest_ticks_, kTickRunMax);
    const bool interior = (p_model_Pa_ > p.monitor_track_edge_Pa) &&
                          (p_model_Pa_ < (p.pressure_max_Pa - p.monitor_track_edge_Pa));
    const bool frozen_moved = (frozen_ticks_ >= p.monitor_frozen_ticks) && interior &&
                              (abs_of(p_model_Pa_ - p_model_at_freeze_Pa_) > p.monitor_settled_frozen_Pa);
    const Real rest_band_Pa = p.monitor_settled_abs_Pa + (p.monitor_settled_rel * p_model_Pa_);
    const bool off_rest = (rest_ticks_ >= p.monitor_settled_ticks) &&
                          (frozen_moved || (abs_of(residual_f_Pa_) > rest_band_Pa));
    rest_bad_ticks_ = count_run(off_rest, rest_bad_ticks_, kTickRunMax);
    if ((chain_ticks_ >= p.monitor_chain_ticks) || (rest_bad_ticks_ >= p.monitor_chain_ticks)) {
        latch_chain(fault::kBrakeChain);
    }
}

Real WheelMonitor::check_pressure(const Real p_raw_Pa, const BcuParams& p) {
    step_servo_model(p);
    if (blank_ticks_ > 0U) {
        // Changeover: the automatic selector is still connecting the alternate supply, so the pressure cannot
        // follow the command yet; the model starts from what the piston set reads once the blank ends.
        --blank_ticks_;
        const Real p_Pa = clamp(finite_or(p_raw_Pa, 0.0f), 0.0f, p.pressure_max_Pa);
        p_model_Pa_ = p_Pa;
        dp_model_Pa_s_ = (p_Pa - p_last_good_Pa_) * inv_tick_1_s_;   // the valve's rate, as its readings move
        prev_model_Pa_ = p_Pa;
        p_last_good_Pa_ = p_Pa;
        return p_Pa;
    }
    const bool in_range = is_finite(p_raw_Pa) && (p_raw_Pa >= p.monitor_range_low_Pa) &&
                          (p_raw_Pa <= (p.monitor_range_high_ratio * p.pressure_max_Pa));
    const Real p_Pa = check_transducer(p_raw_Pa, in_range, p);
    check_tracking(p_Pa, in_range, p);
    check_residual(p_Pa, p);
    // Once the transducer or the chain is distrusted the observer is driven by the model: a stuck or frozen reading
    // would feed it a torque the brake does not apply.
    const bool distrusted = (faults_ & (fault::kTransducer | fault::kBrakeChain)) != 0U;
    return distrusted ? p_model_Pa_ : p_Pa;
}

WheelCheck WheelMonitor::check(const WheelSample& s, const Real v_ref_mps, const BcuParams& p) {
    WheelCheck out{0.0f, 0.0f, false};
    check_speed(s, v_ref_mps, p, out);
    out.pressure_Pa = check_pressure(s.pressure_raw_Pa, p);
    return out;
}

void WheelMonitor::command_written(const Real valve_cmd_Pa, const BcuParams& p) {
    cmd_Pa_ = clamp(valve_cmd_Pa, 0.0f, p.pressure_max_Pa);
}

}  // namespace bcu
