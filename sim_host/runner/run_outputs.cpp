#include "runner/run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "plant/plant.hpp"
#include "runner/output_text.hpp"
#include "runner/replace_file.hpp"
#include "runner/write_fault.hpp"

namespace sim {

namespace {

// JSON has no NaN or infinity: a non-finite figure is written as null (the run's "error" says why).
struct Num {
    double v;
};
std::ostream& operator<<(std::ostream& o, const Num n) {
    if (std::isfinite(n.v)) {
        o << n.v;
    } else {
        o << "null";
    }
    return o;
}

const char* model_name(PlantConfig::Model m) {
    return (m == PlantConfig::Model::kAircraft) ? "aircraft" : "single_wheel";
}

// The landing fields of summary.json (landing runs only).
void write_landing_json(std::ostream& o, const LandingMetrics& l) {
    o << "  \"main_contact_s\": " << Num{l.main_contact_s} << ",\n";
    o << "  \"nose_contact_s\": " << Num{l.nose_contact_s} << ",\n";
    o << "  \"wow_s\": " << Num{l.wow_s} << ",\n";
    o << "  \"touchdown_to_spinup_s\": " << Num{l.touchdown_to_spinup_s} << ",\n";
    o << "  \"first_brake_torque_s\": " << Num{l.first_torque_s} << ",\n";
    o << "  \"autobrake_target_mps2\": " << Num{l.autobrake_target_mps2} << ",\n";
    o << "  \"autobrake_onset_s\": " << Num{l.autobrake_onset_s} << ",\n";
    o << "  \"regulated_end_s\": " << Num{l.regulated_end_s} << ",\n";
    o << "  \"regulated_s\": " << Num{l.regulated_s} << ",\n";
    o << "  \"decel_mean_mps2\": " << Num{l.decel_mean_mps2} << ",\n";
    o << "  \"decel_error_rms_mps2\": " << Num{l.decel_error_rms_mps2} << ",\n";
    o << "  \"decel_error_max_pct\": " << Num{l.decel_error_max_pct} << ",\n";
    o << "  \"max_jerk_mps3\": " << Num{l.max_jerk_mps3} << ",\n";
    o << "  \"antiskid_takeover\": " << (l.antiskid_takeover ? "true" : "false") << ",\n";
    o << "  \"antiskid_takeover_s\": " << Num{l.antiskid_takeover_s} << ",\n";
    o << "  \"unbraked_over_s\": " << Num{l.unbraked_over_s} << ",\n";
    o << "  \"max_lateral_deviation_m\": " << Num{l.max_lateral_deviation_m} << ",\n";
    o << "  \"max_heading_error_deg\": " << Num{l.max_heading_error_deg} << ",\n";
    o << "  \"split_friction\": " << (l.split_friction ? "true" : "false") << ",\n";
    o << "  \"runway_exit_s\": " << Num{l.runway_exit_s} << ",\n";
}

}  // namespace

std::string summary_json(const Scenario& sc, const RunResult& r, const std::map<std::string, double>& extra) {
    std::ostringstream o;
    o << std::setprecision(10);
    o << "{\n";
    o << "  \"scenario\": " << json_string(sc.name) << ",\n";
    o << "  \"description\": " << json_string(sc.description) << ",\n";
    o << "  \"model\": \"" << model_name(sc.plant.model) << "\",\n";
    o << "  \"law\": \"" << bcu_law_name(sc.law) << "\",\n";
    o << "  \"mass_kg\": " << Num{sc.plant.mass_kg} << ",\n";
    o << "  \"brake_gain_factor\": " << Num{sc.plant.brake_gain_factor} << ",\n";
    o << "  \"runway\": [";
    for (size_t i = 0; i < sc.plant.runway.size(); ++i) {
        const RunwaySegment& seg = sc.plant.runway[i];
        o << (i ? ", " : "") << "{\"start_m\": " << Num{seg.start_m} << ", \"condition\": \""
          << runway_condition_name(seg.condition) << "\"";
        if (seg.split) {
            o << ", \"condition_right\": \"" << runway_condition_name(seg.condition_right) << "\"";
        }
        o << "}";
    }
    o << "],\n";
    o << "  \"v0_mps\": " << Num{sc.plant.v0_mps} << ",\n";
    o << "  \"v_end_mps\": " << Num{sc.v_end_mps} << ",\n";
    o << "  \"reached_v_end\": " << (r.reached_v_end ? "true" : "false") << ",\n";
    o << "  \"error\": ";
    if (r.error.empty()) {
        o << "null,\n";
    } else {
        o << json_string(r.error) << ",\n";
    }
    o << "  \"stopping_distance_m\": " << Num{r.stopping_distance_m} << ",\n";
    o << "  \"min_distance_m\": " << Num{r.min_distance_m} << ",\n";
    o << "  \"distance_ratio\": " << Num{(r.min_distance_m > 0.0) ? r.stopping_distance_m / r.min_distance_m : 0.0}
      << ",\n";
    o << "  \"efficiency_pct\": " << Num{r.efficiency_pct} << ",\n";
    o << "  \"max_lock_s\": " << Num{r.max_lock_s} << ",\n";
    o << "  \"max_speed_error_pct\": " << Num{r.max_speed_error_pct} << ",\n";
    o << "  \"final_speed_mps\": " << Num{r.final_speed_mps} << ",\n";
    o << "  \"braking_time_s\": " << Num{r.braking_time_s} << ",\n";
    o << "  \"sim_time_s\": " << Num{r.sim_time_s} << ",\n";
    o << "  \"ticks\": " << r.ticks << ",\n";
    o << "  \"faults_applied\": " << r.faults_applied << ",\n";
    o << "  \"fault_time_s\": " << Num{r.fault_time_s} << ",\n";
    o << "  \"fault_detect_time_s\": " << Num{r.detect_time_s} << ",\n";
    o << "  \"fault_alert_time_s\": " << Num{r.alert_time_s} << ",\n";
    o << "  \"final_faults\": " << r.final_faults << ",\n";
    o << "  \"final_alerts\": " << r.final_alerts << ",\n";
    o << "  \"final_mode\": " << static_cast<int>(r.final_mode) << ",\n";
    if (bcu::kRealIsFixed) {
        o << "  \"saturations\": " << r.saturations << ",\n";
    }
    if (r.landing.landing) {
        write_landing_json(o, r.landing);
    }
    for (const auto& kv : extra) {
        o << "  " << json_string(kv.first) << ": " << Num{kv.second} << ",\n";
    }
    o << "  \"wheels\": [\n";
    for (size_t i = 0; i < r.wheel.size(); ++i) {
        const WheelMetrics& w = r.wheel[i];
        o << "    {\"wheel\": " << i << ", \"efficiency_pct\": " << Num{w.efficiency_pct} << ", \"max_lock_s\": "
          << Num{w.max_lock_s} << ", \"max_slip\": " << Num{w.max_slip} << ", \"ndi_share\": " << Num{w.ndi_share} << "}"
          << (i + 1 < r.wheel.size() ? "," : "") << "\n";
    }
    o << "  ]\n}\n";
    return o.str();
}

std::string human_summary(const Scenario& sc, const RunResult& r) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(1);
    o << "scenario " << sc.name << " (" << model_name(sc.plant.model) << ", " << sc.plant.mass_kg << " kg, "
      << sc.plant.v0_mps << " -> " << sc.v_end_mps << " m/s"
      << ((sc.law == BcuLaw::kSlip) ? "" : ", law baseline") << ")\n";
    o << "  stopping distance  " << r.stopping_distance_m << " m   (minimum attainable " << r.min_distance_m
      << " m, ratio " << std::setprecision(3)
      << ((r.min_distance_m > 0.0) ? r.stopping_distance_m / r.min_distance_m : 0.0) << ")\n";
    o << std::setprecision(2);
    o << "  efficiency (eq.47) " << r.efficiency_pct << " %\n";
    o << "  longest lock       " << r.max_lock_s << " s (slip >= 0.9)\n";
    o << "  speed-estimate err " << r.max_speed_error_pct << " % max\n";
    o << "  final speed        " << r.final_speed_mps << " m/s after " << r.sim_time_s << " s (" << r.ticks
      << " ticks)" << (r.reached_v_end ? "" : "  [v_end NOT reached]") << "\n";
    if (r.landing.landing) {
        const LandingMetrics& l = r.landing;
        o << std::setprecision(2) << "  touchdown          main gear " << l.main_contact_s << " s, spin-up after "
          << l.touchdown_to_spinup_s << " s, nose gear " << l.nose_contact_s << " s, first brake torque "
          << l.first_torque_s << " s\n";
        if (l.autobrake_target_mps2 > 0.0) {
            o << "  autobrake          target " << l.autobrake_target_mps2 << " m/s^2, regulated " << l.regulated_s
              << " s, mean " << l.decel_mean_mps2
              << " (rms error " << l.decel_error_rms_mps2 << ", max " << std::setprecision(1)
              << l.decel_error_max_pct << " %), max jerk " << std::setprecision(2) << l.max_jerk_mps3 << " m/s^3\n";
            if (l.antiskid_takeover) {
                o << "  autobrake          runway cannot give the target: antiskid took over at "
                  << l.antiskid_takeover_s << " s (no lock: longest " << r.max_lock_s << " s)\n";
            }
        }
        o << "  lateral            max deviation " << l.max_lateral_deviation_m << " m, max heading error "
          << l.max_heading_error_deg << " deg" << (l.split_friction ? " (split friction)" : "");
        if (l.runway_exit_s >= 0.0) {
            o << ", off a 45 m runway at " << l.runway_exit_s << " s";
        }
        o << "\n";
    }
    if (r.faults_applied > 0) {
        o << std::setprecision(3) << "  fault injected     t = " << r.fault_time_s << " s; detected after "
          << ((r.detect_time_s >= 0.0) ? (r.detect_time_s - r.fault_time_s) * 1000.0 : -1.0) << " ms, alert after "
          << ((r.alert_time_s >= 0.0) ? (r.alert_time_s - r.fault_time_s) * 1000.0 : -1.0)
          << " ms; faults 0x" << std::hex << r.final_faults << " alerts 0x" << r.final_alerts << std::dec
          << " mode " << static_cast<int>(r.final_mode) << "\n";
    }
    return o.str();
}

bool write_file_atomic(const std::string& dir, const std::string& name, const std::string& text, std::string& error) {
    const std::string final_path = dir + "/" + name;
    const std::string tmp_path = final_path + ".tmp";
    {
        std::ofstream f(tmp_path, std::ios::binary | std::ios::trunc);
        if (!f) {
            error = "cannot write " + tmp_path;
            return false;
        }
        f.write(text.data(), static_cast<std::streamsize>(text.size()));   // one buffered write
        f.flush();
        if (!f.good() || write_fault_injected(final_path)) {
            f.close();
            std::remove(tmp_path.c_str());
            error = "write failed: " + tmp_path;
            return false;
        }
    }
    return replace_file(tmp_path, final_path, error);
}

const std::vector<std::string>& run_output_files() {
    static const std::vector<std::string> names = {
        "summary.json",  "trace.csv",      "tick_timing.csv",    "timing_report.txt", "speeds.png",
        "slip.png",      "aircraft_speed.png", "grip_moment.png", "landing.png"};
    return names;
}

void remove_run_outputs(const std::string& dir) {
    for (const std::string& name : run_output_files()) {
        const std::string path = dir + "/" + name;
        std::remove(path.c_str());
        std::remove((path + ".tmp").c_str());
    }
}

}  // namespace sim
