// The rows of the scenario key table, one function per section (scenario_keys.hpp describes the table).
#include "scenario/scenario_keys.hpp"

#include <sstream>
#include <utility>

#include "plant/aircraft_params.hpp"
#include "scenario/scenario.hpp"

namespace sim {

namespace {

std::string num(const double v) {
    std::ostringstream ss;
    ss << v;
    return ss.str();
}

ScenarioKey row(const char* section, const char* key, KeyType type) {
    ScenarioKey k;
    k.section = section;
    k.key = key;
    k.type = type;
    return k;
}

ScenarioKey number_key(const char* section, const char* key, double lo, double hi, const char* unit,
                       std::string dflt, std::string doc, NumberSetter set) {
    ScenarioKey k = row(section, key, KeyType::kNumber);
    k.min = lo;
    k.max = hi;
    k.unit = unit;
    k.default_value = std::move(dflt);
    k.doc = std::move(doc);
    k.set_number = set;
    return k;
}

ScenarioKey enum_key(const char* section, const char* key, std::vector<std::string> names, std::string dflt,
                     std::string doc, ChoiceSetter set) {
    ScenarioKey k = row(section, key, KeyType::kEnum);
    k.names = std::move(names);
    k.default_value = std::move(dflt);
    k.doc = std::move(doc);
    k.set_choice = set;
    return k;
}

ScenarioKey value_key(const char* section, const char* key, KeyType type, std::string dflt, std::string doc,
                      ValueParser parse) {
    ScenarioKey k = row(section, key, type);
    k.default_value = std::move(dflt);
    k.doc = std::move(doc);
    k.parse = parse;
    return k;
}

ScenarioKey required(ScenarioKey k) {
    k.required = true;
    return k;
}

ScenarioKey repeatable(ScenarioKey k) {
    k.repeatable = true;
    return k;
}

// The default is derived from other keys after all of them are read (scenario.cpp applies it).
ScenarioKey derived_default(ScenarioKey k, std::string rule) {
    k.default_value.clear();
    k.default_rule = std::move(rule);
    return k;
}

void scenario_section(std::vector<ScenarioKey>& t) {
    t.push_back(required(value_key("scenario", "name", KeyType::kText, "",
                                   "run name of letters, digits, '_', '-', '.'; default output folder runs/<name>/",
                                   parse_name_key)));
    t.push_back(value_key("scenario", "description", KeyType::kText, "", "free text copied to summary.json",
                          parse_description_key));
    t.push_back(enum_key("scenario", "model", {"single_wheel", "aircraft"}, "single_wheel",
                         "plant: the synthesis model of eqs. 1-4 or the aircraft (validation) model",
                         [](Scenario& s, size_t i) {
                             s.plant.model =
                                 (i == 1U) ? PlantConfig::Model::kAircraft : PlantConfig::Model::kSingleWheel;
                         }));
    ScenarioKey seed = number_key("scenario", "seed", 0.0, 4294967295.0, "", "1",
                                  "seed of noise-type faults; same seed, same bytes out",
                                  [](Scenario& s, double v) { s.plant.seed = static_cast<uint32_t>(v); });
    seed.type = KeyType::kInteger;
    t.push_back(seed);
}

void maneuver_section(std::vector<ScenarioKey>& t) {
    const std::string touchdown_v0 = num(kTouchdownV0Min_mps) + ".." + num(kTouchdownV0Max_mps);
    t.push_back(required(number_key("maneuver", "v0_mps", 1.0, 120.0, "m/s", "",
                                    "initial ground speed, wheels free rolling; start = touchdown: the touchdown "
                                    "speed, " + touchdown_v0,
                                    [](Scenario& s, double v) { s.plant.v0_mps = v; })));
    t.push_back(enum_key("maneuver", "start", {"ground", "touchdown"}, "ground",
                         "rolling on the gears at v0, or (aircraft, v0 in " + touchdown_v0 +
                             ") airborne with the main gear touching down at v0",
                         [](Scenario& s, size_t i) { s.plant.landing.airborne = i == 1U; }));
    t.push_back(number_key("maneuver", "sink_rate_mps", 0.3, 3.0, "m/s", "1.0", "start = touchdown: sink rate",
                           [](Scenario& s, double v) { s.plant.landing.sink_rate_mps = v; }));
    t.push_back(number_key("maneuver", "pitch_deg", 2.0, 9.0, "deg", "5.0",
                           "start = touchdown: pitch attitude at main-gear contact",
                           [](Scenario& s, double v) { s.plant.landing.pitch_deg = v; }));
    t.push_back(required(number_key("maneuver", "v_end_mps", kVEndMin_mps, 120.0, "m/s", "",
                                    "run ends at this ground speed, at least " + num(kStopSpeedDropMin_mps) +
                                        " m/s below v0_mps (from " + num(kVEndMin_mps) + ": slower, the wheels "
                                        "stopping under the pedal braking below the antiskid cutout read as locks)",
                                    [](Scenario& s, double v) { s.v_end_mps = v; })));
    t.push_back(number_key("maneuver", "brake_onset_s", 0.1, 10.0, "s", "0.5",
                           "free roll before the brakes are applied (eq. 46 window)",
                           [](Scenario& s, double v) { s.brake_onset_s = v; }));
    t.push_back(number_key("maneuver", "max_time_s", 1.0, 1000.0, "s", "180", "simulation time limit",
                           [](Scenario& s, double v) { s.max_time_s = v; }));
}

void aircraft_section(std::vector<ScenarioKey>& t) {
    t.push_back(derived_default(
        number_key("aircraft", "mass_kg", 1000.0, 100000.0, "kg", "",
                   "single wheel: equivalent mass m of eq. 1, at most " + num(kSingleWheelMassMax_kg) +
                       "; aircraft: gross mass, at least " + num(kAircraftMassMin_kg),
                   [](Scenario& s, double v) { s.plant.mass_kg = v; }),
        num(params::kSingleWheelMass_kg) + " single_wheel / " + num(params::kDesignMass_kg) + " aircraft"));
    t.push_back(derived_default(number_key("aircraft", "bus_weight_kg", 0.0, 200000.0, "kg", "",
                                           "gross weight sent to the BCU on the bus; 0 = invalid (BCU uses its "
                                           "default)",
                                           [](Scenario& s, double v) { s.gross_weight_bus_kg = v; }),
                                "= mass_kg"));
    t.push_back(number_key("aircraft", "thrust_N", -150000.0, 100000.0, "N", "0",
                           "residual thrust (negative: reverse from the start)",
                           [](Scenario& s, double v) { s.plant.thrust_N = v; }));
    t.push_back(number_key("aircraft", "reverse_thrust_N", 0.0, 150000.0, "N", "0",
                           "start = touchdown: reverse thrust after main-gear contact (0: off; schedule in "
                           "sim_host/plant/touchdown_model.hpp)",
                           [](Scenario& s, double v) { s.plant.landing.reverse_thrust_N = v; }));
    t.push_back(number_key("aircraft", "reverse_delay_s", 0.0, 20.0, "s", num(params::kReverseDelay_s),
                           "start = touchdown: main-gear contact to the start of the reverse spool-up (the crew's "
                           "selection and the reverser's deployment)",
                           [](Scenario& s, double v) { s.plant.landing.reverse_delay_s = v; }));
    t.push_back(enum_key("aircraft", "ground_spoilers", {"true", "false"}, "true",
                         "start = touchdown: ground spoilers deploy after main-gear touchdown",
                         [](Scenario& s, size_t i) { s.plant.landing.ground_spoilers = i == 0U; }));
    t.push_back(enum_key("aircraft", "inertial", {"false", "true"}, "false",
                         "the BSCU reads the inertial reference's along-track acceleration (ADIRU, "
                         "sim_host/plant/inertial_reference.hpp); false: wheel-only speed estimate",
                         [](Scenario& s, size_t i) { s.plant.inertial.installed = i == 1U; }));
    t.push_back(number_key("aircraft", "inertial_bias_mps2", -0.5, 0.5, "m/s^2", "0.01",
                           "inertial: constant error of the acceleration word",
                           [](Scenario& s, double v) { s.plant.inertial.bias_mps2 = v; }));
    t.push_back(number_key("aircraft", "inertial_noise_mps2", 0.01, 1.0, "m/s^2", "0.05",
                           "inertial: standard deviation of each word's white noise (runway roughness; a word on a "
                           "rolling aircraft always carries some, and the BSCU's stuck test relies on it)",
                           [](Scenario& s, double v) { s.plant.inertial.noise_mps2 = v; }));
    t.push_back(enum_key("aircraft", "reverser_input", {"false", "true"}, "false",
                         "the BSCU reads the reversers' deployed switches and the engines' computed reverse thrust "
                         "(sim_host/plant/reverser_sensor.hpp)",
                         [](Scenario& s, size_t i) { s.plant.reverser.installed = i == 1U; }));
    t.push_back(number_key("aircraft", "reverser_thrust_error", -0.3, 0.3, "1", "0.05",
                           "reverser_input: share by which the computed reverse thrust reads high",
                           [](Scenario& s, double v) { s.plant.reverser.thrust_error = v; }));
}

void runway_brake_sections(std::vector<ScenarioKey>& t) {
    t.push_back(repeatable(derived_default(
        value_key("runway", "segment", KeyType::kSegment, "",
                  "'<start_m> <condition> [<condition_right>]': condition dry|wet|very_wet|snow|ice from start_m "
                  "(0.." + num(kSegmentStartMax_m) + ") after brake onset, on the right half condition_right "
                  "when given (split friction; repeatable, increasing start_m; the first starts at 0)",
                  parse_segment_key),
        "0 dry")));
    t.push_back(number_key("brake", "gain_factor", 0.5, 2.0, "", "1.0",
                           "brake gain / nominal (carbon brake variation); without aircraft.inertial at most " +
                               num(kGainFactorMaxWheelOnly) + " (single wheel " + num(kSingleWheelGainFactorMaxWheelOnly) +
                               "); below 0.5 the brake cannot reach the dry peak grip (a loss-of-braking fault: "
                               "[faults] inject brake_gain)",
                           [](Scenario& s, double v) { s.plant.brake_gain_factor = v; }));
}

void crew_bcu_sections(std::vector<ScenarioKey>& t) {
    t.push_back(enum_key("crew", "brake_enable", {"true", "false"}, "true",
                         "RTO / maximum-braking trigger from brake onset (false: pedals or autobrake only)",
                         [](Scenario& s, size_t i) { s.crew.brake_enable = i == 0U; }));
    t.push_back(number_key("crew", "pedal_01", 0.0, 1.0, "", "0", "pedal demand on both pedals from brake onset",
                           [](Scenario& s, double v) { s.crew.pedal_01 = v; }));
    t.push_back(value_key("crew", "pedal_profile", KeyType::kProfile, "",
                          "'t0 p0 t1 p1 ...': pedal demand 0..1 against time since start (0.." +
                              num(kPedalProfileTimeMax_s) + " s, increasing), linear between points, held "
                              "outside; from brake onset, instead of pedal_01",
                          parse_pedal_profile_key));
    t.push_back(enum_key("crew", "pilot", {"centreline", "hands_off"}, "centreline",
                         "aircraft: PD on lateral offset and heading (sim_host/plant/pilot_model.hpp), or nobody "
                         "steering",
                         [](Scenario& s, size_t i) {
                             s.plant.pilot = (i == 0U) ? PilotMode::kCentreline : PilotMode::kHandsOff;
                         }));
    // The word's index is the hal::AutobrakeSelector value.
    t.push_back(enum_key("crew", "autobrake", {"off", "lo", "med", "max", "rto"}, "off", "autobrake selector",
                         [](Scenario& s, size_t i) { s.crew.autobrake = static_cast<int>(i); }));
    t.push_back(number_key("crew", "touchdown_s", 0.0, 10.0, "s", "0",
                           "weight on wheels from this time (0: on ground from the start)",
                           [](Scenario& s, double v) { s.crew.touchdown_s = v; }));
    t.push_back(enum_key("bcu", "law", {"slip", "baseline"}, "slip",
                         "the antiskid law the BCU runs, the paper's slip law or the incumbent deceleration-threshold "
                         "/ pressure-bias-modulation baseline (firmware/control/BASELINE.md); host firmware only",
                         [](Scenario& s, size_t i) { s.law = (i == 1U) ? BcuLaw::kBaseline : BcuLaw::kSlip; }));
}

void faults_section(std::vector<ScenarioKey>& t) {
    t.push_back(repeatable(value_key(
        "faults", "inject", KeyType::kFault, "",
        "'<when> <wheel|all> <class> [level]': when = <t>s (time since start, at most max_time_s) or <x>m "
        "(distance since brake onset); wheel 0 on the single wheel, 0..3 on the aircraft; class sensor_open | "
        "sensor_stuck | sensor_noise <edge jitter std s> | sensor_spikes <rate 1/s> | missing_teeth <fraction> | "
        "valve_stuck | valve_slow <omega0 divisor> | transducer_low | transducer_high | transducer_stuck | "
        "brake_gain <factor> | tick_overrun <cycles> (unit-wide: all only) | clear; hydraulic brake system "
        "(aircraft only): normal_supply_loss | alternate_supply_loss | accumulator_precharge_low <precharge "
        "share 0.05..1> | selector_stuck_normal | selector_stuck_alternate (unit-wide: all only) | "
        "alt_valve_stuck | alt_valve_slow <omega0 divisor> (a wheel's alternate servo valve); inertial "
        "reference (unit-wide: all only): inertial_bias <m/s^2, -5..5> | inertial_stuck | inertial_noise <std "
        "m/s^2> | inertial_dropout; reversers' engine words (unit-wide): reverser_invalid",
        parse_fault_key)));
}

}  // namespace

const char* key_type_name(const KeyType t) {
    switch (t) {
        case KeyType::kNumber: return "number";
        case KeyType::kInteger: return "integer";
        case KeyType::kText: return "text";
        case KeyType::kEnum: return "enum";
        case KeyType::kSegment: return "segment";
        case KeyType::kProfile: return "profile";
        case KeyType::kFault: return "fault";
    }
    return "text";
}

const std::vector<ScenarioKey>& scenario_keys() {
    static const std::vector<ScenarioKey> keys = [] {
        std::vector<ScenarioKey> t;
        scenario_section(t);
        maneuver_section(t);
        aircraft_section(t);
        runway_brake_sections(t);
        crew_bcu_sections(t);
        faults_section(t);
        return t;
    }();
    return keys;
}

const ScenarioKey* find_scenario_key(const std::string& section, const std::string& key) {
    for (const ScenarioKey& k : scenario_keys()) {
        if (section == k.section && key == k.key) {
            return &k;
        }
    }
    return nullptr;
}

void write_scenario_keys(std::ostream& o) {
    std::string section;
    for (const ScenarioKey& k : scenario_keys()) {
        if (section != k.section) {
            section = k.section;
            o << "[" << section << "]\n";
        }
        o << "  " << k.key << " (" << key_type_name(k.type);
        if (k.type == KeyType::kNumber) {
            o << " in [" << num(k.min) << ", " << num(k.max) << "]" << (k.unit[0] != '\0' ? " " : "") << k.unit;
        } else if (k.type == KeyType::kInteger) {
            o << " in [" << static_cast<long long>(k.min) << ", " << static_cast<long long>(k.max) << "]";
        }
        for (size_t i = 0; i < k.names.size(); ++i) {
            o << (i == 0U ? " " : " | ") << k.names[i];
        }
        o << (k.required ? ", required" : "") << (k.repeatable ? ", repeatable" : "");
        const std::string& dflt = k.default_rule.empty() ? k.default_value : k.default_rule;
        o << (dflt.empty() ? "" : ", default ") << dflt << ")\n      " << k.doc << "\n";
    }
}

}  // namespace sim
