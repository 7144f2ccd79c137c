// Grip moment of one wheel from its momentum balance over a tick (eq. 2: J omega' = Psi - T_b):
//   Psi_k = T_k + J (omega_k - omega_{k-1}) / dt
// with the applied torque T (measured pressure x nominal gain) and the measured wheel speed. Summed over the
// braked wheels it drives the aircraft-speed estimate (eq. 43): unlike the ESO estimate it has no observer lag,
// so torque transients do not leave a lasting offset in v_hat (eq. 44 integrates any lag).
// A locked or deeply skidding wheel breaks the balance (the brake holds the wheel still, J omega' = 0 while
// Psi < T_b, and no tooth edges arrive); its grip moment is then held at the last value
// trusted before the skid.
#ifndef BCU_ESTIMATION_GRIP_MOMENTUM_HPP
#define BCU_ESTIMATION_GRIP_MOMENTUM_HPP

#include "common/real.hpp"
#include "config/param_table.hpp"

namespace bcu {

class GripMomentum {
public:
    GripMomentum() = default;
    void configure(Real inertia_kgm2, Real dt_s, Real psi_limit_Nm, Real trust_tau_s);
    void start(Real omega_meas_rad_s);
    // One tick. skidding: the wheel's slip estimate says the balance cannot be trusted (deep slip or lock).
    Real update(Real torque_applied_Nm, Real omega_meas_rad_s, bool skidding);
    Real psi_Nm() const { return psi_Nm_; }
    Real trusted_psi_Nm() const { return trusted_Nm_; }

private:
    Real inertia_kgm2_{kDefaultParams.wheel_inertia_kgm2};
    Real dt_s_{kDefaultParams.tick_s};
    Real skid_min_Nm_{0.0f};     // least balance seen in the present skid
    Real psi_limit_Nm_{0.0f};    // set by configure()
    Real trust_gain_{kDefaultParams.tick_s / kDefaultParams.grip_trust_tau_s};   // dt / tau of the trusted value
    Real prev_omega_rad_s_{0.0f};
    Real psi_Nm_{0.0f};
    Real trusted_Nm_{0.0f};
};

}  // namespace bcu

#endif  // BCU_ESTIMATION_GRIP_MOMENTUM_HPP
