// Wheel protections and the reference-speed guard.
// - ReferenceGuard: the reference speed used for slip may not collapse when every wheel skids together (ice):
//   it never falls faster than a bounded deceleration, and during a collective skid it follows the last trusted
//   deceleration (A320 practice: fastest wheel with the deceleration limited). It never falls below the
//   fastest valid wheel.
// - Locked-wheel protection (737NG): on a pair (0-1, 2-3) the slower wheel is released when it turns at less
//   than locked_wheel_ratio of its partner, above locked_wheel_min_mps.
// - Spin-down / hydroplaning protection: a wheel far below the reference is released and re-applied only after
//   it has spun back up (below the antiskid cut-out, in the open loop, from a lower slip: lowspeed_spindown_slip).
// - No-spin-up monitor: a wheel that stays released without spinning up is declared failed.
#ifndef BCU_SUPERVISOR_PROTECTIONS_HPP
#define BCU_SUPERVISOR_PROTECTIONS_HPP

#include <cstdint>

#include "common/real.hpp"
#include "config/param_table.hpp"

namespace bcu {

struct ReferenceGuardConfig {
    Real tick_s;
    Real decel_max_mps2;        // the reference never falls faster
    Real hold_decel_max_mps2;   // cap of the deceleration held during a collective skid ...
    Real hold_decel_min_mps2;   // ... and its floor
    Real trusted_tau_s;         // filter of the trusted deceleration
};

class ReferenceGuard {
public:
    ReferenceGuard() = default;
    void configure(const ReferenceGuardConfig& c);
    void reset();
    // v_est: estimator output; fastest_valid_mps: fastest wheel with a valid sensor; collective_skid: every
    // valid braked wheel deep in slip; braking: brakes applied.
    Real update(Real v_est_mps, Real fastest_valid_mps, bool collective_skid, bool braking);
    Real speed_mps() const { return v_ref_mps_; }
    bool holding() const { return holding_; }

private:
    ReferenceGuardConfig c_{kDefaultParams.tick_s, kDefaultParams.ref_decel_max_mps2,
                            kDefaultParams.ref_hold_decel_mps2, kDefaultParams.ref_hold_decel_min_mps2,
                            kDefaultParams.ref_trusted_tau_s};
    Real v_ref_mps_{0.0f};
    Real decel_trusted_mps2_{0.0f};
    bool holding_{false};
};

struct ProtectionInputs {
    Real omega_rad_s;           // this wheel, validated
    Real partner_omega_rad_s;   // pair partner (negative when there is none or its sensor is invalid)
    Real slip;                  // against the reference speed
    Real v_ref_mps;
    bool antiskid_active;       // the wheel is under antiskid this tick
    bool starved;               // demand present but the command is (near) zero
    bool open_loop;             // below the antiskid cut-out: no slip law, the spin-down release is the only one
};

class WheelProtection {
public:
    WheelProtection() = default;
    void reset();
    // Returns true while the wheel must be held released. Thresholds: the locked_*, spindown_*, spinup_* and
    // antiskid_cutout_mps parameters of p.
    bool update(const ProtectionInputs& in, const BcuParams& p);
    bool locked_release() const { return locked_; }
    bool spindown_release() const { return spindown_; }
    bool no_spin_up() const { return no_spin_up_; }

private:
    bool locked_{false};
    bool spindown_{false};
    uint8_t spindown_ticks_{0U};
    Real released_s_{0.0f};
    Real omega_min_rad_s_{0.0f};
    bool no_spin_up_{false};
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_PROTECTIONS_HPP
