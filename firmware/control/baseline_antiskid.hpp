// Incumbent baseline antiskid for one wheel: a deceleration-threshold / pressure-bias-modulation (PBM) law of
// the Hydro-Aire Mark II/III family in digital form (control/BASELINE.md names the published scheme and how each
// threshold was chosen). It sees only what such a system sees: its wheel's speed (tooth estimator, validated by
// the supervisor's monitor), the wheel's velocity reference (control/baseline_reference.hpp), the measured
// brake pressure as torque, and the pilot / autobrake demand. Per tick:
//   skid onset   wheel deceleration past the threshold, or slip velocity (reference - wheel) past its threshold;
//   PBM level    the torque the wheel was found to take: at each skid onset it drops to a share of the applied
//                torque (skid-level memory), during the skid it integrates the excess slip velocity down, and
//                without skid it creeps up so that the next skid finds the new friction level;
//   transient    on top of the level, a release proportional to the excess slip velocity and a lead release
//                proportional to the deceleration past the threshold, so a deep skid is dumped before lock;
//   application  the command rises at most at the application rate (adaptive brake application), never above
//                the demand (antiskid only ever reduces it).
#ifndef BCU_CONTROL_BASELINE_ANTISKID_HPP
#define BCU_CONTROL_BASELINE_ANTISKID_HPP

#include "common/real.hpp"
#include "config/bcu_params.hpp"
#include "config/param_table.hpp"

namespace bcu {

struct BaselineConfig {
    Real decel_threshold_mps2;
    Real slip_velocity_mps;
    Real slip_ratio;
    Real learn_share;
    Real pbm_gain_1_m;
    Real creep_per_s;
    Real creep_accel_per_s2;
    Real transient_1_mps;
    Real lead_s2_m;
    Real apply_rate_Nm_s;
    Real decel_tau_s;
    Real level_floor_share;
    Real episode_memory_s;
    Real torque_max_Nm;
    Real dt_s;
};

// The baseline's thresholds from the parameter table (config/bcu_params.hpp, the bl_* entries).
BaselineConfig baseline_config(const BcuParams& p, Real torque_max_Nm);

struct BaselineInput {
    Real ref_speed_mps;    // this wheel's velocity reference (slope-limited wheel speed)
    Real wheel_speed_mps;  // this wheel, validated
    Real demand_Nm;        // pilot / autobrake demand
    Real applied_Nm;       // measured brake pressure x nominal brake gain
    bool entering;         // first antiskid tick after another wheel mode: command continuous from torque_now_Nm
    Real torque_now_Nm;    // torque commanded on the previous tick
};

class BaselineAntiskid {
public:
    BaselineAntiskid() = default;
    void configure(const BaselineConfig& c);
    Real update(const BaselineInput& in);
    // Slip velocity past which a skid is declared at this reference speed.
    Real slip_threshold_mps(Real ref_speed_mps) const;
    Real level_Nm() const { return level_Nm_; }
    Real decel_mps2() const { return decel_mps2_; }
    bool skidding() const { return skid_; }
    bool in_episode() const { return episode_; }

private:
    BaselineConfig c_{};
    Real lowpass_{kDefaultParams.tick_s / (kDefaultParams.bl_decel_tau_s + kDefaultParams.tick_s)};   // as configure() sets it
    Real level_Nm_{0.0f};
    Real cmd_Nm_{0.0f};
    Real prev_speed_mps_{0.0f};
    Real decel_mps2_{0.0f};
    Real since_skid_s_{0.0f};
    bool learned_{false};   // a skid has set the level since power-up
    bool skid_{false};      // a threshold is crossed this tick
    bool episode_{false};   // inside one skid (the level has learned from it)
};

}  // namespace bcu

#endif  // BCU_CONTROL_BASELINE_ANTISKID_HPP
