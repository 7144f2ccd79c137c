// Coverage of bcu::params_valid(): every range check rejects its own out-of-range value (each condition of the
// validation chain taken false once), and the defaults are valid.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "config/bcu_params.hpp"

namespace {

using bcu::BcuParams;
using Mutation = std::function<void(BcuParams&)>;

TEST(CoverageParams, DefaultsAreValid) { EXPECT_TRUE(bcu::params_valid(bcu::default_params())); }

TEST(CoverageParams, EveryRangeCheckRejectsItsValue) {
    const std::vector<Mutation> bad = {
        [](BcuParams& p) { p.tick_s = 0.0001f; },
        [](BcuParams& p) { p.tick_s = 0.1f; },
        [](BcuParams& p) { p.braked_wheels = 0U; },
        [](BcuParams& p) { p.braked_wheels = 5U; },
        [](BcuParams& p) { p.teeth_per_rev = 4U; },
        [](BcuParams& p) { p.teeth_per_rev = 2000U; },
        [](BcuParams& p) { p.wheel_inertia_kgm2 = 0.5f; },
        [](BcuParams& p) { p.wheel_inertia_kgm2 = 600.0f; },
        [](BcuParams& p) { p.rolling_radius_m = 0.05f; },
        [](BcuParams& p) { p.rolling_radius_m = 3.0f; },
        [](BcuParams& p) { p.brake_gain_Nm_per_Pa = 0.0f; },
        [](BcuParams& p) { p.pressure_max_Pa = 0.0f; },
        [](BcuParams& p) { p.eso_l1_1_s = 0.0f; },
        [](BcuParams& p) { p.eso_l2_over_j_1_s2 = 0.0f; },
        [](BcuParams& p) { p.pi_alpha_1_s = 0.0f; },
        [](BcuParams& p) { p.gamma0_Nm = 0.0f; },
        [](BcuParams& p) { p.gamma1_Nm = 0.0f; },
        [](BcuParams& p) { p.ndi_gamma_Nm_per_m = 0.0f; },
        [](BcuParams& p) { p.ndi_transition_tau_s = 0.0f; },
        [](BcuParams& p) { p.hysteresis_slip = 0.0f; },
        [](BcuParams& p) { p.slip_setpoint = 0.0f; },
        [](BcuParams& p) { p.hysteresis_slip = 0.45f; },
        [](BcuParams& p) { p.setpoint_min = 0.0f; },
        [](BcuParams& p) { p.setpoint_min = p.slip_setpoint * 1.5f; },
        [](BcuParams& p) { p.setpoint_max = p.slip_setpoint * 0.5f; },
        [](BcuParams& p) { p.setpoint_max = 0.6f; },
        [](BcuParams& p) { p.setpoint_backoff = 0.0f; },
        [](BcuParams& p) { p.setpoint_backoff = 1.5f; },
        [](BcuParams& p) { p.setpoint_creep_per_s = -1.0f; },
        [](BcuParams& p) { p.hysteresis_ratio = 0.0f; },
        [](BcuParams& p) { p.setpoint_tau_s = 0.0f; },
        [](BcuParams& p) { p.gross_weight_min_kg = 0.0f; },
        [](BcuParams& p) { p.gross_weight_min_kg = p.gross_weight_max_kg; },
        [](BcuParams& p) { p.antiskid_cutout_mps = 0.0f; },
        [](BcuParams& p) { p.antiskid_cutout_mps = 40.0f; },
        [](BcuParams& p) { p.touchdown_spinup_mps = 0.0f; },
        [](BcuParams& p) { p.touchdown_delay_s = -1.0f; },
        [](BcuParams& p) { p.touchdown_ground_s = 0.0f; },
        [](BcuParams& p) { p.autobrake_lo_mps2 = 0.0f; },
        [](BcuParams& p) { p.autobrake_med_mps2 = p.autobrake_lo_mps2; },
        [](BcuParams& p) { p.autobrake_med_mps2 = 12.0f; },
        [](BcuParams& p) { p.autobrake_lo_delay_s = -1.0f; },
        [](BcuParams& p) { p.autobrake_med_delay_s = -1.0f; },
        [](BcuParams& p) { p.autobrake_disarm_pedal_01 = 0.0f; },
        [](BcuParams& p) { p.autobrake_disarm_pedal_01 = 1.0f; },
        [](BcuParams& p) { p.alternate_pressure_max_Pa = 0.0f; },
        [](BcuParams& p) { p.alternate_pressure_max_Pa = p.pressure_max_Pa * 2.0f; },
        [](BcuParams& p) { p.locked_wheel_ratio = 0.0f; },
        [](BcuParams& p) { p.locked_wheel_ratio = 0.7f; },
        [](BcuParams& p) { p.locked_wheel_min_mps = -1.0f; },
        [](BcuParams& p) { p.ref_decel_max_mps2 = 0.5f; },
        [](BcuParams& p) { p.ref_hold_decel_mps2 = 0.0f; },
        [](BcuParams& p) { p.ref_hold_decel_mps2 = p.ref_decel_max_mps2 * 2.0f; },
        [](BcuParams& p) { p.fade_rate_Nm_s = 0.0f; },
        [](BcuParams& p) { p.tick_budget_cycles = 0U; },
        [](BcuParams& p) { p.probe_first_s = -1.0f; },
        [](BcuParams& p) { p.probe_period_s = 0.0f; },
        [](BcuParams& p) { p.probe_max_s = 2.0f; },
        [](BcuParams& p) { p.probe_min_speed_mps = 1.0f; },
    };
    for (size_t i = 0U; i < bad.size(); ++i) {
        BcuParams p = bcu::default_params();
        bad[i](p);
        EXPECT_FALSE(bcu::params_valid(p)) << "mutation " << i << " accepted";
    }
}

}  // namespace
