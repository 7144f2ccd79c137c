#include "campaign_stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "campaign_format.hpp"
#include "campaign_landing_stats.hpp"
#include "runner/output_text.hpp"

namespace campaign {

bool lock_at_step(const double lock_after_step_s) {
    return (lock_after_step_s >= 0.0) && (lock_after_step_s <= kStepLockWindow_s);
}

namespace {

struct Col {
    int rc, eff, ratio, lock, err_pct, err_mps, reached, cls, band, uniform, after_step;
};

Col columns(const Table& t) {
    return Col{t.column("rc"), t.column("efficiency_pct"), t.column("distance_ratio"), t.column("longest_lock_s"),
               t.column("speed_err_max_pct"), t.column("speed_err_max_mps"), t.column("reached_v_end"),
               t.column("runway_class"), t.column("gain_band"), t.column("uniform_share_ratio"),
               t.column("lock_after_step_s")};
}

double num(const std::vector<std::string>& f, int col, bool& ok) {
    double v = 0.0;
    ok = col >= 0 && parse_double(f[static_cast<size_t>(col)], v);
    return v;
}

std::string block(const std::vector<double>& v, const std::vector<std::pair<const char*, double>>& which,
                  bool with_mean, bool with_min) {
    if (v.empty()) {
        return "null";
    }
    std::string s = "{";
    bool first = true;
    const auto put = [&](const char* name, double x) {
        s += std::string(first ? "" : ", ") + "\"" + name + "\": " + fmt(x);
        first = false;
    };
    if (with_min) {
        put("min", *std::min_element(v.begin(), v.end()));
    }
    for (const auto& w : which) {
        put(w.first, percentile(v, w.second));
    }
    if (with_mean) {
        double sum = 0.0;
        for (const double x : v) {
            sum += x;
        }
        put("mean", sum / static_cast<double>(v.size()));
    }
    return s + "}";
}

// Figures of one group of rows (all, one runway class, one gain band), as JSON members at `indent`.
std::string group_body(const Table& t, const std::vector<const std::string*>& rows, const std::string& indent) {
    const Col c = columns(t);
    int64_t failed = 0;
    int64_t locks = 0;
    int64_t locks_at_step = 0;
    int64_t not_reached = 0;
    std::vector<double> eff, ratio, err_pct, err_mps, lock, uniform;
    for (const std::string* line : rows) {
        const std::vector<std::string> f = split_row(*line);
        bool ok = false;
        const double rc = num(f, c.rc, ok);
        double x = num(f, c.reached, ok);
        not_reached += (ok && x == 0.0) ? 1 : 0;
        if (!ok || rc != 0.0) {
            ++failed;   // counted, and no figure of it: a run that did not finish is no stop
            continue;
        }
        x = num(f, c.lock, ok);
        if (ok) {
            lock.push_back(x);
            locks += x > kLockLimit_s ? 1 : 0;
            bool after_ok = false;
            const double after = num(f, c.after_step, after_ok);
            locks_at_step += (x > kLockLimit_s && after_ok && lock_at_step(after)) ? 1 : 0;
        }
        if ((x = num(f, c.eff, ok)), ok) eff.push_back(x);
        if ((x = num(f, c.ratio, ok)), ok && x > 0.0) ratio.push_back(x);
        if ((x = num(f, c.err_pct, ok)), ok) err_pct.push_back(x);
        if ((x = num(f, c.err_mps, ok)), ok) err_mps.push_back(x);
        if ((x = num(f, c.uniform, ok)), ok && x > 0.0) uniform.push_back(x);
    }
    const std::vector<std::pair<const char*, double>> tail = {{"median", 50}, {"p95", 95}, {"p99", 99}, {"max", 100}};
    std::string s;
    s += indent + "  \"runs\": " + fmt(static_cast<int64_t>(rows.size())) + ",\n";
    s += indent + "  \"failed\": " + fmt(failed) + ",\n";
    s += indent + "  \"finished\": " + fmt(static_cast<int64_t>(rows.size()) - failed) + ",\n";
    s += indent + "  \"not_reached_v_end\": " + fmt(not_reached) + ",\n";
    s += indent + "  \"locks_over_0_1s\": " + fmt(locks) + ",\n";
    s += indent + "  \"locks_over_0_1s_at_friction_step\": " + fmt(locks_at_step) + ",\n";
    s += indent + "  \"efficiency_pct\": " +
         block(eff, {{"p1", 1}, {"p5", 5}, {"median", 50}}, true, true) + ",\n";
    s += indent + "  \"distance_ratio\": " + block(ratio, tail, false, false) + ",\n";
    s += indent + "  \"uniform_share_ratio\": " + block(uniform, tail, false, false) + ",\n";
    s += indent + "  \"longest_lock_s\": " + block(lock, tail, false, false) + ",\n";
    s += indent + "  \"speed_err_max_pct\": " + block(err_pct, tail, false, false) + ",\n";
    s += indent + "  \"speed_err_max_mps\": " + block(err_mps, tail, false, false);
    return s;
}

std::string group_json(const Table& t, const std::vector<const std::string*>& rows, const std::string& indent) {
    return "{\n" + group_body(t, rows, indent) + "\n" + indent + "}";
}

std::string split_json(const Table& t, int col, const std::string& indent) {
    std::map<std::string, std::vector<const std::string*>> groups;
    for (const auto& kv : t.rows) {
        const std::vector<std::string> f = split_row(kv.second);
        const std::string key = col >= 0 ? f[static_cast<size_t>(col)] : "";
        groups[key.empty() ? "none" : key].push_back(&kv.second);
    }
    std::string s = "{";
    bool first = true;
    for (const auto& g : groups) {
        s += std::string(first ? "\n" : ",\n") + indent + "  \"" + g.first + "\": " + group_json(t, g.second, indent + "  ");
        first = false;
    }
    return s + "\n" + indent + "}";
}

// Per fault class (the sample.fault.class column): the group's figures and the crew-alert delay after the fault
// (fault_alert_delay_s; -1 = never alerted), median and max, R-13.
std::string fault_class_json(const Table& t, int cls_col, const std::string& indent) {
    const int delay_col = t.column("fault_alert_delay_s");
    std::map<std::string, std::vector<const std::string*>> groups;
    for (const auto& kv : t.rows) {
        groups[split_row(kv.second)[static_cast<size_t>(cls_col)]].push_back(&kv.second);
    }
    std::string s = "{";
    bool first = true;
    for (const auto& g : groups) {
        std::vector<double> delay;
        int64_t never = 0;
        for (const std::string* line : g.second) {
            bool ok = false;
            const double d = num(split_row(*line), delay_col, ok);
            never += (ok && d < 0.0) ? 1 : 0;
            if (ok && d >= 0.0) delay.push_back(d);
        }
        const std::string in = indent + "  ";
        s += std::string(first ? "\n" : ",\n") + in + "\"" + g.first + "\": {\n" + group_body(t, g.second, in) + ",\n" +
             in + "  \"alert_delay_s\": " + block(delay, {{"median", 50}, {"max", 100}}, false, false) + ",\n" + in +
             "  \"never_alerted\": " + fmt(never) + "\n" + in + "}";
        first = false;
    }
    return s + "\n" + indent + "}";
}

}  // namespace

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const double pos = p / 100.0 * static_cast<double>(v.size() - 1U);
    const size_t lo = static_cast<size_t>(std::floor(pos));
    const size_t hi = std::min(lo + 1U, v.size() - 1U);
    const double frac = pos - static_cast<double>(lo);
    return frac == 0.0 ? v[lo] : v[lo] + (v[hi] - v[lo]) * frac;
}

std::vector<int64_t> worst_runs(const Table& t, size_t n) {
    const Col c = columns(t);
    struct Key {
        int64_t index;
        bool failed;
        double ratio;
    };
    std::vector<Key> keys;
    for (const auto& kv : t.rows) {
        const std::vector<std::string> f = split_row(kv.second);
        bool ok = false;
        const double rc = num(f, c.rc, ok);
        const bool failed = !ok || rc != 0.0;
        const double ratio = num(f, c.ratio, ok);
        keys.push_back(Key{kv.first, failed, ok ? ratio : 0.0});
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
        if (a.failed != b.failed) return a.failed;
        if (a.ratio != b.ratio) return a.ratio > b.ratio;
        return a.index < b.index;
    });
    std::vector<int64_t> out;
    for (size_t k = 0; k < keys.size() && k < n; ++k) {
        out.push_back(keys[k].index);
    }
    return out;
}

std::string campaign_json(const Spec& spec, const Table& t, const std::string& shard, const std::vector<int64_t>& worst,
                          const std::string& error) {
    std::vector<const std::string*> all;
    for (const auto& kv : t.rows) {
        all.push_back(&kv.second);
    }
    const Col c = columns(t);
    std::string s = "{\n";
    s += "  \"campaign\": " + sim::json_string(spec.name) + ",\n";
    s += "  \"model\": \"" + spec.model + "\",\n";
    s += "  \"law\": \"" + spec.law + "\",\n";
    s += "  \"seed\": " + fmt(spec.seed) + ",\n";
    s += "  \"runs_requested\": " + fmt(spec.runs) + ",\n";
    s += "  \"shard\": \"" + shard + "\",\n";
    s += "  \"lock_limit_s\": " + fmt(kLockLimit_s) + ",\n";
    s += "  \"error\": " + (error.empty() ? std::string("null") : sim::json_string(error)) + ",\n";
    std::string w;
    for (const int64_t i : worst) {
        w += (w.empty() ? "" : ", ") + fmt(i);
    }
    s += "  \"worst_runs\": [" + w + "],\n";
    s += group_body(t, all, "") + ",\n";
    s += has_landing_rows(t) ? landing_json(t) + ",\n" : "";
    s += "  \"by_runway_class\": " + split_json(t, c.cls, "  ") + ",\n";
    s += "  \"by_gain_band\": " + split_json(t, c.band, "  ");
    const int fault_col = t.column("sample.fault.class");
    if (fault_col >= 0) {
        s += ",\n  \"by_fault_class\": " + fault_class_json(t, fault_col, "  ");
    }
    return s + "\n}\n";
}

}  // namespace campaign
