// Slip setpoint (supervisor/slip_setpoint.hpp): onset approach, creep, back-off at a skid, ceiling, and the settle
// window after a probe's re-application.
#include <gtest/gtest.h>

#include <cmath>

#include "supervisor/slip_setpoint.hpp"

namespace {

constexpr float kDt = 0.007f;
// initial, tau, creep, backoff, min, max, h max, h ratio, ceiling ratio, ceiling relax, resume settle,
// step-up ratio, step-up creep, resume target share
const bcu::SlipSetpointConfig kCfg{0.07f, 0.3f, 0.01f, 0.7f, 0.005f, 0.10f, 0.03f, 1.0f, 0.95f, 0.005f, 1.0f,
                                   1.5f, 0.05f, 0.85f, 0.7f};

bcu::SlipSetpoint started() {
    bcu::SlipSetpoint s;
    s.configure(kCfg, kDt);
    s.start();
    return s;
}

void run(bcu::SlipSetpoint& s, int ticks, float& last) {
    for (int k = 0; k < ticks; ++k) {
        s.observe_switch(false);
        last = s.update(0.0f);
    }
}

TEST(SlipSetpoint, OnsetApproachesTheInitialValueAsAFirstOrderLag) {
    bcu::SlipSetpoint s = started();
    float v = 0.0f;
    run(s, 43, v);   // 0.3 s = one time constant (the target creeps meanwhile by 0.003)
    EXPECT_NEAR(v, 0.07f * (1.0f - std::exp(-1.0f)), 0.004f);
    EXPECT_FLOAT_EQ(s.hysteresis(), std::fmin(0.03f, v));
}

TEST(SlipSetpoint, CreepsUpToTheCeilingWhileStable) {
    bcu::SlipSetpoint s = started();
    float v = 0.0f;
    run(s, 1500, v);   // 10.5 s: 0.07 + 0.105 creep, capped at 0.10
    EXPECT_NEAR(v, 0.10f, 1e-4f);
    EXPECT_FLOAT_EQ(s.hysteresis(), 0.03f);
}

TEST(SlipSetpoint, SkidBacksOffAndCapsTheCreepJustBelowTheSkiddingSetpoint) {
    bcu::SlipSetpoint s = started();
    float v = 0.0f;
    run(s, 1500, v);
    s.observe_switch(true);   // skid at 0.10
    v = s.update(0.0f);
    EXPECT_NEAR(v, 0.07f, 1e-4f);   // x0.7
    run(s, 1500, v);                // creep resumes, stops at 0.95 x 0.10 plus the slow relaxation
    EXPECT_LT(v, 0.095f + 0.005f * 1500 * kDt + 1e-4f);
    EXPECT_GT(v, 0.09f);
}

TEST(SlipSetpoint, TheFirstSkidOfAStopCutsByTheOnsetFactorTheNextByTheFullOne) {
    bcu::SlipSetpointConfig cfg = kCfg;
    cfg.onset_backoff = 0.85f;
    bcu::SlipSetpoint s;
    s.configure(cfg, kDt);
    s.start();
    float v = 0.0f;
    run(s, 1500, v);          // at the 0.10 ceiling
    s.observe_switch(true);   // first skid of the stop
    v = s.update(0.0f);
    EXPECT_NEAR(v, 0.085f, 1e-4f);
    run(s, 200, v);
    const float before = v;
    s.observe_switch(true);   // second skid
    v = s.update(0.0f);
    EXPECT_NEAR(v, 0.7f * before, 1e-4f);
    // A probe's resumption ends the onset too: its first skid afterwards takes the full factor.
    s.start();
    run(s, 1500, v);
    s.resume_from(v);
    run(s, 400, v);           // past resume_settle_s
    const float resumed = v;
    s.observe_switch(true);
    v = s.update(0.0f);
    EXPECT_NEAR(v, 0.7f * resumed, 2e-4f);
}

TEST(SlipSetpoint, ASkidRightAfterAResumptionIsNotAPeakSignal) {
    bcu::SlipSetpoint s = started();
    float v = 0.0f;
    run(s, 300, v);
    const float before = v;
    s.resume_from(0.01f);
    s.observe_switch(true);   // within the 1 s settle window
    v = s.update(0.0f);
    EXPECT_GT(v, 0.009f);     // re-approaching from the slip now, not backed off by the skid
    run(s, 200, v);
    // Back at the pre-probe setpoint lowered to resume_target_share, plus the creep since.
    const float share = kCfg.resume_target_share;
    EXPECT_GT(v, share * before);
    EXPECT_LT(v, before);
    s.observe_switch(true);   // after the window: backs off
    EXPECT_LT(s.update(0.0f), 0.75f * v);
}

TEST(SlipSetpoint, FrictionStepUpClearsTheCeilingAndReseeksThePeakFaster) {
    // Ice: a skid at a small setpoint leaves a low ceiling and target; the creep alone would need ~8 s to reach a
    // dry peak. A grip well above the grip at that skid (step_up_ratio) clears the ceiling and creeps faster.
    bcu::SlipSetpoint slow = started();
    bcu::SlipSetpoint fast = started();
    float v_slow = 0.0f;
    float v_fast = 0.0f;
    for (bcu::SlipSetpoint* s : {&slow, &fast}) {
        for (int k = 0; k < 300; ++k) {
            s->observe_switch(false);
            static_cast<void>(s->update(2000.0f));
        }
        s->observe_switch(true);   // skid with 2 kNm of grip
        static_cast<void>(s->update(2000.0f));
    }
    for (int k = 0; k < 143; ++k) {   // 1 s on a dry strip
        slow.observe_switch(false);
        fast.observe_switch(false);
        v_slow = slow.update(2000.0f);    // grip unchanged: still the slippery surface
        v_fast = fast.update(20000.0f);   // ten times the grip at the skid
    }
    EXPECT_GT(v_fast - v_slow, 0.5f * (kCfg.step_up_creep_per_s - kCfg.creep_per_s));
}

TEST(SlipSetpoint, DroppedSkidIsNotActedOn) {
    bcu::SlipSetpoint s = started();
    float v = 0.0f;
    run(s, 300, v);
    s.observe_switch(true);
    s.drop_pending_skid();
    EXPECT_GE(s.update(0.0f), v);
}

}  // namespace
