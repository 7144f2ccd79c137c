// Gain-scheduled PI slip controller of the stable region: K_p(v) of eq. 23, K_i(lambda, v) of eq. 27 with the
// eq. 24 fit of gamma, alpha from eq. 29, in the torque-continuous form of eq. 38. Integrator protected
// against windup by clamping it so the command stays in [0, T_max].
#ifndef BCU_CONTROL_SLIP_PI_HPP
#define BCU_CONTROL_SLIP_PI_HPP

#include "common/real.hpp"
#include "config/param_table.hpp"

namespace bcu {

struct SlipPiGains {
    Real kp_Nm;        // per unit slip
    Real ki_Nm_s;      // per unit slip per second
};

class SlipPi {
public:
    SlipPi() = default;
    void configure(Real alpha_1_s, Real gamma0_Nm, Real gamma1_Nm, Real inertia_kgm2, Real radius_m,
                   Real torque_max_Nm, Real dt_s);
    // Eq. 23 and eq. 27; gamma(lambda) of eq. 24 is floored at 0, where eq. 27's premise gamma(lambda_c) ~ 0
    // holds, so K_i never turns negative past the fit's zero crossing (a negative K_i would integrate away from lambda_c).
    // grip_scale: gamma = r F_z dmu/dlambda (eq. 9) scales with the load and the friction level; the eq. 24 fit is
    // the dry curve (BcuParams::fit_peak_grip_Nm). The caller passes the wheel's grip level relative to that curve's peak grip
    // moment, so that on a wet runway K_i is not a multiple of what eq. 20b asks for.
    SlipPiGains gains(Real slip, Real speed_mps, Real grip_scale) const;
    // Start of a PI interval at t_k (eq. 38): u(t_k) is the torque then commanded.
    void start(Real torque_at_switch_Nm);
    // The same, with eq. 38's u(t_k) replaced by a transition operator like eq. 39's: from the torque commanded at
    // t_k towards hold_Nm, the weight of u(t_k) decaying by blend_decay per tick. The command stays continuous.
    void start_towards(Real torque_at_switch_Nm, Real hold_Nm, Real blend_decay);
    // torque_limit_Nm: the demanded torque; the slip controller only ever reduces the demand.
    Real update(Real slip_setpoint, Real slip, Real speed_mps, Real torque_limit_Nm, Real grip_scale);
    Real output_Nm() const { return u_Nm_; }

private:
    Real alpha_1_s_{kDefaultParams.pi_alpha_1_s};
    Real gamma0_Nm_{kDefaultParams.gamma0_Nm};
    Real gamma1_Nm_{kDefaultParams.gamma1_Nm};
    Real j_over_r_{kDefaultParams.wheel_inertia_kgm2 / kDefaultParams.rolling_radius_m};
    Real torque_max_Nm_{kDefaultParams.brake_gain_Nm_per_Pa * kDefaultParams.pressure_max_Pa};
    Real dt_s_{kDefaultParams.tick_s};
    Real u_k_Nm_{0.0f};
    Real hold_Nm_{0.0f};          // where the transition leads u(t_k); u(t_k) itself after start()
    Real blend_decay_{1.0f};      // per-tick factor of u(t_k) - hold_Nm
    Real integral_Nm_{0.0f};
    Real u_Nm_{0.0f};
};

}  // namespace bcu

#endif  // BCU_CONTROL_SLIP_PI_HPP
