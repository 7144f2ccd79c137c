// The BCU parameter set: one set for every runway, mass and brake gain (a BCU is not re-tuned per runway).
// The fields are declared here; their defaults, ranges, units and sources are the entries of the one parameter
// table, config/param_table.hpp (the generated firmware/config/PARAMETERS.md lists them). Every field is a Real
// or a count (uint32_t), so a table entry can name it by a member pointer.
#ifndef BCU_CONFIG_BCU_PARAMS_HPP
#define BCU_CONFIG_BCU_PARAMS_HPP

#include <cstdint>

#include "common/real.hpp"

namespace bcu {

// Which antiskid law runs behind the supervisor (BcuParams::law_select, a count in the table): the paper's slip
// law (the flight set) or the incumbent deceleration-threshold / pressure-bias-modulation baseline it is compared
// with (control/BASELINE.md).
enum class LawSelect : uint32_t { kSlip = 0U, kBaseline = 1U };

struct BcuParams {
    // --- Timing and wheel hardware ---
    Real tick_s;
    uint32_t braked_wheels;
    uint32_t teeth_per_rev;
    uint32_t tooth_interval_max_us;
    Real wheel_inertia_kgm2;
    Real rolling_radius_m;
    Real wheel_speed_max_rad_s;
    // --- Brake chain ---
    Real brake_gain_Nm_per_Pa;
    Real pressure_max_Pa;
    Real servo_omega0_rad_s;
    Real servo_zeta;
    // --- Extended state observer, eq. 41, and the momentum balance ---
    Real eso_l1_1_s;
    Real eso_l2_over_j_1_s2;
    Real skid_slip;
    Real grip_trust_tau_s;
    Real free_grip_share;
    Real free_grip_floor_Nm;
    Real free_spinup_max_mps2;
    Real grip_peak_tau_s;
    // --- Aircraft speed and slip estimation, eqs. 43-46 ---
    Real kd_window_s;
    Real free_wheel_slip;
    Real free_wheel_gain;
    Real anchor_min_drop_mps;
    Real anchor_settled_mps;
    Real scale_ratio_min;
    Real scale_ratio_max;
    Real grip_scale_est_min;
    Real grip_scale_est_max;
    Real scale_prior_sigma;
    Real scale_sigma_min;
    Real anchor_noise_mps;
    Real scale_drift_sigma;
    Real anchor_radius_share_per_N;
    Real anchor_gate_sigmas;
    Real landing_kd_prior_Ns2pm2;
    Real landing_bias_sigma_mps2;
    Real landing_bias_drift_mps2;
    Real landing_bias_max_mps2;
    Real landing_bias_window_s;
    Real linear_slip_stiffness;
    Real linear_anchor_mu_max;
    Real linear_anchor_tau_s;
    Real main_load_share;
    Real linear_anchor_slip_tol;
    Real radius_share_per_kg;
    Real radius_reference_mass_kg;
    // --- Inertial reference input (supervisor/inertial_monitor.hpp, estimation/aircraft_speed_estimator.hpp) ---
    Real inertial_accel_max_mps2;
    Real inertial_dropout_s;
    Real inertial_stuck_s;
    Real inertial_noise_gain;
    Real inertial_noise_max_mps2;
    Real inertial_innovation_max_mps2;
    Real inertial_innovation_s;
    Real inertial_residual_tau_s;
    Real inertial_window_s;
    Real inertial_bias_gain;
    Real inertial_bias_max_mps2;
    Real inertial_drift_sigma_mps2;
    Real inertial_gate_sigmas;
    Real reverser_thrust_max_N;
    Real reverser_stowed_thrust_max_N;
    Real reverser_dropout_s;
    Real contact_tau_s;
    Real contact_tol_mps;
    Real contact_decel_min_mps2;
    Real speed_est_min_mps;
    Real gross_weight_default_kg;
    Real gross_weight_min_kg;
    Real gross_weight_max_kg;
    // --- Slip control: scheduled PI (eqs. 23, 27, 29) ---
    Real pi_alpha_1_s;
    Real gamma0_Nm;
    Real gamma1_Nm;
    Real fit_peak_grip_Nm;
    Real grip_scale_min;
    Real grip_scale_max;
    // --- NDI release (eqs. 37, 39) ---
    Real ndi_gamma_Nm_per_m;
    Real ndi_transition_tau_s;
    Real ndi_dump_slip;
    Real ndi_dump_decel_mps2;
    Real pi_exit_grip_share;
    Real hysteresis_full_speed_mps;
    Real hysteresis_low_speed_share;
    // --- Switching (section 3.3) ---
    Real hysteresis_slip;
    Real hysteresis_ratio;
    // --- Setpoint (supervisor/slip_setpoint.hpp: creep and back off) ---
    Real slip_setpoint;
    Real setpoint_tau_s;
    Real setpoint_creep_per_s;
    Real setpoint_backoff;
    Real setpoint_min;
    Real setpoint_max;
    Real setpoint_ceiling_ratio;
    Real setpoint_ceiling_relax_per_s;
    Real setpoint_step_up_ratio;
    Real setpoint_step_up_creep_per_s;
    // --- Reference-speed probe (estimation/reference_probe.hpp) ---
    Real probe_first_s;
    Real probe_period_s;
    Real probe_period_min_s;
    Real probe_error_budget;
    Real probe_error_budget_max_mps;
    Real probe_max_s;
    Real probe_min_speed_mps;
    Real probe_resume_share;
    Real probe_resume_lead_ratio;
    Real probe_resume_target_share;
    Real setpoint_onset_backoff;
    Real probe_settle_s;
    // --- Law selection and the incumbent baseline (control/BASELINE.md) ---
    uint32_t law_select;   // LawSelect: 0 slip law, 1 baseline
    Real bl_ref_decel_mps2;
    Real bl_ref_margin_mps2;
    Real bl_ref_allowance;
    Real bl_decel_threshold_mps2;
    Real bl_slip_velocity_mps;
    Real bl_slip_ratio;
    Real bl_learn_share;
    Real bl_pbm_gain_1_m;
    Real bl_creep_per_s;
    Real bl_creep_accel_per_s2;
    Real bl_transient_1_mps;
    Real bl_lead_s2_m;
    Real bl_apply_rate_Nm_s;
    Real bl_decel_tau_s;
    Real bl_level_floor_share;
    Real bl_episode_memory_s;
    // --- Brake-chain test pulse ---
    uint32_t chain_test_period_ticks;
    uint32_t chain_test_ticks;
    Real chain_test_dip_Pa;
    Real chain_test_min_cmd_Pa;
    // --- Modes and demand ---
    Real antiskid_cutout_mps;
    Real cutout_hyst_mps;
    Real touchdown_spinup_mps;
    Real touchdown_delay_s;
    Real touchdown_ground_s;
    Real spinup_detect_mps;
    Real touchdown_seen_mps;
    Real liftoff_delay_s;
    Real touchdown_spinup_alone_s;
    Real liftoff_min_mps;
    Real spinup_settle_s;
    Real pedal_tolerance_01;
    Real demand_min_Nm;
    Real alternate_pressure_max_Pa;
    Real paired_share;
    uint32_t paired_control;
    Real brake_gain_min_cmd_Nm;
    Real brake_gain_low_ratio;
    Real brake_gain_min_deficit_mps;
    Real brake_gain_firm_cmd_Nm;
    Real brake_gain_pair_match;
    Real brake_gain_held_min_ratio;
    Real brake_gain_cap_share;
    Real brake_gain_tau_s;
    Real brake_gain_steady_rate_Nm_s;
    uint32_t brake_gain_low_ticks;
    Real brake_gain_avg_tau_s;
    uint32_t brake_gain_avg_ticks;
    Real yaw_diff_max_Nm;
    Real autobrake_limited_share;
    uint32_t autobrake_limited_ticks;
    Real probe_autobrake_share;
    Real fade_rate_Nm_s;
    Real fade_down_ratio;
    // --- Autobrake ---
    Real autobrake_lo_mps2;
    Real autobrake_med_mps2;
    Real autobrake_lo_delay_s;
    Real autobrake_med_delay_s;
    Real autobrake_disarm_pedal_01;
    Real autobrake_jerk_mps3;
    Real autobrake_decel_kp;
    Real autobrake_decel_ki_1_s;
    Real autobrake_decel_filter_s;
    // --- Reference guard and wheel protections ---
    Real ref_decel_max_mps2;
    Real ref_hold_decel_mps2;
    Real ref_hold_decel_min_mps2;
    Real ref_trusted_tau_s;
    Real collective_skid_slip;
    Real locked_wheel_ratio;
    Real locked_reapply_ratio;
    Real locked_wheel_min_mps;
    Real spindown_slip;
    Real spinup_slip;
    uint32_t spindown_ticks;
    Real lowspeed_spindown_slip;
    Real spinup_progress_rad_s;
    Real spinup_recovery_s;
    Real starved_share;
    // --- Wheel-speed monitor ---
    Real monitor_omega_rate_max_rad_s2;
    Real monitor_omega_rise_max_rad_s2;
    Real monitor_omega_min_rad_s;
    uint32_t monitor_warmup_ticks;
    uint32_t monitor_settle_ticks;
    uint32_t monitor_stuck_ticks;
    uint32_t monitor_drop_ticks;
    uint32_t monitor_reject_run_max;
    Real monitor_overspeed_ratio;
    Real monitor_overspeed_margin_mps;
    Real monitor_spike_score_latch;
    Real monitor_spike_decay_1_s;
    Real monitor_erratic_tau_s;
    Real monitor_erratic_abs_rad_s;
    Real monitor_erratic_rel;
    uint32_t monitor_erratic_ticks;
    Real monitor_dip_min_rad_s;
    Real monitor_dip_score_latch;
    // --- Pressure-transducer and brake-chain monitor ---
    Real monitor_range_low_Pa;
    Real monitor_range_high_ratio;
    uint32_t monitor_range_ticks;
    Real monitor_chain_tau_s;
    Real monitor_chain_abs_Pa;
    Real monitor_chain_rel;
    uint32_t monitor_chain_ticks;
    Real monitor_settled_band_Pa;
    uint32_t monitor_settled_ticks;
    Real monitor_settled_abs_Pa;
    Real monitor_settled_rel;
    Real monitor_settled_frozen_Pa;
    uint32_t monitor_frozen_ticks;
    Real monitor_frozen_model_move_Pa;
    Real monitor_track_tau_s;
    Real monitor_track_step_min_Pa;
    Real monitor_track_edge_Pa;
    Real monitor_track_move_enough_Pa;
    Real monitor_track_ratio;
    uint32_t monitor_track_ticks;
    // --- Loss-of-braking monitor (supervisor/decel_monitor.hpp) ---
    Real decel_window_s;
    Real decel_judge_min_mps;
    Real decel_expected_min_mps2;
    Real decel_ratio;
    uint32_t decel_low_ticks;
    Real decel_steady_slip;
    uint32_t decel_settle_ticks;
    Real decel_released_torque_Nm;
    // Brakes too strong (the same window: supervisor/decel_monitor.hpp, FAULTS.md)
    Real decel_high_ratio;
    uint32_t decel_high_ticks;
    Real decel_high_expected_min_mps2;
    Real decel_high_gain_max;
    Real decel_high_scale;
    uint32_t decel_high_settle_ticks;
    Real decel_high_min_mps;
    Real decel_word_tau_s;
    Real decel_word_ratio;
    Real decel_word_excess_min_mps2;
    Real decel_word_landing_excess_mps2;
    Real decel_word_expected_min_mps2;
    Real silent_slip;
    Real silent_time_s;
    Real silent_spin_up_rad_s;
    Real silent_under_slip;
    Real silent_under_time_s;
    uint32_t silent_under_restart_ticks;
    // --- Hydraulic selector: normal / alternate paths (supervisor/hydraulic_selector.hpp) ---
    Real hyd_supply_low_Pa;
    uint32_t hyd_supply_low_ticks;
    Real hyd_accu_low_Pa;
    Real hyd_accu_only_pressure_max_Pa;
    uint32_t hyd_disagree_ticks;
    uint32_t hyd_changeover_blank_ticks;
    // --- Power-up test and computing monitor ---
    uint32_t bit_test_ticks;
    uint32_t bit_bad_samples;
    Real bit_rest_pressure_max_Pa;
    uint32_t tick_budget_cycles;
    uint32_t overrun_run_max;
};

inline bool baseline_selected(const BcuParams& p) { return p.law_select == static_cast<uint32_t>(LawSelect::kBaseline); }

// The defaults of the parameter table (the flight set).
BcuParams default_params();
// Every field within its table range, and the cross-field rules (params_cross_valid) hold.
bool params_valid(const BcuParams& p);
// A value of the count field within that field's table range (false for a field the table does not name).
bool param_count_valid(uint32_t BcuParams::*field, uint32_t value);
// The rules that tie fields together (ordering of thresholds, filters not faster than the tick).
bool params_cross_valid(const BcuParams& p);
// The first cross-field rule of params_cross_valid that p breaks, as text ("spinup_slip < spindown_slip"), or
// nullptr when all hold.
const char* params_cross_rule_broken(const BcuParams& p);

}  // namespace bcu

#endif  // BCU_CONFIG_BCU_PARAMS_HPP
