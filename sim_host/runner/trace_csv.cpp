// trace.csv text: one row per tick, every number as printf's %.7g writes it (format_g7: the bytes of the former
// ostream output without its per-number locale and stream machinery), each row written into room sized once.
#include <charconv>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string>

#include "runner/g7_format.hpp"
#include "runner/run_outputs.hpp"
#include "runner/trace_text.hpp"

namespace sim {

namespace {

char* num(char* p, double v) {
    *p++ = ',';
    return format_g7(p, v);
}

char* num(char* p, uint32_t v) {
    *p++ = ',';
    return std::to_chars(p, p + 10, v).ptr;   // 10 digits hold any uint32_t
}

// Wheels with the same values have the same text: a symmetric roll formats each pair once.
bool same_wheel(const TraceWheel& a, const TraceWheel& b) {
    return std::memcmp(&a, &b, offsetof(TraceWheel, faults) + sizeof(a.faults)) == 0;
}

char* wheel_text(char* p, const TraceWheel& w) {
    for (const float f : {w.omega_true_rad_s, w.omega_meas_rad_s, w.slip_true, w.slip_hat, w.setpoint,
                          w.torque_cmd_Nm, w.torque_applied_Nm, w.psi_true_Nm, w.psi_hat_Nm, w.mu, w.mu_peak,
                          w.normal_load_N}) {
        p = num(p, static_cast<double>(f));
    }
    p = num(p, static_cast<uint32_t>(w.law));
    p = num(p, static_cast<uint32_t>(w.mode));
    return num(p, static_cast<uint32_t>(w.faults));
}

char* landing_text(char* p, const TraceLanding& l) {
    for (const float f : {l.lateral_m, l.heading_deg, l.steer_deg, l.rudder_deg, l.main_load_N, l.nose_load_N,
                          l.spoilers_01, l.thrust_N, l.height_m, l.decel_mps2}) {
        p = num(p, static_cast<double>(f));
    }
    p = num(p, static_cast<uint32_t>(l.wow));
    return num(p, static_cast<uint32_t>(l.autobrake_state));
}

}  // namespace

std::string trace_header(int wheels, bool landing) {
    std::string h = "time_s,v_true_mps,v_hat_mps,distance_m,v_ref_mps,mode,alerts,faults";
    for (int i = 0; i < wheels; ++i) {
        const std::string p = "w" + std::to_string(i) + "_";
        h += "," + p + "omega_true_rad_s," + p + "omega_meas_rad_s," + p + "slip_true," + p + "slip_hat," + p +
             "slip_setpoint," + p + "torque_cmd_Nm," + p + "torque_applied_Nm," + p + "psi_true_Nm," + p +
             "psi_hat_Nm," + p + "mu," + p + "mu_peak," + p + "fz_N," + p + "law," + p + "mode," + p + "faults";
    }
    if (landing) {
        h += ",lateral_m,heading_deg,nose_steer_deg,rudder_deg,main_gear_load_N,nose_gear_load_N,spoilers_01,"
             "thrust_N,cg_height_m,decel_mps2,wow,autobrake_state";
    }
    return h + "\n";
}

char* trace_row_text(char* p, const TraceRow& row, int wheels, bool landing) {
    p = format_g7(p, row.time_s);
    p = num(p, row.v_true_mps);
    p = num(p, row.v_hat_mps);
    p = num(p, row.distance_m);
    p = num(p, row.v_ref_mps);
    p = num(p, static_cast<uint32_t>(row.mode));
    p = num(p, row.alerts);
    p = num(p, row.faults);
    const char* text[kMaxBrakedWheels] = {};
    size_t bytes[kMaxBrakedWheels] = {};
    for (int i = 0; i < wheels; ++i) {
        int twin = 0;
        while (twin < i && !same_wheel(row.wheel[twin], row.wheel[i])) {
            ++twin;
        }
        text[i] = p;
        if (twin < i) {
            bytes[i] = bytes[twin];
            std::memcpy(p, text[twin], bytes[i]);
            p += bytes[i];
        } else {
            p = wheel_text(p, row.wheel[i]);
            bytes[i] = static_cast<size_t>(p - text[i]);
        }
    }
    if (landing) {
        p = landing_text(p, row.landing);
    }
    *p++ = '\n';
    return p;
}

std::string trace_csv(const RunResult& r) {
    const std::string header = trace_header(r.wheels, r.landing.landing);
    // Not zero-filled: every byte up to the end of the text is written before it is read.
    const size_t cap = header.size() + kTraceRowMaxBytes * r.trace.size();
    std::unique_ptr<char[]> text(new char[cap]);
    std::memcpy(text.get(), header.data(), header.size());
    char* p = text.get() + header.size();
    for (const TraceRow& row : r.trace) {
        p = trace_row_text(p, row, r.wheels, r.landing.landing);
    }
    return std::string(text.get(), p);
}

}  // namespace sim
