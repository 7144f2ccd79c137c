#include "campaign_row_check.hpp"

#include <algorithm>
#include <cmath>

#include "campaign_format.hpp"
#include "campaign_run.hpp"
#include "scenario/value_text.hpp"

namespace campaign {

namespace {

enum class Kind { kReal, kCount, kText, kWord, kBand, kDelay };

struct ColumnRule {
    const char* name;
    Kind kind;
    double lo, hi;          // kReal, kCount: inclusive range
    const char* expected;   // said in the error
};

constexpr double kBig = 1.0e300;

// The summary columns after rc and error (campaign_run.cpp writes them in this order).
const ColumnRule kRules[] = {
    {"efficiency_pct", Kind::kReal, 0.0, 100.0, "a decimal in [0, 100]"},
    {"distance_ratio", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"stopping_distance_m", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"min_distance_m", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"longest_lock_s", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"speed_err_max_pct", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"speed_err_max_mps", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"reached_v_end", Kind::kCount, 0.0, 1.0, "0 or 1"},
    {"runway_class", Kind::kWord, 0.0, 0.0, "dry | wet | very_wet | snow | ice | mixed"},
    {"gain_band", Kind::kBand, 0.0, 0.0, "a band A.B-C.D"},
    {"alerts", Kind::kCount, 0.0, 4294967295.0, "an integer in [0, 4294967295]"},
    {"braking_time_s", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"ndi_share", Kind::kReal, 0.0, 1.0, "a decimal in [0, 1]"},
    {"final_speed_mps", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"fault_alert_delay_s", Kind::kDelay, 0.0, kBig, "a decimal >= 0, or -1 (none)"},
    {"ticks", Kind::kCount, 0.0, 9.0e15, "an integer >= 0"},
    {"uniform_share_ratio", Kind::kReal, 0.0, kBig, "a decimal >= 0"},
    {"lock_after_step_s", Kind::kDelay, 0.0, kBig, "a decimal >= 0, or -1 (none)"},
};

bool word_ok(const std::string& v) {
    for (const char* w : {"dry", "wet", "very_wet", "snow", "ice", "mixed"}) {
        if (v == w) {
            return true;
        }
    }
    return false;
}

// "1.1-1.2": two decimals with one digit after the point, 0.1 apart.
bool band_ok(const std::string& v) {
    const size_t dash = v.find('-', 1);
    double lo = 0.0;
    double hi = 0.0;
    return dash != std::string::npos && parse_double(v.substr(0, dash), lo) && parse_double(v.substr(dash + 1), hi) &&
           v.substr(0, dash) == fmt_fixed(lo, 1) + (fmt_fixed(lo, 1).find('.') == std::string::npos ? ".0" : "") &&
           std::fabs(hi - lo - 0.1) < 1e-9 && lo >= 0.0;
}

bool value_ok(const ColumnRule& r, const std::string& v) {
    double x = 0.0;
    switch (r.kind) {
        case Kind::kReal:
            return parse_double(v, x) && x >= r.lo && x <= r.hi;
        case Kind::kCount: {
            int64_t n = 0;
            return parse_int(v, n) && static_cast<double>(n) >= r.lo && static_cast<double>(n) <= r.hi;
        }
        case Kind::kDelay:
            return v == "-1" || (parse_double(v, x) && x >= 0.0);
        case Kind::kWord:
            return word_ok(v);
        case Kind::kBand:
            return band_ok(v);
        case Kind::kText:
        default:
            return true;
    }
}

// A landing column (campaign_landing_stats.hpp): empty for a ground start; braking_mode a word of its list; every
// other one a finite decimal.
bool landing_value_ok(const std::string& column, const std::string& v) {
    if (v.empty()) {
        return true;
    }
    if (column == "braking_mode") {
        for (const char* w : {"lo", "med", "max", "pedals", "profile", "rto", "off"}) {
            if (v == w) {
                return true;
            }
        }
        return false;
    }
    double x = 0.0;
    return parse_double(v, x) && std::isfinite(x);
}

}  // namespace

bool check_rows(const Spec& spec, const RunInfo& info, const Table& t, const std::string& path, std::string& error) {
    const std::vector<std::string> header = csv_header(spec);
    if (t.header != header) {
        error = path + ":1: expected the columns " + join_row(header) + " (this folder's spec.ini), got " +
                sim::shown(join_row(t.header));
        return false;
    }
    // The rc column: after the sampled columns; the landing columns follow the summary rules.
    const size_t first = static_cast<size_t>(std::find(header.begin(), header.end(), "rc") - header.begin());
    const size_t landing_first = first + 2U + (sizeof kRules / sizeof kRules[0]);
    if (first >= header.size() || landing_first > header.size()) {
        error = path + ":1: no rc column followed by the summary columns in " + sim::shown(join_row(header));
        return false;
    }
    for (const auto& kv : t.rows) {
        const auto line_it = t.lines.find(kv.first);
        const std::string where = path + ":" + fmt(line_it != t.lines.end() ? line_it->second : 0) + ": run " +
                                  fmt(kv.first) + ": ";
        const auto bad = [&](const std::string& col, const std::string& v, const std::string& expected) {
            error = where + col + " = " + sim::shown(v) + ": expected " + expected;
            return false;
        };
        if (kv.first >= info.runs || kv.first % info.shard_n != info.shard_k) {
            return bad("index", fmt(kv.first), "a run of shard " + info.shard_text() + " of " + fmt(info.runs) +
                                                   " runs (run.ini)");
        }
        const std::vector<std::string> f = split_row(kv.second);
        const std::vector<std::string> want = split_row(row_prefix(spec, kv.first));
        for (size_t k = 1; k < want.size(); ++k) {
            if (f[k] != want[k]) {
                return bad(header[k], f[k], sim::shown(want[k]) + ", the value the spec draws for this run");
            }
        }
        int64_t rc = 0;
        if (!parse_int(f[first], rc) || rc < kRcOk || rc > kRcCrashed) {
            return bad("rc", f[first], "0 (ok), 1 (failed), 2 (bad scenario) or 3 (worker died)");
        }
        for (size_t k = 0; k < sizeof kRules / sizeof kRules[0]; ++k) {
            const ColumnRule& r = kRules[k];
            if (header[first + 2U + k] != r.name) {   // csv_header and this table out of step: refuse, never guess
                return bad(header[first + 2U + k], "", std::string("the column ") + r.name + " here");
            }
            const std::string& v = f[first + 2U + k];
            const bool no_run = rc == kRcBadScenario || rc == kRcCrashed;
            if (no_run ? !v.empty() : !value_ok(r, v)) {
                return bad(r.name, v, no_run ? std::string("nothing (rc ") + fmt(rc) + ": no run)" : r.expected);
            }
        }
        if (rc == kRcOk && f[first + 2U + 7U] != "1") {
            return bad("reached_v_end", f[first + 2U + 7U], "1 with rc 0");
        }
        for (size_t k = landing_first; k < header.size(); ++k) {
            if (!landing_value_ok(header[k], f[k])) {
                return bad(header[k], f[k], "nothing (a ground start), a braking mode, or a finite decimal");
            }
        }
    }
    return true;
}

}  // namespace campaign
