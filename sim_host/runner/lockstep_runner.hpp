// Lockstep runner (ArduPilot SITL style): the simulator owns time. Each 7 ms tick the host HAL is given the
// sensor outputs of the plant (tooth edges, transducer pressure, crew and discrete inputs), the firmware ticks,
// its valve commands are applied and the plant advances one tick. Plant truth is logged beside the firmware's
// estimates and never crosses the HAL. A tick is step (faults due, fault_injector.hpp; sensor frame; firmware;
// valve commands), record (fault response, landing sample, trace row: run_record.hpp), advance, metrics.
#ifndef SIM_RUNNER_LOCKSTEP_RUNNER_HPP
#define SIM_RUNNER_LOCKSTEP_RUNNER_HPP

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/bcu_params.hpp"
#include "common/bcu_io.hpp"
#include "hal/hal_frames.hpp"
#include "plant/aircraft_params.hpp"
#include "runner/landing_metrics.hpp"
#include "runner/metrics.hpp"
#include "scenario/scenario.hpp"

namespace sim {

// The BCU tick: the plant's (plant/aircraft_params.hpp), which the flight set's tick_s equals (lockstep_runner.cpp).
constexpr double kTick_s = params::kTick_s;
// The speed-estimate error is judged relative above this speed and absolute below it: at low speed a
// fixed error is a large share of a small speed, while the slip it causes stays small.
constexpr double kSpeedErrorSplit_mps = 20.0;

// One firmware tick behind the HAL: in-process (host) or processor-in-the-loop. Returns false on link failure.
using FirmwareStep = std::function<bool(const hal::SensorFrame& in, bcu::BcuOutput& out, std::string& error)>;

struct TraceWheel {
    float omega_true_rad_s, omega_meas_rad_s, slip_true, slip_hat, setpoint, torque_cmd_Nm, torque_applied_Nm;
    float psi_true_Nm, psi_hat_Nm, mu, mu_peak, normal_load_N;
    uint8_t law;
    uint8_t mode, faults;   // supervisor wheel mode and latched wheel fault bits
};

// Landing columns of the trace (only for landing runs, is_landing_run()).
struct TraceLanding {
    float lateral_m, heading_deg, steer_deg, rudder_deg, main_load_N, nose_load_N, spoilers_01, thrust_N, height_m;
    float decel_mps2;  // true, smoothed over LandingRecorder::kDecelWindow_s
    uint8_t wow, autobrake_state;
};

struct TraceRow {
    double time_s;
    double v_true_mps, v_hat_mps, distance_m;
    double v_ref_mps;
    uint32_t alerts, faults;     // crew-alert and latched fault bit fields of the BCU output
    uint8_t mode;                // BCU unit mode
    TraceWheel wheel[kMaxBrakedWheels];
    TraceLanding landing;
};

struct RunResult {
    bool ok = false;
    std::string error;
    bool reached_v_end = false;
    double stopping_distance_m = 0.0;   // from brake onset until v <= v_end
    double min_distance_m = 0.0;        // same plant, every braked wheel held at its friction peak
    double efficiency_pct = 0.0;        // eq. 47 over all braked wheels
    double max_lock_s = 0.0;
    double lock_after_step_s = -1.0;   // MetricsAccumulator::overall_lock_after_step_s
    double final_speed_mps = 0.0;
    double sim_time_s = 0.0;
    double braking_time_s = 0.0;
    double max_speed_error_pct = 0.0;   // |v_hat - v| / v over the braking process, max
    double max_speed_error_fast_pct = 0.0;  // the same above kSpeedErrorSplit_mps
    double max_speed_error_slow_mps = 0.0;  // |v_hat - v| at or below kSpeedErrorSplit_mps (above v_end), max
    double max_speed_error_spinup_pct = 0.0;  // landing: |v_hat - v| / v from every wheel's spin-up to v_end, max
    uint64_t ticks = 0;
    int wheels = 0;
    std::vector<WheelMetrics> wheel;
    std::vector<TraceRow> trace;
    // Fault injection (scenario [faults]): when the first fault was applied, and when the BCU first latched a
    // fault bit and raised a crew alert after it (-1 = never).
    int faults_applied = 0;
    double fault_time_s = -1.0;
    double detect_time_s = -1.0;
    double alert_time_s = -1.0;
    uint32_t final_faults = 0;
    uint32_t final_alerts = 0;
    uint32_t alerts_seen = 0;           // OR of every tick's alerts
    uint32_t failure_alerts_seen = 0;   // the same without the status bits (autobrake disarm, protection release)
    uint8_t final_mode = 0;
    uint32_t saturations = 0;           // fixed-point build: the firmware's clipped results since power-up
    LandingMetrics landing;             // landing.landing false unless is_landing_run()
};

// A landing run: aircraft model started at touchdown, or on a split-friction runway, or with a pedal profile or a
// landing autobrake level; its summary and trace carry the landing fields.
bool is_landing_run(const Scenario& sc);

class FirmwareLink;
// A FirmwareStep driving a firmware link (host or PIL); the link must outlive the step.
FirmwareStep link_firmware_step(FirmwareLink& link);
// Host firmware in this process, through the host HAL backend (a host link owned by the step).
FirmwareStep make_host_firmware_step();
// The flight parameter set with the scenario's selections applied ([bcu] law), and host firmware powered up
// with it: what bcu_sim and the tools run for a scenario.
bcu::BcuParams scenario_firmware_params(const Scenario& sc, bcu::BcuParams base = bcu::default_params());
FirmwareStep make_host_firmware_step(const Scenario& sc);

// Takes the trace rows of a run as each tick makes them (bcu_sim streams them to trace.csv instead of keeping
// them in RunResult::trace).
class TraceSink {
public:
    virtual ~TraceSink() = default;
    // Before the first row: the braked wheels and whether the rows carry the landing columns.
    virtual void begin(int wheels, bool landing) = 0;
    virtual void add(const TraceRow& row) = 0;
};

RunResult run_closed_loop(const Scenario& sc, const FirmwareStep& firmware, bool keep_trace);
// The same with the rows given to sink as they come (RunResult::trace stays empty).
RunResult run_closed_loop(const Scenario& sc, const FirmwareStep& firmware, TraceSink& sink);
// The same on a plant the caller made (tests: a plant that goes non-finite). A plant state that is not finite
// stops the run at once: ok = false, error names the tick and the first non-finite state.
RunResult run_closed_loop_on(std::unique_ptr<Plant> plant, const Scenario& sc, const FirmwareStep& firmware,
                             bool keep_trace);
// Share of braking time with the NDI law active, averaged over the braked wheels (0..1).
double mean_ndi_share(const RunResult& r);
// Minimum attainable distance: same plant and runway, wheels held at the friction peak from brake onset.
double run_min_distance(const Scenario& sc);
// The same stop with every wheel's grip held at share_of_peak of the peak (a stop of uniform efficiency: eq. 47
// equals the share). Its distance over run_min_distance is what that efficiency costs on this runway layout.
double run_uniform_share_distance(const Scenario& sc, double share_of_peak);
// The peak-hold stop (distance from brake onset) with the wheels free until hold_from_s and at their friction peak
// from then on: from a landing's first brake torque, it is what the touchdown protection leaves of the minimum.
double run_peak_hold_from(const Scenario& sc, double hold_from_s);

}  // namespace sim

#endif  // SIM_RUNNER_LOCKSTEP_RUNNER_HPP
