// Scheduled PI (eqs. 23, 27, 29), NDI release (eqs. 34, 37, 39) and hysteretic switch (section 3.3).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "control/law_switch.hpp"
#include "control/ndi_release.hpp"
#include "control/slip_pi.hpp"

namespace {

constexpr float kJ = 40.0f;
constexpr float kR = 0.55f;
constexpr float kAlpha = 14.0f;
constexpr float kGamma0 = 1.11e6f;
constexpr float kGamma1 = 1.48e7f;
constexpr float kTmax = 60000.0f;
constexpr float kDt = 0.007f;

bcu::SlipPi make_pi() {
    bcu::SlipPi pi;
    pi.configure(kAlpha, kGamma0, kGamma1, kJ, kR, kTmax, kDt);
    return pi;
}

// Roots of the linearised closed loop, eq. 19 with the eq. 20 choice (delta_lambda = 0).
std::pair<std::complex<double>, std::complex<double>> closed_loop_poles(double gamma, double kp, double ki, double v) {
    const double b = kR / (kJ * v);
    const double a1 = b * (kp + gamma), a0 = b * ki;
    const std::complex<double> disc = std::sqrt(std::complex<double>(a1 * a1 - 4.0 * a0));
    return {(-a1 + disc) / 2.0, (-a1 - disc) / 2.0};
}

TEST(SlipPi, GainsFollowEquations23And27) {
    const bcu::SlipPi pi = make_pi();
    const float v = 50.0f, lam = 0.03f;
    const bcu::SlipPiGains g = pi.gains(lam, v, 1.0f);
    const double jv_r = kJ * v / kR;
    EXPECT_NEAR(g.kp_Nm, jv_r * kAlpha, 1.0);
    EXPECT_NEAR(g.ki_Nm_s, 0.5 * kAlpha * ((kGamma0 - kGamma1 * lam) + jv_r * kAlpha), 10.0);
}

TEST(SlipPi, PolesNearThePeakMatchEquation21) {
    const bcu::SlipPi pi = make_pi();
    for (float v : {15.0f, 40.0f, 70.0f}) {
        const float lam_peak = kGamma0 / kGamma1;   // gamma(lambda) = 0 on the eq. 24 fit
        const bcu::SlipPiGains g = pi.gains(lam_peak, v, 1.0f);
        const auto p = closed_loop_poles(0.0, g.kp_Nm, g.ki_Nm_s, v);
        EXPECT_NEAR(p.first.real(), -kAlpha / 2.0, 0.05) << v;
        EXPECT_NEAR(std::fabs(p.first.imag()), kAlpha / 2.0, 0.05) << v;
    }
}

TEST(SlipPi, FarFromThePeakOnePoleIsTheOpenLoopPoleAndTheOtherHalfAlpha) {
    // Eq. 22 (p1 ~ -r gamma / (J v), p2 ~ -alpha) holds for the eq. 26 gain. Eq. 27 drops gamma(lambda_c),
    // so far from the peak the Jacobian entry is K_i(lambda_c) = alpha/2 (gamma + J v alpha / r) and the slow
    // pole is -alpha/2: still stable, half as fast. Near the peak (gamma ~ 0) both forms agree (eq. 21).
    const bcu::SlipPi pi = make_pi();
    const float v = 40.0f, lam = 0.005f;
    const double gamma = kGamma0 - kGamma1 * lam;
    const bcu::SlipPiGains g = pi.gains(lam, v, 1.0f);
    const auto p = closed_loop_poles(gamma, g.kp_Nm, g.ki_Nm_s, v);
    EXPECT_NEAR(p.second.real(), -kR * gamma / (kJ * v), 0.05 * kR * gamma / (kJ * v));
    EXPECT_NEAR(p.first.real(), -kAlpha / 2.0, 0.3);
}

TEST(SlipPi, IntegralGainNeverTurnsNegativePastTheFitZero) {
    const bcu::SlipPi pi = make_pi();
    for (float lam = 0.0f; lam <= 1.0f; lam += 0.01f) {
        EXPECT_GT(pi.gains(lam, 10.0f, 1.0f).ki_Nm_s, 0.0f) << lam;
    }
}

TEST(SlipPi, AntiWindupKeepsTheCommandInRangeAndRecoversAtOnce) {
    bcu::SlipPi pi = make_pi();
    pi.start(0.0f);
    for (int k = 0; k < 500; ++k) {   // slip stuck at 0: error +0.07 for 3.5 s
        const float u = pi.update(0.07f, 0.0f, 50.0f, kTmax, 1.0f);
        EXPECT_LE(u, kTmax);
        EXPECT_GE(u, 0.0f);
    }
    EXPECT_FLOAT_EQ(pi.output_Nm(), kTmax);
    // Once the slip exceeds the setpoint the command leaves saturation on the next tick (no wound-up integral).
    const float u = pi.update(0.07f, 0.2f, 50.0f, kTmax, 1.0f);
    EXPECT_LT(u, kTmax);
}

TEST(SlipPi, DemandLimitIsNeverExceeded) {
    bcu::SlipPi pi = make_pi();
    pi.start(0.0f);
    for (int k = 0; k < 200; ++k) {
        EXPECT_LE(pi.update(0.07f, 0.0f, 50.0f, 12000.0f, 1.0f), 12000.0f);
    }
}

TEST(NdiRelease, ReachesTheSetpointInTheTimeOfEquation34) {
    // Eq. 7 with a perfect grip estimate: lambda' = r/(J v) (T - Psi), T = Psi - Gamma v (t - t_k).
    const float gamma_release = 300.0f;
    bcu::NdiRelease ndi;
    ndi.configure(gamma_release, 1e-4f, 0.4f, 0.0f, kTmax, kDt);   // tau -> 0: the transition operator is immediate
    for (double v : {20.0, 45.0, 70.0}) {
        const double psi = 30000.0, lam_c = 0.07, h = 0.03;
        double lam = lam_c + h;
        ndi.start(static_cast<float>(psi), -1.0f);
        int k = 0;
        for (; k < 1000 && lam > lam_c; ++k) {
            const double u = ndi.update(static_cast<float>(psi), static_cast<float>(v), kTmax, static_cast<float>(lam));
            lam += kR / (kJ * v) * (u - psi) * kDt;
        }
        const double t_nom = std::sqrt(2.0 * kJ * v / (gamma_release * v * kR) * h);   // eq. 34, K = Gamma v
        EXPECT_NEAR(k * kDt, t_nom, 2.0 * kDt) << v;
    }
}

TEST(NdiRelease, TransitionStartsFromTheSwitchTorque) {
    bcu::NdiRelease ndi;
    ndi.configure(300.0f, 0.02f, 0.4f, 0.0f, kTmax, kDt);
    ndi.start(40000.0f, -1.0f);
    const float u1 = ndi.update(20000.0f, 50.0f, kTmax, 0.1f);
    // First tick: blend e^{-dt/tau} ~ 0.70 of u(t_k) + 0.30 of Psi_hat, minus the ramp Gamma v dt.
    EXPECT_NEAR(u1, 0.7047f * 40000.0f + 0.2953f * 20000.0f - 300.0f * 50.0f * kDt, 60.0f);
    for (int k = 0; k < 20; ++k) {
        ndi.update(20000.0f, 50.0f, kTmax, 0.1f);
    }
    EXPECT_NEAR(ndi.output_Nm(), 20000.0f - 300.0f * 50.0f * 21 * kDt, 200.0f);
}

TEST(NdiRelease, AFrictionDropIsDumpedAtOnceASlowSkidIsNot) {
    // The slip of a wheel running onto ice grows by ~0.1 per tick: dumped at the second NDI tick when the switch
    // gave no slip before it, far below dump_slip. A skid growing slower than the threshold keeps eq. 39.
    const float decel_mps2 = 240.0f;
    const float v = 30.0f;
    const float rate_per_s = decel_mps2 / v;   // the slip rate of that fall at this speed
    bcu::NdiRelease fast;
    fast.configure(300.0f, 0.02f, 0.4f, decel_mps2, kTmax, kDt);
    fast.start(40000.0f, -1.0f);
    EXPECT_GT(fast.update(20000.0f, v, kTmax, 0.13f), 0.0f);
    EXPECT_EQ(fast.update(20000.0f, v, kTmax, 0.13f + 1.5f * rate_per_s * kDt), 0.0f);
    EXPECT_EQ(fast.update(20000.0f, v, kTmax, 0.10f), 0.0f);   // stays dumped for the interval
    bcu::NdiRelease slow;
    slow.configure(300.0f, 0.02f, 0.4f, decel_mps2, kTmax, kDt);
    slow.start(40000.0f, 0.13f);
    float lam = 0.13f;
    for (int k = 0; k < 9; ++k) {   // at half the rate, to 0.38: below dump_slip
        lam += 0.5f * rate_per_s * kDt;
        EXPECT_GT(slow.update(20000.0f, v, kTmax, lam), 0.0f) << k;
    }
}

TEST(NdiRelease, TheDropIsJudgedAsAWheelFallingBehindTheAircraftNotAsASlipRate) {
    // The same slip rate is a dry-to-ice step at 40 m/s and an ordinary skid near the cut-out: at 12 m/s the
    // wheel falls behind the aircraft 40 / 12 times slower, and a slip-rate threshold had dumped dry skids there.
    const float decel_mps2 = 240.0f;
    const float rate_per_s = 1.2f * decel_mps2 / 40.0f;
    for (const float v : {40.0f, 12.0f}) {
        bcu::NdiRelease ndi;
        ndi.configure(300.0f, 0.02f, 0.4f, decel_mps2, kTmax, kDt);
        ndi.start(40000.0f, 0.10f);
        const float u = ndi.update(20000.0f, v, kTmax, 0.10f + rate_per_s * kDt);
        if (v > 20.0f) {
            EXPECT_EQ(u, 0.0f) << v;
        } else {
            EXPECT_GT(u, 0.0f) << v;
        }
    }
}

TEST(NdiRelease, GivenTheSlipBeforeTheSwitchTheEntryTickItselfDumpsAFrictionDrop) {
    // At a dry-to-ice step the vent of one tick decides whether the wheel reaches lock (IceStepLockBound).
    const float decel_mps2 = 240.0f;
    const float rate_per_s = decel_mps2 / 40.0f;
    bcu::NdiRelease ndi;
    ndi.configure(300.0f, 0.02f, 0.4f, decel_mps2, kTmax, kDt);
    ndi.start(40000.0f, 0.08f);
    EXPECT_EQ(ndi.update(20000.0f, 40.0f, kTmax, 0.08f + 1.1f * rate_per_s * kDt), 0.0f);
    ndi.start(40000.0f, 0.08f);
    EXPECT_GT(ndi.update(20000.0f, 40.0f, kTmax, 0.08f + 0.9f * rate_per_s * kDt), 0.0f);
}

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

TEST(SlipPi, StartTowardsLeadsUtkToTheHoldTorqueByTheTransitionWeight) {
    // Zero slip error: eq. 38 reduces to u(t_k), here the transition T(u(t_k), hold) = hold + (u(t_k) - hold) w^n.
    bcu::SlipPi pi = make_pi();
    const float decay = 0.7f, u_k = 10000.0f, hold = 20000.0f;
    pi.start_towards(u_k, hold, decay);
    EXPECT_FLOAT_EQ(pi.output_Nm(), u_k);   // continuous at t_k
    float w = 1.0f;
    for (int n = 1; n <= 40; ++n) {
        w *= decay;
        EXPECT_NEAR(pi.update(0.05f, 0.05f, 50.0f, kTmax, 1.0f), hold + (u_k - hold) * w, 0.5f) << n;
    }
    pi.start(u_k);   // a plain start holds u(t_k)
    EXPECT_FLOAT_EQ(pi.update(0.05f, 0.05f, 50.0f, kTmax, 1.0f), u_k);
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
