#include "campaign_landing_stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "campaign_format.hpp"
#include "campaign_stats.hpp"
#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace campaign {

namespace {

const std::vector<std::string> kColumns = {
    "landing",           "braking_mode",         "protection_ratio",   "protection_share",   "first_torque_s",
    "spinup_s",          "torque_before_spinup", "wow_s",              "ground_mode_s",      "air_after_ground_s",
    "wow_ok",            "autobrake_target_mps2", "decel_mean_mps2",   "decel_mean_err_pct", "decel_error_rms_mps2",
    "decel_error_max_pct", "max_jerk_mps3",      "regulated_s",        "antiskid_takeover",  "speed_err_pct",
    "speed_err_spinup_pct", "max_lateral_m",     "runway_exit_s",      "unbraked_over_s"};

double since(double t_s, double from_s) { return (t_s >= 0.0 && from_s >= 0.0) ? t_s - from_s : -1.0; }

// The values of a column over rows, the rows kept by `keep` (a row's fields).
struct Rows {
    const Table& t;
    std::vector<std::vector<std::string>> f;
    std::vector<double> values(const std::string& col, bool (*keep)(const Rows&, size_t) = nullptr) const {
        std::vector<double> v;
        const int c = t.column(col);
        for (size_t k = 0; c >= 0 && k < f.size(); ++k) {
            double x = 0.0;
            if ((keep == nullptr || keep(*this, k)) && parse_double(f[k][static_cast<size_t>(c)], x)) {
                v.push_back(x);
            }
        }
        return v;
    }
    double at(size_t k, const std::string& col) const {
        const int c = t.column(col);
        double x = 0.0;
        return (c >= 0 && parse_double(f[k][static_cast<size_t>(c)], x)) ? x : -1.0;
    }
};

bool regulated(const Rows& r, size_t k) { return r.at(k, "regulated_s") > 0.0; }
// The target is the BCU's to hold: the runway gives it (no antiskid take-over) and the aircraft does not exceed it
// with every brake off (reverse thrust on a light aircraft: kUnbrakedOver_s of it).
bool reachable(const Rows& r, size_t k) {
    return regulated(r, k) && r.at(k, "antiskid_takeover") == 0.0 && r.at(k, "unbraked_over_s") < kUnbrakedOver_s;
}

std::string tail(const std::vector<double>& v, const std::vector<std::pair<const char*, double>>& which) {
    if (v.empty()) {
        return "null";
    }
    std::string s = "{";
    for (const auto& w : which) {
        s += std::string(s.size() > 1U ? ", " : "") + "\"" + w.first + "\": " + fmt(percentile(v, w.second));
    }
    return s + "}";
}

std::string count_where(const std::vector<double>& v, bool (*pred)(double)) {
    return fmt(static_cast<int64_t>(std::count_if(v.begin(), v.end(), pred)));
}

std::string group(const Rows& r, const std::string& in) {
    const std::vector<std::pair<const char*, double>> hi = {{"median", 50}, {"p95", 95}, {"p99", 99}, {"max", 100}};
    const std::vector<std::pair<const char*, double>> lo = {{"min", 0}, {"p1", 1}, {"p5", 5}, {"median", 50}};
    int64_t locks = 0;
    int64_t locks_not_at_step = 0;
    for (size_t k = 0; k < r.f.size(); ++k) {
        const bool lock = r.at(k, "longest_lock_s") > kLockLimit_s;
        locks += lock ? 1 : 0;
        locks_not_at_step += (lock && !lock_at_step(r.at(k, "lock_after_step_s"))) ? 1 : 0;
    }
    const std::vector<double> mean_err = r.values("decel_mean_err_pct", reachable);
    std::vector<double> abs_mean_err;
    for (const double x : mean_err) {
        abs_mean_err.push_back(std::fabs(x));
    }
    std::string s = "{\n";
    const auto put = [&](const std::string& name, const std::string& value, bool last = false) {
        s += in + "  \"" + name + "\": " + value + (last ? "\n" : ",\n");
    };
    put("runs", fmt(static_cast<int64_t>(r.f.size())));
    put("not_reached_v_end", count_where(r.values("reached_v_end"), [](double x) { return x == 0.0; }));
    put("locks_over_0_1s", fmt(locks));
    put("locks_over_0_1s_not_at_friction_step", fmt(locks_not_at_step));
    put("wow_wrong", count_where(r.values("wow_ok"), [](double x) { return x == 0.0; }));
    put("torque_before_spinup", count_where(r.values("torque_before_spinup"), [](double x) { return x != 0.0; }));
    put("antiskid_takeover", count_where(r.values("antiskid_takeover"), [](double x) { return x != 0.0; }));
    put("distance_ratio", tail(r.values("distance_ratio"), hi));
    put("efficiency_pct", tail(r.values("efficiency_pct"), lo));
    put("protection_ratio", tail(r.values("protection_ratio"), hi));
    put("protection_share", tail(r.values("protection_share"), hi));
    put("first_torque_s", tail(r.values("first_torque_s"), hi));
    put("spinup_s", tail(r.values("spinup_s"), hi));
    put("ground_mode_s", tail(r.values("ground_mode_s"), hi));
    put("speed_err_pct", tail(r.values("speed_err_pct"), hi));
    put("speed_err_spinup_pct", tail(r.values("speed_err_spinup_pct"), hi));
    put("decel_mean_err_pct_reachable", tail(mean_err, {{"min", 0}, {"median", 50}, {"max", 100}}));
    put("decel_mean_abs_err_pct_reachable", tail(abs_mean_err, hi));
    put("decel_mean_within_5pct_reachable", "{\"count\": " + count_where(abs_mean_err, [](double x) { return x <= 5.0; }) +
                                                ", \"of\": " + fmt(static_cast<int64_t>(abs_mean_err.size())) + "}");
    put("decel_error_max_pct", tail(r.values("decel_error_max_pct", regulated), hi));
    put("decel_error_rms_mps2", tail(r.values("decel_error_rms_mps2", regulated), hi));
    put("max_jerk_mps3", tail(r.values("max_jerk_mps3", regulated), hi));
    // The same where the runway gives the target (no antiskid takeover): what the deceleration loop itself does.
    put("decel_error_max_pct_reachable", tail(r.values("decel_error_max_pct", reachable), hi));
    put("max_jerk_mps3_reachable", tail(r.values("max_jerk_mps3", reachable), hi));
    put("max_lateral_m", tail(r.values("max_lateral_m"), hi), true);
    return s + in + "}";
}

}  // namespace

const std::vector<std::string>& landing_columns() { return kColumns; }

std::string braking_mode_name(const sim::Scenario& sc) {
    static const char* const kAutobrake[] = {"off", "lo", "med", "max", "rto"};
    if (sc.crew.autobrake >= 1 && sc.crew.autobrake <= 4) {
        return kAutobrake[sc.crew.autobrake];
    }
    if (!sc.crew.pedal_profile.empty()) {
        return "profile";
    }
    if (sc.crew.pedal_01 > 0.0) {
        return "pedals";
    }
    return sc.crew.brake_enable ? "rto" : "off";
}

std::string landing_fields(const sim::Scenario& sc, const sim::RunResult& r, double protection_distance_m) {
    const sim::LandingMetrics& m = r.landing;
    if (!m.landing) {
        return landing_empty_fields();
    }
    const double ratio = r.min_distance_m > 0.0 ? r.stopping_distance_m / r.min_distance_m : 0.0;
    const double prot = (r.min_distance_m > 0.0 && protection_distance_m > 0.0) ? protection_distance_m / r.min_distance_m
                                                                               : 1.0;
    const double share = ratio > prot ? (prot - 1.0) / (ratio - 1.0) : 1.0;
    const double contact = m.main_contact_s;
    const double ground = since(m.ground_mode_s, contact);
    const bool wow_ok = ground >= 0.0 && ground <= kWowLatency_s && m.air_after_ground_s <= 0.0;
    const bool torque_early = m.first_torque_s >= 0.0 && (m.spinup_s < 0.0 || m.first_torque_s < m.spinup_s);
    const double target = m.autobrake_target_mps2;
    const double mean_err = (target > 0.0 && m.regulated_s > 0.0) ? 100.0 * (m.decel_mean_mps2 - target) / target : 0.0;
    std::string s = ",1," + braking_mode_name(sc);
    for (const double v : {prot, share, since(m.first_torque_s, contact), m.touchdown_to_spinup_s,
                           torque_early ? 1.0 : 0.0, since(m.wow_s, contact), ground, m.air_after_ground_s,
                           wow_ok ? 1.0 : 0.0, target, m.decel_mean_mps2, mean_err, m.decel_error_rms_mps2,
                           m.decel_error_max_pct, m.max_jerk_mps3, m.regulated_s, m.antiskid_takeover ? 1.0 : 0.0,
                           r.max_speed_error_pct, r.max_speed_error_spinup_pct, m.max_lateral_deviation_m,
                           m.runway_exit_s, m.unbraked_over_s}) {
        s += "," + fmt(v);
    }
    return s;
}

std::string landing_empty_fields() { return std::string(kColumns.size(), ','); }

bool has_landing_rows(const Table& t) {
    const int c = t.column("landing");
    return c >= 0 && std::any_of(t.rows.begin(), t.rows.end(), [&](const auto& kv) {
               return split_row(kv.second)[static_cast<size_t>(c)] == "1";
           });
}

std::string landing_json(const Table& t) {
    const int c_land = t.column("landing");
    const int c_mode = t.column("braking_mode");
    Rows all{t, {}};
    std::map<std::string, Rows> by_mode;
    for (const auto& kv : t.rows) {
        std::vector<std::string> f = split_row(kv.second);
        if (c_land < 0 || f[static_cast<size_t>(c_land)] != "1") {
            continue;
        }
        const std::string mode = f[static_cast<size_t>(c_mode)];
        const std::string key = (mode == "max" || mode == "pedals") ? "max_and_pedals" : "";
        by_mode.emplace(mode, Rows{t, {}}).first->second.f.push_back(f);
        if (!key.empty()) {
            by_mode.emplace(key, Rows{t, {}}).first->second.f.push_back(f);
        }
        if (mode == "lo" || mode == "med") {
            by_mode.emplace("lo_and_med", Rows{t, {}}).first->second.f.push_back(f);
        }
        all.f.push_back(std::move(f));
    }
    std::string s = "  \"landing\": {\n    \"wow_latency_s\": " + fmt(kWowLatency_s) + ",\n    \"all\": " +
                    group(all, "    ") + ",\n    \"by_braking_mode\": {";
    bool first = true;
    for (const auto& g : by_mode) {
        s += std::string(first ? "\n" : ",\n") + "      \"" + g.first + "\": " + group(g.second, "      ");
        first = false;
    }
    return s + "\n    }\n  }";
}

}  // namespace campaign
