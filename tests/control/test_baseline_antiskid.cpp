// The incumbent baseline antiskid (control/BASELINE.md): skid thresholds, skid-level memory, PBM integrator,
// creep, transient release, application rate; and its parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "config/bcu_params.hpp"
#include "control/baseline_antiskid.hpp"
#include "control/baseline_reference.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kR = 0.55f;
constexpr float kMass = 64500.0f;
constexpr float kTmax = 90000.0f;

bcu::BaselineConfig config() { return bcu::baseline_config(bcu::default_params(), kTmax); }

bcu::BaselineAntiskid make_law() {
    bcu::BaselineAntiskid law;
    law.configure(config());
    return law;
}

// One tick of the law with the wheel at wheel_mps against ref_mps, full demand, applied torque as commanded.
float step(bcu::BaselineAntiskid& law, float ref_mps, float wheel_mps, float applied_Nm, bool entering = false,
           float now_Nm = 0.0f) {
    return law.update(bcu::BaselineInput{ref_mps, wheel_mps, kTmax, applied_Nm, entering, now_Nm});
}

TEST(BaselineAntiskid, SlipVelocityThresholdIsTheLargerOfTheFloorAndTheShare) {
    const bcu::BaselineAntiskid law = make_law();
    EXPECT_FLOAT_EQ(law.slip_threshold_mps(10.0f), 1.5f);        // 0.05 x 10 = 0.5 < 1.5
    EXPECT_FLOAT_EQ(law.slip_threshold_mps(70.0f), 3.5f);        // 0.05 x 70
}

TEST(BaselineAntiskid, DecelerationBelowTheThresholdIsNoSkidAndAboveItIs) {
    for (const float decel : {20.0f, 40.0f}) {
        bcu::BaselineAntiskid law = make_law();
        float v = 60.0f;
        step(law, v, v, 0.0f, true);
        bool skid = false;
        for (int k = 0; k < 15; ++k) {
            v -= decel * kDt;
            step(law, v, v, 50000.0f);   // no slip velocity: the reference falls with the wheel
            skid = skid || law.skidding();
        }
        EXPECT_EQ(skid, decel > 30.0f) << decel;
        EXPECT_NEAR(law.decel_mps2(), decel, 1.0f) << "filtered deceleration settles on the true one";
    }
}

TEST(BaselineAntiskid, SlipVelocityPastItsThresholdIsASkid) {
    bcu::BaselineAntiskid law = make_law();
    step(law, 70.0f, 70.0f, 0.0f, true);
    step(law, 70.0f, 70.0f - 3.4f, 0.0f);
    // A step of 3.4 m/s reads as a large deceleration: let the filter settle, then test the slip velocity alone.
    for (int k = 0; k < 30; ++k) {
        step(law, 70.0f, 70.0f - 3.4f, 0.0f);
    }
    EXPECT_FALSE(law.skidding());
    step(law, 70.0f, 70.0f - 3.6f, 0.0f);
    EXPECT_TRUE(law.skidding());
}

TEST(BaselineAntiskid, SkidOnsetLearnsTheLevelOncePerSkid) {
    bcu::BaselineAntiskid law = make_law();
    step(law, 60.0f, 60.0f, 0.0f, true);
    EXPECT_FLOAT_EQ(law.level_Nm(), kTmax);   // before any skid: the full brake
    step(law, 60.0f, 55.0f, 60000.0f);        // 5 m/s > 3.0 m/s: onset with 60 kNm applied
    EXPECT_TRUE(law.in_episode());
    const float learned = config().learn_share * 60000.0f;
    // The same tick already integrates the excess slip velocity (2 m/s) down.
    EXPECT_NEAR(law.level_Nm(), learned * (1.0f - 1.0f * 2.0f * kDt), 1.0f);
    // Later in the same skid, a lower applied torque does not ratchet the level down again.
    const float before = law.level_Nm();
    step(law, 60.0f, 56.9f, 20000.0f);        // excess 0.1 m/s
    EXPECT_NEAR(law.level_Nm(), before * (1.0f - 0.1f * kDt), 1.0f);
}

TEST(BaselineAntiskid, PbmIntegratorLowersTheLevelWithTheExcessSlipVelocity) {
    bcu::BaselineAntiskid law = make_law();
    step(law, 40.0f, 40.0f, 0.0f, true);
    step(law, 40.0f, 37.0f, 50000.0f);        // onset: 3 m/s against 2.0 m/s
    float expect = law.level_Nm();
    for (int k = 0; k < 20; ++k) {
        step(law, 40.0f, 37.0f, 50000.0f);    // excess 1.0 m/s held
        expect *= 1.0f - 1.0f * 1.0f * kDt;
        EXPECT_NEAR(law.level_Nm(), expect, 0.5f) << k;
    }
}

TEST(BaselineAntiskid, WithoutSkidTheLevelCreepsFasterTheLongerItLasts) {
    bcu::BaselineAntiskid law = make_law();
    step(law, 40.0f, 40.0f, 0.0f, true);
    step(law, 40.0f, 36.0f, 40000.0f);        // one skid sets the level
    for (int k = 0; k < 40; ++k) {
        step(law, 40.0f, 40.0f, 0.0f);        // recovered: the wheel back at the reference
    }
    ASSERT_FALSE(law.skidding());
    // Creep per tick: level x (creep + accel x t_since) x dt, the clock at 41 ticks since the skid on the first.
    float prev = law.level_Nm();
    for (int k = 0; k < 10; ++k) {
        step(law, 40.0f, 40.0f, 0.0f);
        const float t_since = static_cast<float>(41 + k) * kDt;
        const float rate = config().creep_per_s + (config().creep_accel_per_s2 * t_since);
        EXPECT_NEAR(law.level_Nm() / prev - 1.0f, rate * kDt, 2e-6f) << k;
        prev = law.level_Nm();
    }
}

TEST(BaselineAntiskid, TransientReleaseActsAtOnceAndApplicationIsRateLimited) {
    bcu::BaselineAntiskid law = make_law();
    float cmd = step(law, 50.0f, 50.0f, 0.0f, true, 0.0f);
    EXPECT_NEAR(cmd, 300000.0f * kDt, 1.0f);   // rise limited by the application rate
    for (int k = 0; k < 60; ++k) {
        cmd = step(law, 50.0f, 50.0f, cmd);
    }
    EXPECT_FLOAT_EQ(cmd, kTmax);               // no skid yet: the full demand
    // A skid with 2 m/s excess slip velocity (4.5 m/s against 2.5) and its deceleration: all released.
    cmd = step(law, 50.0f, 45.5f, cmd);
    EXPECT_FLOAT_EQ(cmd, 0.0f);
    // 0.5 m/s excess with the lead term off: level x (1 - transient x 0.5) in the same tick (releases act at once).
    bcu::BaselineConfig c = config();
    c.lead_s2_m = 0.0f;
    bcu::BaselineAntiskid law2;
    law2.configure(c);
    step(law2, 50.0f, 50.0f, 60000.0f, true, 60000.0f);
    cmd = step(law2, 50.0f, 47.0f, 60000.0f);
    EXPECT_NEAR(cmd, law2.level_Nm() * (1.0f - c.transient_1_mps * 0.5f), 1.0f);
    // The lead term alone: deceleration past the threshold, no slip velocity.
    c = config();
    c.transient_1_mps = 0.0f;
    bcu::BaselineAntiskid law3;
    law3.configure(c);
    float v = 50.0f;
    step(law3, v, v, 60000.0f, true, 60000.0f);
    for (int k = 0; k < 20; ++k) {
        v -= 60.0f * kDt;
        cmd = step(law3, v, v, 60000.0f);
    }
    const float excess_decel = law3.decel_mps2() - 30.0f;
    EXPECT_GT(excess_decel, 25.0f);
    EXPECT_NEAR(cmd, law3.level_Nm() * (1.0f - c.lead_s2_m * excess_decel), 1.0f);
}

TEST(BaselineAntiskid, CommandStaysWithinZeroAndTheDemandWhateverTheInput) {
    bcu::BaselineAntiskid law = make_law();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inputs[] = {0.0f, 1.0f, 35.0f, 70.0f, 200.0f, -5.0f, nan};
    float cmd = 0.0f;
    for (const float ref : inputs) {
        for (const float wheel : inputs) {
            for (const float demand : {0.0f, 20000.0f, kTmax, 2.0f * kTmax, nan}) {
                cmd = law.update(bcu::BaselineInput{ref, wheel, demand, cmd, false, cmd});
                ASSERT_TRUE(std::isfinite(cmd));
                ASSERT_GE(cmd, 0.0f);
                ASSERT_LE(cmd, std::isfinite(demand) ? std::fmin(demand, kTmax) : 0.0f);
            }
        }
    }
}

TEST(BaselineAntiskid, DeeperSlipNeverGivesMoreTorque) {
    // Same state, same inputs except the wheel speed: the command is monotone in the slip velocity.
    for (const float applied : {20000.0f, 60000.0f}) {
        float prev = 1e9f;
        for (float slip_mps = 0.0f; slip_mps < 20.0f; slip_mps += 0.25f) {
            bcu::BaselineAntiskid law = make_law();
            step(law, 50.0f, 50.0f, applied, true, applied);
            const float cmd = step(law, 50.0f, 50.0f - slip_mps, applied);
            EXPECT_LE(cmd, prev + 1e-3f) << slip_mps;
            prev = cmd;
        }
    }
}

TEST(BaselineAntiskid, EnteringIsBumplessFromTheTorqueCommandedNow) {
    bcu::BaselineAntiskid law = make_law();
    EXPECT_FLOAT_EQ(step(law, 50.0f, 50.0f, 30000.0f, true, 30000.0f), 30000.0f + 300000.0f * kDt);
    bcu::BaselineAntiskid low = make_law();
    EXPECT_FLOAT_EQ(low.update(bcu::BaselineInput{50.0f, 50.0f, 10000.0f, 30000.0f, true, 30000.0f}), 10000.0f);
}

TEST(BaselineParams, LawSelectionAndEveryBaselineRangeCheckRejectsItsValue) {
    using bcu::BcuParams;
    bcu::BcuParams ok = bcu::default_params();
    EXPECT_FALSE(bcu::baseline_selected(ok));   // the flight set runs the slip law
    ok.law_select = static_cast<uint32_t>(bcu::LawSelect::kBaseline);
    EXPECT_TRUE(bcu::params_valid(ok));
    const std::vector<std::function<void(BcuParams&)>> bad = {
        [](BcuParams& p) { p.law_select = 2U; },
        [](BcuParams& p) { p.bl_ref_decel_mps2 = 0.1f; },
        [](BcuParams& p) { p.bl_ref_decel_mps2 = 40.0f; },
        [](BcuParams& p) { p.bl_decel_threshold_mps2 = 0.0f; },
        [](BcuParams& p) { p.bl_ref_margin_mps2 = 0.0f; },
        [](BcuParams& p) { p.bl_ref_margin_mps2 = p.bl_ref_decel_mps2 + 1.0f; },
        [](BcuParams& p) { p.bl_ref_allowance = 0.9f; },
        [](BcuParams& p) { p.bl_ref_allowance = 6.0f; },
        [](BcuParams& p) { p.bl_slip_velocity_mps = 0.0f; },
        [](BcuParams& p) { p.bl_slip_ratio = -0.1f; },
        [](BcuParams& p) { p.bl_slip_ratio = 0.6f; },
        [](BcuParams& p) { p.bl_learn_share = 0.0f; },
        [](BcuParams& p) { p.bl_learn_share = 1.1f; },
        [](BcuParams& p) { p.bl_pbm_gain_1_m = -1.0f; },
        [](BcuParams& p) { p.bl_creep_per_s = -0.1f; },
        [](BcuParams& p) { p.bl_creep_per_s = 20.0f; },
        [](BcuParams& p) { p.bl_transient_1_mps = -1.0f; },
        [](BcuParams& p) { p.bl_creep_accel_per_s2 = -1.0f; },
        [](BcuParams& p) { p.bl_creep_accel_per_s2 = 20.0f; },
        [](BcuParams& p) { p.bl_lead_s2_m = -1.0f; },
        [](BcuParams& p) { p.bl_apply_rate_Nm_s = 0.0f; },
    };
    for (size_t i = 0; i < bad.size(); ++i) {
        bcu::BcuParams p = bcu::default_params();
        bad[i](p);
        EXPECT_FALSE(bcu::params_valid(p)) << "mutation " << i;
    }
}

}  // namespace
