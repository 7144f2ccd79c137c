#include "runner/run_record.hpp"

#include "supervisor/supervisor_types.hpp"

namespace sim {

namespace {
// Fault bits that are status, not latched failures (crew-input and weight validity).
constexpr uint32_t kStatusFaultBits = bcu::fault::kWeightInvalid | bcu::fault::kInputInvalid;
// Alert bits that are status, not failure annunciation (protection release, autobrake limited by the antiskid).
constexpr uint32_t kStatusAlertBits = bcu::alert::kReleaseActive | bcu::alert::kAutobrakeLimited;
}  // namespace

LandingSample landing_sample(const Plant& plant, const bcu::BcuOutput& out, bool wow, int n) {
    LandingSample s{};
    s.time_s = plant.time_s();
    s.v_true_mps = plant.speed_mps();
    s.truth = plant.landing_truth();
    s.wow = wow;
    s.unit_mode = out.mode;
    s.autobrake_state = out.autobrake_state;
    s.alerts = out.alerts;
    for (int i = 0; i < n; ++i) {
        const WheelTruth w = plant.wheel(i);
        s.slip_true[i] = w.slip;
        s.slip_hat[i] = static_cast<double>(out.wheel[i].slip_hat);
        s.setpoint[i] = static_cast<double>(out.wheel[i].slip_setpoint);
        s.torque_Nm[i] = w.torque_Nm;
        s.omega_rad_s[i] = w.omega_rad_s;
    }
    return s;
}

TraceLanding trace_landing(const LandingSample& s, double decel_mps2) {
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    const LandingTruth& t = s.truth;
    return TraceLanding{static_cast<float>(t.lateral_m),   static_cast<float>(t.heading_rad * kDeg),
                        static_cast<float>(t.nose_steer_rad * kDeg), static_cast<float>(t.rudder_rad * kDeg),
                        static_cast<float>(t.main_gear_load_N), static_cast<float>(t.nose_gear_load_N),
                        static_cast<float>(t.spoilers_01), static_cast<float>(t.thrust_N),
                        static_cast<float>(t.height_m), static_cast<float>(decel_mps2),
                        static_cast<uint8_t>(s.wow ? 1U : 0U), s.autobrake_state};
}

TraceRow trace_row(const Plant& plant, const bcu::BcuOutput& out, int n, bool braking, const TraceLanding& landing) {
    TraceRow row{};
    row.time_s = plant.time_s();
    row.v_true_mps = plant.speed_mps();
    row.v_hat_mps = static_cast<double>(out.v_hat_mps);
    row.distance_m = braking ? plant.distance_since_onset_m() : 0.0;
    row.v_ref_mps = static_cast<double>(out.v_ref_mps);
    row.alerts = out.alerts;
    row.faults = out.faults;
    row.mode = out.mode;
    for (int i = 0; i < n; ++i) {
        const WheelTruth w = plant.wheel(i);
        const bcu::WheelDiag& d = out.wheel[i];
        row.wheel[i] = TraceWheel{static_cast<float>(w.omega_rad_s), bcu::real_to_hal(d.omega_meas_rad_s),
                                  static_cast<float>(w.slip), bcu::real_to_hal(d.slip_hat),
                                  bcu::real_to_hal(d.slip_setpoint), bcu::real_to_hal(d.torque_cmd_Nm),
                                  static_cast<float>(w.torque_Nm), static_cast<float>(w.grip_moment_Nm),
                                  bcu::real_to_hal(d.psi_hat_Nm), static_cast<float>(w.mu),
                                  static_cast<float>(w.mu_peak), static_cast<float>(w.normal_load_N),
                                  static_cast<uint8_t>(d.law), d.mode, d.faults};
    }
    row.landing = landing;
    return row;
}

void FaultResponse::faults_applied(const bcu::BcuOutput& before, double t_s, RunResult& r) {
    r.fault_time_s = t_s;
    faults_before_ = before.faults & ~kStatusFaultBits;
    alerts_before_ = before.alerts & ~kStatusAlertBits;
}

void FaultResponse::add(const bcu::BcuOutput& out, double t_s, RunResult& r) const {
    if (r.faults_applied > 0) {
        if (r.detect_time_s < 0.0 && ((out.faults & ~kStatusFaultBits) & ~faults_before_) != 0U) {
            r.detect_time_s = t_s;
        }
        if (r.alert_time_s < 0.0 && ((out.alerts & ~kStatusAlertBits) & ~alerts_before_) != 0U) {
            r.alert_time_s = t_s;
        }
    }
    r.alerts_seen |= out.alerts;
    r.failure_alerts_seen |= out.alerts & ~kStatusAlertBits;
    r.final_faults = out.faults;
    r.final_alerts = out.alerts;
    r.final_mode = out.mode;
    r.saturations = bcu::real_saturation_count();   // in-process firmware only (0 in PIL and in the float build)
}

}  // namespace sim
