// The landing figures of a campaign: runs.csv columns appended after the summary columns (empty for a ground
// start), and campaign.json's "landing" block, over all landings and by braking mode (written only when the
// table holds landings, so that an RTO campaign's campaign.json is unchanged). Definitions:
// - braking_mode: lo | med | max (autobrake), pedals (a constant pedal demand), profile (a pedal profile),
//   rto (the maximum-braking trigger of a ground start), off;
// - protection_ratio: the peak-hold stop whose wheels roll free until the run's first brake torque, over the
//   peak-hold stop from brake onset (min_distance_m); protection_share: (protection_ratio - 1) / (distance_ratio - 1),
//   the share of the distance lost that the touchdown protection costs (1 when the ratio is at or below it);
// - first_torque_s, spinup_s, ground_mode_s: after main-gear contact (runner/landing_metrics.hpp);
//   torque_before_spinup: the first brake torque came before every braked wheel had spun up;
// - wow_ok: the unit left its air mode (touchdown seen) within kWowLatency_s of main-gear contact and never went
//   back to it while rolling above v_end (when the touchdown protection then ends is first_torque_s's matter);
// - decel_*: the autobrake's regulated phase (LO, MED); decel_mean_err_pct = 100 (mean - target) / target;
//   the *_reachable figures (decel_mean_*, decel_error_max_pct_reachable, max_jerk_mps3_reachable) only over the
//   landings whose antiskid never took over (the runway gave the target) and that were not above the target with
//   every brake off for kUnbrakedOver_s (unbraked_over_s: reverse thrust and drag alone exceeded it);
// - speed_err_pct: |v_hat - v| / v from the first brake torque to v_end; speed_err_spinup_pct from spin-up.
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_LANDING_STATS_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_LANDING_STATS_HPP

#include <string>
#include <vector>

#include "campaign_table.hpp"

namespace sim {
struct Scenario;
struct RunResult;
}  // namespace sim

namespace campaign {

// A landing's unit must have seen the touchdown this long after main-gear contact at the latest (a wheel spins
// above spinup_detect_mps within ~0.1 s on dry, ~0.3 s on ice).
constexpr double kWowLatency_s = 1.0;
// A landing above its LO / MED target this long with every brake off is not the autobrake's to hold (0.1 s: a
// tick or two of a re-application is not, a light aircraft's full reverse is).
constexpr double kUnbrakedOver_s = 0.1;

const std::vector<std::string>& landing_columns();
std::string braking_mode_name(const sim::Scenario& sc);
// ",f1,f2,...": the landing columns of a finished run (protection_distance_m: run_peak_hold_from at the first
// torque; <= 0 when the run had no torque).
std::string landing_fields(const sim::Scenario& sc, const sim::RunResult& r, double protection_distance_m);
std::string landing_empty_fields();
bool has_landing_rows(const Table& t);
// "  \"landing\": {...}" (no trailing comma or newline).
std::string landing_json(const Table& t);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_LANDING_STATS_HPP
