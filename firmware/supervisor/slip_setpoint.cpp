#include "supervisor/slip_setpoint.hpp"

#include "config/limits.hpp"

namespace bcu {

void SlipSetpoint::configure(const SlipSetpointConfig& c, const Real dt_s) {
    c_.min_slip = clamp(c.min_slip, limits::kSetpointFloorMin, 0.5f);
    c_.max_slip = clamp(c.max_slip, c_.min_slip, 0.5f);
    c_.initial = clamp(c.initial, c_.min_slip, c_.max_slip);
    c_.tau_s = clamp(c.tau_s, limits::kTimeConstantMin_s, limits::kTimeConstantMax_s);
    c_.creep_per_s = clamp(c.creep_per_s, 0.0f, 1.0f);
    c_.backoff_factor = clamp(c.backoff_factor, limits::kSetpointShareMin, 1.0f);
    c_.hysteresis_max = clamp(c.hysteresis_max, 0.0f, limits::kHysteresisMax);
    c_.hysteresis_ratio = clamp(c.hysteresis_ratio, 0.0f, 2.0f);
    c_.ceiling_ratio = clamp(c.ceiling_ratio, limits::kSetpointShareMin, 1.0f);
    c_.ceiling_relax_per_s = clamp(c.ceiling_relax_per_s, 0.0f, 1.0f);
    c_.resume_settle_s = clamp(c.resume_settle_s, 0.0f, limits::kSettleMax_s);
    c_.step_up_ratio = clamp(c.step_up_ratio, 1.0f, limits::kStepUpRatioMax);
    c_.step_up_creep_per_s = clamp(c.step_up_creep_per_s, 0.0f, 1.0f);
    c_.resume_target_share = clamp(c.resume_target_share, limits::kSetpointShareMin, 1.0f);
    c_.onset_backoff = clamp(c.onset_backoff, limits::kSetpointShareMin, 1.0f);
    dt_s_ = clamp(dt_s, limits::kTickMin_s, limits::kTickMax_s);
    // Forward-Euler first-order lag; dt / tau <= 1 keeps it monotone.
    approach_per_tick_ = clamp(dt_s_ / c_.tau_s, 0.0f, 1.0f);
    start();
}

void SlipSetpoint::start() {
    target_ = c_.initial;
    value_ = 0.0f;
    ceiling_ = c_.max_slip;
    since_resume_s_ = c_.resume_settle_s + 1.0f;
    skid_pending_ = false;
    reseeking_ = false;
    skid_grip_Nm_ = 0.0f;
    onset_ = true;
}

void SlipSetpoint::resume_from(const Real slip) {
    // Re-approached from below a slightly lowered target: the torque comes back at once but the setpoint lags
    // it, and a re-approach to the old target, at the peak, overshoots into a skid and a PI/NDI cycle.
    target_ = max_of(c_.min_slip, c_.resume_target_share * target_);
    value_ = clamp(slip, 0.0f, target_);
    since_resume_s_ = 0.0f;
    onset_ = false;
}

void SlipSetpoint::observe_switch(const bool entered_ndi) {
    skid_pending_ = entered_ndi && (since_resume_s_ > c_.resume_settle_s);
    since_resume_s_ = min_of(since_resume_s_ + dt_s_, c_.resume_settle_s + 1.0f);
}

Real SlipSetpoint::hysteresis() const {
    // While lambda_c re-approaches its target after a probe the peak has not moved: the band stays that of the
    // target, or the re-application would be handed to NDI as soon as the slip outruns the approach.
    const Real base = (since_resume_s_ <= c_.resume_settle_s) ? max_of(value_, target_) : value_;
    return min_of(c_.hysteresis_max, c_.hysteresis_ratio * base);
}

Real SlipSetpoint::update(const Real grip_Nm) {
    const Real grip = finite_or(grip_Nm, 0.0f);
    if (!skid_pending_ && (skid_grip_Nm_ > 0.0f) && (grip > (c_.step_up_ratio * skid_grip_Nm_))) {
        // Friction step-up (ice or snow patch ends on a dry strip): the ceiling and backed-off target belong to the
        // slippery surface; re-seek the peak at the faster creep until the next skid marks it.
        ceiling_ = c_.max_slip;
        reseeking_ = true;
        skid_grip_Nm_ = 0.0f;
    }
    if (skid_pending_) {
        skid_grip_Nm_ = max_of(grip, 0.0f);
        reseeking_ = false;
        const Real skid_setpoint = min_of(target_, value_);
        ceiling_ = max_of(c_.min_slip, skid_setpoint * c_.ceiling_ratio);
        // A skid while the torque still builds from zero is as often the servo lag's overshoot as a peak below
        // lambda_c: cut less, and let a second skid cut the full factor.
        const Real backoff = onset_ ? c_.onset_backoff : c_.backoff_factor;
        onset_ = false;
        target_ = max_of(c_.min_slip, skid_setpoint * backoff);
        value_ = min_of(value_, target_);
    } else {
        ceiling_ = min_of(ceiling_ + (c_.ceiling_relax_per_s * dt_s_), c_.max_slip);
        const Real creep = reseeking_ ? c_.step_up_creep_per_s : c_.creep_per_s;
        target_ = min_of(target_ + (creep * dt_s_), max_of(ceiling_, target_));
    }
    value_ = clamp(value_ + ((target_ - value_) * approach_per_tick_), 0.0f, target_);
    return value_;
}

}  // namespace bcu
