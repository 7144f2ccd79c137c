// Inputs a run would ignore or misread are refused with the file, the line, the value and what was expected: keys
// the single-wheel model has no use for, a pedal level beside a pedal profile, a wheel or a count written as a
// decimal, a stop too short to measure; and the output text of any scenario is valid UTF-8 and valid JSON.
#include <gtest/gtest.h>

#include <string>

#include "runner/lockstep_runner.hpp"
#include "runner/output_text.hpp"
#include "runner/run_outputs.hpp"
#include "scenario/scenario.hpp"

namespace {

const std::string kSingle = "[scenario]\nname = t\nmodel = single_wheel\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n";
const std::string kAircraft = "[scenario]\nname = t\nmodel = aircraft\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n";

std::string error_of(const std::string& text) {
    sim::Scenario s;
    std::string err;
    EXPECT_FALSE(sim::parse_scenario_text("x.ini", text, s, err)) << text;
    return err;
}

bool parses(const std::string& text) {
    sim::Scenario s;
    std::string err;
    const bool ok = sim::parse_scenario_text("x.ini", text, s, err);
    EXPECT_TRUE(ok) << err;
    return ok;
}

TEST(RefusedInputs, KeysTheSingleWheelModelWouldIgnore) {
    EXPECT_EQ(error_of(kSingle + "[aircraft]\nthrust_N = 5000\n"),
              "x.ini:8: expected no aircraft.thrust_N with model = single_wheel (eqs. 1-4 have no thrust), got 5000");
    EXPECT_EQ(error_of(kSingle + "[crew]\npilot = hands_off\n"),
              "x.ini:8: expected no crew.pilot with model = single_wheel (no lateral motion to steer)");
    EXPECT_EQ(error_of(kSingle + "[runway]\nsegment = 0 dry\nsegment = 300 dry ice\n"),
              "x.ini:9: expected one condition per runway.segment with model = single_wheel (one wheel, no split "
              "friction), got dry ice from 300 m");
    // The same keys mean something on the aircraft; a zero thrust is no input the single wheel ignores.
    EXPECT_TRUE(parses(kAircraft + "[aircraft]\nthrust_N = 5000\n[crew]\npilot = hands_off\n[runway]\nsegment = 0 dry ice\n"));
    EXPECT_TRUE(parses(kSingle + "[aircraft]\nthrust_N = 0\n[runway]\nsegment = 0 dry dry\n"));
}

TEST(RefusedInputs, PedalLevelBesidePedalProfile) {
    EXPECT_EQ(error_of(kAircraft + "[crew]\nbrake_enable = false\npedal_01 = 0.5\npedal_profile = 0 0 3 1\n"),
              "x.ini:9: expected crew.pedal_01 or crew.pedal_profile, not both (the profile, line 10, replaces "
              "pedal_01)");
}

TEST(RefusedInputs, WheelAndCountsWrittenAsIntegers) {
    EXPECT_NE(error_of(kAircraft + "[faults]\ninject = 3s 1.0 sensor_open\n").find("(wheel: 0..3 or all)"),
              std::string::npos);
    EXPECT_NE(error_of(kAircraft + "[faults]\ninject = 3s +1 sensor_open\n").find("(wheel: 0..3 or all)"),
              std::string::npos);
    EXPECT_EQ(error_of(kAircraft + "[faults]\ninject = 3s all tick_overrun 1.5\n"),
              "x.ini:8: expected an integer level in [1, 4294967295] for fault class tick_overrun, got '1.5'");
    EXPECT_EQ(error_of(kAircraft + "[faults]\ninject = 3s all tick_overrun 0\n"),
              "x.ini:8: expected an integer level in [1, 4294967295] for fault class tick_overrun, got '0'");
    EXPECT_TRUE(parses(kAircraft + "[faults]\ninject = 3s 1 sensor_open\ninject = 4s all tick_overrun 2\n"));
}

TEST(RefusedInputs, ErrorsShowTheValue) {
    EXPECT_EQ(error_of("[scenario]\nname = t\nseed = 1.5\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n"),
              "x.ini:3: expected scenario.seed to be an integer in [0, 4294967295], got '1.5'");
    EXPECT_EQ(error_of("[scenario]\nname = t\n[maneuver]\nv0_mps = 70\nv_end_mps = 80\n"),
              "x.ini:5: expected maneuver.v_end_mps at least 1 m/s below maneuver.v0_mps = 70 (a shorter stop gives "
              "no braking figures), got 80");
}

TEST(RefusedInputs, AStopTooShortToMeasure) {
    // 69.99 from 70 m/s was reached in the free roll: ratio 0, e% 0, "reached_v_end": true.
    EXPECT_NE(error_of("[scenario]\nname = t\n[maneuver]\nv0_mps = 70\nv_end_mps = 69.99\n")
                  .find("x.ini:5: expected maneuver.v_end_mps at least 1 m/s below maneuver.v0_mps = 70"),
              std::string::npos);
    EXPECT_EQ(error_of("[scenario]\nname = t\n[maneuver]\nv0_mps = 70\nv_end_mps = 1\n"),
              "x.ini:5: expected maneuver.v_end_mps in [2, 120], got '1'");
    // The shortest stop that is taken gives figures of a stop.
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::parse_scenario_text("x.ini", kAircraft + "[aircraft]\nmass_kg = 64500\n", sc, err)) << err;
    sc.v_end_mps = sc.plant.v0_mps - 1.0;
    sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
    r.min_distance_m = sim::run_min_distance(sc);
    ASSERT_TRUE(r.reached_v_end);
    EXPECT_GT(r.stopping_distance_m, 0.0);
    EXPECT_GT(r.min_distance_m, 0.0);
    EXPECT_GT(r.efficiency_pct, 0.0);
}

TEST(RefusedInputs, EfficiencyWithoutBrakingIsZeroNotNegative) {
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::parse_scenario_text(
        "x.ini", kAircraft + "max_time_s = 30\n[crew]\nbrake_enable = false\npedal_01 = 0\n", sc, err)) << err;
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
    EXPECT_GE(r.efficiency_pct, 0.0);
    for (const sim::WheelMetrics& w : r.wheel) {
        EXPECT_GE(w.efficiency_pct, 0.0);
    }
}

TEST(OutputText, InvalidUtf8IsReplacedAndValidTextKept) {
    EXPECT_EQ(sim::utf8_text("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9B\xAC"), "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9B\xAC");
    EXPECT_EQ(sim::utf8_text("caf\xe9\xff\xfe"), "caf\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");
    EXPECT_EQ(sim::utf8_text("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");               // overlong '/'
    EXPECT_EQ(sim::utf8_text("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
    EXPECT_EQ(sim::utf8_text("\xF4\x90\x80\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // > U+10FFFF
    EXPECT_EQ(sim::utf8_text("ab\xE2\x82"), "ab\xEF\xBF\xBD\xEF\xBF\xBD");            // cut at the end
    EXPECT_EQ(sim::json_string("a\"b\\c\td\x01\x7F"), "\"a\\\"b\\\\c\\u0009d\\u0001\\u007f\"");
}

TEST(OutputText, SummaryOfAnyDescriptionIsValidUtf8) {
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::parse_scenario_text("x.ini", "[scenario]\nname = t\ndescription = caf\xe9\xff\xfe \"q\" \\\n"
                                                  "[maneuver]\nv0_mps = 70\nv_end_mps = 10\n", sc, err)) << err;
    sim::RunResult r;
    r.error = std::string("bad \xff byte");
    const std::string json = sim::summary_json(sc, r, {});
    EXPECT_EQ(sim::utf8_text(json), json);
    EXPECT_NE(json.find("\"description\": \"caf\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD \\\"q\\\" \\\\\""),
              std::string::npos) << json;
    EXPECT_NE(json.find("\"error\": \"bad \xEF\xBF\xBD byte\""), std::string::npos);
}

}  // namespace
