#include "campaign_run.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <set>

#include "app/bcu_app.hpp"
#include "campaign_format.hpp"
#include "campaign_landing_stats.hpp"
#include "campaign_sampler.hpp"
#include "link/firmware_link.hpp"
#include "param_overrides.hpp"
#include "runner/lockstep_runner.hpp"
#include "runner/output_text.hpp"
#include "scenario/scenario.hpp"

namespace campaign {

namespace {

const char* const kSummaryColumns[] = {"rc",           "error",          "efficiency_pct",     "distance_ratio",
                                       "stopping_distance_m", "min_distance_m", "longest_lock_s", "speed_err_max_pct",
                                       "speed_err_max_mps",   "reached_v_end",  "runway_class",   "gain_band",
                                       "alerts",              "braking_time_s", "ndi_share",      "final_speed_mps",
                                       "fault_alert_delay_s", "ticks",          "uniform_share_ratio", "lock_after_step_s"};


// Brake-gain bands of width kGainBandWidth, named by their edges ("1.1-1.2").
constexpr double kGainBandWidth = 0.1;

std::string gain_band(double gain) {
    const double lo = std::floor(gain / kGainBandWidth + 1e-9) * kGainBandWidth;
    const auto edge = [](double v) {
        const std::string s = fmt_fixed(v, 1);
        return s.find('.') == std::string::npos ? s + ".0" : s;
    };
    return edge(lo) + "-" + edge(lo + kGainBandWidth);
}

// The surfaces the ideal stop meets: segments that start before the minimum-distance stop (a property of the
// scenario, not of the law, so that two laws on the same run share the class).
std::string runway_class(const sim::Scenario& sc, double min_distance_m) {
    std::set<std::string> seen;
    for (const sim::RunwaySegment& s : sc.plant.runway) {
        if (s.start_m <= 0.0 || s.start_m < min_distance_m) {
            seen.insert(sim::runway_condition_name(s.condition));
        }
    }
    return seen.size() == 1U ? *seen.begin() : "mixed";
}

std::string reference_key(const sim::Scenario& sc) {
    std::string k = fmt(static_cast<int>(sc.plant.model)) + " " + fmt(sc.plant.mass_kg) + " " + fmt(sc.plant.v0_mps) +
                    " " + fmt(sc.plant.brake_gain_factor) + " " + fmt(sc.plant.thrust_N) + " " + fmt(sc.v_end_mps) +
                    " " + fmt(sc.brake_onset_s) + " " + fmt(sc.max_time_s);
    for (const sim::RunwaySegment& s : sc.plant.runway) {
        k += " " + fmt(s.start_m) + ":" + fmt(static_cast<int>(s.condition));
    }
    return k;
}

std::string prefix(const Spec& spec, int64_t index, const RunDraw& d) {
    std::string s = fmt(index) + "," + fmt(d.scenario_seed) + "," + d.law + "," + spec.model;
    for (const std::string& v : d.values) {
        s += "," + csv_safe(v);
    }
    return s;
}

}  // namespace

std::string csv_safe(const std::string& s) {
    std::string o = sim::utf8_text(s);
    for (char& c : o) {
        if (c == ',' || c == '\n' || c == '\r') {
            c = ';';
        } else if (c == '"') {
            c = '\'';
        } else if (static_cast<unsigned char>(c) < 0x20U || c == '\x7F') {
            c = ' ';
        }
    }
    return o;
}

std::string row_prefix(const Spec& spec, int64_t index) { return prefix(spec, index, draw_run(spec, index)); }

std::vector<std::string> csv_header(const Spec& spec) {
    std::vector<std::string> h = {"index", "seed", "law", "model"};
    for (const std::string& c : sample_columns(spec)) {
        h.push_back(c);
    }
    for (const char* c : kSummaryColumns) {
        h.emplace_back(c);
    }
    h.insert(h.end(), landing_columns().begin(), landing_columns().end());
    if (bcu::kRealIsFixed) {
        h.emplace_back("saturations");   // the fixed-point build's clipped results (common/FIXED_POINT.md)
    }
    return h;
}

RunEngine::RunEngine(const Spec& spec) : spec_(spec), params_(bcu::default_params()) {
    for (const ParamOverride& o : spec.params) {
        double v = 0.0;
        parse_double(o.value, v);
        tools::set_param_override(params_, o.name, static_cast<float>(v));
    }
}

std::string RunEngine::failed_row(int64_t index, int rc, const std::string& error) const {
    const RunDraw d = draw_run(spec_, index);
    std::string s = prefix(spec_, index, d) + "," + fmt(rc) + "," + csv_safe(error);
    for (size_t k = 2; k < sizeof kSummaryColumns / sizeof kSummaryColumns[0]; ++k) {
        s += ",";
    }
    s += landing_empty_fields();
    return bcu::kRealIsFixed ? (s + ",") : s;
}

std::string RunEngine::crashed_row(int64_t index, const std::string& why) const {
    return failed_row(index, kRcCrashed, why);
}

double RunEngine::reference_distance(const sim::Scenario& sc, double share_of_peak) {
    const std::string key = reference_key(sc) + " " + fmt(share_of_peak);
    const auto it = reference_cache_.find(key);
    if (it != reference_cache_.end()) {
        return it->second;
    }
    const double d = sim::run_uniform_share_distance(sc, share_of_peak);
    reference_cache_.emplace(key, d);
    return d;
}

std::string RunEngine::row(int64_t index) {
    try {
        const RunDraw d = draw_run(spec_, index);
        sim::Scenario sc;
        std::string err;
        if (!sim::parse_scenario_text(run_source_name(spec_, index), d.scenario_text, sc, err)) {
            return failed_row(index, kRcBadScenario, err);
        }
        // The firmware exactly as bcu_sim drives it, powered up afresh for every run with the run's [bcu] law.
        std::unique_ptr<sim::FirmwareLink> link = sim::make_host_link();
        if (!bcu::app_init(sim::scenario_firmware_params(sc, params_))) {
            return failed_row(index, kRcBadScenario, "parameter set fails params_valid()");
        }
        sim::RunResult r = sim::run_closed_loop(sc, sim::link_firmware_step(*link), false);
        r.min_distance_m = reference_distance(sc, 1.0);
        const double uniform_distance_m = reference_distance(sc, kUniformShareOfPeak);
        const int rc = (r.ok && r.reached_v_end) ? kRcOk : kRcFailed;
        const double ratio = r.min_distance_m > 0.0 ? r.stopping_distance_m / r.min_distance_m : 0.0;
        const double alert_delay = (r.alert_time_s >= 0.0 && r.fault_time_s >= 0.0) ? r.alert_time_s - r.fault_time_s
                                                                                      : -1.0;
        std::string s = prefix(spec_, index, d);
        s += "," + fmt(rc) + "," + csv_safe(rc == kRcOk ? "" : r.error);
        s += "," + fmt(r.efficiency_pct) + "," + fmt(ratio) + "," + fmt(r.stopping_distance_m) + "," +
             fmt(r.min_distance_m) + "," + fmt(r.max_lock_s) + "," + fmt(r.max_speed_error_fast_pct) + "," +
             fmt(r.max_speed_error_slow_mps) + "," + (r.reached_v_end ? "1" : "0") + "," +
             runway_class(sc, r.min_distance_m) + "," + gain_band(sc.plant.brake_gain_factor) + "," +
             fmt(r.failure_alerts_seen);
        s += "," + fmt(r.braking_time_s) + "," + fmt(sim::mean_ndi_share(r)) + "," + fmt(r.final_speed_mps) + "," +
             fmt(alert_delay) + "," + fmt(r.ticks) + "," +
             fmt(r.min_distance_m > 0.0 ? uniform_distance_m / r.min_distance_m : 0.0) + "," +
             fmt(r.max_lock_s > 0.0 ? r.lock_after_step_s : -1.0);
        const double first_torque_s = r.landing.first_torque_s;
        s += landing_fields(sc, r, first_torque_s >= 0.0 ? sim::run_peak_hold_from(sc, first_torque_s) : 0.0);
        return bcu::kRealIsFixed ? (s + "," + fmt(r.saturations)) : s;
    } catch (const std::exception& e) {
        return failed_row(index, kRcBadScenario, std::string("exception: ") + e.what());
    }
}

}  // namespace campaign
