// The parameter table (firmware/config/param_table.hpp) as the single source: the defaults are the table's, every
// field is range-checked by params_valid(), and the by-name access of the host tools reaches every field.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "config/bcu_params.hpp"
#include "config/param_table.hpp"

namespace {

using bcu::BcuParams;
using bcu::ParamEntry;

TEST(ParamTable, NamesAreUniqueAndEveryEntryHasUnitAndSource) {
    std::set<std::string> names;
    for (const ParamEntry& e : bcu::kParamTable) {
        EXPECT_TRUE(names.insert(e.name).second) << "duplicate name " << e.name;
        EXPECT_GT(std::strlen(e.unit), 0U) << e.name;
        EXPECT_GT(std::strlen(e.source), 10U) << e.name;
        EXPECT_LE(e.min_value, e.max_value) << e.name;
    }
    EXPECT_GE(bcu::kParamCount, 80U);
}

TEST(ParamTable, DefaultsAreTheTableValuesAndInsideTheirRanges) {
    const BcuParams p = bcu::default_params();
    for (const ParamEntry& e : bcu::kParamTable) {
        EXPECT_EQ(bcu::param_value(p, e), e.default_value) << e.name;
        EXPECT_GE(e.default_value, e.min_value) << e.name;
        EXPECT_LE(e.default_value, e.max_value) << e.name;
    }
    EXPECT_TRUE(bcu::params_valid(p));
    EXPECT_EQ(bcu::param_first_out_of_range(p), nullptr);
}

TEST(ParamTable, EveryFieldOutsideItsRangeIsRejectedAndNamed) {
    for (const ParamEntry& e : bcu::kParamTable) {
        BcuParams above = bcu::default_params();
        const float over = (e.real != nullptr) ? e.max_value + (0.5f * (e.max_value - e.min_value)) + 1.0f
                                               : e.max_value + 1.0f;
        ASSERT_TRUE(bcu::param_set_by_name(above, e.name, over)) << e.name;
        EXPECT_FALSE(bcu::params_valid(above)) << e.name << " = " << over << " accepted";
        EXPECT_EQ(bcu::param_first_out_of_range(above), &e) << e.name;
        if (e.min_value >= 1.0f || e.real != nullptr) {
            BcuParams below = bcu::default_params();
            const float under = (e.real != nullptr) ? e.min_value - (0.5f * (e.max_value - e.min_value)) - 1.0f
                                                    : e.min_value - 1.0f;
            ASSERT_TRUE(bcu::param_set_by_name(below, e.name, under)) << e.name;
            EXPECT_FALSE(bcu::params_valid(below)) << e.name << " = " << under << " accepted";
        }
    }
}

TEST(ParamTable, SetByNameReachesTheFieldAndRefusesWhatItCannotHold) {
    BcuParams p = bcu::default_params();
    EXPECT_TRUE(bcu::param_set_by_name(p, "autobrake_decel_kp", 1.5f));
    EXPECT_EQ(p.autobrake_decel_kp, 1.5f);
    EXPECT_TRUE(bcu::param_set_by_name(p, "chain_test_period_ticks", 40.0f));
    EXPECT_EQ(p.chain_test_period_ticks, 40U);
    EXPECT_FALSE(bcu::param_set_by_name(p, "chain_test_period_ticks", 40.5f));   // a count is whole
    EXPECT_FALSE(bcu::param_set_by_name(p, "chain_test_period_ticks", -1.0f));
    EXPECT_FALSE(bcu::param_set_by_name(p, "no_such_parameter", 1.0f));
    EXPECT_FALSE(bcu::param_set_by_name(p, "tick_s", std::numeric_limits<float>::quiet_NaN()));
    EXPECT_EQ(bcu::param_find("no_such_parameter"), nullptr);
    EXPECT_EQ(p.chain_test_period_ticks, 40U);
}

TEST(ParamTable, CrossFieldRulesHold) {
    const auto rejects = [](void (*mutate)(BcuParams&)) {
        BcuParams p = bcu::default_params();
        mutate(p);
        return !bcu::params_valid(p) && (bcu::param_first_out_of_range(p) == nullptr);
    };
    EXPECT_TRUE(rejects([](BcuParams& p) { p.spinup_slip = p.spindown_slip; }));
    EXPECT_TRUE(rejects([](BcuParams& p) { p.locked_reapply_ratio = p.locked_wheel_ratio; }));
    EXPECT_TRUE(rejects([](BcuParams& p) { p.chain_test_period_ticks = 2U; p.chain_test_ticks = 2U; }));
    EXPECT_TRUE(rejects([](BcuParams& p) { p.grip_scale_min = 1.0f; p.grip_scale_max = 1.0f; }));
    EXPECT_TRUE(rejects([](BcuParams& p) { p.bit_bad_samples = p.bit_test_ticks + 1U; }));
    EXPECT_TRUE(rejects([](BcuParams& p) { p.monitor_chain_tau_s = 0.0072f; p.tick_s = 0.0075f; }));
    EXPECT_TRUE(rejects([](BcuParams& p) { p.gross_weight_default_kg = p.gross_weight_max_kg + 1.0f; }));
    EXPECT_TRUE(rejects([](BcuParams& p) { p.ref_hold_decel_mps2 = 0.2f; }));
}

}  // namespace
