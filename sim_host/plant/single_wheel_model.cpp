#include "plant/single_wheel_model.hpp"

#include "plant/aircraft_params.hpp"
#include "plant/step_plan.hpp"

namespace sim {

SingleWheelModel::SingleWheelModel(const PlantConfig& config, double drag_Ns2pm2)
    : config_(config), drag_(drag_Ns2pm2), runway_(config.runway), wheel_(config.seed, config.brake_gain_factor) {
    wheel_.reset(config.v0_mps, params::kRollingRadius_m, config.mass_kg * params::kGravity_mps2, runway_, 0.0);
    set_faults(0, WheelFaults{});
}

void SingleWheelModel::set_valve_command(int wheel, double pressure_cmd_Pa) {
    if (wheel == 0) {
        wheel_.set_command(pressure_cmd_Pa);
    }
}

void SingleWheelModel::set_faults(int wheel, const WheelFaults& faults) {
    if (wheel == 0) {
        wheel_.set_faults(faults, static_cast<double>(time_ns_));
    }
}

void SingleWheelModel::advance(double dt_s) {
    const StepPlan plan = make_step_plan(dt_s);
    const double fz = config_.mass_kg * params::kGravity_mps2;  // F_z = m g
    for (int j = 0; j < plan.outer; ++j) {
        const double v0 = wheel_.v_mps();
        const WheelStepInputs in{
            v0, accel_mps2_, fz, 0.0, params::kRollingRadius_m, 0.0, distance_m_ - onset_m_, config_.mass_kg, drag_};
        wheel_.begin_step(in, runway_, plan.inner, plan.inner_s, static_cast<double>(time_ns_));
        BrakedWheel::substeps(&wheel_, 1, plan.inner);
        wheel_.end_step();
        distance_m_ += 0.5 * plan.outer_s * (v0 + wheel_.v_mps());
        accel_mps2_ = (wheel_.v_mps() - v0) / plan.outer_s;
        time_ns_ += plan.outer_ns;
    }
    wheel_.sample_transducer();
}

WheelTruth SingleWheelModel::wheel(int i) const {
    return i == 0 ? wheel_.truth() : WheelTruth{};
}

ToothEdges SingleWheelModel::tooth_edges(int i) const {
    return i == 0 ? wheel_.tooth_edges() : ToothEdges{0U, 0U};
}

double SingleWheelModel::pressure_transducer_Pa(int i) const {
    return i == 0 ? wheel_.transducer_Pa() : 0.0;
}

}  // namespace sim
