#include "runner/lockstep_runner.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "config/bcu_params.hpp"
#include "config/param_table.hpp"
#include "link/firmware_link.hpp"
#include "plant/inertial_reference.hpp"
#include "plant/plant.hpp"
#include "plant/runway.hpp"
#include "runner/fault_injector.hpp"
#include "runner/run_record.hpp"

namespace sim {

// One tick period: the plant steps by the tick the firmware's flight set runs (the table's tick_s, in float32).
static_assert(static_cast<float>(kTick_s) == bcu::kDefaultParams.tick_s, "the plant tick is the flight set's tick_s");

namespace {
// One exchange with a link; the steps below capture the link and call this (no std::function is made per tick).
bool exchange(FirmwareLink& link, const hal::SensorFrame& in, bcu::BcuOutput& out, std::string& error) {
    if (!link.exchange(in, out)) {
        error = link.name() + " link: " + link.error();
        return false;
    }
    return true;
}
}  // namespace

FirmwareStep link_firmware_step(FirmwareLink& link) {
    return [&link](const hal::SensorFrame& in, bcu::BcuOutput& out, std::string& error) {
        return exchange(link, in, out, error);
    };
}

FirmwareStep make_host_firmware_step() {
    std::shared_ptr<FirmwareLink> link(make_host_link());
    return [link](const hal::SensorFrame& in, bcu::BcuOutput& out, std::string& error) {
        return exchange(*link, in, out, error);
    };
}

bcu::BcuParams scenario_firmware_params(const Scenario& sc, bcu::BcuParams base) {
    base.law_select = static_cast<uint32_t>((sc.law == BcuLaw::kBaseline) ? bcu::LawSelect::kBaseline : bcu::LawSelect::kSlip);
    return base;
}

FirmwareStep make_host_firmware_step(const Scenario& sc) {
    std::shared_ptr<FirmwareLink> link(make_host_link(scenario_firmware_params(sc)));
    return [link](const hal::SensorFrame& in, bcu::BcuOutput& out, std::string& error) {
        return exchange(*link, in, out, error);
    };
}

namespace {

uint32_t to_us(double t_s) { return static_cast<uint32_t>(static_cast<uint64_t>(std::llround(t_s * 1.0e6))); }

hal::SensorFrame sample_sensors(const Plant& plant, const Scenario& sc, uint32_t tick, bool brake_on,
                                uint32_t tick_cycles, const InertialWord& inertial, const ReverserWord& reverser) {
    hal::SensorFrame f{};
    f.tick = tick;
    f.timer_us = to_us(plant.time_s());
    f.last_tick_cycles = tick_cycles;
    for (int i = 0; i < plant.braked_wheels(); ++i) {
        const ToothEdges e = plant.tooth_edges(i);
        f.wheel[i].edge_count = e.edge_count;
        f.wheel[i].last_edge_time_us = e.last_edge_time_us;
        f.pressure_Pa[i] = static_cast<float>(plant.pressure_transducer_Pa(i));
    }
    const float pedal = brake_on ? static_cast<float>(pedal_at(sc.crew, plant.time_s())) : 0.0f;
    f.pilot.pedal_left_01 = pedal;
    f.pilot.pedal_right_01 = pedal;
    f.pilot.autobrake = static_cast<hal::AutobrakeSelector>(sc.crew.autobrake);
    // The landing-gear proximity sensors (plant output), and the scenario's own touchdown time on top of them.
    f.discretes.weight_on_wheels = plant.time_s() >= sc.crew.touchdown_s - 1e-9 && plant.weight_on_wheels();
    f.discretes.brake_enable = brake_on && sc.crew.brake_enable;
    f.discretes.gross_weight_kg = static_cast<float>(sc.gross_weight_bus_kg);
    f.discretes.program_pins_wheels = static_cast<uint8_t>(plant.braked_wheels());
    const HydraulicReadings h = plant.hydraulic_readings();
    f.hydraulics.alternate_installed = h.alternate_installed;
    f.hydraulics.normal_supply_Pa = static_cast<float>(h.normal_supply_Pa);
    f.hydraulics.alternate_supply_Pa = static_cast<float>(h.alternate_supply_Pa);
    f.hydraulics.accumulator_Pa = static_cast<float>(h.accumulator_Pa);
    for (int i = 0; i < kMaxBrakedWheels; ++i) {
        f.hydraulics.alt_pressure_Pa[i] = static_cast<float>(h.alt_brake_Pa[i]);
    }
    f.inertial.installed = inertial.installed;
    f.inertial.valid = inertial.valid;
    f.inertial.along_accel_mps2 = static_cast<float>(inertial.along_accel_mps2);
    f.reverser.installed = reverser.installed;
    f.reverser.valid = reverser.valid;
    f.reverser.deployed = reverser.deployed;
    f.reverser.reverse_thrust_N = static_cast<float>(reverser.reverse_thrust_N);
    return f;
}

double autobrake_target_mps2(const Scenario& sc) {
    const bcu::BcuParams p = bcu::default_params();
    if (sc.crew.autobrake == static_cast<int>(bcu::AutobrakeSelect::kLo)) return static_cast<double>(p.autobrake_lo_mps2);
    if (sc.crew.autobrake == static_cast<int>(bcu::AutobrakeSelect::kMed)) return static_cast<double>(p.autobrake_med_mps2);
    return 0.0;
}

// The first plant state that is not finite, named ("" when every state is finite): a run that goes non-finite
// stops at once with this in its error instead of integrating NaN to max_time_s.
std::string non_finite_state(const Plant& plant) {
    struct Named {
        const char* name;
        double value;
    };
    const Named unit[] = {{"speed_mps", plant.speed_mps()}, {"distance_m", plant.distance_m()},
                          {"pitch_rad", plant.pitch_rad()}};
    for (const Named& n : unit) {
        if (!std::isfinite(n.value)) return std::string(n.name) + " = " + std::to_string(n.value);
    }
    for (int i = 0; i < plant.braked_wheels(); ++i) {
        const WheelTruth w = plant.wheel(i);
        const Named wheel[] = {{"omega_rad_s", w.omega_rad_s}, {"slip", w.slip}, {"mu", w.mu},
                               {"normal_load_N", w.normal_load_N}, {"grip_moment_Nm", w.grip_moment_Nm},
                               {"pressure_Pa", w.pressure_Pa}, {"torque_Nm", w.torque_Nm}};
        for (const Named& n : wheel) {
            if (!std::isfinite(n.value)) {
                return "wheel " + std::to_string(i) + " " + n.name + " = " + std::to_string(n.value);
            }
        }
    }
    return "";
}

// One closed-loop run, tick by tick: step (faults, sensors, firmware, valve commands), record (fault response,
// landing sample, trace row), then the plant advances and metrics adds the braking-process figures.
class ClosedLoop {
public:
    ClosedLoop(std::unique_ptr<Plant> plant, const Scenario& sc, const FirmwareStep& firmware, bool keep_trace,
               TraceSink* sink)
        : plant_(std::move(plant)),
          sc_(sc),
          firmware_(firmware),
          keep_trace_(keep_trace),
          sink_(sink),
          n_(plant_->braked_wheels()),
          metrics_(n_),
          injector_(sc, n_),
          inertial_(sc.plant.inertial, sc.plant.seed),
          reverser_(sc.plant.reverser),
          landing_(is_landing_run(sc)),
          recorder_(kTick_s, n_, autobrake_target_mps2(sc),
                    static_cast<double>(bcu::default_params().touchdown_spinup_mps),
                    static_cast<double>(bcu::default_params().rolling_radius_m), Runway(sc.plant.runway).split()) {
        r_.wheels = n_;
        if (sink_ != nullptr) {
            sink_->begin(n_, landing_);
        }
    }

    RunResult run() {
        const uint64_t onset_tick = static_cast<uint64_t>(std::llround(sc_.brake_onset_s / kTick_s));
        const uint64_t max_ticks = static_cast<uint64_t>(std::llround(sc_.max_time_s / kTick_s));
        if (keep_trace_) {
            r_.trace.reserve(static_cast<size_t>(std::min<uint64_t>(max_ticks, 200000U)));
        }
        uint64_t tick = 0;
        for (; tick < max_ticks; ++tick) {
            const std::string bad = non_finite_state(*plant_);
            if (!bad.empty()) {
                return stopped_non_finite(tick, bad);
            }
            if (tick == onset_tick) {
                plant_->mark_brake_onset();
                braking_ = true;
            }
            hal::SensorFrame in{};
            if (!step(tick, in)) {
                r_.ok = false;
                r_.ticks = tick;
                return std::move(r_);
            }
            record(in);
            if (braking_ && plant_->speed_mps() <= sc_.v_end_mps) {
                r_.reached_v_end = true;
                break;
            }
            plant_->advance(kTick_s);
            inertial_.sample(plant_->time_s(), kTick_s, plant_->speed_mps());
            reverser_.sample(plant_->landing_truth().thrust_N);
            if (braking_) {
                add_metrics();
            }
        }
        return finish(tick);
    }

private:
    // Faults due now, the sensor frame, one firmware tick and its valve commands; false when the link failed.
    bool step(uint64_t tick, hal::SensorFrame& in) {
        const int applied = injector_.apply(*plant_, braking_);
        if (applied > 0 && r_.faults_applied == 0) {
            response_.faults_applied(out_, plant_->time_s(), r_);
        }
        r_.faults_applied += applied;
        inertial_.set_fault(injector_.inertial_faults());
        reverser_.set_invalid(injector_.reverser_invalid());
        in = sample_sensors(*plant_, sc_, static_cast<uint32_t>(tick), braking_, injector_.tick_cycles(),
                            inertial_.word(), reverser_.word());
        if (!firmware_(in, out_, r_.error)) {
            return false;
        }
        response_.add(out_, plant_->time_s(), r_);
        for (int i = 0; i < n_; ++i) {
            plant_->set_valve_command(i, static_cast<double>(out_.valve_cmd_Pa[i]));
            plant_->set_alternate_valve_command(i, static_cast<double>(out_.hydraulics.alt_valve_cmd_Pa[i]));
        }
        plant_->set_normal_shutoff(out_.hydraulics.normal_shutoff);
        return true;
    }

    // The landing sample (every tick of a landing run) and the trace row.
    void record(const hal::SensorFrame& in) {
        TraceLanding landing_row{};
        if (landing_) {
            const LandingSample ls = landing_sample(*plant_, out_, in.discretes.weight_on_wheels, n_);
            landing_row = trace_landing(ls, recorder_.add(ls));
        }
        if (sink_ != nullptr) {
            sink_->add(trace_row(*plant_, out_, n_, braking_, landing_row));
        } else if (keep_trace_) {
            r_.trace.push_back(trace_row(*plant_, out_, n_, braking_, landing_row));
        }
    }

    // eq. 47 terms, lock time and NDI share of every braked wheel on the ground, and the speed-estimate error.
    void add_metrics() {
        for (int i = 0; i < n_; ++i) {
            const WheelTruth w = plant_->wheel(i);
            if (landing_ && !(w.normal_load_N > 0.0)) {
                continue;  // a wheel in the air (before touchdown, in a bounce) brakes nothing: not counted
            }
            metrics_.add(i, kTick_s, w.mu, w.mu_peak, w.slip, out_.wheel[i].law == bcu::ActiveLaw::kNdiLaw);
        }
        const double v_true = plant_->speed_mps();
        // A landing's estimate counts from the first brake torque: before it the wheels spin up (and roll at the
        // light-load radius while the wing carries the weight), and no slip is controlled on it.
        const bool estimating = !landing_ || recorder_.braking();
        if (landing_ && recorder_.spun_up() && v_true > sc_.v_end_mps) {
            const double err = std::fabs(static_cast<double>(out_.v_hat_mps) - v_true) / v_true * 100.0;
            r_.max_speed_error_spinup_pct = std::max(r_.max_speed_error_spinup_pct, err);
        }
        if (v_true > sc_.v_end_mps && estimating) {
            const double err_mps = std::fabs(static_cast<double>(out_.v_hat_mps) - v_true);
            const double err = err_mps / v_true * 100.0;
            r_.max_speed_error_pct = std::max(r_.max_speed_error_pct, err);
            if (v_true > kSpeedErrorSplit_mps) {
                r_.max_speed_error_fast_pct = std::max(r_.max_speed_error_fast_pct, err);
            } else {
                r_.max_speed_error_slow_mps = std::max(r_.max_speed_error_slow_mps, err_mps);
            }
        }
        r_.braking_time_s += kTick_s;
    }

    RunResult stopped_non_finite(uint64_t tick, const std::string& bad) {
        r_.ok = false;
        r_.ticks = tick;
        r_.sim_time_s = plant_->time_s();
        r_.stopping_distance_m = plant_->distance_since_onset_m();
        r_.final_speed_mps = plant_->speed_mps();
        std::ostringstream e;
        e << "plant state not finite at tick " << tick << " (t = " << plant_->time_s() << " s): " << bad;
        r_.error = e.str();
        return std::move(r_);
    }

    RunResult finish(uint64_t tick) {
        r_.ok = true;
        r_.ticks = tick;
        r_.sim_time_s = plant_->time_s();
        r_.final_speed_mps = plant_->speed_mps();
        r_.stopping_distance_m = plant_->distance_since_onset_m();
        r_.efficiency_pct = metrics_.overall_efficiency_pct();
        r_.max_lock_s = metrics_.overall_max_lock_s();
        r_.lock_after_step_s = metrics_.overall_lock_after_step_s();
        for (int i = 0; i < n_; ++i) {
            r_.wheel.push_back(metrics_.wheel(i));
        }
        if (landing_) {
            r_.landing = recorder_.finish();
        }
        if (!r_.reached_v_end) {
            r_.error = "the aircraft did not reach v_end within max_time_s";
        }
        return std::move(r_);
    }

    std::unique_ptr<Plant> plant_;
    const Scenario& sc_;
    const FirmwareStep& firmware_;
    bool keep_trace_;
    TraceSink* sink_;   // the rows go here when set, else into r_.trace when keep_trace_
    int n_;
    RunResult r_;
    MetricsAccumulator metrics_;
    FaultInjector injector_;
    InertialReference inertial_;   // the ADIRU word the BSCU reads (a sensor on the aircraft, not in the plant state)
    ReverserSensor reverser_;      // the EECs' reverser words
    FaultResponse response_;
    bool landing_;
    LandingRecorder recorder_;
    bcu::BcuOutput out_{};
    bool braking_ = false;
};

}  // namespace

bool is_landing_run(const Scenario& sc) {
    const bool landing_level = sc.crew.autobrake >= static_cast<int>(bcu::AutobrakeSelect::kLo) &&
                               sc.crew.autobrake <= static_cast<int>(bcu::AutobrakeSelect::kMax);
    return sc.plant.model == PlantConfig::Model::kAircraft &&
           (sc.plant.landing.airborne || Runway(sc.plant.runway).split() || !sc.crew.pedal_profile.empty() ||
            landing_level);
}

RunResult run_closed_loop(const Scenario& sc, const FirmwareStep& firmware, bool keep_trace) {
    return run_closed_loop_on(make_plant(sc.plant), sc, firmware, keep_trace);
}

RunResult run_closed_loop(const Scenario& sc, const FirmwareStep& firmware, TraceSink& sink) {
    return ClosedLoop(make_plant(sc.plant), sc, firmware, false, &sink).run();
}

RunResult run_closed_loop_on(std::unique_ptr<Plant> plant, const Scenario& sc, const FirmwareStep& firmware,
                             bool keep_trace) {
    return ClosedLoop(std::move(plant), sc, firmware, keep_trace, nullptr).run();
}

double mean_ndi_share(const RunResult& r) {
    double share = 0.0;
    for (const WheelMetrics& w : r.wheel) {
        share += w.ndi_share;
    }
    return r.wheel.empty() ? 0.0 : share / static_cast<double>(r.wheel.size());
}

namespace {
// Peak-hold stop of run_uniform_share_distance, the hold starting at hold_from_s (>= brake onset).
double peak_hold_distance(const Scenario& sc, double share_of_peak, double hold_from_s) {
    std::unique_ptr<Plant> plant = make_plant(sc.plant);
    const uint64_t onset_tick = static_cast<uint64_t>(std::llround(sc.brake_onset_s / kTick_s));
    const uint64_t hold_tick = static_cast<uint64_t>(std::llround(hold_from_s / kTick_s));
    const uint64_t max_ticks = static_cast<uint64_t>(std::llround(sc.max_time_s / kTick_s));
    for (uint64_t tick = 0; tick < max_ticks; ++tick) {
        if (tick == onset_tick) {
            plant->mark_brake_onset();
        }
        if (tick == hold_tick) {
            plant->set_peak_hold(true, share_of_peak);
        }
        if (tick >= onset_tick && plant->speed_mps() <= sc.v_end_mps) {
            break;
        }
        plant->advance(kTick_s);
    }
    return plant->distance_since_onset_m();
}
}  // namespace

double run_min_distance(const Scenario& sc) { return run_uniform_share_distance(sc, 1.0); }

double run_uniform_share_distance(const Scenario& sc, double share_of_peak) {
    return peak_hold_distance(sc, share_of_peak, sc.brake_onset_s);
}

double run_peak_hold_from(const Scenario& sc, double hold_from_s) {
    return peak_hold_distance(sc, 1.0, std::max(hold_from_s, sc.brake_onset_s));
}

}  // namespace sim
