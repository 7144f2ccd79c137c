// Hysteretic switch between the PI (stable region) and NDI (beyond the peak) laws, section 3.3 / Figure 7:
// PI -> NDI when lambda_hat >= lambda_c + h_lambda, NDI -> PI when lambda_hat <= lambda_c. At each switch the
// incoming law starts from the torque commanded at that instant, so the command is continuous.
#ifndef BCU_CONTROL_LAW_SWITCH_HPP
#define BCU_CONTROL_LAW_SWITCH_HPP

#include "common/bcu_types.hpp"
#include "common/real.hpp"
#include "control/ndi_release.hpp"
#include "control/slip_pi.hpp"

namespace bcu {

struct SlipControlInput {
    Real slip_setpoint;
    Real slip_hat;
    Real speed_mps;     // aircraft-speed estimate, for the scheduling of eqs. 23, 27, 37
    Real psi_hat_Nm;
    Real torque_limit_Nm;   // demanded torque: the slip controller limits it, never exceeds it
    Real hysteresis_slip;   // h_lambda of section 3.3 (the setpoint supervisor scales it with lambda_c)
    Real grip_scale;        // wheel grip level / the eq. 24 fit curve's peak grip (see SlipPi::gains)
};

class LawSwitch {
public:
    LawSwitch() = default;
    // exit_grip_share: at NDI -> PI the PI's u(t_k) is led from the NDI's command towards this share of the way up
    // to Psi_hat (never down), over the NDI's eq. 39 transition time.
    void configure(const SlipPi& pi_template, const NdiRelease& ndi_template, Real exit_grip_share);
    // Hands the wheel to the slip controller, continuing from the torque commanded now (bumpless).
    void engage(Real torque_now_Nm);
    Real update(const SlipControlInput& in);
    ActiveLaw law() const { return law_; }
    // Under the NDI with the brake dumped (past dump_slip or on a friction drop): the wheel is released, not rolling.
    bool dumped() const { return (law_ == ActiveLaw::kNdiLaw) && ndi_.dumped(); }
    Real output_Nm() const { return u_Nm_; }

private:
    SlipPi pi_{};
    NdiRelease ndi_{};
    ActiveLaw law_{ActiveLaw::kPiLaw};
    Real u_Nm_{0.0f};
    Real exit_grip_share_{0.0f};
    Real last_slip_hat_{-1.0f};   // lambda_hat of the previous tick under this switch (< 0: none since engage)
};

}  // namespace bcu

#endif  // BCU_CONTROL_LAW_SWITCH_HPP
