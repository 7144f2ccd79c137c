// A runs.csv read back (a shard's for --merge, the journal or runs.csv for --resume) is checked row by row
// against what bcu_campaign writes before any of it is used: a row that was cut, edited or corrupted is refused
// with its file and line, the value and what was expected, instead of being copied into a merged campaign or
// dropped from its statistics.
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_ROW_CHECK_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_ROW_CHECK_HPP

#include <string>

#include "campaign_outputs.hpp"
#include "campaign_spec.hpp"
#include "campaign_table.hpp"

namespace campaign {

// Every row of t (parsed from path): header = csv_header(spec); its index in the shard of info (index % N == K,
// index < runs); index, seed, law, model and the sampled values exactly as the spec draws run index; rc 0..3;
// rows of rc 2 and 3 (no run) with no figures; rows of rc 0 and 1 with every figure a strict finite decimal in
// its range (e% in [0, 100], ratios, distances, times and errors >= 0, ndi_share in [0, 1], reached_v_end 0 or
// 1 and 1 with rc 0, counts whole, runway_class a condition or mixed, gain_band "A.B-C.D", the delays >= 0 or
// -1). False with error = "<path>:<line>: run <i>: <column> = '<value>': expected ...".
bool check_rows(const Spec& spec, const RunInfo& info, const Table& t, const std::string& path, std::string& error);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_ROW_CHECK_HPP
