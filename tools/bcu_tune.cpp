// bcu_tune: parameter studies. Runs scenarios with the firmware core configured from the default parameter set
// plus NAME=VALUE overrides, and prints one line per scenario. Host-only development tool: the flight
// parameter set is firmware/config/bcu_params.cpp; nothing here changes it.
//   bcu_tune [NAME=VALUE ...] SCENARIO.ini [SCENARIO.ini ...]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>

#include "config/bcu_params.hpp"
#include "core/bcu_core.hpp"
#include "runner/lockstep_runner.hpp"
#include "runner/run_outputs.hpp"
#include "scenario/scenario.hpp"

namespace {

std::map<std::string, float*> real_fields(bcu::BcuParams& p) {
    return {{"wheel_inertia_kgm2", &p.wheel_inertia_kgm2}, {"rolling_radius_m", &p.rolling_radius_m},
            {"eso_l1_1_s", &p.eso_l1_1_s}, {"eso_l2_over_j_1_s2", &p.eso_l2_over_j_1_s2},
            {"kd_window_s", &p.kd_window_s}, {"pi_alpha_1_s", &p.pi_alpha_1_s}, {"gamma0_Nm", &p.gamma0_Nm},
            {"gamma1_Nm", &p.gamma1_Nm}, {"ndi_gamma_Nm_per_m", &p.ndi_gamma_Nm_per_m},
            {"ndi_transition_tau_s", &p.ndi_transition_tau_s}, {"hysteresis_slip", &p.hysteresis_slip}, {"hysteresis_ratio", &p.hysteresis_ratio},
            {"setpoint_creep_per_s", &p.setpoint_creep_per_s}, {"setpoint_backoff", &p.setpoint_backoff},
            {"setpoint_min", &p.setpoint_min}, {"setpoint_max", &p.setpoint_max},
            {"setpoint_ceiling_ratio", &p.setpoint_ceiling_ratio},
            {"setpoint_ceiling_relax_per_s", &p.setpoint_ceiling_relax_per_s}, {"ndi_dump_slip", &p.ndi_dump_slip},
            {"probe_first_s", &p.probe_first_s}, {"probe_period_s", &p.probe_period_s},
            {"probe_max_s", &p.probe_max_s}, {"probe_min_speed_mps", &p.probe_min_speed_mps},
            {"slip_setpoint", &p.slip_setpoint}, {"setpoint_tau_s", &p.setpoint_tau_s},
            {"antiskid_cutout_mps", &p.antiskid_cutout_mps}};
}

}  // namespace

int main(int argc, char** argv) {
    bcu::BcuParams p = bcu::default_params();
    auto fields = real_fields(p);
    int scenarios = 0;
    std::string trace_dir;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--trace=", 8) == 0) {
            trace_dir = argv[i] + 8;
            continue;
        }
        const char* eq = std::strchr(argv[i], '=');
        if (eq == nullptr) {
            continue;
        }
        const std::string name(argv[i], static_cast<size_t>(eq - argv[i]));
        const auto it = fields.find(name);
        if (it == fields.end()) {
            std::cerr << "bcu_tune: unknown parameter " << name << "\n";
            return 2;
        }
        *it->second = std::strtof(eq + 1, nullptr);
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
        bcu::BcuCore core;
        if (!core.configure(p)) {
            std::cerr << "bcu_tune: parameter set fails params_valid()\n";
            return 2;
        }
        sim::FirmwareStep step = [&core](const hal::SensorFrame& f, bcu::BcuOutput& out, std::string&) {
            bcu::BcuInput in{};
            in.time_us = f.timer_us;
            in.tick = f.tick;
            for (int w = 0; w < 4; ++w) {
                in.wheel[w].tooth_count = f.wheel[w].edge_count;
                in.wheel[w].last_edge_time_us = f.wheel[w].last_edge_time_us;
                in.wheel[w].pressure_Pa = f.pressure_Pa[w];
            }
            in.pedal_01[0] = in.pedal_01[1] = f.pilot.pedal_left_01;
            in.pedal_01[2] = in.pedal_01[3] = f.pilot.pedal_right_01;
            in.weight_on_wheels = f.discretes.weight_on_wheels;
            in.brake_enable = f.discretes.brake_enable;
            in.gross_weight_kg = f.discretes.gross_weight_kg;
            in.program_pins_wheels = f.discretes.program_pins_wheels;
            core.tick(in, out);
            return true;
        };
        sim::RunResult r = sim::run_closed_loop(sc, step, !trace_dir.empty());
        if (!trace_dir.empty()) {
            std::string werr;
            sim::write_file_atomic(trace_dir, "trace.csv", sim::trace_csv(r), werr);
        }
        r.min_distance_m = sim::run_min_distance(sc);
        double ndi = 0.0, max_slip = 0.0;
        for (const auto& w : r.wheel) {
            ndi += w.ndi_share / static_cast<double>(r.wheel.size());
            max_slip = std::max(max_slip, w.max_slip);
        }
        std::printf("%-32s eff %6.2f %%  dist %7.1f m  min %7.1f  ratio %.4f  lock %.3f s  maxslip %.3f  ndi %4.1f %%  verr %.2f %%%s\n",
                    sc.name.c_str(), r.efficiency_pct, r.stopping_distance_m, r.min_distance_m,
                    r.min_distance_m > 0 ? r.stopping_distance_m / r.min_distance_m : 0.0, r.max_lock_s, max_slip,
                    100.0 * ndi, r.max_speed_error_pct, r.reached_v_end ? "" : "  NOT STOPPED");
        ++scenarios;
    }
    return scenarios > 0 ? 0 : 2;
}
