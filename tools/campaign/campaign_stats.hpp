// campaign.json: the campaign's figures from its runs.csv table (never from in-memory results, so that a merge
// of shards rebuilds exactly what the unsharded run wrote). Percentiles interpolate linearly between order
// statistics (numpy's default). Figures of the speed estimate are split at kSpeedErrorSplit_mps: speed_err_max_pct is the largest
// relative error above kSpeedErrorSplit_mps (20 m/s), speed_err_max_mps the largest absolute error below it.
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_STATS_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_STATS_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "campaign_spec.hpp"
#include "campaign_table.hpp"

namespace campaign {

// Longest wheel lock that counts as a lock (R-08: no lock over 0.1 s, the paper's Table 1 criterion).
constexpr double kLockLimit_s = 0.1;
// A lock that starts within this time after the wheel's friction peak stepped down (runs.csv lock_after_step_s) is
// counted as that step's: the valve's vent time and the spin-up on the new strip decide it.
constexpr double kStepLockWindow_s = 0.5;
// lock_after_step_s of a run counts its lock as a friction step's.
bool lock_at_step(double lock_after_step_s);

// The n worst runs: failed runs first, then by distance ratio, largest first (ties: lower index first).
std::vector<int64_t> worst_runs(const Table& t, size_t n);
double percentile(std::vector<double> v, double p);
// The figures (percentiles, lock counts) are of the finished runs (rc 0) only; "failed" counts the others and
// "finished" the runs the figures are of. error: what was not written ("" when all was: "error": null).
std::string campaign_json(const Spec& spec, const Table& t, const std::string& shard, const std::vector<int64_t>& worst,
                          const std::string& error);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_STATS_HPP
