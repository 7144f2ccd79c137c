// Generator keys of landing campaigns (campaign_sampler.cpp calls these while it composes a run):
//   crew.braking            braking mode of the run: lo | med | max (autobrake) | pedals (both pedals full from brake
//                           onset) | profile (a pedal profile: 0 until crew.pedal_start_s, linear to crew.pedal_level
//                           over crew.pedal_ramp_s, held); brake_enable is false in every mode
//   crew.pedal_start_s      profile: time the pilot starts pressing [s since start] (default 2)
//   crew.pedal_ramp_s       profile: time to reach the level [s] (default 2)
//   crew.pedal_level        profile: the level held, 0..1 (default 1)
//   aircraft.reverse        off | on: off writes reverse_thrust_N = 0 whatever [sample] draws for the level
//                           (aircraft.reverse_thrust_N and aircraft.reverse_delay_s are ordinary sampled keys)
// Each key is drawn once per run from its own stream, like every sampled key.
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_LANDING_DRAW_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_LANDING_DRAW_HPP

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "campaign_spec.hpp"

namespace campaign {

struct ScenarioLine {
    std::string section, key, value;
    int spec_line = 0;
};
using KeyPicker = std::function<std::string(const SampledKey&)>;

bool is_landing_generator_key(const std::string& name);
std::string landing_generator_key_list();
// Before the sampled keys are written: the values a generator overrides in `drawn` (reverse off: no thrust); the
// generator columns go into `gen`.
void apply_landing_overrides(const Spec& spec, const KeyPicker& pick, std::map<std::string, std::string>& drawn,
                             std::map<std::string, std::string>& gen);
// The scenario lines of the braking mode (empty without crew.braking); its columns go into `gen`.
std::vector<ScenarioLine> landing_braking_lines(const Spec& spec, const KeyPicker& pick,
                                                std::map<std::string, std::string>& gen);
// Both: the overrides, then each scenario line of the braking mode given to add.
void add_landing_keys(const Spec& spec, const KeyPicker& pick, std::map<std::string, std::string>& drawn,
                      std::map<std::string, std::string>& gen, const std::function<void(const ScenarioLine&)>& add);
// A spec error of the landing generator keys ("" when none): a pedal key without crew.braking, a reverse switch
// without aircraft.reverse_thrust_N.
std::string landing_spec_error(const Spec& spec);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_LANDING_DRAW_HPP
