// A scenario shipped under sim_host/scenarios/, loaded for a test: a file that does not parse fails the test with
// the parser's message (file, line, what was expected).
#ifndef BCU_TESTS_SIM_SHIPPED_SCENARIO_HPP
#define BCU_TESTS_SIM_SHIPPED_SCENARIO_HPP

#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario.hpp"

namespace sim_test {

inline sim::Scenario shipped_scenario(const std::string& relative_path) {
    sim::Scenario sc;
    std::string err;
    EXPECT_TRUE(sim::load_scenario(std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios/" + relative_path, sc, err))
        << err;
    return sc;
}

// A scenario written inline by a test; one that does not parse fails the test with the parser's message.
inline sim::Scenario scenario_from_text(const std::string& name, const std::string& text) {
    sim::Scenario sc;
    std::string err;
    EXPECT_TRUE(sim::parse_scenario_text(name, text, sc, err)) << err;
    return sc;
}

}  // namespace sim_test

#endif  // BCU_TESTS_SIM_SHIPPED_SCENARIO_HPP
