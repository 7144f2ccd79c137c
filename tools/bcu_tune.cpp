// bcu_tune: parameter studies. Runs scenarios with the host firmware powered up with the default parameter set
// plus NAME=VALUE overrides, and prints one line per scenario. Host-only development tool: the flight
// parameter set is the table in firmware/config/param_table.hpp; nothing here changes it.
//   bcu_tune [NAME=VALUE ...] [law=slip|baseline] SCENARIO.ini [SCENARIO.ini ...]
// law= (or law_select=0|1, its table name) overrides every scenario's [bcu] law.
//   bcu_tune --list      one row per parameter: name default min max unit description
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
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

namespace {

// NAME=VALUE: the parameter table decides what NAME may be (bcu_tune --list).
bool apply_override(bcu::BcuParams& p, const char* arg, const char* eq) {
    const std::string name(arg, static_cast<size_t>(eq - arg));
    const char* text = eq + 1;
    char* end = nullptr;
    const float value = std::strtof(text, &end);
    if (bcu::param_find(name.c_str()) == nullptr) {
        std::cerr << "bcu_tune: unknown parameter " << name << " (bcu_tune --list shows them)\n";
        return false;
    }
    if (end == text || *end != '\0' || !bcu::param_set_by_name(p, name.c_str(), value)) {
        std::cerr << "bcu_tune: " << name << "=" << text << ": expected "
                  << (bcu::param_find(name.c_str())->real != nullptr ? "a number" : "a whole number") << "\n";
        return false;
    }
    return true;
}

struct TuneOptions {
    std::string trace_dir;
    std::string law_override;
    bool law_select_given = false;
};

// The NAME=VALUE overrides, law= and --trace= of the command line; false (the message printed) on a bad one or a
// set outside the table's ranges or cross-field rules.
bool parse_args(const int argc, char** argv, bcu::BcuParams& p, TuneOptions& o) {
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--trace=", 8) == 0) {
            o.trace_dir = argv[i] + 8;
            continue;
        }
        const char* eq = std::strchr(argv[i], '=');
        if (eq == nullptr) {
            continue;
        }
        if (std::strncmp(argv[i], "law=", 4) == 0) {
            o.law_override = eq + 1;
            if (o.law_override != "slip" && o.law_override != "baseline") {
                std::cerr << "bcu_tune: expected law=slip | baseline, got " << argv[i] << "\n";
                return false;
            }
            continue;
        }
        o.law_select_given = o.law_select_given || (std::strncmp(argv[i], "law_select=", 11) == 0);
        if (!apply_override(p, argv[i], eq)) {
            return false;
        }
    }
    if (const bcu::ParamEntry* bad = bcu::param_first_out_of_range(p)) {
        std::cerr << "bcu_tune: " << bad->name << " = " << bcu::param_value(p, *bad) << " is outside ["
                  << bad->min_value << ", " << bad->max_value << "] " << bad->unit << "\n";
        return false;
    }
    if (!bcu::params_cross_valid(p)) {
        std::cerr << "bcu_tune: the parameter set breaks a cross-field rule of params_cross_valid() "
                     "(firmware/config/bcu_params.cpp)\n";
        return false;
    }
    return true;
}

// One line per run, plus the fault's alert latency and the landing figures where the run has them.
void print_run(const sim::Scenario& sc, const sim::RunResult& r) {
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
    int scenarios = 0;
    TuneOptions o;
    if (!parse_args(argc, argv, p, o)) {
        return 2;
    }
    for (int i = 1; i < argc; ++i) {
        if (std::strchr(argv[i], '=') != nullptr) {
            continue;
        }
        sim::Scenario sc;
        std::string err;
        if (!sim::load_scenario(argv[i], sc, err)) {
            std::cerr << "bcu_tune: " << err << "\n";
            return 2;
        }
        // The firmware exactly as a host run drives it (HAL, app layer, core), powered up with the study's set.
        if (!o.law_override.empty()) {
            sc.law = (o.law_override == "baseline") ? sim::BcuLaw::kBaseline : sim::BcuLaw::kSlip;
        } else if (o.law_select_given) {
            sc.law = bcu::baseline_selected(p) ? sim::BcuLaw::kBaseline : sim::BcuLaw::kSlip;
        }
        std::unique_ptr<sim::FirmwareLink> link = sim::make_host_link();
        if (!bcu::app_init(sim::scenario_firmware_params(sc, p))) {
            std::cerr << "bcu_tune: parameter set fails params_valid()\n";
            return 2;
        }
        sim::RunResult r = sim::run_closed_loop(sc, sim::link_firmware_step(*link), !o.trace_dir.empty());
        if (!o.trace_dir.empty()) {
            std::string werr;
            sim::write_file_atomic(o.trace_dir, "trace.csv", sim::trace_csv(r), werr);
        }
        r.min_distance_m = sim::run_min_distance(sc);
        print_run(sc, r);
        ++scenarios;
    }
    return scenarios > 0 ? 0 : 2;
}
