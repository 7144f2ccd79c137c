// The [faults] inject value, '<when> <wheel|all> <class> [level]', and the checks that need the whole scenario:
// the wheel exists in the model, a unit-wide class (tick_overrun) names no wheel, and the fault is timed within
// the run (before maneuver.max_time_s).
#ifndef SIM_SCENARIO_FAULT_SPEC_HPP
#define SIM_SCENARIO_FAULT_SPEC_HPP

#include <string>

#include "scenario/scenario.hpp"

namespace sim {

// Parses one inject value; false with what = the expected form and the offending part (no file:line).
bool parse_fault_spec(const std::string& value, FaultEvent& out, std::string& what);
// Cross-key checks of sc.faults; false with line and what of the first offending fault.
bool check_faults(const Scenario& sc, int& line, std::string& what);
// A fault class that names no wheel (takes 'all' only); a hydraulic-system class (aircraft model only).
bool fault_class_unit_wide(const std::string& name);
bool fault_class_hydraulic(FaultEvent::Kind kind);
// Braked wheels of a plant model (single wheel: 1, aircraft: 4).
int model_wheels(PlantConfig::Model m);

}  // namespace sim

#endif  // SIM_SCENARIO_FAULT_SPEC_HPP
