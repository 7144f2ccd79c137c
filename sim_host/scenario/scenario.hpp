// A scenario: what is simulated (plant, runway, manoeuvre, faults) and how the crew demands braking.
// Loaded from an INI file against a key table; every key is documented by `bcu_sim --keys`.
#ifndef SIM_SCENARIO_SCENARIO_HPP
#define SIM_SCENARIO_SCENARIO_HPP

#include <string>
#include <vector>

#include "plant/plant.hpp"

namespace sim {

struct Scenario {
    std::string name;
    std::string description;
    std::string source_path;
    PlantConfig plant;
    double v_end_mps = 10.0;          // the run (and every metric) ends when ground speed falls to this
    double brake_onset_s = 0.5;       // free roll before braking: eq. 46 needs the free-rolling deceleration
    double max_time_s = 180.0;        // safety stop of the simulation
    double gross_weight_bus_kg = 0.0; // gross weight on the bus the BCU reads (0 = use plant mass)
};

struct ScenarioKey {
    const char* section;
    const char* key;
    const char* type;        // number, integer, text, enum, segment
    bool required;
    bool repeatable;
    const char* default_value;
    const char* doc;
};

const std::vector<ScenarioKey>& scenario_keys();

// Parses and validates; on error returns false and error = "<file>:<line>: <what was expected>".
bool load_scenario(const std::string& path, Scenario& out, std::string& error);
bool parse_scenario_text(const std::string& path, const std::string& text, Scenario& out, std::string& error);

}  // namespace sim

#endif  // SIM_SCENARIO_SCENARIO_HPP
