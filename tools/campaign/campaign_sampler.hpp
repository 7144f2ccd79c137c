// Draws run i of a campaign and writes it as a scenario INI that bcu_sim replays. Besides the single-valued
// scenario keys, [sample] knows these generator keys:
//   aircraft.bus_weight_error   fraction; bus_weight_kg = mass_kg * (1 + error)
//   runway.segments             number of runway segments (int, 1..16); the first starts at brake onset
//   runway.start_m              start of each further segment [m after brake onset, >= 0] (drawn per segment,
//                               sorted; a start at 0 or repeated adds no segment)
//   runway.condition            condition of each segment (choice of dry wet very_wet snow ice)
//   runway.layout               choice of whole layouts written start:condition;start:condition (e.g. 0:dry;220:ice);
//                               a condition left/right is a split runway (0:dry/ice: left half dry, right half ice)
//   fault.class                 one injected fault per run (a [faults] class name)
//   fault.wheel                 its wheel (0..3 or all; default 0)
//   fault.after_onset_s         its time after brake onset [s]
//   fault.level.<class>         its level when that class is drawn
//   crew.braking, crew.pedal_*, aircraft.reverse: landing campaigns (campaign_landing_draw.hpp)
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_SAMPLER_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_SAMPLER_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "campaign_spec.hpp"

namespace campaign {

struct RunDraw {
    int64_t index = 0;
    uint32_t scenario_seed = 0;
    std::string law;                    // slip | baseline
    std::vector<std::string> values;    // one per sample_columns() entry
    std::string scenario_text;          // the run as a scenario INI
};

// runs.csv columns of the sampled values ("sample.<section>.<key>"), in spec order.
std::vector<std::string> sample_columns(const Spec& spec);
RunDraw draw_run(const Spec& spec, int64_t index);
// A name for parse errors of a run's scenario text.
std::string run_source_name(const Spec& spec, int64_t index);

// Most runway segments runway.segments may draw.
constexpr int64_t kRunwaySegmentsMax = 16;

bool is_generator_key(const std::string& name);
// runway.segments an integer in [1, kRunwaySegmentsMax], runway.start_m and fault.after_onset_s >= 0, at every
// bound (campaign_generator_check.cpp); false with error = "<spec>:<line>: expected ..., got '<value>'".
bool check_generator_ranges(const Spec& spec, std::string& error);
std::string generator_key_list();
// Builds a scenario at every bound of every distribution and parses it; a failure is reported at the spec line
// that caused it.
bool check_spec_bounds(const Spec& spec, std::string& error);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_SAMPLER_HPP
