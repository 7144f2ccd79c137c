#include "plant/aircraft_model.hpp"

#include <algorithm>

#include "plant/aircraft_params.hpp"
#include "plant/step_plan.hpp"

namespace sim {

namespace {
// Independent, deterministic noise streams per wheel from the one configured seed.
uint32_t wheel_seed(uint32_t seed, int wheel) {
    return seed * 4U + static_cast<uint32_t>(wheel) * 0x9E3779B9U + 1U;
}
}  // namespace

AircraftModel::AircraftModel(const PlantConfig& config)
    : config_(config),
      runway_(config.runway),
      airframe_(config.mass_kg, config.thrust_N),
      touchdown_(config.landing, config.thrust_N),
      pilot_(config.pilot),
      wheels_{BrakedWheel(wheel_seed(config.seed, 0), config.brake_gain_factor),
              BrakedWheel(wheel_seed(config.seed, 1), config.brake_gain_factor),
              BrakedWheel(wheel_seed(config.seed, 2), config.brake_gain_factor),
              BrakedWheel(wheel_seed(config.seed, 3), config.brake_gain_factor)} {
    const LandingConfig& l = config.landing;
    if (l.airborne) {
        airframe_.start_airborne(config.v0_mps, l.sink_rate_mps, l.pitch_deg * params::kPi / 180.0,
                                 l.sink_rate_mps * params::kTouchdownLead_s);
    } else {
        airframe_.trim(config.v0_mps);
    }
    for (int i = 0; i < kMaxBrakedWheels; ++i) {
        const WheelContact c = airframe_.braked_contact(i);
        BrakedWheel& w = wheels_[static_cast<size_t>(i)];
        w.set_side(Airframe::gear_of_wheel(i) == Airframe::kLeft ? RunwaySide::kLeft : RunwaySide::kRight);
        w.reset(c.v_axle_mps, c.radius_m, c.fz_N, runway_, c.x_m, !l.airborne);  // airborne: not yet spun up
        w.set_free_twin(airframe_.landing());
        last_contact_[static_cast<size_t>(i)] = c;
        set_faults(i, WheelFaults{});
    }
}

void AircraftModel::set_valve_command(int wheel, double pressure_cmd_Pa) {
    if (valid(wheel)) {
        wheels_[static_cast<size_t>(wheel)].set_command(pressure_cmd_Pa);
    }
}

void AircraftModel::set_alternate_valve_command(int wheel, double pressure_cmd_Pa) {
    hydraulics_.set_alt_command(wheel, pressure_cmd_Pa);
}

void AircraftModel::set_peak_hold(bool on, double share_of_peak) {
    for (BrakedWheel& w : wheels_) {
        w.set_peak_hold(on, share_of_peak);
    }
}

void AircraftModel::set_faults(int wheel, const WheelFaults& faults) {
    if (valid(wheel)) {
        wheels_[static_cast<size_t>(wheel)].set_faults(faults, static_cast<double>(time_ns_));
        hydraulics_.set_alt_valve_fault(wheel, faults.alt_valve, faults.alt_valve_slow_factor);
    }
}

void AircraftModel::advance(double dt_s) {
    const StepPlan plan = make_step_plan(dt_s);
    const double inv_h = 1.0 / plan.outer_s;
    const Airframe::State& now = airframe_.state();
    const double pedal = pilot_.update(dt_s, now[Airframe::kY], now[Airframe::kPsi], now[Airframe::kR]);
    hydraulics_.begin_tick(dt_s);
    std::array<double, kMaxBrakedWheels> alt_Pa{};
    for (BrakedWheel& w : wheels_) {
        w.set_supply_Pa(hydraulics_.normal_valve_supply_Pa());
    }
    for (int j = 0; j < plan.outer; ++j) {
        const double along_m = distance_since_onset_m();
        if (airframe_.landing()) {
            const auto rim = [this](int i) { return wheels_[static_cast<size_t>(i)].systems_rim_mps(); };
            airframe_.set_landing_inputs(touchdown_.update(time_s(), plan.outer_s, airframe_,
                                                           std::min(rim(0), rim(1)), std::min(rim(2), rim(3))));
        }
        airframe_.set_yaw_controls(pedal * params::kNoseSteerMax_rad, pedal * params::kRudderMax_rad);
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            const size_t u = static_cast<size_t>(i);
            const WheelContact c = airframe_.braked_contact(i);
            const WheelContact& p = last_contact_[u];
            // Linear extrapolation over the step with the rates of the previous step (backward differences).
            const WheelStepInputs in{
                c.v_axle_mps, (c.v_axle_mps - p.v_axle_mps) * inv_h, c.fz_N,          (c.fz_N - p.fz_N) * inv_h,
                c.radius_m,   (c.radius_m - p.radius_m) * inv_h,     along_m + c.x_m, 0.0,
                0.0};
            wheels_[u].begin_step(in, runway_, plan.inner, plan.inner_s, static_cast<double>(time_ns_));
            last_contact_[u] = c;
        }
        hydraulics_.step_alternate(plan.inner, plan.inner_s, alt_Pa);
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            wheels_[static_cast<size_t>(i)].set_alternate_Pa(alt_Pa[static_cast<size_t>(i)]);
        }
        BrakedWheel::substeps(wheels_.data(), kMaxBrakedWheels, plan.inner);
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            const size_t u = static_cast<size_t>(i);
            forces_.fx_N[u] = wheels_[u].end_step();
            forces_.mu_peak[u] = wheels_[u].truth().mu_peak;
        }
        // The nose gear's twin tyres straddle the centreline: the mean of the two halves' peaks.
        const double nose_x = along_m + params::kNoseGearX_m;
        const double u = airframe_.state()[Airframe::kU];
        const RunwayCondition nose_left = runway_.condition_at(nose_x, RunwaySide::kLeft);
        const RunwayCondition nose_right = runway_.condition_at(nose_x, RunwaySide::kRight);
        forces_.nose_mu_peak = nose_left == nose_right ? friction_curve(nose_left).peak(u).mu
                                                       : 0.5 * (friction_curve(nose_left).peak(u).mu +
                                                                friction_curve(nose_right).peak(u).mu);
        airframe_.step(plan.outer_s, forces_);
        time_ns_ += plan.outer_ns;
    }
    for (BrakedWheel& w : wheels_) {
        w.sample_transducer();
    }
    hydraulics_.sample_transducers();
}

bool AircraftModel::weight_on_wheels() const {
    return TouchdownModel::strut_on_ground(airframe_, Airframe::kLeft) &&
           TouchdownModel::strut_on_ground(airframe_, Airframe::kRight);
}

LandingTruth AircraftModel::landing_truth() const {
    const Airframe::State& x = airframe_.state();
    const LandingInputs& in = airframe_.landing_inputs();
    const double main_N = airframe_.gear(Airframe::kLeft).normal_N + airframe_.gear(Airframe::kRight).normal_N;
    const double nose_N = airframe_.gear(Airframe::kNose).normal_N;
    const bool landing = airframe_.landing();
    return LandingTruth{x[Airframe::kY],
                        x[Airframe::kPsi],
                        in.nose_steer_rad,
                        in.rudder_rad,
                        main_N,
                        nose_N,
                        main_N > 0.0,
                        nose_N > 0.0,
                        landing ? touchdown_.spoilers_01() : 1.0,
                        landing ? touchdown_.thrust_N() : config_.thrust_N,
                        x[Airframe::kH]};
}

WheelTruth AircraftModel::wheel(int i) const {
    return valid(i) ? wheels_[static_cast<size_t>(i)].truth() : WheelTruth{};
}

ToothEdges AircraftModel::tooth_edges(int i) const {
    return valid(i) ? wheels_[static_cast<size_t>(i)].tooth_edges() : ToothEdges{0U, 0U};
}

double AircraftModel::pressure_transducer_Pa(int i) const {
    return valid(i) ? wheels_[static_cast<size_t>(i)].transducer_Pa() : 0.0;
}

}  // namespace sim
