// make_plant and the runway-condition names used by scenario files.
#include <cstring>

#include "plant/aircraft_model.hpp"
#include "plant/aircraft_params.hpp"
#include "plant/plant.hpp"
#include "plant/single_wheel_model.hpp"

namespace sim {

namespace {
struct ConditionName {
    RunwayCondition condition;
    const char* name;
};
constexpr ConditionName kNames[] = {
    {RunwayCondition::kDry, "dry"},   {RunwayCondition::kWet, "wet"}, {RunwayCondition::kVeryWet, "very_wet"},
    {RunwayCondition::kSnow, "snow"}, {RunwayCondition::kIce, "ice"},
};
}  // namespace

std::unique_ptr<Plant> make_plant(const PlantConfig& config) {
    PlantConfig c = config;
    const bool aircraft = c.model == PlantConfig::Model::kAircraft;
    if (!(c.mass_kg > 0.0)) {  // unset (0): the default scenario mass
        c.mass_kg = aircraft ? params::kDesignMass_kg : params::kSingleWheelMass_kg;
    }
    if (aircraft) {
        return std::make_unique<AircraftModel>(c);
    }
    return std::make_unique<SingleWheelModel>(c, params::kSingleWheelDrag_Ns2pm2);
}

HydraulicReadings Plant::hydraulic_readings() const {
    // One path: the normal supply full, no alternate path installed (the program pin reads false).
    HydraulicReadings r{};
    r.alternate_installed = false;
    r.normal_supply_Pa = params::kNormalSupply_Pa;
    return r;
}

HydraulicTruth Plant::hydraulic_truth() const {
    return HydraulicTruth{1.0, 0.0, params::kNormalSupply_Pa, 0.0, 0.0, 0.0, 0.0};
}

bool parse_runway_condition(const std::string& name, RunwayCondition& out) {
    for (const ConditionName& n : kNames) {
        if (name == n.name) {
            out = n.condition;
            return true;
        }
    }
    return false;
}

const char* runway_condition_name(RunwayCondition c) {
    for (const ConditionName& n : kNames) {
        if (n.condition == c) {
            return n.name;
        }
    }
    return "unknown";
}

}  // namespace sim
