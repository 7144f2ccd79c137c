#include "supervisor/mode_machine.hpp"

#include "config/limits.hpp"

#include "supervisor/transition_table.hpp"

namespace bcu {

namespace {

// Guard bits evaluated once per tick.
constexpr uint32_t kGuardUnitFault = 1U << 0U;
constexpr uint32_t kGuardTestPassGround = 1U << 1U;
constexpr uint32_t kGuardTestPassAir = 1U << 2U;
constexpr uint32_t kGuardTouchdownSeen = 1U << 3U;   // weight on wheels or a wheel spinning
constexpr uint32_t kGuardTouchdownDone = 1U << 4U;   // spin-up delay or ground delay (weight or wheels) expired
constexpr uint32_t kGuardBounce = 1U << 6U;          // weight off for the lift-off delay at a flying speed, and
                                                     // no wheel spinning
constexpr uint32_t kGuardBelowCutout = 1U << 7U;
constexpr uint32_t kGuardAboveCutout = 1U << 8U;     // above cut-out + hysteresis

// Rows are scanned in order; the first match wins, so a unit fault always takes priority.
// The ground modes leave for kAir only when weight is off AND no wheel spins (kGuardBounce): a light touchdown
// that has spun the wheels up but not yet compressed the struts entered kGround through the spin-up, and a
// weight-only lift-off guard would throw it back to kAir every tick (air -> touchdown -> ground -> air ...).
// kDegraded has no outgoing row: the reversion is latched until the next power-up.
constexpr Transition<BrakeMode> kTable[] = {
    {BrakeMode::kPowerUpTest, kGuardUnitFault, BrakeMode::kDegraded},
    {BrakeMode::kPowerUpTest, kGuardTestPassGround, BrakeMode::kGround},
    {BrakeMode::kPowerUpTest, kGuardTestPassAir, BrakeMode::kAir},
    {BrakeMode::kAir, kGuardUnitFault, BrakeMode::kDegraded},
    {BrakeMode::kAir, kGuardTouchdownSeen, BrakeMode::kTouchdown},
    {BrakeMode::kTouchdown, kGuardUnitFault, BrakeMode::kDegraded},
    {BrakeMode::kTouchdown, kGuardTouchdownDone, BrakeMode::kGround},
    {BrakeMode::kTouchdown, kGuardBounce, BrakeMode::kAir},
    {BrakeMode::kGround, kGuardUnitFault, BrakeMode::kDegraded},
    {BrakeMode::kGround, kGuardBounce, BrakeMode::kAir},
    {BrakeMode::kGround, kGuardBelowCutout, BrakeMode::kLowSpeed},
    {BrakeMode::kLowSpeed, kGuardUnitFault, BrakeMode::kDegraded},
    {BrakeMode::kLowSpeed, kGuardBounce, BrakeMode::kAir},
    {BrakeMode::kLowSpeed, kGuardAboveCutout, BrakeMode::kGround},
};

// A wheel gaining less than this over spinup_settle_s has spun up (tooth quantisation is ~0.01 m/s at 70 m/s).
constexpr Real kSpinUpStep_mps = 0.5f;

Real count_up(const bool condition, const Real timer_s, const Real dt_s) {
    return condition ? min_of(timer_s + dt_s, limits::kTimerMax_s) : 0.0f;
}

}  // namespace

void ModeMachine::configure(const ModeConfig& c) {
    c_ = c;
    c_.tick_s = clamp(c.tick_s, limits::kTickMin_s, limits::kTickMax_s);
    reset();
}

void ModeMachine::reset() {
    mode_ = BrakeMode::kPowerUpTest;
    entered_ = false;
    time_in_mode_s_ = 0.0f;
    wow_s_ = 0.0f;
    no_wow_s_ = 0.0f;
    spun_up_s_ = 0.0f;
    landed_ = false;
    wow_seen_ = false;
    spinning_s_ = 0.0f;
    spin_peak_mps_ = 0.0f;
    settled_s_ = 0.0f;
    track_mps_ = 0.0f;
    judged_ = false;
}

bool ModeMachine::rolling_with_aircraft(const ModeInputs& in, const Real fastest_mps, const bool spinning) {
    if (!(in.motion.inertial_usable && spinning)) {
        track_mps_ = fastest_mps;
        judged_ = false;
        return false;
    }
    // The wheel's speed predicted from the word, pulled to the wheel at contact_tau_s: a wheel that does not
    // decelerate with the aircraft runs contact_tau_s times the mismatch ahead of it.
    const Real a = clamp(finite_or(in.motion.along_accel_mps2, 0.0f), -kGravity_mps2, kGravity_mps2);
    const Real k = clamp(c_.tick_s / c_.contact_tau_s, 0.0f, 1.0f);
    track_mps_ = track_mps_ + (a * c_.tick_s) + (k * (fastest_mps - track_mps_));
    judged_ = -a >= c_.contact_decel_min_mps2;
    return judged_ && (abs_of(fastest_mps - track_mps_) < c_.contact_tol_mps);
}

bool ModeMachine::touchdown_done(const ModeInputs& in, const Real fastest_mps, const bool spinning, const bool rolling) {
    const bool wow = in.weight_on_wheels;
    // The votes of the struts and the wheels (mode_machine.hpp). Their timers count in kAir and kTouchdown only:
    // a ground mode is left for kAir with weight off and no wheel spinning, which restarts them.
    wow_s_ = count_up(wow, wow_s_, c_.tick_s);
    spun_up_s_ = count_up(fastest_mps >= c_.spinup_full_mps, spun_up_s_, c_.tick_s);
    spinning_s_ = count_up(spinning, spinning_s_, c_.tick_s);
    const bool gained = fastest_mps > (spin_peak_mps_ + kSpinUpStep_mps);
    spin_peak_mps_ = gained ? fastest_mps : spin_peak_mps_;
    wow_seen_ = wow_seen_ || wow;   // cleared in kAir (update)
    // Once the struts have said weight on wheels, the spin-up counts as over only while they still say so: in a
    // bounce the wheels stop gaining because they are in the air, part spun up, not because they reached the
    // aircraft's speed. Or, with the inertial word, while the wheel decelerates with the aircraft: a heavy
    // aircraft back on its wheels after a bounce, the wing still lifting, need not compress its struts to the
    // discrete's threshold again.
    settled_s_ = count_up(!gained && (wow || !wow_seen_ || rolling), settled_s_, c_.tick_s);
    const bool spun_up = (spun_up_s_ >= c_.spinup_delay_s) && (wow_seen_ || (spun_up_s_ >= c_.spinup_alone_s));
    // The wheels alone: spinning for ground_delay_s, and with the word rolling with the aircraft too (a short
    // contact spins them part way, and they keep that speed in the air while the aircraft floats).
    const bool wheels_down = spun_up || ((spinning_s_ >= c_.ground_delay_s) && (rolling || !in.motion.inertial_usable));
    // A light aircraft hopping on its extended struts: the wheels spinning this long are on the ground; where the
    // word can tell (the aircraft decelerating at contact_decel_min_mps2 or more), only once they roll with it
    // (on ice they spin up for 5-20 s).
    const bool rolling_long = (spinning_s_ >= (c_.ground_delay_s + c_.spinup_alone_s)) && (rolling || !judged_);
    return (wheels_down && (settled_s_ >= c_.spinup_settle_s)) || rolling_long || (wow_s_ >= c_.ground_delay_s);
}

uint32_t ModeMachine::evaluate_guards(const ModeInputs& in) {
    const Real fastest = finite_or(in.fastest_wheel_mps, 0.0f);
    const Real v_ref = finite_or(in.v_ref_mps, 0.0f);
    no_wow_s_ = count_up(!in.weight_on_wheels, no_wow_s_, c_.tick_s);
    const bool spinning = fastest >= c_.spinup_detect_mps;
    const bool lift_off = (no_wow_s_ >= c_.liftoff_delay_s) && (v_ref >= c_.liftoff_min_mps);
    const bool touching = (mode_ == BrakeMode::kAir) || (mode_ == BrakeMode::kTouchdown);

    uint32_t g = 0U;
    g |= in.unit_fault ? kGuardUnitFault : 0U;
    g |= (in.test_done && in.weight_on_wheels) ? kGuardTestPassGround : 0U;
    g |= (in.test_done && !in.weight_on_wheels) ? kGuardTestPassAir : 0U;
    // In the air the wheels stand still: any turning is a contact, long before the 5 m/s of spinning (a light
    // aircraft on ice, its struts extended, reaches that 1-2.6 s after contact).
    const Real seen_mps = (c_.touchdown_seen_mps > 0.0f) ? c_.touchdown_seen_mps : c_.spinup_detect_mps;
    g |= (in.weight_on_wheels || (fastest >= seen_mps)) ? kGuardTouchdownSeen : 0U;
    const bool rolling = touching && rolling_with_aircraft(in, fastest, spinning);
    g |= (touching && touchdown_done(in, fastest, spinning, rolling)) ? kGuardTouchdownDone : 0U;
    g |= (lift_off && !spinning) ? kGuardBounce : 0U;
    g |= (v_ref < c_.cutout_mps) ? kGuardBelowCutout : 0U;
    g |= (v_ref > (c_.cutout_mps + c_.cutout_hyst_mps)) ? kGuardAboveCutout : 0U;
    return g;
}

BrakeMode ModeMachine::update(const ModeInputs& in) {
    const uint32_t guards = evaluate_guards(in);
    const BrakeMode before = mode_;
    entered_ = take_transition(kTable, guards, mode_);
    landed_ = (mode_ != BrakeMode::kAir) && (landed_ || ((before == BrakeMode::kTouchdown) && (mode_ == BrakeMode::kGround)));
    if (mode_ == BrakeMode::kAir) {
        // Airborne: the next touchdown's votes start afresh (a wheel spinning down in the air gains nothing).
        wow_seen_ = false;
        spin_peak_mps_ = finite_or(in.fastest_wheel_mps, 0.0f);
    }
    if (entered_) {
        time_in_mode_s_ = 0.0f;
    } else {
        time_in_mode_s_ = min_of(time_in_mode_s_ + c_.tick_s, limits::kTimerMax_s);
    }
    return mode_;
}

}  // namespace bcu
