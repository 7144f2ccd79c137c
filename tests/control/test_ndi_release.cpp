// NDI release (control/ndi_release.hpp): the time to reach the setpoint of eq. 34, the transition from the switch
// torque (eqs. 37, 39), and the friction-drop dump judged on the wheel's deceleration behind the aircraft.
#include <gtest/gtest.h>

#include <cmath>

#include "control/ndi_release.hpp"
#include "slip_law_rig.hpp"

namespace {

using slip_law_rig::kDt;
using slip_law_rig::kJ;
using slip_law_rig::kR;
using slip_law_rig::kTmax;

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

}  // namespace
