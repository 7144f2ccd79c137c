// Campaign specs: every error names file, line and what was expected; draws depend on (seed, run, key) alone.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "campaign_format.hpp"
#include "campaign_rng.hpp"
#include "campaign_sampler.hpp"
#include "campaign_spec.hpp"
#include "scenario/scenario.hpp"

namespace {

const std::string kHead =
    "[campaign]\n"      // 1
    "name = t\n"        // 2
    "runs = 10\n"       // 3
    "seed = 3\n"        // 4
    "[maneuver]\n"      // 5
    "v_end_mps = 10\n"  // 6
    "[sample]\n";       // 7
const std::string kBody =
    "aircraft.mass_kg = uniform 45000 79000 digits 0\n"           // 8
    "aircraft.bus_weight_error = uniform -0.1 0.1 digits 4\n"     // 9
    "brake.gain_factor = uniform 0.7 1.3 digits 3\n"              // 10
    "maneuver.v0_mps = uniform 50 80 digits 2\n"                  // 11
    "runway.segments = int 1 4\n"                                 // 12
    "runway.start_m = uniform 0 1500 digits 0\n"                  // 13
    "runway.condition = choice dry wet very_wet snow ice\n";      // 14

std::string spec_error(const std::string& text) {
    campaign::Spec s;
    std::string err;
    EXPECT_FALSE(campaign::parse_spec("c.ini", text, s, err));
    return err;
}

void expect_prefix(const std::string& text, const std::string& prefix) {
    const std::string e = spec_error(text);
    EXPECT_EQ(e.rfind(prefix, 0), 0U) << "got: " << e;
}

TEST(CampaignSpec, ParsesTheEnvelope) {
    campaign::Spec s;
    std::string err;
    ASSERT_TRUE(campaign::parse_spec("c.ini", kHead + kBody, s, err)) << err;
    EXPECT_EQ(s.name, "t");
    EXPECT_EQ(s.runs, 10);
    EXPECT_EQ(s.seed, 3U);
    ASSERT_EQ(s.sample.size(), 7U);
    EXPECT_EQ(s.sample[0].dist.kind, campaign::Distribution::Kind::kUniform);
    EXPECT_EQ(s.sample[0].dist.digits, 0);
    EXPECT_EQ(s.sample[6].dist.choices.size(), 5U);
}

// A generator key's draw outside what its generator takes would be changed or dropped without a word.
TEST(CampaignSpec, GeneratorKeysKeepToTheirRange) {
    const std::string cond = "runway.condition = choice dry ice\n";
    expect_prefix(kHead + cond + "runway.segments = int 1 100\n",
                  "c.ini:9: expected runway.segments to be an integer in [1, 16], got '100'");
    expect_prefix(kHead + cond + "runway.segments = int 0 3\n",
                  "c.ini:9: expected runway.segments to be an integer in [1, 16], got '0'");
    expect_prefix(kHead + cond + "runway.segments = uniform 1 3\n",
                  "c.ini:9: expected runway.segments = int LO HI | choice N ..., got 'a continuous distribution'");
    expect_prefix(kHead + cond + "runway.segments = choice 2 x\n",
                  "c.ini:9: expected runway.segments to be an integer in [1, 16], got 'x'");
    expect_prefix(kHead + cond + "runway.segments = int 1 3\nrunway.start_m = uniform -100 1500\n",
                  "c.ini:10: expected runway.start_m to be a number >= 0 (metres after brake onset; 0 adds no "
                  "segment), got '-100'");
    expect_prefix(kHead + "fault.class = choice valve_stuck\nfault.after_onset_s = normal 1 1 -0.5 3\n",
                  "c.ini:9: expected fault.after_onset_s to be a number >= 0");
    campaign::Spec s;
    std::string err;
    EXPECT_TRUE(campaign::parse_spec(
        "c.ini", kHead + "maneuver.v0_mps = choice 70\n" + cond + "runway.segments = choice 1 16\nrunway.start_m = uniform 0 900\n",
        s, err)) << err;
}

TEST(CampaignSpec, SyntaxAndSchemaErrorsNameFileAndLine) {
    expect_prefix(kHead + kBody + "[bogus]\n", "c.ini:15: unknown section [bogus]");
    expect_prefix(kHead + "colour = red\n", "c.ini:8: cannot sample 'colour'");
    expect_prefix(kHead + "brake.gain_factor = triangle 0 1\n", "c.ini:8: expected brake.gain_factor = uniform");
    expect_prefix(kHead + "brake.gain_factor = uniform 1.3 0.7\n", "c.ini:8: expected LO <= HI");
    expect_prefix(kHead + "brake.gain_factor = uniform 0.7 x\n", "c.ini:8: expected brake.gain_factor");
    expect_prefix(kHead + "brake.gain_factor = normal 1 0 0.7 1.3\n", "c.ini:8: expected SD > 0");
    expect_prefix(kHead + "runway.segments = int 1 2.5\n", "c.ini:8: expected integer bounds");
    expect_prefix("[campaign]\nname = t\nruns = 0\n", "c.ini:3: expected campaign.runs an integer in [1, 100000000]");
    expect_prefix("[campaign]\nruns = 5\n", "c.ini:1: missing required key 'name' in [campaign]");
    expect_prefix("[maneuver]\nv0_mps = 70\n", "c.ini:1: missing section [campaign]");
    expect_prefix(kHead + "brake.gain_factor = choice 1\nbrake.gain_factor = choice 2\n", "c.ini:9: key sample.brake.gain_factor given twice");
    expect_prefix(kHead + "[params]\nno_such_param = 1\n", "c.ini:9: unknown firmware parameter 'no_such_param'");
    expect_prefix("[campaign]\nname = t\nruns = 2\nmodel = boat\n", "c.ini:4: expected campaign.model = aircraft | single_wheel");
    expect_prefix("[campaign]\nname = t\nruns = 2\n[scenario]\nname = x\n", "c.ini:5: scenario.name is set by the campaign");
    expect_prefix("[campaign]\nname = t\nruns = 2\n[maneuver]\nspeed = 3\n", "c.ini:5: unknown key 'speed' in [maneuver]");
}

TEST(CampaignSpec, EveryBoundIsCheckedAgainstTheScenarioSchema) {
    // gain_factor's scenario range is [0.5, 2]: the low bound 0.1 is reported on its spec line.
    std::string body = kBody;
    body.replace(body.find("uniform 0.7 1.3"), 15, "uniform 0.1 1.3");
    expect_prefix(kHead + body, "c.ini:10: with brake.gain_factor = 0.1: expected brake.gain_factor in [0.5, 2]");
    // A fixed key that the schema rejects is reported on its own line.
    expect_prefix("[campaign]\nname = t\nruns = 2\n[maneuver]\nv_end_mps = 10\nv0_mps = 500\n",
                  "c.ini:6: expected maneuver.v0_mps in [1, 120]");
    // Required scenario keys must be fixed or sampled.
    expect_prefix("[campaign]\nname = t\nruns = 2\n", "c.ini:1: missing required key 'v0_mps' in [maneuver]");
    expect_prefix(kHead + "maneuver.v0_mps = choice 70\nrunway.condition = choice dry tarmac\n",
                  "c.ini:9: with runway.condition = tarmac: expected a runway condition");
    expect_prefix(kHead + "maneuver.v0_mps = choice 70\nrunway.segments = int 1 3\nrunway.start_m = uniform 0 200000\n"
                          "runway.condition = choice dry\n",
                  "c.ini:10: with runway.start_m = 200000: expected runway.segment = <start_m in [0, 100000]>");
    expect_prefix(kHead + "maneuver.v0_mps = choice 70\nrunway.start_m = uniform 0 100\n",
                  "c.ini:9: runway.start_m needs runway.condition");
    expect_prefix(kHead + "maneuver.v0_mps = choice 70\naircraft.bus_weight_error = uniform -0.1 0.1\n",
                  "c.ini:9: aircraft.bus_weight_error needs aircraft.mass_kg");
    // A fault class with a level needs its level distribution.
    expect_prefix(kHead + "maneuver.v0_mps = choice 70\nfault.class = choice sensor_open brake_gain\n"
                          "fault.after_onset_s = choice 1.5\n",
                  "c.ini:9: with fault.class = brake_gain: expected a decimal level in [0.1, 3] for fault class brake_gain");
    expect_prefix(kHead + "maneuver.v0_mps = choice 70\nfault.wheel = int 0 3\n", "c.ini:9: fault.wheel needs fault.class");
}

TEST(CampaignSpec, DrawsDependOnSeedRunAndKeyAlone) {
    campaign::Spec a;
    campaign::Spec b;
    std::string err;
    ASSERT_TRUE(campaign::parse_spec("a.ini", kHead + kBody, a, err)) << err;
    // The same keys in another order, with one more key: every shared key draws the same value.
    const std::string shuffled = "runway.condition = choice dry wet very_wet snow ice\n"
                                 "maneuver.v0_mps = uniform 50 80 digits 2\n"
                                 "crew.pedal_01 = uniform 0 1\n"
                                 "brake.gain_factor = uniform 0.7 1.3 digits 3\n"
                                 "runway.start_m = uniform 0 1500 digits 0\n"
                                 "aircraft.bus_weight_error = uniform -0.1 0.1 digits 4\n"
                                 "runway.segments = int 1 4\n"
                                 "aircraft.mass_kg = uniform 45000 79000 digits 0\n";
    ASSERT_TRUE(campaign::parse_spec("b.ini", kHead + shuffled, b, err)) << err;
    const auto value = [](const campaign::Spec& s, const campaign::RunDraw& d, const std::string& col) {
        const auto cols = campaign::sample_columns(s);
        for (size_t k = 0; k < cols.size(); ++k) {
            if (cols[k] == col) return d.values[k];
        }
        return std::string("?");
    };
    for (int64_t i = 0; i < 50; ++i) {
        const campaign::RunDraw da = campaign::draw_run(a, i);
        const campaign::RunDraw db = campaign::draw_run(b, i);
        for (const char* col : {"sample.aircraft.mass_kg", "sample.brake.gain_factor", "sample.maneuver.v0_mps",
                                "sample.runway.layout", "sample.aircraft.bus_weight_error"}) {
            EXPECT_EQ(value(a, da, col), value(b, db, col)) << "run " << i << " " << col;
        }
        EXPECT_EQ(da.scenario_text, campaign::draw_run(a, i).scenario_text);   // repeatable
        sim::Scenario sc;
        ASSERT_TRUE(sim::parse_scenario_text("run", da.scenario_text, sc, err)) << err;
        EXPECT_GE(sc.plant.mass_kg, 45000.0);
        EXPECT_LE(sc.plant.mass_kg, 79000.0);
        EXPECT_NEAR(sc.gross_weight_bus_kg / sc.plant.mass_kg, 1.0, 0.1 + 1e-6);
        EXPECT_GE(sc.plant.runway.size(), 1U);
        EXPECT_LE(sc.plant.runway.size(), 4U);
        EXPECT_LE(sc.plant.runway.back().start_m, 1500.0);
    }
    EXPECT_NE(campaign::draw_run(a, 0).scenario_text, campaign::draw_run(a, 1).scenario_text);
}

// A layout's condition written left/right draws a split runway: the scenario gets both halves and parses as a split.
TEST(CampaignSpec, ALayoutConditionLeftSlashRightIsASplitRunway) {
    campaign::Spec s;
    std::string err;
    ASSERT_TRUE(campaign::parse_spec("c.ini", kHead + "maneuver.v0_mps = uniform 50 80 digits 2\n"
                                                      "runway.layout = choice 0:dry/ice;400:wet\n",
                                     s, err))
        << err;
    const campaign::RunDraw d = campaign::draw_run(s, 0);
    EXPECT_NE(d.scenario_text.find("segment = 0 dry ice\n"), std::string::npos) << d.scenario_text;
    EXPECT_NE(d.scenario_text.find("segment = 400 wet\n"), std::string::npos) << d.scenario_text;
    sim::Scenario sc;
    ASSERT_TRUE(sim::parse_scenario_text("draw", d.scenario_text, sc, err)) << err;
    ASSERT_EQ(sc.plant.runway.size(), 2U);
}

TEST(CampaignRng, UniformAndNormalHaveTheirMoments) {
    campaign::Stream s(1, 2, "k");
    double sum = 0.0, sum2 = 0.0, nsum = 0.0, nsum2 = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double u = s.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
        sum2 += u * u;
        const double z = s.standard_normal();
        nsum += z;
        nsum2 += z * z;
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005);
    EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12.0, 0.002);
    EXPECT_NEAR(nsum / n, 0.0, 0.01);
    EXPECT_NEAR(nsum2 / n, 1.0, 0.01);
}

TEST(CampaignRng, PortableLogMatchesLibm) {
    for (double x : {1e-300, 1e-10, 0.001, 0.5, 0.7071, 1.0, 1.5, 2.0, 10.0, 12345.678, 1e300}) {
        EXPECT_NEAR(campaign::portable_log(x), std::log(x), 4e-16 * std::max(1.0, std::fabs(std::log(x)))) << x;
    }
}

TEST(CampaignFormat, ShortestRoundTripAndFixedDigits) {
    EXPECT_EQ(campaign::fmt(0.1), "0.1");
    EXPECT_EQ(campaign::fmt(-0.0), "0");
    EXPECT_EQ(campaign::fmt(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(campaign::fmt(200000.0), "200000");
    EXPECT_EQ(campaign::fmt(1e-7), "1e-07");
    EXPECT_EQ(campaign::fmt(1e20), "1e+20");
    EXPECT_EQ(campaign::fmt_fixed(1.2345, 2), "1.23");
    EXPECT_EQ(campaign::fmt_fixed(1.5, 3), "1.5");
    EXPECT_EQ(campaign::fmt_fixed(2.0, 3), "2");
    double v = 0.0;
    EXPECT_TRUE(campaign::parse_double(campaign::fmt(0.1 + 0.2), v));
    EXPECT_EQ(v, 0.1 + 0.2);
    EXPECT_FALSE(campaign::parse_double("1.5x", v));
}

}  // namespace
