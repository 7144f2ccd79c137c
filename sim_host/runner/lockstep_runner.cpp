#include "runner/lockstep_runner.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "link/firmware_link.hpp"
#include "plant/plant.hpp"

namespace sim {

FirmwareStep link_firmware_step(FirmwareLink& link) {
    return [&link](const hal::SensorFrame& in, bcu::BcuOutput& out, std::string& error) {
        if (!link.exchange(in, out)) {
            error = link.name() + " link: " + link.error();
            return false;
        }
        return true;
    };
}

FirmwareStep make_host_firmware_step() {
    std::shared_ptr<FirmwareLink> link(make_host_link());
    return [link](const hal::SensorFrame& in, bcu::BcuOutput& out, std::string& error) {
        return link_firmware_step(*link)(in, out, error);
    };
}

namespace {

uint32_t to_us(double t_s) { return static_cast<uint32_t>(static_cast<uint64_t>(std::llround(t_s * 1.0e6))); }

hal::SensorFrame sample_sensors(const Plant& plant, const Scenario& sc, uint32_t tick, bool brake_on) {
    hal::SensorFrame f{};
    f.tick = tick;
    f.timer_us = to_us(plant.time_s());
    for (int i = 0; i < plant.braked_wheels(); ++i) {
        const ToothEdges e = plant.tooth_edges(i);
        f.wheel[i].edge_count = e.edge_count;
        f.wheel[i].last_edge_time_us = e.last_edge_time_us;
        f.pressure_Pa[i] = static_cast<float>(plant.pressure_transducer_Pa(i));
    }
    f.pilot.pedal_left_01 = 0.0f;
    f.pilot.pedal_right_01 = 0.0f;
    f.pilot.autobrake = hal::AutobrakeSelector::kOff;
    f.discretes.weight_on_wheels = true;
    f.discretes.brake_enable = brake_on;
    f.discretes.gross_weight_kg = static_cast<float>(sc.gross_weight_bus_kg);
    f.discretes.program_pins_wheels = static_cast<uint8_t>(plant.braked_wheels());
    return f;
}

}  // namespace

RunResult run_closed_loop(const Scenario& sc, const FirmwareStep& firmware, bool keep_trace) {
    RunResult r;
    std::unique_ptr<Plant> plant = make_plant(sc.plant);
    const int n = plant->braked_wheels();
    r.wheels = n;
    MetricsAccumulator metrics(n);
    const uint64_t onset_tick = static_cast<uint64_t>(std::llround(sc.brake_onset_s / kTick_s));
    const uint64_t max_ticks = static_cast<uint64_t>(std::llround(sc.max_time_s / kTick_s));
    if (keep_trace) {
        r.trace.reserve(static_cast<size_t>(std::min<uint64_t>(max_ticks, 200000U)));
    }
    bcu::BcuOutput out{};
    uint64_t tick = 0;
    bool braking = false;
    for (; tick < max_ticks; ++tick) {
        if (tick == onset_tick) {
            plant->mark_brake_onset();
            braking = true;
        }
        const hal::SensorFrame in = sample_sensors(*plant, sc, static_cast<uint32_t>(tick), braking);
        if (!firmware(in, out, r.error)) {
            r.ok = false;
            r.ticks = tick;
            return r;
        }
        for (int i = 0; i < n; ++i) {
            plant->set_valve_command(i, static_cast<double>(out.valve_cmd_Pa[i]));
        }
        const double v = plant->speed_mps();
        if (keep_trace) {
            TraceRow row{};
            row.time_s = plant->time_s();
            row.v_true_mps = v;
            row.v_hat_mps = static_cast<double>(out.v_hat_mps);
            row.distance_m = braking ? plant->distance_since_onset_m() : 0.0;
            for (int i = 0; i < n; ++i) {
                const WheelTruth w = plant->wheel(i);
                const bcu::WheelDiag& d = out.wheel[i];
                row.wheel[i] = TraceWheel{static_cast<float>(w.omega_rad_s), d.omega_meas_rad_s,
                                          static_cast<float>(w.slip), d.slip_hat, d.slip_setpoint, d.torque_cmd_Nm,
                                          static_cast<float>(w.torque_Nm), static_cast<float>(w.grip_moment_Nm),
                                          d.psi_hat_Nm, static_cast<float>(w.mu), static_cast<float>(w.mu_peak),
                                          static_cast<float>(w.normal_load_N), static_cast<uint8_t>(d.law)};
            }
            r.trace.push_back(row);
        }
        if (braking && v <= sc.v_end_mps) {
            r.reached_v_end = true;
            break;
        }
        plant->advance(kTick_s);
        if (braking) {
            for (int i = 0; i < n; ++i) {
                const WheelTruth w = plant->wheel(i);
                metrics.add(i, kTick_s, w.mu, w.mu_peak, w.slip, out.wheel[i].law == bcu::ActiveLaw::kNdiLaw);
            }
            const double v_true = plant->speed_mps();
            if (v_true > sc.v_end_mps) {
                const double err = std::fabs(static_cast<double>(out.v_hat_mps) - v_true) / v_true * 100.0;
                r.max_speed_error_pct = std::max(r.max_speed_error_pct, err);
            }
            r.braking_time_s += kTick_s;
        }
    }
    r.ok = true;
    r.ticks = tick;
    r.sim_time_s = plant->time_s();
    r.final_speed_mps = plant->speed_mps();
    r.stopping_distance_m = plant->distance_since_onset_m();
    r.efficiency_pct = metrics.overall_efficiency_pct();
    r.max_lock_s = metrics.overall_max_lock_s();
    for (int i = 0; i < n; ++i) {
        r.wheel.push_back(metrics.wheel(i));
    }
    if (!r.reached_v_end) {
        r.error = "the aircraft did not reach v_end within max_time_s";
    }
    return r;
}

double run_min_distance(const Scenario& sc) {
    std::unique_ptr<Plant> plant = make_plant(sc.plant);
    const uint64_t onset_tick = static_cast<uint64_t>(std::llround(sc.brake_onset_s / kTick_s));
    const uint64_t max_ticks = static_cast<uint64_t>(std::llround(sc.max_time_s / kTick_s));
    for (uint64_t tick = 0; tick < max_ticks; ++tick) {
        if (tick == onset_tick) {
            plant->mark_brake_onset();
            plant->set_peak_hold(true);
        }
        if (tick >= onset_tick && plant->speed_mps() <= sc.v_end_mps) {
            break;
        }
        plant->advance(kTick_s);
    }
    return plant->distance_since_onset_m();
}

}  // namespace sim
