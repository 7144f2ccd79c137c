// Scheduled PI of the slip loop (control/slip_pi.hpp): the gains of eqs. 23 and 27, the closed-loop poles of
// eqs. 19-21, anti-windup and the demand limit, the transition of eq. 38, and the one-tick monotonicity of R-16.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "config/bcu_params.hpp"
#include "control/slip_pi.hpp"
#include "slip_law_rig.hpp"

namespace {

using namespace slip_law_rig;  // NOLINT: the rig's constants read as the equations' symbols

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

// R-16 analysis (REQUIREMENTS.md): one PI tick from an equal state (same u(t_k), same integral) is
//   u(lambda) = u_k + I + e B(lambda),  e = lambda* - lambda,  B = K_p + (alpha dt / 2)(s gamma(lambda) + K_p),
// gamma(lambda) = max(gamma0 - gamma1 lambda, 0) (eq. 24, 27). Below the setpoint (e >= 0) and past gamma's zero
// crossing (B constant) u falls with lambda. In the band lambda* < lambda < gamma0/gamma1 deeper slip shrinks K_i
// faster than the error grows: du/dlambda = -K_p (1 + alpha dt/2) + (alpha dt/2) s (2 gamma1 lambda - gamma1
// lambda* - gamma0), positive at low speed / high grip scale. The test asserts monotonicity wherever that
// derivative is <= 0 over the pair and that every counterexample lies inside the predicted band.
TEST(SlipPiMonotone, R16_OneTickFromEqualStateMonotoneExceptThePredictedKiBand) {
    const bcu::BcuParams p = bcu::default_params();
    const double a = p.pi_alpha_1_s, g0 = p.gamma0_Nm, g1 = p.gamma1_Nm, dt = p.tick_s;
    const double kp_per_v = p.wheel_inertia_kgm2 / p.rolling_radius_m * a;
    int pairs = 0, counterexamples = 0, unexplained = 0;
    double worst_v = 0.0;
    for (double v = 10.0; v <= 70.0; v += 5.0) {
        for (double gs : {0.1, 0.5, 1.0, 1.5, 2.0, 2.5}) {
            for (double sp : {0.005, 0.02, 0.04, 0.06, 0.08, 0.10}) {
                for (int k = 0; k < 80; ++k) {
                    const double l1 = 0.0025 * k, l2 = l1 + 0.0025;
                    bcu::SlipPi pi1, pi2;
                    pi1.configure(p.pi_alpha_1_s, p.gamma0_Nm, p.gamma1_Nm, p.wheel_inertia_kgm2, p.rolling_radius_m,
                                  90000.0f, p.tick_s);
                    pi1.start(40000.0f);
                    pi2 = pi1;
                    const float u1 = pi1.update(float(sp), float(l1), float(v), 90000.0f, float(gs));
                    const float u2 = pi2.update(float(sp), float(l2), float(v), 90000.0f, float(gs));
                    ++pairs;
                    const double slope = -kp_per_v * v * (1.0 + 0.5 * a * dt) +
                                         0.5 * a * dt * gs * (2.0 * g1 * l2 - g1 * sp - g0);
                    const bool band = (l2 > sp) && (l1 < g0 / g1) && (slope > 0.0);
                    if (u2 > u1 + 0.01f) {
                        ++counterexamples;
                        worst_v = (gs <= 1.0) ? std::max(worst_v, v) : worst_v;
                        unexplained += band ? 0 : 1;
                    }
                }
            }
        }
    }
    std::printf("R-16 PI one tick: %d counterexamples in %d pairs (all in the K_i band: %s), highest speed at grip scale <= 1: %.0f m/s\n",
                counterexamples, pairs, unexplained == 0 ? "yes" : "no", worst_v);
    EXPECT_EQ(unexplained, 0);
    // Documented counterexample: v = 15 m/s, grip scale 1, lambda* = 0.04: lambda 0.0725 commands more than 0.070.
    bcu::SlipPi a1, a2;
    a1.configure(p.pi_alpha_1_s, p.gamma0_Nm, p.gamma1_Nm, p.wheel_inertia_kgm2, p.rolling_radius_m, 90000.0f,
                 p.tick_s);
    a1.start(40000.0f);
    a2 = a1;
    const float shallow = a1.update(0.04f, 0.070f, 15.0f, 90000.0f, 1.0f);
    const float deep = a2.update(0.04f, 0.0725f, 15.0f, 90000.0f, 1.0f);
    std::printf("R-16 counterexample (15 m/s, scale 1, setpoint 0.04): slip 0.070 -> %.2f Nm, slip 0.0725 -> %.2f Nm\n", shallow, deep);
    EXPECT_GT(deep, shallow);   // open deviation (REQUIREMENTS.md R-16): flips when the control owner fixes eq. 27
}

}  // namespace
