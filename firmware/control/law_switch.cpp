#include "control/law_switch.hpp"

namespace bcu {

void LawSwitch::configure(const SlipPi& pi_template, const NdiRelease& ndi_template, const Real exit_grip_share) {
    pi_ = pi_template;
    ndi_ = ndi_template;
    exit_grip_share_ = clamp(exit_grip_share, 0.0f, 1.0f);
    engage(0.0f);
}

void LawSwitch::engage(const Real torque_now_Nm) {
    law_ = ActiveLaw::kPiLaw;
    pi_.start(torque_now_Nm);
    u_Nm_ = pi_.output_Nm();
    last_slip_hat_ = -1.0f;
}

Real LawSwitch::update(const SlipControlInput& in) {
    const Real h = clamp(in.hysteresis_slip, 0.0f, 0.5f);
    // A friction drop goes to the NDI (and its dump) at once, past the setpoint, without waiting for the band;
    // judged only on a PI tick inside the band (the NDI judges its own ticks).
    const bool pi_law = (law_ == ActiveLaw::kPiLaw);
    const bool past_band = pi_law && (in.slip_hat >= (in.slip_setpoint + h));
    const bool drop = pi_law && !past_band && (last_slip_hat_ >= 0.0f) && (in.slip_hat > in.slip_setpoint) &&
                      ndi_.friction_drop(last_slip_hat_, in.slip_hat, in.speed_mps);
    if (past_band || drop) {
        law_ = ActiveLaw::kNdiLaw;
        ndi_.start(u_Nm_, last_slip_hat_);
    } else if ((law_ == ActiveLaw::kNdiLaw) && (in.slip_hat <= in.slip_setpoint)) {
        // The release has been driven past the peak's flat top by the valve lag: the torque it commands when the slip
        // is back at lambda_c is well below the grip there, and the wheel would spin up through the rising side.
        law_ = ActiveLaw::kPiLaw;
        const Real lift_Nm = exit_grip_share_ * max_of(finite_or(in.psi_hat_Nm, 0.0f) - u_Nm_, 0.0f);
        pi_.start_towards(u_Nm_, u_Nm_ + lift_Nm, ndi_.transition_decay());
    } else {
        // stay in the current law
    }
    if (law_ == ActiveLaw::kNdiLaw) {
        u_Nm_ = ndi_.update(in.psi_hat_Nm, in.speed_mps, in.torque_limit_Nm, in.slip_hat);
    } else {
        u_Nm_ = pi_.update(in.slip_setpoint, in.slip_hat, in.speed_mps, in.torque_limit_Nm, in.grip_scale);
    }
    last_slip_hat_ = in.slip_hat;
    return u_Nm_;
}

}  // namespace bcu
