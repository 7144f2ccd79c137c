// Scenario input that used to be accepted silently or reported misleadingly: one number grammar for
// every numeric key, comments only on their own line, user text shown cut and escaped, the model's wheels and the
// run's duration checked against every fault, the aircraft mass range the model supports, directories refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"
#include "scenario/value_text.hpp"

namespace {

const std::string kHead = "[scenario]\nname = t\nmodel = single_wheel\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n";

std::string error_of(const std::string& text) {
    sim::Scenario s;
    std::string err;
    EXPECT_FALSE(sim::parse_scenario_text("x.ini", text, s, err)) << text;
    return err;
}

sim::Scenario parsed(const std::string& text) { return sim_test::scenario_from_text("x.ini", text); }

TEST(NumberGrammar, PlainDecimalWithOptionalExponentOnly) {
    double v = 0.0;
    for (const char* ok : {"70", "-3", "+2.5", "0.5", ".5", "5.", "1e3", "1.5E-2", "2e+1"}) {
        EXPECT_TRUE(sim::parse_number(ok, v)) << ok;
    }
    EXPECT_TRUE(sim::parse_number("1.5E-2", v));
    EXPECT_DOUBLE_EQ(v, 0.015);
    for (const char* bad : {"0x46", "0x1.18p6", "0X10", "inf", "nan", "-infinity", "1e", "e5", ".", "+", "",
                            "1.2.3", "70 m/s", " 70", "1,5", "1e999"}) {
        EXPECT_FALSE(sim::parse_number(bad, v)) << bad;
    }
    EXPECT_FALSE(sim::parse_number(std::string("1\0" "2", 3), v));
}

TEST(NumberGrammar, EveryNumericKeyRefusesHexAndHexFloat) {
    struct Case {
        const char* lines;
        const char* error;
    };
    for (const Case& c : {Case{"v0_mps = 0x46", "x.ini:5: expected a decimal number"},
                          Case{"v0_mps = 0x1.18p6", "x.ini:5: expected a decimal number"},
                          Case{"v0_mps = 70\nbrake_onset_s = 0x1", "x.ini:6: expected a decimal number"}}) {
        const std::string e = error_of("[scenario]\nname = t\n[maneuver]\nv_end_mps = 10\n" + std::string(c.lines) + "\n");
        EXPECT_EQ(e.rfind(c.error, 0), 0U) << e;
    }
    EXPECT_NE(error_of(kHead + "[brake]\ngain_factor = 0x1\n").find("x.ini:8: expected a decimal number"),
              std::string::npos);
    EXPECT_NE(error_of(kHead + "[runway]\nsegment = 0x0 dry\n").find("x.ini:8: expected runway.segment"),
              std::string::npos);
    const std::string e = error_of(kHead + "[faults]\ninject = 0x3s 0 sensor_open\n");
    EXPECT_NE(e.find("x.ini:8: expected faults.inject"), std::string::npos) << e;
    EXPECT_NE(error_of(kHead + "[faults]\ninject = 3s 0 brake_gain 0x1\n").find("expected a decimal level"),
              std::string::npos);
}

TEST(NumberGrammar, ValueCutAtANulByteIsAnError) {
    const std::string text = kHead + "[aircraft]\nmass_kg = 1" + std::string(1, '\0') + "2\n";
    const std::string e = error_of(text);
    EXPECT_EQ(e.rfind("x.ini:8: expected text without NUL bytes, got 'mass_kg = 1\\x002'", 0), 0U) << e;
}

TEST(ScenarioText, HashOrSemicolonAfterAValueIsPartOfIt) {
    EXPECT_EQ(parsed(kHead + "[scenario]\n").description, "");
    const sim::Scenario s = parsed("[scenario]\nname = t\ndescription = Rev #2; dry\n[maneuver]\nv0_mps = 70\n"
                                   "v_end_mps = 10\n");
    EXPECT_EQ(s.description, "Rev #2; dry");
    EXPECT_EQ(parsed("; c\n  # c\n" + kHead).name, "t");
}

TEST(ScenarioText, ErrorsShowInvisibleCharactersEscapedAndLongValuesCut) {
    // A BOM at the very start is an editor's signature and is skipped; anywhere else it is shown.
    EXPECT_EQ(parsed("\xEF\xBB\xBF" + kHead).name, "t");
    const std::string e = error_of(kHead + "[crew]\nautobrake = \xEF\xBB\xBFmax\n");
    EXPECT_NE(e.find("got '\\xEF\\xBB\\xBFmax'"), std::string::npos) << e;
    EXPECT_NE(error_of(kHead + "[crew]\nautobrake = m\tx\n").find("'m\\x09x'"), std::string::npos);
    const std::string big(1000000, '7');
    const std::string e2 = error_of(kHead + "[aircraft]\nmass_kg = " + big + "\n");
    EXPECT_LT(e2.size(), 200U) << e2.substr(0, 300);
    EXPECT_NE(e2.find("(cut; 1000000 bytes in all)"), std::string::npos) << e2.substr(0, 300);
}

TEST(ScenarioFaults, WheelTheModelDoesNotHaveIsAnError) {
    const std::string e = error_of(kHead + "[faults]\ninject = 3s 1 sensor_open\n");
    EXPECT_EQ(e, "x.ini:8: expected a wheel 0..0 or all: the single_wheel model has 1 braked wheel, got wheel 1");
    EXPECT_EQ(parsed(kHead + "[faults]\ninject = 3s 0 sensor_open\n").faults.size(), 1U);
    const std::string ac = "[scenario]\nname = t\nmodel = aircraft\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n";
    EXPECT_EQ(parsed(ac + "[faults]\ninject = 3s 3 sensor_open\n").faults[0].wheel, 3);
    EXPECT_NE(error_of(ac + "[faults]\ninject = 3s 4 sensor_open\n").find("x.ini:8: expected faults.inject"),
              std::string::npos);
}

TEST(ScenarioFaults, WheelNumberOnAUnitWideFaultIsAnError) {
    const std::string e = error_of(kHead + "[faults]\ninject = 3s 0 tick_overrun 2000000\n");
    EXPECT_EQ(e, "x.ini:8: expected 'all' for the unit-wide fault class tick_overrun, got wheel 0");
    EXPECT_EQ(parsed(kHead + "[faults]\ninject = 3s all tick_overrun 2000000\n").faults.size(), 1U);
}

TEST(ScenarioFaults, FaultAfterTheTimeLimitIsAnError) {
    const std::string e = error_of(kHead + "max_time_s = 20\n[faults]\ninject = 25s 0 sensor_open\n");
    EXPECT_EQ(e, "x.ini:9: expected the fault within the run (maneuver.max_time_s = 20 s), got 25 s");
    EXPECT_EQ(parsed(kHead + "max_time_s = 20\n[faults]\ninject = 19s 0 sensor_open\n").faults.size(), 1U);
}

TEST(ScenarioRanges, AircraftMassBelowWhatTheModelSupportsIsRefused) {
    const std::string ac = "[scenario]\nname = t\nmodel = aircraft\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n";
    const std::string e = error_of(ac + "[aircraft]\nmass_kg = 20000\n");
    EXPECT_EQ(e.rfind("x.ini:8: expected aircraft.mass_kg in [30000, 100000] for the aircraft model", 0), 0U) << e;
    EXPECT_DOUBLE_EQ(parsed(kHead + "[aircraft]\nmass_kg = 1000\n").plant.mass_kg, 1000.0);   // single wheel
    EXPECT_DOUBLE_EQ(parsed(ac + "[aircraft]\nmass_kg = 30000\n").plant.mass_kg, 30000.0);
}

TEST(ScenarioRanges, SingleWheelMassBeyondWhatItsBrakeCanHoldIsRefused) {
    // Above 17.9 t the single wheel's 90 kNm brake cannot reach the dry peak grip: the stop would be capped by the
    // brake's capacity (ratio 3.3 at 100 t), not by the control.
    const std::string e = error_of(kHead + "[aircraft]\nmass_kg = 20000\n");
    EXPECT_EQ(e.rfind("x.ini:8: expected aircraft.mass_kg in [1000, 17900] for the single-wheel model", 0), 0U) << e;
    EXPECT_NE(e.find("got 20000"), std::string::npos) << e;
    EXPECT_DOUBLE_EQ(parsed(kHead + "[aircraft]\nmass_kg = 17900\n").plant.mass_kg, 17900.0);
}

TEST(ScenarioFile, ADirectoryIsAClearError) {
    sim::Scenario s;
    std::string err;
    const std::string dir = std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios";
    EXPECT_FALSE(sim::load_scenario(dir, s, err));
    EXPECT_EQ(err, dir + ":0: expected a scenario file, got a directory");
}

TEST(ScenarioFile, EveryShippedScenarioStillParses) {
    int n = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(BCU_SOURCE_DIR) +
                                                                        "/sim_host/scenarios")) {
        if (e.path().extension() != ".ini") continue;
        sim::Scenario s;
        std::string err;
        EXPECT_TRUE(sim::load_scenario(e.path().string(), s, err)) << err;
        EXPECT_EQ(s.description.find("  "), std::string::npos) << e.path();
        ++n;
    }
    EXPECT_GE(n, 50);
}

}  // namespace
