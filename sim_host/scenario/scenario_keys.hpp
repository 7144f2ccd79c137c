// The scenario key table: one row per key of a scenario file, holding its type, range, unit, default and how it is
// stored. The parser (scenario.cpp) and `bcu_sim --keys` are both driven by it, so a range, a default or an
// accepted word is written once. Keys of their own syntax (name, segment, pedal profile, fault) name a parser.
#ifndef SIM_SCENARIO_SCENARIO_KEYS_HPP
#define SIM_SCENARIO_SCENARIO_KEYS_HPP

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "scenario/ini_file.hpp"

namespace sim {

struct Scenario;

enum class KeyType { kNumber, kInteger, kText, kEnum, kSegment, kProfile, kFault };
const char* key_type_name(KeyType t);

using NumberSetter = void (*)(Scenario& s, double v);
using ChoiceSetter = void (*)(Scenario& s, size_t index);   // index into ScenarioKey::names
using ValueParser = bool (*)(IniErrorSink& c, const IniEntry& e, Scenario& s);

struct ScenarioKey {
    const char* section = "";
    const char* key = "";
    KeyType type = KeyType::kText;
    bool required = false;
    bool repeatable = false;
    std::string default_value;   // value text applied, as if written in the file, when the key is absent ("": none)
    std::string default_rule;    // instead of default_value: a default derived from other keys (shown, not parsed)
    double min = 0.0;            // kNumber, kInteger: accepted range
    double max = 0.0;
    const char* unit = "";       // kNumber: SI unit of the value ("" dimensionless)
    std::vector<std::string> names;  // kEnum: the accepted words
    std::string doc;
    NumberSetter set_number = nullptr;  // kNumber, kInteger
    ChoiceSetter set_choice = nullptr;  // kEnum
    ValueParser parse = nullptr;        // kText, kSegment, kProfile, kFault
};

// Rules that tie keys together (checked after every key, scenario.cpp), named here because the docs quote them.
constexpr double kTouchdownV0Min_mps = 40.0;   // maneuver.start = touchdown: the speeds the landing model covers
constexpr double kTouchdownV0Max_mps = 90.0;
// The aircraft model's gear air springs and tyres are sized for the A320 class: below this mass its struts stay
// topped out and the model is outside what it was built and checked for.
constexpr double kAircraftMassMin_kg = 30000.0;
// The single-wheel model's brake (90 kNm at 20 MPa) exceeds the dry peak grip (82 kNm at the paper's 16.3 t) up to
// this equivalent mass; above it the stop is capped by the brake's capacity, not by the control (ratio 3.3 at 100 t).
constexpr double kSingleWheelMassMax_kg = 17900.0;
// [brake] gain_factor (0.5-2.0) without the inertial input: above these the unit brakes the paper RTOs beyond
// 1.10 of the minimum distance. It learns a stronger brake only from its free-rolling anchors (eq. 43's grip
// scale), which the aircraft's probes give too slowly above 1.8 (1.10-1.11 at 1.9-2.0) and the single wheel,
// with no second wheel to probe, never (1.15-1.22 at 1.1); with the inertial word the measured deceleration
// finds it (supervisor/decel_monitor.hpp).
constexpr double kGainFactorMaxWheelOnly = 1.8;
constexpr double kSingleWheelGainFactorMaxWheelOnly = 1.05;
// maneuver.v_end_mps: the smallest speed drop of a run. The stop must take braking ticks to measure: closer to
// v0_mps, v_end is reached in the free roll or within a few ticks of brake onset and the figures mean nothing.
constexpr double kStopSpeedDropMin_mps = 1.0;
// maneuver.v_end_mps: the slowest end of a run. Below the antiskid cutout (antiskid_cutout_mps, paper section 5.2)
// the pedals brake open loop, and under 2 m/s a wheel coming to rest passes slip 0.9 for more than 0.1 s: the lock
// figure would be the standstill's, not the antiskid's (dry RTO: 0.15 s at v_end 1, 0.09 s at 2).
constexpr double kVEndMin_mps = 2.0;
// runway.segment: the farthest start of a segment after brake onset.
constexpr double kSegmentStartMax_m = 1.0e5;

// Every key, in the order of `bcu_sim --keys` (sections in schema order).
const std::vector<ScenarioKey>& scenario_keys();
// The row of section.key, or nullptr.
const ScenarioKey* find_scenario_key(const std::string& section, const std::string& key);
// Validates e.value against row k and stores it in s; false with c's error ("<file>:<line>: expected ...").
bool apply_scenario_key(IniErrorSink& c, const ScenarioKey& k, const IniEntry& e, Scenario& s);
// `bcu_sim --keys`: every row with its type, range, unit, default and doc.
void write_scenario_keys(std::ostream& o);

// Parsers of the keys with their own syntax (scenario_values.cpp).
bool parse_name_key(IniErrorSink& c, const IniEntry& e, Scenario& s);
bool parse_description_key(IniErrorSink& c, const IniEntry& e, Scenario& s);
bool parse_segment_key(IniErrorSink& c, const IniEntry& e, Scenario& s);
bool parse_pedal_profile_key(IniErrorSink& c, const IniEntry& e, Scenario& s);
bool parse_fault_key(IniErrorSink& c, const IniEntry& e, Scenario& s);

}  // namespace sim

#endif  // SIM_SCENARIO_SCENARIO_KEYS_HPP
