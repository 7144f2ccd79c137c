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
    {RunwayCondition::kDry, "dry"},       {RunwayCondition::kWet, "wet"}, {RunwayCondition::kVeryWet, "very_wet"},
    {RunwayCondition::kSnow, "snow"},     {RunwayCondition::kIce, "ice"},
};
}  // namespace

std::unique_ptr<Plant> make_plant(const PlantConfig& config) {
    if (config.model == PlantConfig::Model::kAircraft) {
        return std::make_unique<AircraftModel>(config);
    }
    return std::make_unique<SingleWheelModel>(config, params::kSingleWheelDrag_Ns2pm2);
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
