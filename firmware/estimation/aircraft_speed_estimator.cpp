#include "estimation/aircraft_speed_estimator.hpp"

#include "config/limits.hpp"

namespace bcu {

namespace {
constexpr Real kSpeedMax_mps = kSpeedPlausibleMax_mps;
constexpr Real kKdOverMMax_1_m = limits::kDragOverMassMax_1_m;
constexpr Real kSumPsiLimit_Nm = limits::kGripSumMax_Nm;
constexpr Real kDecelMax_mps2 = limits::kAircraftDecelMax_mps2;
}  // namespace

void AircraftSpeedEstimator::configure(const Real tick_s, const Real rolling_radius_m, const Real kd_window_s,
                                       const Real speed_min_mps, const SpeedAnchorConfig& anchors) {
    a_ = anchors;
    tick_s_ = clamp(tick_s, limits::kTickMin_s, limits::kTickMax_s);
    radius_m_ = clamp(rolling_radius_m, limits::kRadiusMin_m, limits::kRadiusMax_m);
    speed_min_mps_ = clamp(speed_min_mps, limits::kSpeedFloorMin_mps, limits::kSpeedFloorMax_mps);
    const Real n = clamp(kd_window_s / tick_s_, 2.0f, static_cast<Real>(kWindowMax));
    window_len_ = static_cast<uint8_t>(n);
    reset();
}

void AircraftSpeedEstimator::reset() {
    window_fill_ = 0U;
    window_head_ = 0U;
    for (uint8_t i = 0U; i < kWindowMax; ++i) {
        window_mps_[i] = 0.0f;
    }
    v_hat_mps_ = 0.0f;
    kd_over_m_1_m_ = 0.0f;
    grip_scale_ = 1.0f;
    scale_var_ = (a_.scale_prior_sigma * a_.scale_prior_sigma);
    discard_window();
    anchor_requested_ = false;
    gate_armed_ = false;
    refused_ = false;
    last_error_mps_ = 0.0f;
    spinup_level_ = false;
    landing_ticks_ = 0U;
    landing_stop_ = false;
    bias_mps2_ = 0.0f;
    bias_var_ = 0.0f;
    inertial_ok_ = false;
    inertial_bias_mps2_ = 0.0f;
    word_sigma_mps2_ = a_.inertial_drift_sigma_mps2;
    innovation_mps2_ = 0.0f;
    linear_anchor_mps_ = -1.0f;
}

void AircraftSpeedEstimator::set_aircraft_motion(const AircraftMotion& m) {
    const bool usable = m.inertial_usable;
    const Real along_accel_mps2 = m.along_accel_mps2;
    reverse_mps2_ = clamp(finite_or(m.reverse_decel_mps2, 0.0f), 0.0f, kDecelMax_mps2);
    if (inertial_ok_ && !usable) {
        trusted_wheels_changed();   // back on eq. 43: its scale and residual have not been judged lately
        innovation_mps2_ = 0.0f;
        // Only a positive residual is physical (reverse thrust, spoiler drag); a negative one is a grip-model
        // error (bus weight, brake gain) that is a share of the grip, not a constant: held, it would lift v_hat
        // on ice where the grip term vanishes.
        bias_mps2_ = max_of(bias_mps2_, 0.0f);
    }
    word_levelled_ = word_levelled_ && usable;
    inertial_ok_ = usable;
    accel_mps2_ = usable ? clamp(along_accel_mps2, -kDecelMax_mps2, kDecelMax_mps2) : 0.0f;
}

Real AircraftSpeedEstimator::inertial_drop_mps(const Real grip_drop_mps, const Real drag_drop_mps, const Real mass_kg) {
    // The word measures the aircraft; v_hat is in the wheels' nominal-radius units: the wheels read 1 / ratio of
    // the ground speed, the loaded radius over the nominal (1 / ratio to first order: the ratio is within 1 +- 0.05).
    const Real frame = 2.0f - radius_ratio(mass_kg);
    const Real measured_mps2 = (inertial_bias_mps2_ - accel_mps2_) * frame;   // deceleration, positive
    if (landing_stop_) {
        // The residual eq. 43 lacks is what the word measures beyond the grip and drag terms: filtered at the
        // innovation's time constant, so the fallback inherits the reverse thrust and spoiler drag of the moment.
        const Real lacked_mps2 = measured_mps2 - ((grip_drop_mps + drag_drop_mps) / tick_s_) - reverse_mps2_;
        const Real k = clamp(tick_s_ / a_.inertial_tau_s, 0.0f, 1.0f);
        bias_mps2_ = clamp(bias_mps2_ + (k * (lacked_mps2 - bias_mps2_)), -a_.bias_max_mps2, a_.bias_max_mps2);
    }
    return measured_mps2 * tick_s_;
}

void AircraftSpeedEstimator::judge_word(const Real correction_mps, const Real window_s) {
    // The anchors' correction over the window since the previous anchor, as a rate: what the integrated word was
    // off by (a correction down: v_hat was high, the word reads high). Over at least inertial_window_s, so that
    // one anchor's noise over a short window is not taken for a bias.
    const Real span_s = max_of(window_s, a_.inertial_window_s);
    innovation_mps2_ = clamp(-correction_mps / span_s, -kDecelMax_mps2, kDecelMax_mps2);
    const Real b = inertial_bias_mps2_ + (a_.inertial_bias_gain * innovation_mps2_);
    inertial_bias_mps2_ = clamp(b, -a_.inertial_bias_max_mps2, a_.inertial_bias_max_mps2);
    const Real left_mps2 = clamp(1.0f - a_.inertial_bias_gain, 0.0f, 1.0f) * word_sigma_mps2_;
    word_sigma_mps2_ = min_of(max_of(left_mps2, a_.anchor_noise_mps / span_s), a_.inertial_drift_sigma_mps2);
}

void AircraftSpeedEstimator::update_free_rolling(const Real fastest_wheel_speed_mps) {
    const Real v = clamp(fastest_wheel_speed_mps, 0.0f, kSpeedMax_mps);
    window_mps_[window_head_] = v;
    window_head_ = static_cast<uint8_t>((window_head_ + 1U) % window_len_);
    if (window_fill_ < window_len_) {
        ++window_fill_;
    }
    v_hat_mps_ = v;
}

Real AircraftSpeedEstimator::window_decel_mps2() const {
    // Least-squares slope of the window samples against time (oldest first). The sample times are centred, so any
    // constant may be taken off the speeds without changing the slope: the oldest sample, close to all of them,
    // keeps the products small (no cancellation) and spares a pass for the mean. Sum (k - mean_k)^2 over
    // k = 0..n-1 is n (n^2 - 1) / 12.
    if (window_fill_ < 3U) {
        return 0.0f;
    }
    const uint8_t n = window_fill_;
    uint8_t idx = (window_fill_ < window_len_) ? 0U : window_head_;
    const Real v_ref = window_mps_[idx];
    const Real mean_k = 0.5f * static_cast<Real>(n - 1U);
    Real sxy = 0.0f;
    for (uint8_t k = 0U; k < n; ++k) {
        sxy += (static_cast<Real>(k) - mean_k) * (window_mps_[idx] - v_ref);
        idx = (static_cast<uint8_t>(idx + 1U) < window_len_) ? static_cast<uint8_t>(idx + 1U) : static_cast<uint8_t>(0U);
    }
    const Real nf = static_cast<Real>(n);
    const Real sxx = (nf * ((nf * nf) - 1.0f)) / 12.0f;   // >= 2 for n >= 3
    const Real slope_mps_per_tick = sxy / sxx;
    return -slope_mps_per_tick / tick_s_;
}

void AircraftSpeedEstimator::start_braking(const Real landing_window_s, const Real drag_prior_1_m) {
    const bool after_touchdown = landing_window_s > 0.0f;
    // Eq. 46: k_d / m = (free-rolling deceleration) / v0^2; negative or implausible values are bounded.
    const Real v0 = max_of(v_hat_mps_, speed_min_mps_);
    const Real floor_1_m = after_touchdown ? clamp(drag_prior_1_m, 0.0f, kKdOverMMax_1_m) : 0.0f;
    kd_over_m_1_m_ = clamp(window_decel_mps2() / (v0 * v0), floor_1_m, kKdOverMMax_1_m);
    spinup_level_ = after_touchdown;
    landing_stop_ = after_touchdown && (a_.bias_sigma_mps2 > 0.0f);
    bias_mps2_ = 0.0f;
    bias_var_ = a_.bias_sigma_mps2 * a_.bias_sigma_mps2;
    landing_ticks_ = static_cast<uint32_t>(clamp(landing_window_s, 0.0f, limits::kLandingWindowMax_s) / tick_s_);
    word_levelled_ = false;
    discard_window();
    anchor_requested_ = false;   // a change before braking: the stop's first probe anchors anyway
    // Nor is the level known yet (a touchdown's spin-up), unless the inertial word carries it: the spin-up gave it,
    // the word's drift bounds its error since, and a wheel braked then released in a bounce, rolling in the air at
    // its slipping speed, passes every free-rolling test but the gate (it set v_hat 30 % low).
    gate_armed_ = after_touchdown && inertial_ok_;
    refused_ = false;
    last_error_mps_ = 0.0f;
}

void AircraftSpeedEstimator::update_braking(const Real sum_psi_Nm, const Real mass_kg,
                                            const Real fastest_wheel_speed_mps, const Real free_wheel_speed_mps) {
    const Real m = clamp(mass_kg, limits::kMassMin_kg, limits::kMassMax_kg);
    const Real psi = clamp(sum_psi_Nm, -kSumPsiLimit_Nm, kSumPsiLimit_Nm);
    // Eq. 43: v_dot = -(k_d/m) v^2 - c sum(Psi_i) / (r m), one explicit step per tick (eq. 44).
    const Real grip_drop_mps = (grip_scale_ * psi * tick_s_) / (radius_m_ * m);
    const Real drag_drop_mps = kd_over_m_1_m_ * v_hat_mps_ * v_hat_mps_ * tick_s_;
    const Real max_drop_mps = kDecelMax_mps2 * tick_s_;
    const Real bias_drop_mps = (bias_mps2_ + reverse_mps2_) * tick_s_;   // 0 but on a landing
    const Real drop_mps = inertial_ok_ ? inertial_drop_mps(grip_drop_mps, drag_drop_mps, m)
                                       : (grip_drop_mps + drag_drop_mps + bias_drop_mps);
    Real v_next = v_hat_mps_ - clamp(drop_mps, -max_drop_mps, max_drop_mps);
    if (landing_stop_ || inertial_ok_) {
        grow_bias_spread();
    }
    anchor_drop_mps_ = clamp(anchor_drop_mps_ + grip_drop_mps, -kSpeedMax_mps, kSpeedMax_mps);
    // Anchors: a speed the aircraft certainly has (a free-rolling wheel) or at least has (the fastest wheel).
    const Real predicted_mps = v_next;
    const Real fastest = clamp(fastest_wheel_speed_mps, 0.0f, kSpeedMax_mps);
    Real anchor_error_mps = 0.0f;   // v_hat - free-rolling anchor: > 0 when the model under-predicted the deceleration
    bool free_anchor = false;
    v_next = max_of((free_wheel_speed_mps <= 0.0f) ? pulled_to_linear_anchor(v_next) : v_next, fastest);
    if (free_wheel_speed_mps > 0.0f) {
        // The braking force m a moves load to the nose gear: the main tyres deflect less and roll on a larger
        // radius, so the probed wheel's r omega (nominal r) reads low by that share.
        const Real force_N = clamp(m * ((grip_drop_mps + drag_drop_mps) / tick_s_), 0.0f, m * kDecelMax_mps2);
        const Real radius_share = clamp(a_.radius_share_per_N * force_N, 0.0f, limits::kRadiusShareMax);
        const Real v_free = clamp(free_wheel_speed_mps, 0.0f, kSpeedMax_mps) * ((1.0f + a_.free_wheel_slip) + radius_share);
        // A free wheel never reads above the aircraft, but one still slipping reads below it, and passes for free
        // on ice, where its grip is below the free share of the grip it showed on dry. A low anchor far outside
        // what the estimate can have drifted by is such a wheel; after a change of the trusted wheels the model
        // itself is in doubt, and every anchor is taken.
        const Real error_mps = v_next - v_free;
        const bool implausible = anchor_implausible(error_mps);
        refused_ = refused_ || implausible;
        if (!implausible) {
            last_error_mps_ = episode_ ? last_error_mps_ : error_mps;
            anchor_error_mps = error_mps;
            free_anchor = true;
            anchor_requested_ = false;
            gate_armed_ = true;
            v_next -= a_.free_wheel_gain * anchor_error_mps;
        }
    } else if (refused_) {
        // Refused once, not twice: the estimate may be the one that is wrong. The next probe is asked for at once
        // and its anchor taken whatever it reads.
        refused_ = false;
        gate_armed_ = false;
        anchor_requested_ = true;
    } else {
        // no free-rolling wheel
    }
    track_anchor_episode(free_anchor, anchor_error_mps, v_next - predicted_mps);
    if (landing_ticks_ > 0U) {
        level_spin_up(predicted_mps, fastest, free_anchor, max_drop_mps);
    }
    v_hat_mps_ = clamp(v_next, 0.0f, kSpeedMax_mps);
    scale_var_ = min_of(scale_var_ + ((a_.scale_drift_sigma * a_.scale_drift_sigma) * tick_s_), (a_.scale_prior_sigma * a_.scale_prior_sigma));
}

Real AircraftSpeedEstimator::pulled_to_linear_anchor(const Real v_mps) const {
    // A slow pull, not an anchor: the wheel's modelled slip errs by up to half of itself, so the estimate settles
    // within that of the wheel, and the comparison windows and learnt terms go on untouched. Not while v_hat rides
    // the spin-up.
    if ((linear_anchor_mps_ <= 0.0f) || spinup_level_) {
        return v_mps;
    }
    const Real k = clamp(tick_s_ / a_.linear_tau_s, 0.0f, 1.0f);
    return v_mps + (k * (clamp(linear_anchor_mps_, 0.0f, kSpeedMax_mps) - v_mps));
}

void AircraftSpeedEstimator::grow_bias_spread() {
    window_time_s_ = min_of(window_time_s_ + tick_s_, limits::kLandingWindowMax_s);
    if (!landing_stop_) {
        return;   // the window's time only: the word's drift grows with it (anchor_wanted)
    }
    bias_var_ = min_of(bias_var_ + ((a_.bias_drift_mps2 * a_.bias_drift_mps2) * tick_s_),
                       a_.bias_sigma_mps2 * a_.bias_sigma_mps2);
}

void AircraftSpeedEstimator::level_spin_up(const Real predicted_mps, const Real fastest_mps, const bool free_anchor,
                                           const Real max_drop_mps) {
    // After a touchdown, while the wheels still spin up or roll free in a bounce (an unbraked wheel in the air
    // passes for a free-rolling anchor), v_hat rides the fastest wheel and the window starts after it, until the
    // braked wheels' slip takes the fastest one clearly below the prediction. Within the landing window a later
    // lift by a braked wheel faster than any deceleration error can build up in one tick is the same: a wheel
    // that spun up again on touching down after the bounce, not a model error to learn from.
    spinup_level_ = spinup_level_ && (fastest_mps > (predicted_mps - a_.anchor_noise_mps));
    if (spinup_level_ || (!free_anchor && ((fastest_mps - predicted_mps) > max_drop_mps))) {
        discard_window();
    }
    landing_ticks_ = landing_ticks_ - 1U;
}

bool AircraftSpeedEstimator::anchor_implausible(const Real error_mps) const {
    // With the inertial word the estimate's likely error is small and known: a wheel that still slips on ice
    // reads far below it and is refused once (the next probe is taken, whatever it reads).
    const Real gate = inertial_ok_ ? a_.inertial_gate_sigmas : a_.gate_sigmas;
    return (gate > 0.0f) && gate_armed_ && !anchor_requested_ && (error_mps > 0.0f) &&
           beyond_likely_error(error_mps, gate);
}

bool AircraftSpeedEstimator::beyond_likely_error(const Real error_mps, const Real sigmas) const {
    // The error the estimate may have built up since the last anchor: the scale spread over the predicted drop
    // (the word's drift over the time, with the inertial word), the anchor's own noise, the fastest-wheel bound's
    // lifts, and what the last anchor had to correct.
    const Real d = anchor_drop_mps_;
    const Real drift_mps = word_sigma_mps2_ * window_time_s_;
    const Real model_sq = inertial_ok_ ? (drift_mps * drift_mps) : (scale_var_ * d * d);
    const Real lift = max_of(window_corr_mps_, 0.0f);
    const Real likely_sq = model_sq + (a_.anchor_noise_mps * a_.anchor_noise_mps) + (lift * lift) +
                           (last_error_mps_ * last_error_mps_);
    return (error_mps * error_mps) > ((sigmas * sigmas) * likely_sq);
}

void AircraftSpeedEstimator::track_anchor_episode(const bool free_anchor, const Real anchor_error_mps,
                                                  const Real corr_mps) {
    // Learn the grip scale over a window between free-rolling anchors: the speed drop the model predicted over it,
    // against what the anchors moved v_hat by in it, so c_true / c = (D - corr) / D. The window's corrections
    // are the fastest-wheel bound's lifts (a braked wheel slips: it says the aircraft is at least that fast, and
    // closes nothing) and the whole episode of the free-rolling anchor that closes it (a probed wheel reads
    // free-rolling while it still spins up the last of its slip: the first anchored tick alone sees a fraction
    // of the error). Were the bound's lifts taken as consistent anchors, v_hat riding a slipping wheel (a low
    // brake gain on dry) would restart the window each tick: nothing learnt, no probe asked for. corr_mps is
    // zero on a tick without an anchor (v_hat is then the prediction).
    if (episode_) {
        if (free_anchor) {
            episode_corr_mps_ = clamp(episode_corr_mps_ + corr_mps, -kSpeedMax_mps, kSpeedMax_mps);
            anchor_drop_mps_ = 0.0f;
            return;
        }
        episode_ = false;
        if (inertial_ok_) {
            // The word measured the deceleration, not eq. 43. The first anchor of the stop sets the level the
            // word is integrated from (v0 was the fastest wheel, the end of a spin-up): it says nothing of the word.
            if (word_levelled_) {
                judge_word(episode_corr_mps_, episode_time_s_);
            }
            word_levelled_ = true;
            return;
        }
        if (landing_stop_) {
            learn_bias(episode_corr_mps_, episode_time_s_);
            return;
        }
        // The first anchor of a stop teaches the scale too: with the first probe probe_first_s after onset the
        // load transfer of brake application (a step in the loaded rolling radius, so in r omega) is complete and
        // small beside anchor_noise_mps; taken as a level only, it left the scale at its prior spread and the
        // estimate asked for a second probe at once (estimation/DESIGN.md, "The grip scale").
        learn_scale(episode_drop_mps_, episode_corr_mps_);
    }
    const Real window_corr_mps = clamp(window_corr_mps_ + corr_mps, -kSpeedMax_mps, kSpeedMax_mps);
    const bool judged = (anchor_drop_mps_ > a_.anchor_min_drop_mps) ||
                        ((landing_stop_ || inertial_ok_) && (window_time_s_ >= a_.bias_window_s));
    if (free_anchor && judged) {
        episode_ = true;
        episode_drop_mps_ = anchor_drop_mps_;
        episode_corr_mps_ = window_corr_mps;
        episode_time_s_ = window_time_s_;
        anchor_drop_mps_ = 0.0f;
        window_corr_mps_ = 0.0f;
        window_time_s_ = 0.0f;
    } else if (free_anchor && (abs_of(anchor_error_mps) < a_.anchor_settled_mps)) {
        anchor_drop_mps_ = 0.0f;   // consistent anchor: restart the comparison window from here
        window_corr_mps_ = 0.0f;
        window_time_s_ = 0.0f;
    } else {
        window_corr_mps_ = window_corr_mps;
    }
}

void AircraftSpeedEstimator::learn_scale(const Real drop_mps, const Real correction_mps) {
    // Scalar Kalman update of the scale: the measurement's spread is the anchor noise over the drop it spans.
    const Real d = max_of(drop_mps, a_.anchor_min_drop_mps);
    const Real ratio = clamp((d - correction_mps) / d, a_.ratio_min, a_.ratio_max);
    const Real noise = a_.anchor_noise_mps / d;
    const Real meas_var = noise * noise;
    const Real gain = scale_var_ / (scale_var_ + meas_var);
    grip_scale_ = clamp(grip_scale_ * (1.0f + (gain * (ratio - 1.0f))), a_.scale_min, a_.scale_max);
    scale_var_ = max_of((scale_var_ * meas_var) / (scale_var_ + meas_var), (a_.scale_sigma_min * a_.scale_sigma_min));
}

void AircraftSpeedEstimator::learn_bias(const Real correction_mps, const Real window_s) {
    // The deceleration the model lacked over the window (a correction down: v_hat was high, b too small), weighed
    // against the anchor's noise spread over the window.
    const Real t = max_of(window_s, a_.bias_window_s);
    const Real rate_mps2 = -correction_mps / t;
    const Real noise = a_.anchor_noise_mps / t;
    const Real gain = bias_var_ / (bias_var_ + (noise * noise));
    bias_mps2_ = clamp(bias_mps2_ + (gain * rate_mps2), -a_.bias_max_mps2, a_.bias_max_mps2);
    bias_var_ = (bias_var_ * (noise * noise)) / (bias_var_ + (noise * noise));
}

void AircraftSpeedEstimator::discard_window() {
    anchor_drop_mps_ = 0.0f;
    window_corr_mps_ = 0.0f;
    window_time_s_ = 0.0f;
    episode_ = false;
}

void AircraftSpeedEstimator::trusted_wheels_changed() {
    discard_window();
    anchor_requested_ = true;
    gate_armed_ = false;
}

void AircraftSpeedEstimator::brake_gain_rescaled(const Real ratio) {
    // The grip moments now come ratio times larger from the same pressures: the scale learnt on the old ones
    // (which held part of that ratio) is divided by it. v_hat has drifted while the nominal gain drove it, and
    // nothing in the scale's spread says so: as after a change of the trusted wheels, an anchor is wanted.
    grip_scale_ = clamp(grip_scale_ / clamp(ratio, limits::kRatioStepMin, limits::kRatioStepMax), a_.scale_min, a_.scale_max);
    scale_var_ = a_.scale_prior_sigma * a_.scale_prior_sigma;
    trusted_wheels_changed();
}

bool AircraftSpeedEstimator::anchor_wanted(const Real error_budget_mps) const {
    // Standard deviation of the speed error the scale uncertainty has built up since the last anchor, against the
    // budget (squared: no square root in the tick).
    const Real d = anchor_drop_mps_;
    // Or the fastest-wheel bound has lifted v_hat by more than the budget since the last free-rolling anchor:
    // evidence of at least that much model error, while the truth lies higher by the slip of a braked wheel.
    // On a landing, the residual's spread over the time since the last anchor too.
    const Real t = window_time_s_;
    const Real drift_mps = word_sigma_mps2_ * t;
    const Real var_mps2 = inertial_ok_ ? (drift_mps * drift_mps)
                                       : ((scale_var_ * d * d) + (landing_stop_ ? (bias_var_ * t * t) : 0.0f));
    return anchor_requested_ || (window_corr_mps_ > error_budget_mps) ||
           (var_mps2 > (error_budget_mps * error_budget_mps));
}

Real AircraftSpeedEstimator::radius_ratio(const Real mass_kg) const {
    const Real share = a_.radius_share_per_kg * (finite_or(mass_kg, a_.radius_reference_mass_kg) - a_.radius_reference_mass_kg);
    return 1.0f - clamp(share, -limits::kRadiusShareMax, limits::kRadiusShareMax);
}

Real AircraftSpeedEstimator::ground_speed_mps(const Real mass_kg) const {
    return clamp(v_hat_mps_ * radius_ratio(mass_kg), 0.0f, kSpeedMax_mps);
}

Real slip_estimate(const Real wheel_speed_mps, const Real v_hat_mps, const Real speed_min_mps) {
    const Real v = finite_or(v_hat_mps, 0.0f);
    // Below the minimum speed (standstill, or no speed reading yet) the slip is undefined: report none.
    if (!(v >= speed_min_mps)) {
        return 0.0f;
    }
    const Real w = finite_or(wheel_speed_mps, 0.0f);
    return clamp(1.0f - (w / v), 0.0f, 1.0f);
}

}  // namespace bcu
