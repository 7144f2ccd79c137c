// Hysteretic PI <-> NDI switch of section 3.3 (control/law_switch.hpp): the switching band, the torque
// continuity at each switch, the friction drop dumped on the entry tick, and the PI's resumption after a release.
#include <gtest/gtest.h>

#include <cmath>

#include "control/law_switch.hpp"
#include "control/ndi_release.hpp"
#include "control/slip_pi.hpp"
#include "slip_law_rig.hpp"

namespace {

using namespace slip_law_rig;  // NOLINT: the rig's constants read as the equations' symbols

TEST(LawSwitch, AFrictionDropIsDumpedOnTheTickTheWheelEntersNdi) {
    bcu::NdiRelease ndi;
    ndi.configure(300.0f, 0.02f, 0.4f, 240.0f, kTmax, kDt);   // 6 /s of slip at 40 m/s
    bcu::LawSwitch s;
    s.configure(make_pi(), ndi, 0.0f);
    s.engage(40000.0f);
    const float lc = 0.09f;
    auto step = [&](float lam) { return s.update(bcu::SlipControlInput{lc, lam, 40.0f, 40000.0f, kTmax, 0.03f, 1.0f}); };
    EXPECT_GT(step(0.08f), 0.0f);
    EXPECT_EQ(step(0.125f), 0.0f);   // 0.045 in one tick: 6.4 /s
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kNdiLaw);
    s.engage(40000.0f);               // no slip before a fresh engage: the rate needs a second tick
    EXPECT_GT(step(0.125f), 0.0f);
}

bcu::LawSwitch make_switch() {
    bcu::NdiRelease ndi;
    ndi.configure(300.0f, 0.02f, 0.4f, 0.0f, kTmax, kDt);
    bcu::LawSwitch s;
    s.configure(make_pi(), ndi, 0.0f);
    return s;
}

TEST(LawSwitch, HysteresisSwitchesToNdiAtSetpointPlusHAndBackAtSetpoint) {
    bcu::LawSwitch s = make_switch();
    s.engage(20000.0f);
    const float lc = 0.07f;
    auto step = [&](float lam) { return s.update(bcu::SlipControlInput{lc, lam, 50.0f, 25000.0f, kTmax, 0.03f, 1.0f}); };
    step(0.09f);
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kPiLaw);
    step(0.0999f);
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kPiLaw);
    step(0.10f);
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kNdiLaw);
    step(0.08f);
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kNdiLaw);   // inside the hysteresis band: stays
    step(0.0701f);
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kNdiLaw);
    step(0.07f);
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kPiLaw);
}

TEST(LawSwitch, CommandedTorqueIsContinuousAtEachSwitch) {
    bcu::LawSwitch s = make_switch();
    s.engage(30000.0f);
    const float lc = 0.07f, v = 50.0f, psi = 28000.0f;
    float prev = s.output_Nm();
    // Ramp the slip through the band and back; at a switch the jump is bounded by one tick of the incoming law.
    const float seq[] = {0.06f, 0.08f, 0.095f, 0.10f, 0.105f, 0.09f, 0.075f, 0.07f, 0.065f};
    bcu::ActiveLaw prev_law = s.law();
    for (float lam : seq) {
        const float u = s.update(bcu::SlipControlInput{lc, lam, v, psi, kTmax, 0.03f, 1.0f});
        if (s.law() != prev_law) {
            const float pi_tick_bound = 0.5f * kAlpha * (kGamma0 + kJ * v / kR * kAlpha) * 0.05f * kDt +
                                        kJ * v / kR * kAlpha * 0.05f;
            const float ndi_tick_bound = 0.3f * std::fabs(psi - prev) + 300.0f * v * kDt;
            EXPECT_LE(std::fabs(u - prev), std::max(pi_tick_bound, ndi_tick_bound) + 1.0f) << lam;
        }
        prev_law = s.law();
        prev = u;
    }
}

// The switch of make_switch() with the NDI -> PI lift: after a release the PI resumes exit_share of the way from the
// NDI's last command up to Psi_hat, continuously, and never below the NDI's command.
float lifted_resume(float exit_share, float psi, int ndi_ticks, float& u_at_exit) {
    bcu::NdiRelease ndi;
    ndi.configure(300.0f, 0.02f, 0.4f, 0.0f, kTmax, kDt);
    bcu::LawSwitch s;
    s.configure(make_pi(), ndi, exit_share);
    s.engage(20000.0f);
    const float lc = 0.07f;
    auto step = [&](float lam) { return s.update(bcu::SlipControlInput{lc, lam, 50.0f, psi, kTmax, 0.03f, 1.0f}); };
    step(0.12f);   // past lambda_c + h: NDI
    for (int n = 0; n < ndi_ticks; ++n) {
        u_at_exit = step(0.11f);
    }
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kNdiLaw);
    const float first = step(lc);   // back at lambda_c: PI, zero error from here on
    EXPECT_EQ(s.law(), bcu::ActiveLaw::kPiLaw);
    EXPECT_LE(std::fabs(first - u_at_exit), std::fabs(exit_share * (psi - u_at_exit)) + 1.0f);
    float u = first;
    for (int n = 0; n < 60; ++n) {
        u = step(lc);
    }
    return u;
}

TEST(LawSwitch, ThePiResumesPartWayUpToPsiHatAfterARelease) {
    float u_exit = 0.0f;
    const float psi = 30000.0f;
    const float resumed = lifted_resume(0.5f, psi, 60, u_exit);
    ASSERT_LT(u_exit, psi - 5000.0f);   // the release's eq. 37 ramp took the command well below the grip
    EXPECT_NEAR(resumed, u_exit + 0.5f * (psi - u_exit), 1.0f);
    EXPECT_NEAR(lifted_resume(0.0f, psi, 60, u_exit), u_exit, 1.0f);   // share 0: the paper's eq. 38 from u(t_k)
    // A release left after one tick, its command still above Psi_hat: no lift, and never a cut.
    const float held = lifted_resume(0.5f, 10000.0f, 1, u_exit);
    ASSERT_GT(u_exit, 10000.0f);
    EXPECT_NEAR(held, u_exit, 1.0f);
}

}  // namespace
