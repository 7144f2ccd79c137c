#include "plant/aircraft_model.hpp"

#include "plant/aircraft_params.hpp"
#include "plant/step_plan.hpp"

namespace sim {

namespace {
// Independent, deterministic noise streams per wheel from the one configured seed.
uint32_t wheel_seed(uint32_t seed, int wheel) { return seed * 4U + static_cast<uint32_t>(wheel) * 0x9E3779B9U + 1U; }
}  // namespace

AircraftModel::AircraftModel(const PlantConfig& config)
    : config_(config),
      runway_(config.runway),
      airframe_(config.mass_kg, config.thrust_N),
      wheels_{BrakedWheel(wheel_seed(config.seed, 0)), BrakedWheel(wheel_seed(config.seed, 1)),
              BrakedWheel(wheel_seed(config.seed, 2)), BrakedWheel(wheel_seed(config.seed, 3))} {
    airframe_.trim(config.v0_mps);
    for (int i = 0; i < kMaxBrakedWheels; ++i) {
        const WheelContact c = airframe_.braked_contact(i);
        wheels_[static_cast<size_t>(i)].reset(c.v_axle_mps, c.radius_m, c.fz_N, runway_, c.x_m);
        last_contact_[static_cast<size_t>(i)] = c;
        set_faults(i, WheelFaults{});
    }
}

void AircraftModel::set_valve_command(int wheel, double pressure_cmd_Pa) {
    if (valid(wheel)) {
        wheels_[static_cast<size_t>(wheel)].set_command(pressure_cmd_Pa);
    }
}

void AircraftModel::set_peak_hold(bool on) {
    for (BrakedWheel& w : wheels_) {
        w.set_peak_hold(on);
    }
}

void AircraftModel::set_faults(int wheel, const WheelFaults& faults) {
    if (valid(wheel)) {
        wheels_[static_cast<size_t>(wheel)].set_faults(faults, config_.brake_gain_factor, static_cast<double>(time_ns_));
    }
}

void AircraftModel::advance(double dt_s) {
    const StepPlan plan = make_step_plan(dt_s);
    const double inv_h = 1.0 / plan.outer_s;
    for (int j = 0; j < plan.outer; ++j) {
        const double along_m = distance_since_onset_m();
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            const size_t u = static_cast<size_t>(i);
            const WheelContact c = airframe_.braked_contact(i);
            const WheelContact& p = last_contact_[u];
            // Linear extrapolation over the step with the rates of the previous step (backward differences).
            const WheelStepInputs in{c.v_axle_mps, (c.v_axle_mps - p.v_axle_mps) * inv_h, c.fz_N, (c.fz_N - p.fz_N) * inv_h,
                                     c.radius_m,   (c.radius_m - p.radius_m) * inv_h,     along_m + c.x_m, 0.0, 0.0};
            wheels_[u].begin_step(in, runway_, plan.inner, plan.inner_s, static_cast<double>(time_ns_));
            last_contact_[u] = c;
        }
        BrakedWheel::substeps(wheels_.data(), kMaxBrakedWheels, plan.inner);
        for (int i = 0; i < kMaxBrakedWheels; ++i) {
            const size_t u = static_cast<size_t>(i);
            forces_.fx_N[u] = wheels_[u].end_step();
            forces_.mu_peak[u] = wheels_[u].truth().mu_peak;
        }
        const RunwayCondition nose_surface = runway_.condition_at(along_m + params::kNoseGearX_m);
        forces_.nose_mu_peak = friction_curve(nose_surface).peak(airframe_.state()[Airframe::kU]).mu;
        airframe_.step(plan.outer_s, forces_);
        time_ns_ += plan.outer_ns;
    }
    for (BrakedWheel& w : wheels_) {
        w.sample_transducer();
    }
}

WheelTruth AircraftModel::wheel(int i) const { return valid(i) ? wheels_[static_cast<size_t>(i)].truth() : WheelTruth{}; }

ToothEdges AircraftModel::tooth_edges(int i) const {
    return valid(i) ? wheels_[static_cast<size_t>(i)].tooth_edges() : ToothEdges{0U, 0U};
}

double AircraftModel::pressure_transducer_Pa(int i) const {
    return valid(i) ? wheels_[static_cast<size_t>(i)].transducer_Pa() : 0.0;
}

}  // namespace sim
