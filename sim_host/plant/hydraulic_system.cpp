#include "plant/hydraulic_system.hpp"

#include <algorithm>
#include <cmath>

#include "plant/aircraft_params.hpp"
#include "plant/pressure_transducer.hpp"

namespace sim {

namespace {
bool valid(const int i) { return i >= 0 && i < kMaxBrakedWheels; }

// Moves a valve position towards its target at full travel per kSelectorTravel_s.
double travel(const double pos, const double target, const double dt_s) {
    const double step = dt_s / params::kSelectorTravel_s;
    return (target > pos) ? std::min(pos + step, target) : std::max(pos - step, target);
}
}  // namespace

double HydraulicSystem::gas_volume_m3() {
    // Fluid stored between precharge and the full supply: V0 (1 - (p0 / p_s)^(1/n)) = 7 applications [bs 4].
    const double stored_share =
        1.0 - std::pow(params::kAccuPrecharge_Pa / params::kAlternateSupply_Pa, 1.0 / params::kAccuPolytropic);
    return params::kAccuFullApplications * params::kAccuApplication_m3 / stored_share;
}

HydraulicSystem::HydraulicSystem()
    : green_Pa_(params::kNormalSupply_Pa),
      yellow_Pa_(params::kAlternateSupply_Pa),
      precharge_Pa_(params::kAccuPrecharge_Pa),
      fluid_m3_(0.0),
      v0_m3_(gas_volume_m3()) {
    recharge();
    sample_transducers();
}

void HydraulicSystem::set_fluid(const double fluid_m3) {
    fluid_m3_ = fluid_m3;
    p_acc_Pa_ = accumulator_pressure_Pa(fluid_m3);  // the gas law once per change, not per read
}

double HydraulicSystem::accumulator_pressure_Pa(const double fluid_m3) const {
    const double v0 = v0_m3_;
    if (!(fluid_m3 > 0.0)) {
        return 0.0;  // piston on its stop: nothing on the fluid side
    }
    const double gas = std::max(v0 - fluid_m3, 1e-3 * v0);
    return precharge_Pa_ * std::pow(v0 / gas, params::kAccuPolytropic);
}

void HydraulicSystem::recharge() {
    // The yellow pump refills the accumulator to its own pressure (pump flow >> brake flow [est]).
    if (yellow_Pa_ > p_acc_Pa_ * (1.0 + 1e-12) && yellow_Pa_ > precharge_Pa_) {
        set_fluid(v0_m3_ * (1.0 - std::pow(precharge_Pa_ / yellow_Pa_, 1.0 / params::kAccuPolytropic)));
    }
}

void HydraulicSystem::set_faults(const HydraulicFaults& f) {
    // A precharge that leaked: the same gas at a lower pressure; the fluid volume stays, its pressure falls.
    precharge_Pa_ = params::kAccuPrecharge_Pa * std::clamp(f.precharge_factor, 0.05, 1.0);
    set_fluid(fluid_m3_);
    faults_ = f;
}

void HydraulicSystem::set_alt_valve_fault(const int wheel, const ServoValve::Mode mode, const double slow_factor) {
    if (valid(wheel)) {
        alt_[static_cast<size_t>(wheel)].set_fault(mode, slow_factor);
    }
}

void HydraulicSystem::set_alt_command(const int wheel, const double p_cmd_Pa) {
    if (valid(wheel)) {
        alt_[static_cast<size_t>(wheel)].set_command(p_cmd_Pa);
    }
}

double HydraulicSystem::alternate_source_Pa() const {
    return std::max(yellow_Pa_, p_acc_Pa_);
}

void HydraulicSystem::begin_tick(const double dt_s) {
    const double decay = std::exp(-dt_s / params::kSupplyLossTau_s);
    green_Pa_ = faults_.normal_supply_loss ? green_Pa_ * decay : params::kNormalSupply_Pa;
    yellow_Pa_ = faults_.alternate_supply_loss ? yellow_Pa_ * decay : params::kAlternateSupply_Pa;
    recharge();
    using S = HydraulicFaults::Selector;
    const double target = shut_cmd_ ? 0.0 : 1.0;
    selector_ = (faults_.selector == S::kStuckNormal)      ? 1.0
                : (faults_.selector == S::kStuckAlternate) ? 0.0
                                                           : travel(selector_, target, dt_s);
    // The automatic selector is a hydraulic valve: normal brake supply low -> alternate connected [bs 2, 3].
    const double p_normal = normal_valve_supply_Pa();
    const double auto_target = (p_normal < params::kAutoSelectorOpen_Pa)    ? 1.0
                               : (p_normal > params::kAutoSelectorClose_Pa) ? 0.0
                                                                            : auto_selector_;
    auto_selector_ = travel(auto_selector_, auto_target, dt_s);
}

void HydraulicSystem::step_alternate(const int n, const double h_s, std::array<double, kMaxBrakedWheels>& mean_Pa) {
    const double supply = auto_selector_ * alternate_source_Pa();
    double drawn_m3 = 0.0;
    for (int i = 0; i < kMaxBrakedWheels; ++i) {
        ServoValve& v = alt_[static_cast<size_t>(i)];
        if (v.command_Pa() == 0.0 && v.pressure_Pa() == 0.0 && v.rate_Pa_s() == 0.0) {
            mean_Pa[static_cast<size_t>(i)] = 0.0;  // at rest on return pressure: its step would give exactly this
            continue;
        }
        v.set_step(h_s);
        v.set_supply_Pa(supply);
        const double p_start = v.pressure_Pa();
        double sum = 0.0;
        for (int k = 0; k < n; ++k) {
            v.step();
            sum += v.pressure_Pa();
        }
        mean_Pa[static_cast<size_t>(i)] = sum / n;
        drawn_m3 += std::max(v.pressure_Pa() - p_start, 0.0) * params::kBrakeCompliance_m3_per_Pa;
    }
    // Yellow supplies the flow while it can; below the accumulator's pressure the check valve opens.
    if (drawn_m3 > 0.0 && yellow_Pa_ < p_acc_Pa_) {
        set_fluid(std::max(fluid_m3_ - drawn_m3, 0.0));
    }
}

double HydraulicSystem::alt_pressure_Pa(const int wheel) const {
    return valid(wheel) ? alt_[static_cast<size_t>(wheel)].pressure_Pa() : 0.0;
}

void HydraulicSystem::sample_transducers() {
    readings_.alternate_installed = true;
    readings_.normal_supply_Pa = PressureTransducer::quantise(normal_valve_supply_Pa());
    readings_.alternate_supply_Pa = PressureTransducer::quantise(yellow_Pa_);
    readings_.accumulator_Pa = PressureTransducer::quantise(std::max(p_acc_Pa_, yellow_Pa_));
    for (int i = 0; i < kMaxBrakedWheels; ++i) {
        readings_.alt_brake_Pa[static_cast<size_t>(i)] = PressureTransducer::quantise(alt_pressure_Pa(i));
    }
}

HydraulicTruth HydraulicSystem::truth() const {
    // Accumulator-only applications left: the fluid above what the 1000 psi limit still needs.
    return HydraulicTruth{selector_,  auto_selector_, green_Pa_, alternate_source_Pa(), p_acc_Pa_, fluid_m3_,
                          fluid_m3_ / params::kAccuApplication_m3};
}

}  // namespace sim
