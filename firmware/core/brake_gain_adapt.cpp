// The torque model takes the brake gain the supervisor found (decel_monitor.hpp, brakes too strong).
//
// Every torque the core handles is pressure x torque_per_pa_. With the nominal gain on brakes that give q times
// more torque per pascal, the momentum-balance grip moments read 1/q of the grip, the speed estimate (eq. 43)
// falls q times slower than the aircraft and drifts high, the slip estimate reads high (eq. 45), and the PI, whose
// gains (eqs. 23, 27) are torque per unit slip, reaches the wheel with q times its design gain: the wheels are
// held at a fraction of their grip while the estimate believes them at the setpoint. Taking q into the model
// restores all of them at once. The switch is bumpless: every torque state the core holds is multiplied by q, so
// the commanded pressures do not step; the ESO and the trusted grip moment re-converge within their own time
// constants (eq. 41, grip_trust_tau_s).
#include "core/bcu_core.hpp"

namespace bcu {

void BcuCore::adapt_brake_gain(const BrakeMonitorRecord& monitors) {
    // The speed estimate's anchors measure the same: its learnt grip scale is the unit's brake gain (times the bus
    // weight's error) over the model's. Past decel_high_scale, outside the healthy envelope, it is the finding;
    // but only while every wheel is trusted: a wheel fault (missing teeth, a transducer failed low) corrupts the
    // grip sum the scale was learnt on before its monitor found it.
    // And only after the wheels' window has asked for an anchor since braking began (or since the last step):
    // a wheel reading low (missing teeth) passes for a free-rolling anchor below the aircraft and teaches the
    // scale high with no wheel decelerating faster than the model explains.
    if (monitors.gain_suspect) {
        speed_.request_anchor();
        gain_suspected_ = true;
    }
    const Real c = speed_.grip_scale();
    const bool all_trusted = trusted_now_ == static_cast<uint8_t>((1U << n_wheels_) - 1U);
    // The supervisor's multiple only ever rises; q is this step of it.
    Real target = monitors.gain_ratio;
    if (gain_suspected_ && all_trusted && (c >= p_.decel_high_scale)) {
        gain_suspected_ = false;
        target = supervisor_.report_brake_gain_high(gain_ratio_ * c, p_);
    }
    if (!(target > gain_ratio_)) {
        return;
    }
    const Real q = target / gain_ratio_;
    gain_ratio_ = target;
    torque_per_pa_ = p_.brake_gain_Nm_per_Pa * target;
    for (uint8_t i = 0U; i < n_wheels_; ++i) {
        WheelChannel& w = wheel_[i];
        w.torque_cmd_Nm = clamp(w.torque_cmd_Nm * q, 0.0f, torque_max_Nm_);
        w.torque_applied_Nm *= q;
        w.grip_peak_Nm *= q;
        w.grip_seen_Nm *= q;
        w.probe_resume_Nm *= q;
        psi_wheel_Nm_[i] *= q;
        if (w.mode == WheelMode::kAntiskid) {
            w.control.engage(w.torque_cmd_Nm);
        }
    }
    speed_.brake_gain_rescaled(q);
}

}  // namespace bcu
