#include "control/baseline_antiskid.hpp"

#include "config/limits.hpp"

namespace bcu {

namespace {
// The creep clock stops here (the level is at the full brake long before; no unbounded state).
constexpr Real kCreepClock_s = limits::kBaselineCreepClockMax_s;
}  // namespace

BaselineConfig baseline_config(const BcuParams& p, const Real torque_max_Nm) {
    return BaselineConfig{p.bl_decel_threshold_mps2, p.bl_slip_velocity_mps, p.bl_slip_ratio,
                          p.bl_learn_share,          p.bl_pbm_gain_1_m,      p.bl_creep_per_s,
                          p.bl_creep_accel_per_s2,   p.bl_transient_1_mps,   p.bl_lead_s2_m,
                          p.bl_apply_rate_Nm_s,      p.bl_decel_tau_s,       p.bl_level_floor_share,
                          p.bl_episode_memory_s,     torque_max_Nm,          p.tick_s};
}

void BaselineAntiskid::configure(const BaselineConfig& c) {
    c_ = c;
    lowpass_ = clamp(c.dt_s / (c.decel_tau_s + c.dt_s), 0.0f, 1.0f);
    level_Nm_ = c.torque_max_Nm;
    cmd_Nm_ = 0.0f;
    prev_speed_mps_ = 0.0f;
    decel_mps2_ = 0.0f;
    since_skid_s_ = 0.0f;
    learned_ = false;
    skid_ = false;
    episode_ = false;
}

Real BaselineAntiskid::slip_threshold_mps(const Real ref_speed_mps) const {
    return max_of(c_.slip_velocity_mps, c_.slip_ratio * ref_speed_mps);
}

Real BaselineAntiskid::update(const BaselineInput& in) {
    const Real v_mps = max_of(finite_or(in.wheel_speed_mps, 0.0f), 0.0f);
    const Real demand_Nm = clamp(in.demand_Nm, 0.0f, c_.torque_max_Nm);
    if (in.entering) {
        // Bumpless: from the torque commanded now; before any skid the level is the full brake.
        cmd_Nm_ = clamp(in.torque_now_Nm, 0.0f, demand_Nm);
        level_Nm_ = learned_ ? level_Nm_ : c_.torque_max_Nm;
        prev_speed_mps_ = v_mps;
        decel_mps2_ = 0.0f;
        skid_ = false;
        episode_ = false;
    }
    const Real raw_decel_mps2 = (prev_speed_mps_ - v_mps) / c_.dt_s;
    prev_speed_mps_ = v_mps;
    decel_mps2_ += lowpass_ * (raw_decel_mps2 - decel_mps2_);

    const Real excess_mps = (in.ref_speed_mps - v_mps) - slip_threshold_mps(in.ref_speed_mps);
    const Real excess_decel_mps2 = decel_mps2_ - c_.decel_threshold_mps2;
    skid_ = (excess_mps > 0.0f) || (excess_decel_mps2 > 0.0f);
    if (skid_ && !episode_) {
        // Skid-level memory, once per skid: the wheel could not take the torque applied now.
        level_Nm_ = min_of(level_Nm_, c_.learn_share * clamp(in.applied_Nm, 0.0f, c_.torque_max_Nm));
        learned_ = true;
        episode_ = true;
    }
    // The skid episode ends when the wheel spins up again, or when the thresholds have stayed clear for
    // episode_memory_s (a wheel that never needed to spin up: the onset was marginal).
    episode_ = episode_ && (skid_ || ((decel_mps2_ > 0.0f) && (since_skid_s_ < c_.episode_memory_s)));

    const Real dt_s = c_.dt_s;
    if (skid_) {
        level_Nm_ -= level_Nm_ * c_.pbm_gain_1_m * max_of(excess_mps, 0.0f) * dt_s;   // PBM integrator
        since_skid_s_ = 0.0f;
    } else {
        // The longer no skid, the faster the creep: after a step up in friction the level finds the new peak
        // within seconds, while right after a skid it stays just below the level learned.
        since_skid_s_ = min_of(since_skid_s_ + dt_s, kCreepClock_s);
        level_Nm_ += level_Nm_ * (c_.creep_per_s + (c_.creep_accel_per_s2 * since_skid_s_)) * dt_s;
    }
    level_Nm_ = clamp(level_Nm_, c_.level_floor_share * c_.torque_max_Nm, c_.torque_max_Nm);

    const Real release_share = (c_.transient_1_mps * max_of(excess_mps, 0.0f)) +
                               (c_.lead_s2_m * max_of(excess_decel_mps2, 0.0f));
    const Real transient_Nm = level_Nm_ * release_share;
    const Real target_Nm = clamp(min_of(demand_Nm, level_Nm_) - transient_Nm, 0.0f, demand_Nm);
    // Releases act at once; applications rise at the application rate.
    cmd_Nm_ = min_of(target_Nm, cmd_Nm_ + (c_.apply_rate_Nm_s * dt_s));
    cmd_Nm_ = clamp(cmd_Nm_, 0.0f, demand_Nm);
    return cmd_Nm_;
}

}  // namespace bcu
