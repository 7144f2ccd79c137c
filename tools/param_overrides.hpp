// Firmware parameter overrides by name, for host studies (bcu_tune, bcu_campaign). The only name -> field map
// of the tools: a lookup in the firmware parameter table, which carries the names (config/param_table.hpp).
// It never changes the flight parameter set (firmware/config/bcu_params.cpp).
#ifndef TOOLS_PARAM_OVERRIDES_HPP
#define TOOLS_PARAM_OVERRIDES_HPP

#include <string>
#include <vector>

#include "config/bcu_params.hpp"

namespace tools {

// Sets parameter `name` of p to value; false when no parameter has that name.
bool set_param_override(bcu::BcuParams& p, const std::string& name, float value);
std::vector<std::string> param_override_names();

}  // namespace tools

#endif  // TOOLS_PARAM_OVERRIDES_HPP
