// Extended state observer, eq. 41: exact discretisation, designed poles, convergence.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/grip_observer.hpp"

namespace {

constexpr float kDt = 0.007f;
constexpr float kJ = 40.0f;

TEST(GripObserver, DiscretePolesAreExpOfTheDesignedContinuousPoles) {
    // s^2 + L1 s + L2/J = s^2 + 40 s + 800: p = -20 +- 20j (omega_n = 28.3 rad/s, zeta = 0.71).
    bcu::GripObserver o;
    o.configure(40.0f, 800.0f, kJ, kDt);
    const bcu::Mat2& phi = o.phi();
    const double trace = static_cast<double>(phi.a11) + phi.a22;
    const double det = static_cast<double>(phi.a11) * phi.a22 - static_cast<double>(phi.a12) * phi.a21;
    const double T = kDt;
    EXPECT_NEAR(trace, 2.0 * std::exp(-20.0 * T) * std::cos(20.0 * T), 1e-6);
    EXPECT_NEAR(det, std::exp(-40.0 * T), 1e-6);
    const double radius = std::sqrt(det);
    EXPECT_NEAR(-std::log(radius) / T, 20.0, 1e-3);   // real part of the continuous poles
}

TEST(GripObserver, ZohMatchesClosedFormForAScalarDecay) {
    const bcu::Mat2 f{-10.0f, 0.0f, 0.0f, -5.0f};
    const bcu::Mat2 g{1.0f, 0.0f, 0.0f, 1.0f};
    bcu::Mat2 phi{}, gamma{};
    bcu::zoh_discretise(f, g, 0.01f, phi, gamma);
    EXPECT_NEAR(phi.a11, std::exp(-0.1), 1e-6);
    EXPECT_NEAR(phi.a22, std::exp(-0.05), 1e-6);
    EXPECT_NEAR(gamma.a11, (1.0 - std::exp(-0.1)) / 10.0, 1e-7);
    EXPECT_NEAR(gamma.a22, (1.0 - std::exp(-0.05)) / 5.0, 1e-7);
}

TEST(GripObserver, ConvergesToAConstantGripMomentWithTheDesignedBandwidth) {
    // True wheel: J w' = Psi - T with Psi = 30 kNm, T = 25 kNm (exact integration per tick).
    bcu::GripObserver o;
    o.configure(40.0f, 800.0f, kJ, kDt);
    o.reset(100.0f, 0.0f);
    const double psi = 30000.0, torque = 25000.0;
    double w = 100.0;
    double err_at_100ms = 0.0;
    for (int k = 0; k < 100; ++k) {
        o.update(static_cast<float>(torque), static_cast<float>(w));
        w += (psi - torque) / kJ * kDt;
        if (k == 14) {
            err_at_100ms = std::fabs(o.psi_hat_Nm() - psi) / psi;
        }
    }
    EXPECT_NEAR(o.psi_hat_Nm(), psi, psi * 0.002);
    // Error envelope e^{-20 t}: after ~0.1 s the error has fallen well below its initial 100 %.
    EXPECT_LT(err_at_100ms, 0.5);
}

TEST(GripObserver, StatesStayBoundedForAbsurdInputs) {
    bcu::GripObserver o;
    o.configure(40.0f, 800.0f, kJ, kDt);
    for (int k = 0; k < 1000; ++k) {
        o.update((k % 2) ? 1e30f : -1e30f, (k % 3) ? NAN : 1e30f);
        EXPECT_TRUE(std::isfinite(o.psi_hat_Nm()));
        EXPECT_TRUE(std::isfinite(o.omega_hat_rad_s()));
    }
}

}  // namespace
