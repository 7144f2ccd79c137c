// The files of a finished campaign folder (also of a merge): spec.ini (the spec verbatim), run.ini (seed, runs,
// shard), runs.csv, campaign.json, worst/NNN.ini (ready-to-run scenarios of the worst runs, worst first,
// worst/worst.csv lists them) and the plots (tools/campaign/plot_campaign.py).
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_OUTPUTS_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_OUTPUTS_HPP

#include <string>

#include "campaign_spec.hpp"
#include "campaign_table.hpp"

namespace campaign {

constexpr size_t kWorstRuns = 20;

struct RunInfo {
    uint64_t seed = 0;
    int64_t runs = 0;
    int shard_k = 0;
    int shard_n = 1;
    std::string law = "slip";
    std::string shard_text() const;   // "K/N", or "none" for a whole campaign
};

std::string run_ini_text(const RunInfo& info);
bool parse_run_ini(const std::string& path, const std::string& text, RunInfo& out, std::string& error);

// Removes runs.csv, campaign.json, the figures and worst/ (its files, and the folder when empty) from dir.
void remove_campaign_outputs(const std::string& dir);

bool make_dirs(const std::string& path, std::string& error);
bool read_file(const std::string& path, std::string& text);
bool file_exists(const std::string& path);

// runs.csv, worst/, campaign.json and (when plots) the figures, into dir, after removing those of a former
// campaign. False with error set: a failed runs.csv, worst/ or campaign.json write leaves none of them; failed
// plots leave no figure and a campaign.json whose "error" says so.
bool write_campaign_outputs(const std::string& dir, const Spec& spec, const Table& t, const RunInfo& info, bool plots,
                            std::string& error);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_OUTPUTS_HPP
