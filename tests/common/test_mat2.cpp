// Exact zero-order-hold discretisation (common/mat2.hpp): Phi = exp(F dt) and Gamma = int_0^dt exp(F s) ds G
// against the closed forms of a decoupled decay, a double integrator, a harmonic oscillator and eq. 11's valve.
#include <gtest/gtest.h>

#include <cmath>

#include "common/mat2.hpp"

namespace {

constexpr float kDt = 0.007f;

void discretise(const bcu::Mat2& f, const bcu::Mat2& g, float dt, bcu::Mat2& phi, bcu::Mat2& gamma) {
    bcu::zoh_discretise(f, g, dt, phi, gamma);
}

TEST(Mat2Zoh, DecoupledDecaysGiveTheScalarExponentials) {
    const float a = 40.0f, b = 3.0f;
    bcu::Mat2 phi{}, gamma{};
    discretise(bcu::Mat2{-a, 0.0f, 0.0f, -b}, bcu::Mat2{1.0f, 0.0f, 0.0f, 2.0f}, kDt, phi, gamma);
    EXPECT_NEAR(phi.a11, std::exp(-a * kDt), 1e-6);
    EXPECT_NEAR(phi.a22, std::exp(-b * kDt), 1e-6);
    EXPECT_FLOAT_EQ(phi.a12, 0.0f);
    EXPECT_FLOAT_EQ(phi.a21, 0.0f);
    EXPECT_NEAR(gamma.a11, (1.0 - std::exp(-a * kDt)) / a, 1e-8);          // int_0^dt e^{-a s} ds
    EXPECT_NEAR(gamma.a22, 2.0 * (1.0 - std::exp(-b * kDt)) / b, 1e-8);
}

TEST(Mat2Zoh, DoubleIntegratorIsExactInTwoTerms) {
    // F nilpotent: exp(F dt) = I + F dt, Gamma = (I dt + F dt^2 / 2) G.
    bcu::Mat2 phi{}, gamma{};
    const float dt = 0.05f;
    discretise(bcu::Mat2{0.0f, 1.0f, 0.0f, 0.0f}, bcu::Mat2{0.0f, 0.0f, 1.0f, 0.0f}, dt, phi, gamma);
    EXPECT_FLOAT_EQ(phi.a11, 1.0f);
    EXPECT_FLOAT_EQ(phi.a12, dt);
    EXPECT_FLOAT_EQ(phi.a21, 0.0f);
    EXPECT_FLOAT_EQ(phi.a22, 1.0f);
    EXPECT_NEAR(gamma.a11, dt * dt / 2.0f, 1e-9);
    EXPECT_NEAR(gamma.a21, dt, 1e-9);
}

TEST(Mat2Zoh, HarmonicOscillatorRotatesByOmegaDt) {
    const float w = 30.0f;
    bcu::Mat2 phi{}, gamma{};
    discretise(bcu::Mat2{0.0f, w, -w, 0.0f}, bcu::Mat2{0.0f, 0.0f, 0.0f, 0.0f}, kDt, phi, gamma);
    EXPECT_NEAR(phi.a11, std::cos(w * kDt), 1e-6);
    EXPECT_NEAR(phi.a12, std::sin(w * kDt), 1e-6);
    EXPECT_NEAR(phi.a21, -std::sin(w * kDt), 1e-6);
    EXPECT_NEAR(phi.a22, std::cos(w * kDt), 1e-6);
    EXPECT_FLOAT_EQ(gamma.a11, 0.0f);
}

TEST(Mat2Zoh, ValveModelOfEquation11HasUnitStaticGainAndTheDampedStepResponse) {
    // p'' = w0^2 (u - p) - 2 zeta w0 p': a held command u is reached with unit gain, and the discrete step response
    // equals the continuous one at every tick (ZOH is exact for a held input).
    const double w0 = 30.0, z = 0.6;
    const bcu::Mat2 f{0.0f, 1.0f, static_cast<float>(-w0 * w0), static_cast<float>(-2.0 * z * w0)};
    const bcu::Mat2 g{0.0f, 0.0f, static_cast<float>(w0 * w0), 0.0f};
    bcu::Mat2 phi{}, gamma{};
    discretise(f, g, kDt, phi, gamma);
    double p = 0.0, dp = 0.0;
    const double wd = w0 * std::sqrt(1.0 - z * z);
    for (int k = 1; k <= 200; ++k) {
        const double p1 = phi.a11 * p + phi.a12 * dp + gamma.a11;
        dp = phi.a21 * p + phi.a22 * dp + gamma.a21;
        p = p1;
        const double t = k * kDt;
        const double exact = 1.0 - std::exp(-z * w0 * t) * (std::cos(wd * t) + z * w0 / wd * std::sin(wd * t));
        ASSERT_NEAR(p, exact, 1e-4) << k;
    }
    EXPECT_NEAR(p, 1.0, 1e-4);
}

TEST(Mat2Zoh, ZeroStepIsTheIdentityAndNoInput) {
    bcu::Mat2 phi{}, gamma{};
    discretise(bcu::Mat2{-5.0f, 2.0f, 1.0f, -3.0f}, bcu::Mat2{1.0f, 1.0f, 1.0f, 1.0f}, 0.0f, phi, gamma);
    EXPECT_FLOAT_EQ(phi.a11, 1.0f);
    EXPECT_FLOAT_EQ(phi.a12, 0.0f);
    EXPECT_FLOAT_EQ(phi.a21, 0.0f);
    EXPECT_FLOAT_EQ(phi.a22, 1.0f);
    EXPECT_FLOAT_EQ(gamma.a11, 0.0f);
    EXPECT_FLOAT_EQ(gamma.a22, 0.0f);
}

}  // namespace
