#include "supervisor/autobrake.hpp"

#include "config/limits.hpp"

#include "supervisor/transition_table.hpp"

namespace bcu {

namespace {

constexpr uint32_t kGuardSelectorOff = 1U << 0U;
constexpr uint32_t kGuardSelectorOn = 1U << 1U;
constexpr uint32_t kGuardPedal = 1U << 2U;          // pedal override
constexpr uint32_t kGuardUnitDegraded = 1U << 3U;   // no antiskid: autobrake not available
constexpr uint32_t kGuardActivate = 1U << 4U;       // arming rule of the selected level met
constexpr uint32_t kGuardLevelChanged = 1U << 5U;   // selector moved to another level while armed/active
constexpr uint32_t kGuardLiftOff = 1U << 6U;

constexpr Transition<AutobrakeState> kTable[] = {
    {AutobrakeState::kArmed, kGuardSelectorOff, AutobrakeState::kOff},
    {AutobrakeState::kActive, kGuardSelectorOff, AutobrakeState::kOff},
    {AutobrakeState::kDisarmed, kGuardSelectorOff, AutobrakeState::kOff},
    {AutobrakeState::kOff, kGuardSelectorOn, AutobrakeState::kArmed},
    {AutobrakeState::kArmed, kGuardPedal | kGuardUnitDegraded | kGuardLevelChanged, AutobrakeState::kDisarmed},
    {AutobrakeState::kActive, kGuardPedal | kGuardUnitDegraded | kGuardLevelChanged | kGuardLiftOff,
     AutobrakeState::kDisarmed},
    {AutobrakeState::kArmed, kGuardActivate, AutobrakeState::kActive},
};

bool is_landing_level(const AutobrakeSelect s) {
    return (s == AutobrakeSelect::kLo) || (s == AutobrakeSelect::kMed) || (s == AutobrakeSelect::kMax);
}

bool is_valid_level(const AutobrakeSelect s) { return is_landing_level(s) || (s == AutobrakeSelect::kRto); }

}  // namespace

void Autobrake::configure(const AutobrakeConfig& c) {
    c_ = c;
    c_.tick_s = clamp(c.tick_s, limits::kTickMin_s, limits::kTickMax_s);
    c_.decel_filter_s = clamp(c.decel_filter_s, c_.tick_s, limits::kTimeConstantMax_s);
    reset();
}

void Autobrake::reset() {
    state_ = AutobrakeState::kOff;
    level_ = AutobrakeSelect::kOff;
    v_prev_mps_ = 0.0f;
    have_prev_ = false;
    decel_mps2_ = 0.0f;
    target_ramp_mps2_ = 0.0f;
    integral_Nm_ = 0.0f;
    demand_Nm_ = 0.0f;
}

uint32_t Autobrake::evaluate_guards(const AutobrakeInputs& in) const {
    const bool on_ground = (in.mode == BrakeMode::kGround) || (in.mode == BrakeMode::kLowSpeed);
    const bool selected = is_valid_level(in.selector);
    bool activate = false;
    if (in.mode == BrakeMode::kGround) {
        if (level_ == AutobrakeSelect::kRto) {
            activate = in.rto_trigger;
        } else if (level_ == AutobrakeSelect::kLo) {
            activate = in.time_in_mode_s >= c_.lo_delay_s;
        } else if (level_ == AutobrakeSelect::kMed) {
            activate = in.time_in_mode_s >= c_.med_delay_s;
        } else {
            activate = level_ == AutobrakeSelect::kMax;
        }
    }
    uint32_t g = 0U;
    g |= selected ? kGuardSelectorOn : kGuardSelectorOff;
    g |= (in.pedal_max_01 > c_.disarm_pedal_01) ? kGuardPedal : 0U;
    g |= (in.mode == BrakeMode::kDegraded) ? kGuardUnitDegraded : 0U;
    g |= activate ? kGuardActivate : 0U;
    g |= (selected && (in.selector != level_)) ? kGuardLevelChanged : 0U;
    g |= ((state_ == AutobrakeState::kActive) && !on_ground) ? kGuardLiftOff : 0U;
    return g;
}

Real Autobrake::control(const AutobrakeInputs& in) {
    // Measured deceleration: the inertial reference's word where the aircraft has one (A320 practice), else the
    // first-order filtered backward difference of the reference speed. A step of the reference (the estimate
    // re-anchoring on a probed or spun-up wheel) is bounded to twice the largest target per sample, symmetrically:
    // a one-sided bound would rectify the tooth-quantisation noise into a bias.
    const Real v = clamp(in.v_ref_mps, 0.0f, kSpeedPlausibleMax_mps);
    const Real raw_max = 2.0f * max_of(c_.lo_decel_mps2, c_.med_decel_mps2);
    const Real diff_mps2 = have_prev_ ? ((v_prev_mps_ - v) / c_.tick_s) : 0.0f;
    const Real raw = clamp(in.motion.inertial_usable ? -in.motion.along_accel_mps2 : diff_mps2, -raw_max, raw_max);
    v_prev_mps_ = v;
    have_prev_ = true;
    const Real a = c_.tick_s / c_.decel_filter_s;
    decel_mps2_ = clamp(decel_mps2_ + (a * (raw - decel_mps2_)), -raw_max, raw_max);
    if (state_ != AutobrakeState::kActive) {
        target_ramp_mps2_ = 0.0f;
        integral_Nm_ = 0.0f;
        demand_Nm_ = 0.0f;
        return 0.0f;
    }
    if ((level_ == AutobrakeSelect::kMax) || (level_ == AutobrakeSelect::kRto)) {
        return in.torque_max_Nm;   // full demand: the antiskid limits it
    }
    const Real target = (level_ == AutobrakeSelect::kLo) ? c_.lo_decel_mps2 : c_.med_decel_mps2;
    // Torque per wheel that gives a deceleration a: a m r / n (drag and brake-gain errors left to the integral).
    const Real n = static_cast<Real>((in.wheels < 1U) ? 1U : in.wheels);
    const Real nm_per_mps2 = clamp(in.mass_kg, limits::kMassMin_kg, limits::kMassMax_kg) * clamp(in.radius_m, limits::kRadiusMin_m, limits::kRadiusMax_m) / n;
    // The reversers' share, where the engines tell it, is taken off the brakes' demand at once: their deploy and
    // their stow at 70 kt change the deceleration by up to 2.7 m/s^2 within a second or two, faster than the loop
    // follows.
    const Real reverse_mps2 = clamp(finite_or(in.motion.reverse_decel_mps2, 0.0f), 0.0f, raw_max);
    if (target_ramp_mps2_ <= 0.0f) {
        // Activation: drag, spoilers and reverse already decelerate the aircraft; the brakes supply the rest, so
        // the integral starts at minus that share instead of learning it through an overshoot of the target.
        integral_Nm_ = -nm_per_mps2 * clamp(decel_mps2_ - reverse_mps2, 0.0f, target);
    }
    target_ramp_mps2_ = min_of(target_ramp_mps2_ + (c_.jerk_mps3 * c_.tick_s), target);
    const Real err = target_ramp_mps2_ - decel_mps2_;
    // Conditional integration: while the antiskid holds a wheel below the demand, more demand cannot give more
    // deceleration, and an integral wound up on ice would overshoot the target when the friction returns. Nor
    // does it wind down past the brakes' whole feed-forward (the target less the reversers' known share): no
    // demand can go below zero, and with the reverse thrust alone above the target (80 kN on a light aircraft) an
    // integral wound down to minus the torque limit left the brakes off for 3 s after the reversers stowed, the
    // deceleration at a tenth of the target.
    const bool wind_up = in.limited && (err > 0.0f);
    const Real step_Nm = wind_up ? 0.0f : (nm_per_mps2 * c_.decel_ki_1_s * err * c_.tick_s);
    const Real floor_Nm = min_of(nm_per_mps2 * clamp(target - reverse_mps2, 0.0f, target), in.torque_max_Nm);
    integral_Nm_ = clamp(integral_Nm_ + step_Nm, -floor_Nm, in.torque_max_Nm);
    const Real u = clamp((nm_per_mps2 * ((target_ramp_mps2_ - reverse_mps2) + (c_.decel_kp * err))) + integral_Nm_,
                         0.0f, in.torque_max_Nm);
    // Jerk limit (passenger comfort, LANDING.md): the demand moves no faster than the torque that changes the
    // deceleration at jerk_mps3, whatever the loop asks (a probe or a speed-estimate step cannot kick it).
    const Real slew_Nm = nm_per_mps2 * c_.jerk_mps3 * c_.tick_s;
    demand_Nm_ = clamp(u, demand_Nm_ - slew_Nm, demand_Nm_ + slew_Nm);
    return demand_Nm_;
}

Real Autobrake::update(const AutobrakeInputs& in) {
    const uint32_t guards = evaluate_guards(in);
    if (take_transition(kTable, guards, state_)) {
        if (state_ == AutobrakeState::kArmed) {
            level_ = in.selector;
        } else if (state_ == AutobrakeState::kOff) {
            level_ = AutobrakeSelect::kOff;
        } else {
            // level kept while active or disarmed
        }
    }
    return control(in);
}

}  // namespace bcu
