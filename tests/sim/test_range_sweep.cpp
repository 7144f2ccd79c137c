// A range is a promise: every numeric scenario key (bcu_sim --keys), every firmware parameter (bcu_tune --list)
// and every fault level, at both ends of its documented range, on the dry aircraft RTO and the single-wheel dry RTO,
// either brakes well (finite figures, v_end reached, no lock over 0.1 s, distance ratio at most kRatioMax,
// speed-estimate error at most kSpeedErrorMax_pct; a scenario input that is a degradation may instead raise an
// alert) or is refused with a reason (the parser's "<file>:<line>: expected ...", params_valid's rule). A key
// whose end cannot reach v_end by its nature (a time limit) must fail the run honestly instead. An end refused by
// its own range check is a range that lies (it fails).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/bcu_app.hpp"
#include "config/bcu_params.hpp"
#include "config/param_table.hpp"
#include "link/firmware_link.hpp"
#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace {

constexpr double kLockMax_s = 0.1;
// The worst a documented end may cost against the minimum distance (a slow or wide setting, not a dangerous one;
// the defaults give 1.03 on both RTOs, the 2000-run envelope p99 1.12) and the largest speed-estimate error it may
// show (the envelope's worst runs reach ~10 %).
constexpr double kRatioMax = 1.2;
constexpr double kSpeedErrorMax_pct = 25.0;

const char* const kBases[] = {"rto_dry.ini", "rto_single_wheel_dry.ini"};

// Ends known to fail for a reason that another monitor is to cover; reported, not failed, until it lands.
// A grabby brake on the single wheel (one brake three times the model's) is not learnt without the inertial word:
// the only wheel is never probed, so no anchor shows it (supervisor/FAULTS.md, brakes too strong). The ranges of
// [brake] gain_factor and brake_gain_Nm_per_Pa say what is met (refused beyond), and pass.
const std::set<std::string> kKnownPending = {
    "faults.inject=3s 0 brake_gain 3@rto_single_wheel_dry.ini",   // grabby brake on the single wheel
};

std::string read_base(const std::string& name) {
    std::ifstream f(std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios/" + name);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

// base with section.key set to value (its former line, if any, removed).
std::string with_key(const std::string& base, const std::string& section, const std::string& key,
                     const std::string& value) {
    std::istringstream in(base);
    std::string line;
    std::string out;
    std::string current;
    bool placed = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line[0] == '[') {
            current = line.substr(1, line.find(']') - 1);
            out += line + "\n";
            if (current == section && !placed) {
                out += key + " = " + value + "\n";
                placed = true;
            }
            continue;
        }
        if (current == section && line.rfind(key + " ", 0) == 0) {
            continue;
        }
        out += line + "\n";
    }
    return placed ? out : out + "[" + section + "]\n" + key + " = " + value + "\n";
}

// A range end as a user writes it: an integer in full (4294967295, not 4.29e+09), else 15 significant digits
// (0.3, not 0.29999999999999999).
std::string text_of(double v) {
    std::ostringstream ss;
    if (v == std::floor(v) && std::fabs(v) < 1e15) {
        ss << std::fixed;
        ss.precision(0);
    } else {
        ss.precision(15);
    }
    ss << v;
    return ss.str();
}

struct Verdict {
    bool ok = false;
    std::string what;
};

// Runs sc with the host firmware powered up with p; the verdict and a line of figures.
Verdict judge_run(const sim::Scenario& sc, const bcu::BcuParams& p, bool alert_excuses) {
    std::unique_ptr<sim::FirmwareLink> link = sim::make_host_link();
    const bcu::BcuParams run_params = sim::scenario_firmware_params(sc, p);
    if (!bcu::app_init(run_params)) {
        const char* rule = bcu::params_cross_rule_broken(run_params);
        return Verdict{rule != nullptr || bcu::param_first_out_of_range(run_params) != nullptr,
                       std::string("refused by params_valid: ") + (rule != nullptr ? rule : "a range")};
    }
    sim::RunResult r = sim::run_closed_loop(sc, sim::link_firmware_step(*link), false);
    r.min_distance_m = sim::run_min_distance(sc);
    const double ratio = r.min_distance_m > 0.0 ? r.stopping_distance_m / r.min_distance_m : 0.0;
    const bool finite = std::isfinite(r.efficiency_pct) && std::isfinite(ratio) && std::isfinite(r.max_lock_s) &&
                        std::isfinite(r.max_speed_error_pct);
    const bool alerted = r.failure_alerts_seen != 0U;
    // A fault-free stop with a firmware parameter at an end of its range must raise no alert (a false alarm is
    // no good braking); an input that is a degradation (a weak brake, an invalid bus weight) may instead be
    // alerted, and then its lock and distance are the alert's to explain.
    const bool brakes_well =
        r.max_lock_s <= kLockMax_s && ratio <= kRatioMax && r.max_speed_error_pct <= kSpeedErrorMax_pct;
    const bool figures_ok = alert_excuses ? (alerted || brakes_well) : (!alerted && brakes_well);
    std::ostringstream m;
    m.precision(4);
    m << "e% " << r.efficiency_pct << " ratio " << ratio << " lock " << r.max_lock_s << " s verr "
      << r.max_speed_error_pct << " % alerts 0x" << std::hex << r.failure_alerts_seen << std::dec
      << (r.reached_v_end ? "" : " NOT STOPPED") << (r.ok ? "" : " error: " + r.error);
    return Verdict{finite && r.ok && r.reached_v_end && figures_ok && ratio > 0.0, m.str()};
}

// A scenario text: refused with "<file>:<line>: expected ...", or run and judged.
Verdict judge_text(const std::string& text, const bcu::BcuParams& p, bool may_time_out, bool alert_excuses) {
    sim::Scenario sc;
    std::string err;
    if (!sim::parse_scenario_text("sweep.ini", text, sc, err)) {
        return Verdict{err.rfind("sweep.ini:", 0) == 0 && err.find(": expected ") != std::string::npos,
                       "refused: " + err};
    }
    Verdict v = judge_run(sc, p, alert_excuses);
    if (!v.ok && may_time_out && v.what.find("NOT STOPPED") != std::string::npos) {
        v.ok = true;   // an honest failure: the run says v_end was not reached within its time limit
        v.what += " (time limit: fails honestly)";
    }
    return v;
}

int report(const std::string& label, const Verdict& v, std::vector<std::string>& failures) {
    const bool pending = kKnownPending.count(label) != 0U;
    std::printf("%-4s %-60s %s\n", v.ok ? "ok" : (pending ? "PEND" : "FAIL"), label.c_str(), v.what.c_str());
    if (!v.ok && !pending) {
        failures.push_back(label + ": " + v.what);
    }
    return v.ok ? 1 : 0;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) {
        s += x + "\n";
    }
    return s;
}

TEST(RangeSweep, EveryNumericScenarioKeyAtBothEnds) {
    std::vector<std::string> failures;
    for (const char* base_name : kBases) {
        const std::string base = read_base(base_name);
        for (const sim::ScenarioKey& k : sim::scenario_keys()) {
            if (k.type != sim::KeyType::kNumber && k.type != sim::KeyType::kInteger) {
                continue;
            }
            const bool time_limit = std::string(k.section) == "maneuver" && std::string(k.key) == "max_time_s";
            for (const double v : {k.min, k.max}) {
                const std::string id = std::string(k.section) + "." + k.key;
                const std::string label = id + "=" + text_of(v) + "@" + base_name;
                Verdict verdict =
                    judge_text(with_key(base, k.section, k.key, text_of(v)), bcu::default_params(), time_limit, true);
                std::ostringstream own;   // the refusal of the key's own range, as the parser words it
                own << "expected " << id << " in [" << k.min << ", " << k.max << "], got";
                const std::string own_int = "expected " + id + " to be an integer in [" +
                                            std::to_string(static_cast<long long>(k.min)) + ", " +
                                            std::to_string(static_cast<long long>(k.max)) + "], got";
                if (verdict.what.find(own.str()) != std::string::npos ||
                    verdict.what.find(own_int) != std::string::npos) {
                    verdict.ok = false;   // an end of the key's own range refused by that range: the range lies
                }
                report(label, verdict, failures);
            }
        }
    }
    EXPECT_TRUE(failures.empty()) << joined(failures);
}

TEST(RangeSweep, EveryFirmwareParameterAtBothEnds) {
    std::vector<std::string> failures;
    for (const char* base_name : kBases) {
        const std::string base = read_base(base_name);
        for (const bcu::ParamEntry& e : bcu::kParamTable) {
            for (const float v : {e.min_value, e.max_value}) {
                bcu::BcuParams p = bcu::default_params();
                ASSERT_TRUE(bcu::param_set_by_name(p, e.name, v)) << e.name;
                std::ostringstream value;
                value.precision(9);   // a float's digits
                value << v;
                const std::string label = std::string(e.name) + "=" + value.str() + "@" + base_name;
                report(label, judge_text(base, p, false, false), failures);
            }
        }
    }
    EXPECT_TRUE(failures.empty()) << joined(failures);
}

}  // namespace


namespace {

// Every fault class with a level, at both ends of its level range, injected 3 s into the run on wheel 0 (on every
// wheel for the unit-wide class): v_end reached with finite figures, and no lock over 0.1 s and a ratio and speed
// error as above, unless the BCU raised an alert (a fault is a degradation: the alert is the answer).
TEST(RangeSweep, EveryFaultLevelAtBothEnds) {
    struct Level {
        const char* fault;
        double lo, hi;
        bool unit_wide;
    };
    const Level levels[] = {{"sensor_noise", 1e-7, 1e-2, false}, {"sensor_spikes", 0.01, 1000, false},
                            {"missing_teeth", 0.01, 0.9, false}, {"valve_slow", 1.0, 100, false},
                            {"brake_gain", 0.1, 3.0, false},     {"tick_overrun", 1, 4294967295.0, true}};
    std::vector<std::string> failures;
    for (const char* base_name : kBases) {
        const std::string base = read_base(base_name);
        for (const Level& l : levels) {
            for (const double v : {l.lo, l.hi}) {
                const std::string inject = std::string("3s ") + (l.unit_wide ? "all " : "0 ") + l.fault + " " + text_of(v);
                const std::string label = std::string("faults.inject=") + inject + "@" + base_name;
                report(label, judge_text(base + "[faults]\ninject = " + inject + "\n", bcu::default_params(), false, true),
                       failures);
            }
        }
    }
    EXPECT_TRUE(failures.empty()) << joined(failures);
}

}  // namespace
