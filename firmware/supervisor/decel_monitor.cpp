#include "supervisor/decel_monitor.hpp"

#include "config/limits.hpp"

namespace bcu {

namespace {
constexpr Real kMassMin_kg = limits::kMassDivisorMin_kg;
constexpr uint32_t kCountMax = 100000U;  // saturation of the tick counters (far above any threshold's range)
}  // namespace

void DecelMonitor::configure(const BcuParams& p) { reset(p); }

void DecelMonitor::reset(const BcuParams& p) {
    have_prev_ = false;
    v_prev_mps_ = 0.0f;
    restart_windows(p);
    high_gain_ = 0.0f;
    decel_low_ = false;
    silent_mask_ = 0U;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        omega_prev_rad_s_[i] = 0.0f;
        silent_[i] = ReleasedWindow{0.0f, 0.0f, 0U};
        under_[i] = ReleasedWindow{0.0f, 0.0f, 0U};
        rolled_[i] = false;
    }
}

// The windows of both rules start again (not judging: braking off, too slow, the inputs not fresh); what they
// latched stays.
void DecelMonitor::restart_windows(const BcuParams& p) {
    achieved_f_mps2_ = 0.0f;
    expected_f_mps2_ = 0.0f;
    low_ticks_ = 0U;
    wheel_f_mps2_ = 0.0f;
    high_exp_f_mps2_ = 0.0f;
    high_window_ = 0U;
    high_settle_ = p.decel_high_settle_ticks;
    suspect_ = false;
    high_ticks_ = 0U;
    settle_ = p.decel_settle_ticks;
    restart_word();
}

void DecelMonitor::restart_word() {
    word_f_mps2_ = 0.0f;
    word_exp_f_mps2_ = 0.0f;
    word_window_ = 0U;
    word_ticks_ = 0U;
}

void DecelMonitor::update_decel(const DecelInputs& in, const bool fresh, const BcuParams& p) {
    const Real v = finite_or(in.v_ref_mps, 0.0f);
    const bool judge = fresh && in.judge && (v >= p.decel_judge_min_mps);
    if (!judge) {
        restart_windows(p);
        return;
    }
    const Real r = p.rolling_radius_m;
    Real force_N = 0.0f;
    Real wheel_drop_rad_s = 0.0f;   // sum over the wheels of omega_prev - omega
    bool steady = true;
    bool all_known = true;
    for (uint8_t i = 0U; (i < in.wheels) && (i < kMaxWheels); ++i) {
        const DecelWheel& w = in.wheel[i];
        const Real omega = finite_or(w.omega_rad_s, 0.0f);
        const Real torque = w.torque_known ? clamp(finite_or(w.torque_Nm, 0.0f), 0.0f, limits::kTorqueMax_Nm) : 0.0f;
        steady = steady && w.speed_valid && ((omega * r) > ((1.0f - p.decel_steady_slip) * v)) &&
                 (!w.torque_known || (torque >= p.decel_released_torque_Nm));
        // Eq. 1 of the wheel: J dw/dt = r F_x - T, so the tyre force is (T + J dw/dt) / r.
        const Real dw = (omega - omega_prev_rad_s_[i]) / p.tick_s;
        force_N += (torque + (p.wheel_inertia_kgm2 * dw)) / r;
        all_known = all_known && w.speed_valid && w.torque_known;
        wheel_drop_rad_s += omega_prev_rad_s_[i] - omega;
    }
    const Real expected = force_N / max_of(finite_or(in.mass_kg, 0.0f), kMassMin_kg);
    update_word(expected, all_known, in, p);
    // A skid, a release or a probe moves the reference by re-anchoring, not by deceleration: the window is frozen
    // through it and for decel_settle_ticks after.
    settle_ = steady ? ((settle_ > 0U) ? (settle_ - 1U) : 0U) : p.decel_settle_ticks;
    if (settle_ > 0U) {
        suspect_ = false;
        high_settle_ = p.decel_high_settle_ticks;
        return;
    }
    const Real achieved = (v_prev_mps_ - v) / p.tick_s;
    const Real k = clamp(p.tick_s / p.decel_window_s, 0.0f, 1.0f);
    // A braking aircraft does not speed up: a rise of the reference is a re-anchoring of the estimate (probe, free
    // wheel), not a deceleration, and counts as none (which can only over-state what the brakes achieve).
    achieved_f_mps2_ += k * (clamp(achieved, 0.0f, limits::kDecelFilteredMax_mps2) - achieved_f_mps2_);
    expected_f_mps2_ += k * (clamp(expected, -limits::kDecelFilteredMax_mps2, limits::kDecelFilteredMax_mps2) - expected_f_mps2_);
    const bool low = (expected_f_mps2_ >= p.decel_expected_min_mps2) &&
                     (achieved_f_mps2_ < (p.decel_ratio * expected_f_mps2_));
    low_ticks_ = low ? ((low_ticks_ < kCountMax) ? (low_ticks_ + 1U) : kCountMax) : 0U;
    if (low_ticks_ >= p.decel_low_ticks) {
        decel_low_ = true;
    }
    const Real n_ticks = ((in.wheels > 0U) ? static_cast<Real>(in.wheels) : 1.0f) * p.tick_s;
    // With the words the deceleration is measured (update_word): the wheels' window, which only asks the speed
    // estimate for an anchor, is the wheel-only unit's.
    if (in.word_ok && all_known) {
        suspect_ = false;
        return;
    }
    update_high(expected, (wheel_drop_rad_s * r) / n_ticks, in, p);
}

void DecelMonitor::update_high(const Real expected_mps2, const Real wheel_decel_mps2, const DecelInputs& in,
                               const BcuParams& p) {
    // Its own window (decel_window_s), frozen while any wheel is not under the PI law and for decel_settle_ticks
    // after: a skid handed to the NDI, and a friction step with it, moves the wheels' speeds by their slip, not
    // by the aircraft's deceleration. The first window after brake onset (the wheels spinning down to their slip)
    // is not judged either.
    high_settle_ = in.all_pi ? ((high_settle_ > 0U) ? (high_settle_ - 1U) : 0U) : p.decel_high_settle_ticks;
    if (high_settle_ > 0U) {
        suspect_ = false;
        return;
    }
    const Real k = clamp(p.tick_s / p.decel_window_s, 0.0f, 1.0f);
    high_exp_f_mps2_ += k * (clamp(expected_mps2, -limits::kDecelFilteredMax_mps2, limits::kDecelFilteredMax_mps2) - high_exp_f_mps2_);
    wheel_f_mps2_ += k * (clamp(wheel_decel_mps2, -limits::kDecelFilteredMax_mps2, limits::kDecelFilteredMax_mps2) - wheel_f_mps2_);
    high_window_ = (high_window_ < kCountMax) ? (high_window_ + 1U) : kCountMax;
    const Real braked_mps2 = wheel_f_mps2_ - clamp(finite_or(in.drag_mps2, 0.0f), 0.0f, limits::kDragDecelMax_mps2);
    // Beyond what the model (its multiple, once found) explains by decel_high_ratio for decel_high_ticks: the
    // speed estimate is asked for an anchor (suspect_, one tick), whose probe measures the multiple. The window
    // alone is no finding: slip changes of the wheels (onset, friction steps, the PI/NDI cycles of snow and ice)
    // move it past the ratio in healthy runs.
    const bool judged = (high_exp_f_mps2_ >= p.decel_high_expected_min_mps2) && (in.v_ref_mps >= p.decel_high_min_mps) &&
                        ((static_cast<Real>(high_window_) * p.tick_s) >= p.decel_window_s);
    const bool high = judged && (braked_mps2 > (p.decel_high_ratio * max_of(high_gain_, 1.0f) * high_exp_f_mps2_));
    high_ticks_ = high ? ((high_ticks_ < kCountMax) ? (high_ticks_ + 1U) : kCountMax) : 0U;
    suspect_ = high_ticks_ >= p.decel_high_ticks;
    high_ticks_ = suspect_ ? 0U : high_ticks_;
}

void DecelMonitor::update_word(const Real expected_mps2, const bool all_known, const DecelInputs& in,
                               const BcuParams& p) {
    if (!(in.word_ok && all_known)) {
        restart_word();
        return;
    }
    // Every input is bounded already: the word by its monitor (inertial_accel_max_mps2), the reversers' share by
    // theirs, the drag by k_d/m's bound and the tyre forces by the clamped torques and validated speeds; the
    // filters are convex combinations of them.
    const Real k = p.tick_s / p.decel_word_tau_s;   // <= 0.16: tick_s <= 7.8 ms, decel_word_tau_s >= 0.05 s
    word_f_mps2_ += k * ((in.word_decel_mps2 - in.drag_mps2) - word_f_mps2_);
    word_exp_f_mps2_ += k * (expected_mps2 - word_exp_f_mps2_);
    word_window_ = (word_window_ < kCountMax) ? (word_window_ + 1U) : kCountMax;
    const Real gain = max_of(high_gain_, 1.0f);
    const Real explained = gain * word_exp_f_mps2_;
    const Real share = (high_gain_ > 0.0f) ? limits::kGainRefineShare : (p.decel_word_ratio - 1.0f);
    // After a touchdown the wing still lifts until derotation and the spoilers: its induced drag, which eq. 43
    // does not model, is up to lift over L/D (70 % of the weight at L/D 10: 0.7 m/s^2).
    const Real excess_min = in.landed ? p.decel_word_landing_excess_mps2 : p.decel_word_excess_min_mps2;
    const bool judged = (word_exp_f_mps2_ >= p.decel_word_expected_min_mps2) &&
                        ((static_cast<Real>(word_window_) * p.tick_s) >= p.decel_word_tau_s);
    const bool high = judged && ((word_f_mps2_ - explained) >= max_of(share * explained, excess_min));
    word_ticks_ = high ? (word_ticks_ + 1U) : 0U;   // reset at decel_high_ticks (<= 10 000) below
    if (word_ticks_ >= p.decel_high_ticks) {
        raise_high(word_f_mps2_ / word_exp_f_mps2_, p);
        word_ticks_ = 0U;
    }
}

void DecelMonitor::raise_high(const Real multiple, const BcuParams& p) {
    high_gain_ = max_of(high_gain_, clamp(finite_or(multiple, 1.0f), 1.0f, p.decel_high_gain_max));
}

bool DecelMonitor::step_window(ReleasedWindow& w, const bool watch, const Real omega_rad_s,
                               const uint32_t restart_ticks, const Real time_s, const BcuParams& p) {
    if (!watch && (w.s <= 0.0f)) {
        // The healthy tick: no window running, so none to hold; it starts from this reading.
        w.min_rad_s = omega_rad_s;
        w.off_ticks = restart_ticks;
        return false;
    }
    // Not watched, or spinning up (a wheel, not a dead sensor): the window restarts from this reading.
    const bool off = !watch || ((omega_rad_s - w.min_rad_s) >= p.silent_spin_up_rad_s);
    w.off_ticks = off ? ((w.off_ticks < kCountMax) ? (w.off_ticks + 1U) : w.off_ticks) : 0U;
    if (w.off_ticks >= restart_ticks) {
        w.s = 0.0f;
        w.min_rad_s = omega_rad_s;
    } else if (!off) {
        w.s = min_of(w.s + p.tick_s, limits::kTimerMax_s);
        w.min_rad_s = min_of(w.min_rad_s, omega_rad_s);
    } else {
        // an odd tick off: the window holds
    }
    return w.s >= time_s;
}

void DecelMonitor::update_silent(const DecelInputs& in, const bool fresh, const BcuParams& p) {
    const Real v = finite_or(in.v_ref_mps, 0.0f);
    const Real r = p.rolling_radius_m;
    // The two fastest valid wheels: each wheel's fastest other is the first, or the second for the first itself.
    Real top_rad_s = 0.0f;
    Real second_rad_s = 0.0f;
    uint8_t top_i = kMaxWheels;
    for (uint8_t i = 0U; (i < in.wheels) && (i < kMaxWheels); ++i) {
        const Real omega = in.wheel[i].speed_valid ? finite_or(in.wheel[i].omega_rad_s, 0.0f) : 0.0f;
        if (omega > top_rad_s) {
            second_rad_s = top_rad_s;
            top_rad_s = omega;
            top_i = i;
        } else {
            second_rad_s = max_of(second_rad_s, omega);
        }
    }
    const bool active = fresh && in.judge && (v >= p.decel_judge_min_mps);
    for (uint8_t i = 0U; (i < in.wheels) && (i < kMaxWheels); ++i) {
        const DecelWheel& w = in.wheel[i];
        const Real omega = finite_or(w.omega_rad_s, 0.0f);
        const bool released = w.torque_known && (finite_or(w.torque_Nm, 0.0f) < p.decel_released_torque_Nm);
        const bool watch = active && w.speed_valid && released;
        const bool stopped = (omega * r) < ((1.0f - p.silent_slip) * v);
        const Real other_rad_s = (i == top_i) ? second_rad_s : top_rad_s;
        const bool under = omega < ((1.0f - p.silent_under_slip) * other_rad_s);
        // A wheel that has never come up to the others may never have been on the ground long enough to spin up
        // (a short first contact on a slippery half, then a bounce): its shortfall is not a sensor's. Forgotten
        // whenever the unit leaves its ground modes, so that the next landing's wheels are judged afresh.
        rolled_[i] = in.judge && (rolled_[i] || (w.speed_valid && !under && (other_rad_s > 0.0f)));
        const bool silent = step_window(silent_[i], watch && stopped, omega, 1U, p.silent_time_s, p);
        const bool low = step_window(under_[i], watch && under && rolled_[i], omega, p.silent_under_restart_ticks,
                                     p.silent_under_time_s, p);
        if (silent || low) {
            silent_mask_ = static_cast<uint8_t>(silent_mask_ | (1U << i));
        }
    }
}

void DecelMonitor::update(const DecelInputs& in, const BcuParams& p) {
    const bool fresh = have_prev_;
    update_decel(in, fresh, p);
    update_silent(in, fresh, p);
    have_prev_ = true;
    v_prev_mps_ = finite_or(in.v_ref_mps, 0.0f);
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        omega_prev_rad_s_[i] = (i < in.wheels) ? finite_or(in.wheel[i].omega_rad_s, 0.0f) : 0.0f;
    }
}

}  // namespace bcu
