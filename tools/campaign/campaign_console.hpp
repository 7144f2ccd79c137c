// The campaign's figures on the console after a run or a merge (those of campaign.json, in short).
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_CONSOLE_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_CONSOLE_HPP

#include <string>

#include "campaign_table.hpp"

namespace campaign {

// Runs, failed runs, and the lock counts and percentiles of the finished runs (rc 0), as campaign.json counts them.
void print_summary(const Table& t, const std::string& dir);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_CONSOLE_HPP
