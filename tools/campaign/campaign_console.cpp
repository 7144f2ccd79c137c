#include "campaign_console.hpp"

#include <cstdio>

#include "campaign_format.hpp"
#include "campaign_run.hpp"
#include "campaign_stats.hpp"

namespace campaign {

void print_summary(const Table& t, const std::string& dir) {
    std::vector<double> eff, ratio, uniform;
    int64_t failed = 0;
    int64_t locks = 0;
    int64_t locks_at_step = 0;
    const int c_rc = t.column("rc");
    const int c_after = t.column("lock_after_step_s");   // absent from a runs.csv written before it
    const int c_uniform = t.column("uniform_share_ratio");   // absent from a runs.csv written before it
    for (const auto& kv : t.rows) {
        const std::vector<std::string> f = split_row(kv.second);
        double v = 0.0;
        if (f[static_cast<size_t>(c_rc)] != "0") {
            ++failed;   // no figure of a run that did not finish (campaign.json counts the same way)
            continue;
        }
        if (parse_double(f[static_cast<size_t>(t.column("efficiency_pct"))], v)) eff.push_back(v);
        if (parse_double(f[static_cast<size_t>(t.column("distance_ratio"))], v)) ratio.push_back(v);
        if (c_uniform >= 0 && parse_double(f[static_cast<size_t>(c_uniform)], v) && v > 0.0) uniform.push_back(v);
        if (parse_double(f[static_cast<size_t>(t.column("longest_lock_s"))], v) && v > kLockLimit_s) {
            ++locks;
            double after = -1.0;
            locks_at_step += (c_after >= 0 && parse_double(f[static_cast<size_t>(c_after)], after) &&
                              lock_at_step(after)) ? 1 : 0;
        }
    }
    std::printf("  %zu runs, %lld failed; figures over the %lld finished: %lld with a lock over 0.1 s (%lld of them "
                "within %.1f s of a friction step down)\n",
                t.rows.size(), static_cast<long long>(failed),
                static_cast<long long>(static_cast<int64_t>(t.rows.size()) - failed), static_cast<long long>(locks),
                static_cast<long long>(locks_at_step), kStepLockWindow_s);
    if (!eff.empty() && !ratio.empty()) {
        std::printf("  e%% (eq. 47) min %.2f  p1 %.2f  p5 %.2f  median %.2f\n", percentile(eff, 0),
                    percentile(eff, 1), percentile(eff, 5), percentile(eff, 50));
        std::printf("  distance ratio median %.4f  p95 %.4f  p99 %.4f  max %.4f\n", percentile(ratio, 50),
                    percentile(ratio, 95), percentile(ratio, 99), percentile(ratio, 100));
    }
    if (!uniform.empty()) {
        std::printf("  the same runways braked at %.0f %% of the peak throughout: ratio median %.4f  p99 %.4f  max %.4f\n",
                    100.0 * kUniformShareOfPeak, percentile(uniform, 50), percentile(uniform, 99),
                    percentile(uniform, 100));
    }
    std::printf("  outputs in %s/ (runs.csv, campaign.json, worst/)\n", dir.c_str());
}

}  // namespace campaign
