// bcu_tune: parameter studies. Runs scenarios with the host firmware powered up with the default parameter set
// plus NAME=VALUE overrides, and prints one line per scenario. Host-only development tool: the flight
// parameter set is the table in firmware/config/param_table.hpp; nothing here changes it.
//   bcu_tune [NAME=VALUE ...] [law=slip|baseline] SCENARIO.ini [SCENARIO.ini ...]
// law= (or law_select=0|1, its table name) overrides every scenario's [bcu] law.
//   bcu_tune --list      one row per parameter: name default min max unit description
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "app/bcu_app.hpp"
#include "config/bcu_params.hpp"
#include "config/param_table.hpp"
#include "param_text.hpp"
#include "link/firmware_link.hpp"
#include "param_overrides.hpp"
#include "runner/lockstep_runner.hpp"
#include "runner/run_outputs.hpp"
#include "scenario/scenario.hpp"
#include "scenario/value_text.hpp"

namespace {

void usage(std::FILE* f) {
    std::fputs("usage: bcu_tune [NAME=VALUE ...] [law=slip|baseline] [--trace=DIR] SCENARIO.ini [SCENARIO.ini ...]\n"
               "       bcu_tune --list      (every parameter: name default min max unit description)\n"
               "  NAME=VALUE  a firmware parameter (bcu_tune --list) for every scenario; VALUE a plain decimal\n"
               "              (digits, optional '.' and exponent: no hex, no blank), each NAME once\n",
               f);
}

// NAME=VALUE: the parameter table decides what NAME may be (bcu_tune --list); the value is a plain decimal of
// the scenario files' grammar (value_text.hpp).
bool apply_override(bcu::BcuParams& p, const char* arg, const char* eq) {
    const std::string name(arg, static_cast<size_t>(eq - arg));
    const std::string text = eq + 1;
    const bcu::ParamEntry* const e = bcu::param_find(name.c_str());
    if (e == nullptr) {
        std::cerr << "bcu_tune: unknown parameter " << sim::shown(name) << " (bcu_tune --list shows them)\n";
        return false;
    }
    double value = 0.0;
    const bool number = sim::parse_number(text, value) && std::fabs(value) <= 3.0e38;   // a float holds it
    if (!number || !bcu::param_set_by_name(p, name.c_str(), static_cast<float>(value))) {
        std::cerr << "bcu_tune: " << name << " = " << sim::shown(text) << ": expected "
                  << (e->real != nullptr ? "a decimal number" : "a whole number") << " in ["
                  << tools::float_text(bcu::real_to_hal(e->min_value)) << ", "
                  << tools::float_text(bcu::real_to_hal(e->max_value)) << "] " << e->unit
                  << "\n";
        return false;
    }
    return true;
}

// The overrides and options of the command line into p; false (after saying why) on a bad one.
bool parse_overrides(int argc, char** argv, bcu::BcuParams& p, std::string& trace_dir, std::string& law_override,
                     bool& law_select_given) {
    std::set<std::string> names;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--trace=", 8) == 0) {
            trace_dir = argv[i] + 8;
            continue;
        }
        const char* eq = std::strchr(argv[i], '=');
        if (eq == nullptr) {
            if (argv[i][0] == '-') {
                std::cerr << "bcu_tune: unknown option " << argv[i] << "\n";
                usage(stderr);
                return false;
            }
            continue;
        }
        const std::string name(argv[i], static_cast<size_t>(eq - argv[i]));
        if (!names.insert(name == "law_select" ? std::string("law") : name).second) {
            std::cerr << "bcu_tune: " << name << " given twice (" << argv[i] << "); expected each name once\n";
            return false;
        }
        if (name == "law") {
            law_override = eq + 1;
            if (law_override != "slip" && law_override != "baseline") {
                std::cerr << "bcu_tune: expected law=slip | baseline, got " << argv[i] << "\n";
                return false;
            }
            continue;
        }
        law_select_given = law_select_given || (name == "law_select");
        if (!apply_override(p, argv[i], eq)) {
            return false;
        }
    }
    return true;
}

// The set within every range of the table and its cross-field rules; false after saying which is broken.
bool set_within_rules(const bcu::BcuParams& p) {
    if (const bcu::ParamEntry* bad = bcu::param_first_out_of_range(p)) {
        std::cerr << "bcu_tune: " << bad->name << " = " << bcu::real_to_hal(bcu::param_value(p, *bad)) << " is outside ["
                  << bcu::real_to_hal(bad->min_value) << ", " << bcu::real_to_hal(bad->max_value) << "] " << bad->unit << "\n";
        return false;
    }
    if (const char* rule = bcu::params_cross_rule_broken(p)) {
        std::cerr << "bcu_tune: the parameter set breaks a cross-field rule of params_cross_valid(): " << rule
                  << " (firmware/config/bcu_params.cpp)\n";
        return false;
    }
    return true;
}

// One scenario's line (and its fault and landing lines) of the study.
void print_result(const sim::Scenario& sc, const sim::RunResult& r) {
    double max_slip = 0.0;
    for (const auto& w : r.wheel) {
        max_slip = std::max(max_slip, w.max_slip);
    }
    std::printf("%-32s eff %6.2f %%  dist %7.1f m  min %7.1f  ratio %.4f  lock %.3f s  maxslip %.3f  ndi %4.1f %%  verr %.2f %%%s\n",
                sc.name.c_str(), r.efficiency_pct, r.stopping_distance_m, r.min_distance_m,
                r.min_distance_m > 0 ? r.stopping_distance_m / r.min_distance_m : 0.0, r.max_lock_s, max_slip,
                100.0 * sim::mean_ndi_share(r), r.max_speed_error_pct, r.reached_v_end ? "" : "  NOT STOPPED");
    if ((r.fault_time_s >= 0.0) && (r.alert_time_s >= 0.0)) {
        std::printf("%-32s fault at %.3f s  alert %.3f s after it\n", "", r.fault_time_s,
                    r.alert_time_s - r.fault_time_s);
    } else if (r.fault_time_s >= 0.0) {
        std::printf("%-32s fault at %.3f s  alert none\n", "", r.fault_time_s);
    }
    if (r.landing.landing) {
        std::printf("%-32s lateral %.2f m  heading %.2f deg  off-runway %.2f s  decel %.3f (target %.2f)\n", "",
                    r.landing.max_lateral_deviation_m, r.landing.max_heading_error_deg, r.landing.runway_exit_s,
                    r.landing.decel_mean_mps2, r.landing.autobrake_target_mps2);
    }
}

}  // namespace

int main(int argc, char** argv) {
    bcu::BcuParams p = bcu::default_params();
    if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
        std::fputs(tools::param_list_text().c_str(), stdout);
        return 0;
    }
    if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        usage(stdout);
        return 0;
    }
    int scenarios = 0;
    std::string trace_dir;
    std::string law_override;
    bool law_select_given = false;
    if (!parse_overrides(argc, argv, p, trace_dir, law_override, law_select_given)) {
        return 2;
    }
    bool any_scenario = false;
    for (int i = 1; i < argc; ++i) {
        any_scenario = any_scenario || (std::strchr(argv[i], '=') == nullptr);
    }
    if (!any_scenario) {
        std::cerr << "bcu_tune: no scenario given\n";
        usage(stderr);
        return 2;
    }
    if (!set_within_rules(p)) {
        return 2;
    }
    for (int i = 1; i < argc; ++i) {
        if (std::strchr(argv[i], '=') != nullptr || std::strncmp(argv[i], "--trace=", 8) == 0) {
            continue;
        }
        sim::Scenario sc;
        std::string err;
        if (!sim::load_scenario(argv[i], sc, err)) {
            std::cerr << "bcu_tune: " << err << "\n";
            return 2;
        }
        // The firmware exactly as a host run drives it (HAL, app layer, core), powered up with the study's set.
        if (!law_override.empty()) {
            sc.law = (law_override == "baseline") ? sim::BcuLaw::kBaseline : sim::BcuLaw::kSlip;
        } else if (law_select_given) {
            sc.law = bcu::baseline_selected(p) ? sim::BcuLaw::kBaseline : sim::BcuLaw::kSlip;
        }
        std::unique_ptr<sim::FirmwareLink> link = sim::make_host_link();
        if (!bcu::app_init(sim::scenario_firmware_params(sc, p))) {
            std::cerr << "bcu_tune: parameter set fails params_valid()\n";
            return 2;
        }
        sim::RunResult r = sim::run_closed_loop(sc, sim::link_firmware_step(*link), !trace_dir.empty());
        std::string werr;
        if (!trace_dir.empty() && !sim::write_file_atomic(trace_dir, "trace.csv", sim::trace_csv(r), werr)) {
            std::cerr << "bcu_tune: " << werr << "\n";   // the study's trace is an output: a failed one fails
            return 1;
        }
        r.min_distance_m = sim::run_min_distance(sc);
        print_result(sc, r);
        ++scenarios;
    }
    return scenarios > 0 ? 0 : 2;
}
