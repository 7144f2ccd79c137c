// One campaign run: draw it, run it with the host firmware in the loop, and format its runs.csv row.
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_RUN_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_RUN_HPP

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "campaign_spec.hpp"
#include "config/bcu_params.hpp"

namespace sim {
struct Scenario;
}

namespace campaign {

// runs.csv columns: index, seed, law, model, the sampled values, then the summary figures (fixed contract).
std::vector<std::string> csv_header(const Spec& spec);

// Exit codes of a run (runs.csv `rc`).
constexpr int kRcOk = 0;          // reached v_end
constexpr int kRcFailed = 1;      // did not reach v_end, or the firmware link failed
constexpr int kRcBadScenario = 2; // the drawn scenario does not parse (or an exception)
constexpr int kRcCrashed = 3;     // the worker process died in this run

// The share of the friction peak of the uniform-efficiency reference stop in column uniform_share_ratio: the
// distance ratio a controller holding eq. 47 at this share on every wheel all the way would reach on the run's
// runway. Where a slippery stretch starts just past the minimum stop, it is far above 1 / share.
constexpr double kUniformShareOfPeak = 0.98;

class RunEngine {
public:
    explicit RunEngine(const Spec& spec);
    // The runs.csv line of run `index` (no newline).
    std::string row(int64_t index);
    // The row of a run whose worker died.
    std::string crashed_row(int64_t index, const std::string& why) const;

private:
    std::string failed_row(int64_t index, int rc, const std::string& error) const;
    // Distance of the reference stop held at share_of_peak of the friction peak (1: the minimum distance).
    double reference_distance(const sim::Scenario& sc, double share_of_peak);

    const Spec& spec_;
    bcu::BcuParams params_;
    std::map<std::string, double> reference_cache_;   // same plant, runway and share, same reference stop
};

// Text safe inside one CSV field: valid UTF-8 (invalid bytes as U+FFFD), no separators, quotes, line breaks or
// other control characters.
std::string csv_safe(const std::string& s);
// The fields of run index's row before its figures (index, seed, law, model, the sampled values), as row() writes
// them: what a row read back must start with.
std::string row_prefix(const Spec& spec, int64_t index);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_RUN_HPP
