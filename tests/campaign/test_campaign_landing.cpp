// The landing generator keys of the campaign sampler (campaign_landing_draw.hpp) and the landing block of
// campaign.json (campaign_landing_stats.hpp): each braking mode writes its crew lines, the reverse switch zeroes
// the level, bad choices name their line, and the landing figures are computed from runs.csv alone.
#include <gtest/gtest.h>

#include <string>

#include "campaign_landing_draw.hpp"
#include "campaign_landing_stats.hpp"
#include "campaign_sampler.hpp"
#include "campaign_spec.hpp"
#include "campaign_table.hpp"

namespace {

const std::string kHead =
    "[campaign]\nname = l\nruns = 40\nseed = 3\nmodel = aircraft\n[maneuver]\nstart = touchdown\nv_end_mps = 10\n"
    "brake_onset_s = 0.1\n[sample]\naircraft.mass_kg = uniform 30000 100000 digits 0\n"
    "maneuver.v0_mps = uniform 60 78 digits 2\n";

TEST(CampaignLanding, EachBrakingModeWritesItsCrewLinesAndTheReverseSwitchZeroesTheLevel) {
    campaign::Spec s;
    std::string err;
    const std::string body = "aircraft.reverse = choice off on\naircraft.reverse_thrust_N = uniform 20000 80000 digits 0\n"
                             "crew.braking = choice lo med max pedals profile\ncrew.pedal_start_s = uniform 1 6 digits 2\n";
    ASSERT_TRUE(campaign::parse_spec("l.ini", kHead + body, s, err)) << err;
    int seen_off = 0;
    int seen_profile = 0;
    for (int64_t i = 0; i < 40; ++i) {
        const campaign::RunDraw d = campaign::draw_run(s, i);
        const std::string& t = d.scenario_text;
        EXPECT_NE(t.find("brake_enable = false"), std::string::npos) << t;
        const bool off = d.values[2] == "off";   // sample columns: mass, v0, reverse, level, braking, pedal start
        if (off) {
            ++seen_off;
            EXPECT_NE(t.find("reverse_thrust_N = 0\n"), std::string::npos) << t;
        }
        if (d.values[4] == "profile") {
            ++seen_profile;
            EXPECT_NE(t.find("pedal_profile = 0 0 " + d.values[5]), std::string::npos) << t;
        } else if (d.values[4] == "pedals") {
            EXPECT_NE(t.find("pedal_01 = 1"), std::string::npos) << t;
        } else {
            EXPECT_NE(t.find("autobrake = " + d.values[4]), std::string::npos) << t;
        }
    }
    EXPECT_GT(seen_off, 0);
    EXPECT_GT(seen_profile, 0);
}

TEST(CampaignLanding, BadLandingKeysNameTheirLine) {
    campaign::Spec s;
    std::string err;
    EXPECT_FALSE(campaign::parse_spec("l.ini", kHead + "crew.braking = choice lo fast\n", s, err));
    EXPECT_NE(err.find("l.ini:13: expected crew.braking choices"), std::string::npos) << err;
    EXPECT_FALSE(campaign::parse_spec("l.ini", kHead + "crew.pedal_level = uniform 0.3 1\n", s, err));
    EXPECT_NE(err.find("l.ini:13: crew.pedal_level needs crew.braking"), std::string::npos) << err;
    EXPECT_FALSE(campaign::parse_spec("l.ini", kHead + "aircraft.reverse = choice off on\n", s, err));
    EXPECT_NE(err.find("needs aircraft.reverse_thrust_N"), std::string::npos) << err;
}

TEST(CampaignLanding, TheLandingBlockIsComputedFromTheTableAndAbsentWithoutLandings) {
    campaign::Table t;
    t.header = {"index", "distance_ratio", "efficiency_pct", "longest_lock_s", "lock_after_step_s", "reached_v_end"};
    for (const std::string& c : campaign::landing_columns()) t.header.push_back(c);
    const auto row = [&](int i, const std::string& ratio, const std::string& mode, const std::string& lock,
                         const std::string& wow_ok) {
        std::vector<std::string> f(t.header.size(), "0");
        f[0] = std::to_string(i);
        f[1] = ratio;
        f[3] = lock;
        f[4] = "-1";
        f[5] = "1";
        f[static_cast<size_t>(t.column("landing"))] = "1";
        f[static_cast<size_t>(t.column("braking_mode"))] = mode;
        f[static_cast<size_t>(t.column("wow_ok"))] = wow_ok;
        t.rows[i] = campaign::join_row(f);
    };
    EXPECT_FALSE(campaign::has_landing_rows(t));
    row(0, "1.05", "max", "0", "1");
    row(1, "1.15", "pedals", "0.2", "0");
    row(2, "1.30", "lo", "0", "1");
    ASSERT_TRUE(campaign::has_landing_rows(t));
    const std::string j = campaign::landing_json(t);
    EXPECT_NE(j.find("\"max_and_pedals\": {\n        \"runs\": 2,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"locks_over_0_1s_not_at_friction_step\": 1"), std::string::npos) << j;
    EXPECT_NE(j.find("\"wow_wrong\": 1"), std::string::npos) << j;
    EXPECT_NE(j.find("\"distance_ratio\": {\"median\": 1.1,"), std::string::npos) << j;
}

}  // namespace
