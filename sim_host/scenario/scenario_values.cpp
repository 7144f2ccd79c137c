// Validation of one scenario value against its key-table row, and the parsers of the keys with their own syntax.
// Every error is "<file>:<line>: expected ...", with the user's text cut and escaped by shown().
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "scenario/fault_spec.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_keys.hpp"
#include "scenario/value_text.hpp"

namespace sim {

namespace {

std::string id_of(const IniEntry& e) { return e.section + "." + e.key; }

bool number_in(IniErrorSink& c, const IniEntry& e, double lo, double hi, double& out) {
    double v = 0.0;
    if (!parse_number(e.value, v)) {
        return c.fail(e.line, "expected a decimal number (digits, optional '.' and exponent) for " + id_of(e) +
                                  ", got " + shown(e.value));
    }
    if (v < lo || v > hi) {
        std::ostringstream ss;
        ss << "expected " << id_of(e) << " in [" << lo << ", " << hi << "], got " << shown(e.value);
        return c.fail(e.line, ss.str());
    }
    out = v;
    return true;
}

bool integer_in(IniErrorSink& c, const IniEntry& e, double lo, double hi, double& out) {
    if (!number_in(c, e, lo, hi, out) || out != std::floor(out)) {
        return c.fail(e.line, "expected " + id_of(e) + " to be an integer in [" +
                                  std::to_string(static_cast<long long>(lo)) + ", " +
                                  std::to_string(static_cast<long long>(hi)) + "], got " + shown(e.value));
    }
    return true;
}

bool choice_of(IniErrorSink& c, const ScenarioKey& k, const IniEntry& e, size_t& index) {
    const auto it = std::find(k.names.begin(), k.names.end(), e.value);
    if (it == k.names.end()) {
        std::string words;
        for (const std::string& n : k.names) {
            words += (words.empty() ? "" : " | ") + n;
        }
        return c.fail(e.line, "expected " + id_of(e) + " = " + words + ", got " + shown(e.value));
    }
    index = static_cast<size_t>(it - k.names.begin());
    return true;
}

}  // namespace

bool apply_scenario_key(IniErrorSink& c, const ScenarioKey& k, const IniEntry& e, Scenario& s) {
    double v = 0.0;
    size_t index = 0;
    switch (k.type) {
        case KeyType::kNumber:
            if (!number_in(c, e, k.min, k.max, v)) {
                return false;
            }
            k.set_number(s, v);
            return true;
        case KeyType::kInteger:
            if (!integer_in(c, e, k.min, k.max, v)) {
                return false;
            }
            k.set_number(s, v);
            return true;
        case KeyType::kEnum:
            if (!choice_of(c, k, e, index)) {
                return false;
            }
            k.set_choice(s, index);
            return true;
        case KeyType::kText:
        case KeyType::kSegment:
        case KeyType::kProfile:
        case KeyType::kFault:
            return k.parse(c, e, s);
    }
    return false;
}

bool parse_name_key(IniErrorSink& c, const IniEntry& e, Scenario& s) {
    s.name = e.value;
    const bool ok = std::all_of(s.name.begin(), s.name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
    });
    if (!ok || s.name.empty() || s.name[0] == '.') {
        return c.fail(e.line, "expected a name of letters, digits, '_', '-', '.', got " + shown(e.value));
    }
    return true;
}

bool parse_description_key(IniErrorSink& /*c*/, const IniEntry& e, Scenario& s) {
    s.description = e.value;
    return true;
}

bool parse_segment_key(IniErrorSink& c, const IniEntry& e, Scenario& s) {
    std::istringstream ss(e.value);
    std::string start_s;
    std::string cond_s;
    std::string right_s;
    std::string extra;
    ss >> start_s >> cond_s >> right_s >> extra;
    double start = 0.0;
    RunwayCondition cond{};
    RunwayCondition right{};
    if (!parse_number(start_s, start) || cond_s.empty() || !extra.empty() || start < 0.0 ||
        start > kSegmentStartMax_m) {
        std::ostringstream m;
        m << "expected runway.segment = <start_m in [0, " << kSegmentStartMax_m << "]> <condition> "
          << "[<condition_right>], got " << shown(e.value);
        return c.fail(e.line, m.str());
    }
    for (const std::string& name : {cond_s, right_s.empty() ? cond_s : right_s}) {
        if (!parse_runway_condition(name, name == cond_s ? cond : right)) {
            return c.fail(e.line, "expected a runway condition dry | wet | very_wet | snow | ice, got " + shown(name));
        }
    }
    std::vector<RunwaySegment>& runway = s.plant.runway;
    if (runway.empty() && start != 0.0) {
        return c.fail(e.line, "expected the first runway.segment to start at 0");
    }
    if (!runway.empty() && start <= runway.back().start_m) {
        return c.fail(e.line, "expected runway.segment start_m to increase from one segment to the next");
    }
    runway.push_back(RunwaySegment{start, cond, !right_s.empty() && right != cond, right});
    return true;
}

bool parse_pedal_profile_key(IniErrorSink& c, const IniEntry& e, Scenario& s) {
    std::string what;
    if (!parse_pedal_profile(e.value, s.crew.pedal_profile, what)) {
        std::ostringstream m;
        m << "expected crew.pedal_profile = t0 p0 t1 p1 ... (t increasing in [0, " << kPedalProfileTimeMax_s
          << "] s, p in [0, 1]): " << what;
        return c.fail(e.line, m.str());
    }
    return true;
}

bool parse_fault_key(IniErrorSink& c, const IniEntry& e, Scenario& s) {
    FaultEvent f;
    f.line = e.line;
    std::string what;
    if (!parse_fault_spec(e.value, f, what)) {
        return c.fail(e.line, what);
    }
    s.faults.push_back(f);
    return true;
}

}  // namespace sim
