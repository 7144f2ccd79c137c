#include "scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "plant/aircraft_params.hpp"
#include "scenario/fault_spec.hpp"
#include "scenario/ini_file.hpp"
#include "scenario/value_text.hpp"

namespace sim {

const char* bcu_law_name(const BcuLaw law) { return (law == BcuLaw::kBaseline) ? "baseline" : "slip"; }

const char* fault_kind_name(FaultEvent::Kind k) {
    switch (k) {
        case FaultEvent::Kind::kSensorOpen: return "sensor_open";
        case FaultEvent::Kind::kSensorStuck: return "sensor_stuck";
        case FaultEvent::Kind::kSensorNoise: return "sensor_noise";
        case FaultEvent::Kind::kSensorSpikes: return "sensor_spikes";
        case FaultEvent::Kind::kMissingTeeth: return "missing_teeth";
        case FaultEvent::Kind::kValveStuck: return "valve_stuck";
        case FaultEvent::Kind::kValveSlow: return "valve_slow";
        case FaultEvent::Kind::kTransducerLow: return "transducer_low";
        case FaultEvent::Kind::kTransducerHigh: return "transducer_high";
        case FaultEvent::Kind::kTransducerStuck: return "transducer_stuck";
        case FaultEvent::Kind::kBrakeGain: return "brake_gain";
        case FaultEvent::Kind::kTickOverrun: return "tick_overrun";
        case FaultEvent::Kind::kClear: return "clear";
        case FaultEvent::Kind::kNormalSupplyLoss: return "normal_supply_loss";
        case FaultEvent::Kind::kAlternateSupplyLoss: return "alternate_supply_loss";
        case FaultEvent::Kind::kAccumulatorPrechargeLow: return "accumulator_precharge_low";
        case FaultEvent::Kind::kSelectorStuckNormal: return "selector_stuck_normal";
        case FaultEvent::Kind::kSelectorStuckAlternate: return "selector_stuck_alternate";
        case FaultEvent::Kind::kAltValveStuck: return "alt_valve_stuck";
        case FaultEvent::Kind::kAltValveSlow: return "alt_valve_slow";
        case FaultEvent::Kind::kInertialBias: return "inertial_bias";
        case FaultEvent::Kind::kInertialStuck: return "inertial_stuck";
        case FaultEvent::Kind::kInertialNoise: return "inertial_noise";
        case FaultEvent::Kind::kInertialDropout: return "inertial_dropout";
        case FaultEvent::Kind::kReverserInvalid: return "reverser_invalid";
    }
    return "clear";
}

namespace {

using Ctx = IniErrorSink;

// The line of an entry that was given, 0 when it was not.
int line_of(const std::map<std::string, int>& seen, const std::string& id) {
    const auto it = seen.find(id);
    return (it == seen.end()) ? 0 : it->second;
}

// Every section and key is in the table, a single-valued key is given once, every required key is given;
// seen = the line of each key given (its first line).
bool check_keys(Ctx& c, const IniFile& ini, std::map<std::string, int>& seen) {
    const auto& keys = scenario_keys();
    for (const auto& s : ini.sections) {
        const bool known = std::any_of(keys.begin(), keys.end(), [&](const ScenarioKey& k) { return s.name == k.section; });
        if (!known) {
            std::string all;
            for (const ScenarioKey& k : keys) {
                const std::string name = std::string("[") + k.section + "]";
                all += (all.find(name) == std::string::npos) ? " " + name : "";
            }
            return c.fail(s.line, "unknown section [" + s.name + "]; expected one of" + all);
        }
    }
    for (const auto& e : ini.entries) {
        const ScenarioKey* k = find_scenario_key(e.section, e.key);
        if (k == nullptr) {
            return c.fail(e.line, "unknown key '" + e.key + "' in [" + e.section + "] (see bcu_sim --keys)");
        }
        const std::string id = e.section + "." + e.key;
        if (!k->repeatable && seen.count(id) != 0U) {
            return c.fail(e.line, "key " + id + " given twice (first on line " + std::to_string(seen[id]) + ")");
        }
        seen.emplace(id, e.line);
    }
    for (const auto& k : keys) {
        if (k.required && seen.count(std::string(k.section) + "." + k.key) == 0U) {
            int line = 1;
            for (const auto& sec : ini.sections) {
                if (sec.name == k.section) {
                    line = sec.line;
                    break;
                }
            }
            return c.fail(line, std::string("missing required key '") + k.key + "' in [" + k.section + "]");
        }
    }
    return true;
}

// The table's default value of every key not given, then the file's entries in file order.
bool apply_keys(Ctx& c, const IniFile& ini, const std::map<std::string, int>& seen, Scenario& s) {
    for (const ScenarioKey& k : scenario_keys()) {
        if (!k.default_value.empty() && seen.count(std::string(k.section) + "." + k.key) == 0U) {
            const IniEntry dflt{k.section, k.key, k.default_value, 0};
            if (!apply_scenario_key(c, k, dflt, s)) {
                return false;
            }
        }
    }
    for (const IniEntry& e : ini.entries) {
        if (!apply_scenario_key(c, *find_scenario_key(e.section, e.key), e, s)) {
            return false;
        }
    }
    return true;
}

// The defaults that follow from other keys (the table's default_rule).
void apply_derived_defaults(const std::map<std::string, int>& seen, Scenario& s) {
    if (s.plant.runway.empty()) {
        s.plant.runway.push_back(RunwaySegment{0.0, RunwayCondition::kDry});
    }
    if (seen.count("aircraft.mass_kg") == 0U) {
        s.plant.mass_kg =
            (s.plant.model == PlantConfig::Model::kAircraft) ? params::kDesignMass_kg : params::kSingleWheelMass_kg;
    }
    if (seen.count("aircraft.bus_weight_kg") == 0U) {
        s.gross_weight_bus_kg = s.plant.mass_kg;
    }
}

// Keys the run would ignore are refused: the single-wheel model has no engines, no second runway half and no
// pilot, and a pedal profile replaces pedal_01.
bool check_ignored_keys(Ctx& c, const IniFile& ini, const std::map<std::string, int>& seen, const Scenario& s) {
    if (line_of(seen, "crew.pedal_01") != 0 && line_of(seen, "crew.pedal_profile") != 0) {
        return c.fail(line_of(seen, "crew.pedal_01"), "expected crew.pedal_01 or crew.pedal_profile, not both (the "
                                                      "profile, line " + std::to_string(line_of(seen, "crew.pedal_profile")) +
                                                      ", replaces pedal_01)");
    }
    if (s.plant.model != PlantConfig::Model::kSingleWheel) {
        return true;
    }
    if (s.plant.thrust_N != 0.0) {
        std::ostringstream m;
        m << "expected no aircraft.thrust_N with model = single_wheel (eqs. 1-4 have no thrust), got " << s.plant.thrust_N;
        return c.fail(line_of(seen, "aircraft.thrust_N"), m.str());
    }
    if (line_of(seen, "crew.pilot") != 0) {
        return c.fail(line_of(seen, "crew.pilot"), "expected no crew.pilot with model = single_wheel (no lateral motion "
                                                   "to steer)");
    }
    std::vector<int> segment_lines;   // the file line of each runway.segment, in order
    for (const IniEntry& e : ini.entries) {
        if (e.section == "runway" && e.key == "segment") {
            segment_lines.push_back(e.line);
        }
    }
    for (size_t k = 0; k < s.plant.runway.size(); ++k) {
        const RunwaySegment& seg = s.plant.runway[k];
        if (seg.split) {
            std::ostringstream m;
            m << "expected one condition per runway.segment with model = single_wheel (one wheel, no split friction), "
              << "got " << runway_condition_name(seg.condition) << " " << runway_condition_name(seg.condition_right)
              << " from " << seg.start_m << " m";
            return c.fail(k < segment_lines.size() ? segment_lines[k] : line_of(seen, "runway.segment"), m.str());
        }
    }
    return true;
}

// The rules that tie keys together.
bool check_cross_keys(Ctx& c, const IniFile& ini, const std::map<std::string, int>& seen, const Scenario& s) {
    if (s.v_end_mps > s.plant.v0_mps - kStopSpeedDropMin_mps) {
        std::ostringstream m;
        m << "expected maneuver.v_end_mps at least " << kStopSpeedDropMin_mps << " m/s below maneuver.v0_mps = "
          << s.plant.v0_mps << " (a shorter stop gives no braking figures), got " << s.v_end_mps;
        return c.fail(line_of(seen, "maneuver.v_end_mps"), m.str());
    }
    if (s.plant.landing.airborne && (s.plant.model != PlantConfig::Model::kAircraft ||
                                     s.plant.v0_mps < kTouchdownV0Min_mps || s.plant.v0_mps > kTouchdownV0Max_mps)) {
        std::ostringstream m;
        m << "expected maneuver.start = touchdown with model = aircraft and v0_mps in [" << kTouchdownV0Min_mps
          << ", " << kTouchdownV0Max_mps << "]";
        return c.fail(line_of(seen, "maneuver.start"), m.str());
    }
    // The key's range covers both models; each model holds a narrower one.
    const ScenarioKey* mass_key = find_scenario_key("aircraft", "mass_kg");
    const bool aircraft = s.plant.model == PlantConfig::Model::kAircraft;
    const double mass_min_kg = aircraft ? kAircraftMassMin_kg : mass_key->min;
    const double mass_max_kg = aircraft ? mass_key->max : kSingleWheelMassMax_kg;
    if (s.plant.mass_kg < mass_min_kg || s.plant.mass_kg > mass_max_kg) {
        std::ostringstream m;
        m << "expected aircraft.mass_kg in [" << mass_min_kg << ", " << mass_max_kg << "] for the "
          << (aircraft ? "aircraft model (its gear and tyres are the A320 class')"
                       : "single-wheel model (its brake holds the dry peak grip only up to that equivalent mass)")
          << ", got " << s.plant.mass_kg;
        return c.fail(line_of(seen, "aircraft.mass_kg"), m.str());
    }
    const double gain_max = aircraft ? kGainFactorMaxWheelOnly : kSingleWheelGainFactorMaxWheelOnly;
    if (!s.plant.inertial.installed && s.plant.brake_gain_factor > gain_max) {
        std::ostringstream m;
        m << "expected brake.gain_factor at most " << gain_max << " on the " << (aircraft ? "aircraft" : "single-wheel")
          << " model without aircraft.inertial = true (the unit learns a stronger brake only from its free-rolling "
          << "anchors, too slowly beyond that), got " << s.plant.brake_gain_factor;
        return c.fail(line_of(seen, "brake.gain_factor"), m.str());
    }
    int fault_line = 0;
    std::string what;
    if (!check_faults(s, fault_line, what)) {
        return c.fail(fault_line, what);
    }
    return check_ignored_keys(c, ini, seen, s);
}

}  // namespace

bool parse_scenario_text(const std::string& path, const std::string& text, Scenario& out, std::string& error) {
    IniFile ini;
    if (!parse_ini(path, text, ini, error)) {
        return false;
    }
    Ctx c{path, error};
    std::map<std::string, int> seen;
    Scenario s;
    s.source_path = path;
    if (!check_keys(c, ini, seen) || !apply_keys(c, ini, seen, s)) {
        return false;
    }
    apply_derived_defaults(seen, s);
    if (!check_cross_keys(c, ini, seen, s)) {
        return false;
    }
    out = s;
    return true;
}

bool load_scenario(const std::string& path, Scenario& out, std::string& error) {
    std::string text;
    return read_text_file(path, text, error) && parse_scenario_text(path, text, out, error);
}

}  // namespace sim
