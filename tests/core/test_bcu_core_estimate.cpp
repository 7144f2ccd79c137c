// The core's estimate stage (core/bcu_core_estimate.cpp), through BcuCore::tick: the aircraft speed follows the
// fastest wheel while no brake is applied, and each wheel's slip is the one eq. 45 value against this tick's
// reference speed (ReferenceRecord: computed once, 0 below the estimate's minimum speed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "../supervisor/supervisor_rig.hpp"
#include "config/param_table.hpp"

namespace {

using supervisor_rig::Rig;

float expected_slip(const bcu::BcuOutput& out, const int i) {
    const bcu::BcuParams& p = bcu::kDefaultParams;
    if (!(out.v_ref_mps >= p.speed_est_min_mps)) {
        return 0.0f;
    }
    const float wheel_mps = out.wheel[i].omega_meas_rad_s * p.rolling_radius_m;
    return std::min(std::max(1.0f - (wheel_mps / out.v_ref_mps), 0.0f), 1.0f);
}

TEST(BcuCoreEstimate, UnbrakedEstimateFollowsTheFastestWheel) {
    Rig rig(40.0);
    rig.omega[2] = 45.0 / supervisor_rig::kR;   // one wheel faster: the estimate takes the fastest valid reading
    rig.step(200);
    EXPECT_NEAR(rig.out.v_hat_mps, 45.0f, 0.1f);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.out.valve_cmd_Pa[i], 0.0f);
}

TEST(BcuCoreEstimate, SlipIsOneValueAgainstThisTicksReference) {
    Rig rig(60.0);
    rig.in.brake_enable = true;
    int checked = 0;
    for (int k = 0; k < 600; ++k) {
        // The wheels slow below the aircraft as braking would: slip between 0 and 0.3.
        for (int i = 0; i < 4; ++i) rig.omega[i] = (60.0 - 0.05 * k) * (1.0 - 0.001 * ((k + 37 * i) % 300)) / supervisor_rig::kR;
        rig.step();
        for (int i = 0; i < 4; ++i) {
            ASSERT_EQ(rig.out.wheel[i].slip_hat, expected_slip(rig.out, i)) << "tick " << k << " wheel " << i;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 2400);
}

TEST(BcuCoreEstimate, SlipIsZeroAtStandstill) {
    Rig rig(0.0);
    rig.in.brake_enable = true;
    rig.step(50);
    EXPECT_LT(rig.out.v_ref_mps, bcu::kDefaultParams.speed_est_min_mps);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.out.wheel[i].slip_hat, 0.0f) << i;
}

}  // namespace
