// NDI release law of the unstable region (eq. 37) with K(v) = Gamma v, and the transition operator of eq. 39
// that blends from the torque commanded at the switch to Psi_hat, so the command is continuous at t_k.
#ifndef BCU_CONTROL_NDI_RELEASE_HPP
#define BCU_CONTROL_NDI_RELEASE_HPP

#include "common/real.hpp"
#include "config/param_table.hpp"

namespace bcu {

class NdiRelease {
public:
    NdiRelease() = default;
    // gamma_Nm_per_m: Gamma [Nm / (m/s) / s]; transition_tau_s: time constant of T(c, s); dump_slip: see update.
    // dump_decel_mps2: a wheel falling behind the aircraft faster than this (slip rate x v) is a friction drop (a
    // dry-to-ice step): the brake is dumped at once rather than at dump_slip, as the servo valve then needs its
    // whole vent time before the wheel can spin up (0: off).
    void configure(Real gamma_Nm_per_m, Real transition_tau_s, Real dump_slip, Real dump_decel_mps2, Real torque_max_Nm,
                   Real dt_s);
    // slip_before_switch: lambda_hat of the tick before the switch (< 0: none), so that the entry tick itself can
    // see a friction drop; at a dry-to-ice step one tick of vent time decides whether the wheel reaches lock.
    void start(Real torque_at_switch_Nm, Real slip_before_switch);
    Real transition_decay() const { return blend_decay_; }   // per tick, of the eq. 39 operator
    bool dumped() const { return dumped_; }
    // u = T(u(t_k), Psi_hat) - Gamma v (t - t_k)   (eq. 39)
    // Eq. 39 rests on |Psi_hat - Psi| staying bounded (eq. 30). A wheel spinning down towards lock breaks that
    // premise: no tooth edges arrive and the brake holds it still, so the ESO's Psi_hat converges to the brake
    // torque itself and the law would hold the lock. Past dump_slip the command is dumped
    // to 0 and stays there for the rest of this NDI interval (the PI takes over from 0 at lambda_c: continuous).
    Real update(Real psi_hat_Nm, Real speed_mps, Real torque_limit_Nm, Real slip_hat);
    Real output_Nm() const { return u_Nm_; }
    // The wheel fell behind the aircraft faster than dump_decel_mps2 from slip_before to slip over one tick.
    bool friction_drop(Real slip_before, Real slip, Real speed_mps) const;

private:
    Real gamma_Nm_per_m_{kDefaultParams.ndi_gamma_Nm_per_m};
    Real blend_decay_{0.0f};       // per-tick factor of the transition weight: exp(-dt / tau), set by configure()
    Real torque_max_Nm_{kDefaultParams.brake_gain_Nm_per_Pa * kDefaultParams.pressure_max_Pa};
    Real dt_s_{kDefaultParams.tick_s};
    Real u_k_Nm_{0.0f};
    Real blend_{1.0f};             // weight of u(t_k) in T(c, s) = blend c + (1 - blend) s
    Real elapsed_s_{0.0f};
    Real u_Nm_{0.0f};
    Real dump_slip_{kDefaultParams.ndi_dump_slip};
    bool dumped_{false};
    Real dump_decel_per_tick_mps_{0.0f};   // 0: off
    Real prev_slip_{-1.0f};          // < 0: none yet in this interval
};

}  // namespace bcu

#endif  // BCU_CONTROL_NDI_RELEASE_HPP
