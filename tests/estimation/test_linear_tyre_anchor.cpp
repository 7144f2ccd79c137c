// Speed anchor from braked wheels below their peak (estimation/linear_tyre_anchor.hpp): r omega (1 + mu / C) with
// mu = Psi / (r m g share / n); a wheel is taken only with its whole demand, mu in [0, mu_max] and its slip against
// v_hat within slip_tol of mu / C; the fastest such anchor wins; -1 for none.
#include <gtest/gtest.h>

#include <limits>

#include "estimation/linear_tyre_anchor.hpp"

namespace {

constexpr float kR = 0.5f;       // r
constexpr float kMass = 40000.0f;
constexpr float kShare = 0.8f;
constexpr float kC = 20.0f;
constexpr float kMuMax = 0.2f;
constexpr float kTol = 0.02f;
const bcu::LinearTyreConfig kCfg{kC, kMuMax, kShare, kR, kTol};

// Grip moment giving mu on one of n wheels.
float psi_for(float mu, int n) { return mu * kR * kMass * bcu::kGravity_mps2 * kShare / static_cast<float>(n); }

// A wheel turning so that r omega = v (1 - slip).
bcu::LinearTyreWheel wheel(float v_mps, float slip, float mu, bool met = true, int n = 4) {
    return bcu::LinearTyreWheel{v_mps * (1.0f - slip) / kR, psi_for(mu, n), met};
}

}  // namespace

TEST(LinearTyreAnchor, GivesTheWheelSpeedRaisedByTheModelledSlip) {
    // mu 0.1: modelled slip 0.005; a wheel at that slip of 50 m/s reads 49.75 m/s and anchors at 49.75 * 1.005.
    const bcu::LinearTyreWheel w[bcu::kMaxWheels] = {wheel(50.0f, 0.005f, 0.1f), wheel(50.0f, 0.005f, 0.1f),
                                                     wheel(50.0f, 0.005f, 0.1f), wheel(50.0f, 0.005f, 0.1f)};
    const float v = bcu::linear_tyre_anchor_mps(w, 4U, kMass, 50.0f, kCfg);
    EXPECT_NEAR(v, 49.75f * 1.005f, 1e-3f);
    EXPECT_NEAR(v, 50.0f, 0.01f);   // within mu^2 / C^2 of the truth when C is right
}

TEST(LinearTyreAnchor, TakesTheFastestQualifyingWheel) {
    const bcu::LinearTyreWheel w[bcu::kMaxWheels] = {wheel(50.0f, 0.01f, 0.1f), wheel(50.0f, 0.004f, 0.1f),
                                                     wheel(50.0f, 0.008f, 0.1f), wheel(50.0f, 0.006f, 0.1f)};
    EXPECT_NEAR(bcu::linear_tyre_anchor_mps(w, 4U, kMass, 50.0f, kCfg), 50.0f * 0.996f * 1.005f, 1e-3f);
}

TEST(LinearTyreAnchor, RefusesWheelsNotGivenTheirDemandOrAboveMuMaxOrOffTheLinearStart) {
    const bcu::LinearTyreWheel limited[bcu::kMaxWheels] = {wheel(50.0f, 0.005f, 0.1f, false), {}, {}, {}};
    EXPECT_LT(bcu::linear_tyre_anchor_mps(limited, 1U, kMass, 50.0f, kCfg), 0.0f);
    // One wheel of one carries the whole share: mu 0.25 is above mu_max.
    const bcu::LinearTyreWheel high[bcu::kMaxWheels] = {wheel(50.0f, 0.0125f, 0.25f, true, 1), {}, {}, {}};
    EXPECT_LT(bcu::linear_tyre_anchor_mps(high, 1U, kMass, 50.0f, kCfg), 0.0f);
    // mu 0.1 but slip 0.04 against v_hat: 0.035 from mu / C, beyond slip_tol (the curve bends, or v_hat is off).
    const bcu::LinearTyreWheel bent[bcu::kMaxWheels] = {wheel(50.0f, 0.04f, 0.1f, true, 1), {}, {}, {}};
    EXPECT_LT(bcu::linear_tyre_anchor_mps(bent, 1U, kMass, 50.0f, kCfg), 0.0f);
    // A wheel pushed forward (negative grip) is no braked wheel on its linear start.
    const bcu::LinearTyreWheel pushed[bcu::kMaxWheels] = {wheel(50.0f, 0.0f, -0.05f, true, 1), {}, {}, {}};
    EXPECT_LT(bcu::linear_tyre_anchor_mps(pushed, 1U, kMass, 50.0f, kCfg), 0.0f);
}

TEST(LinearTyreAnchor, MovesTheEstimateByAtMostSlipTol) {
    // v_hat 1.5 % high: the wheel (slip 0.005 at mu 0.1) is still taken, and the anchor is the true speed.
    const bcu::LinearTyreWheel w[bcu::kMaxWheels] = {wheel(50.0f, 0.005f, 0.1f, true, 1), {}, {}, {}};
    EXPECT_NEAR(bcu::linear_tyre_anchor_mps(w, 1U, kMass, 50.75f, kCfg), 50.0f, 0.01f);
    // 3 % high: beyond slip_tol, nothing.
    EXPECT_LT(bcu::linear_tyre_anchor_mps(w, 1U, kMass, 51.5f, kCfg), 0.0f);
}

TEST(LinearTyreAnchor, IsTotal) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const bcu::LinearTyreWheel bad[bcu::kMaxWheels] = {{nan, nan, true}, {inf, 1.0e3f, true}, {-5.0f, 1.0e3f, true},
                                                       {10.0f, inf, true}};
    for (const float v_hat : {nan, inf, -1.0f, 0.0f, 0.5f, 50.0f}) {
        for (const float m : {nan, inf, -1.0f, 0.0f, kMass}) {
            const float v = bcu::linear_tyre_anchor_mps(bad, 4U, m, v_hat, kCfg);
            EXPECT_TRUE(v == -1.0f || (v >= 0.0f && v <= bcu::kSpeedPlausibleMax_mps)) << v;
        }
    }
    const bcu::LinearTyreWheel w[bcu::kMaxWheels] = {wheel(50.0f, 0.005f, 0.1f), {}, {}, {}};
    EXPECT_LT(bcu::linear_tyre_anchor_mps(w, 0U, kMass, 50.0f, kCfg), 0.0f);
    const bcu::LinearTyreConfig zero{0.0f, kMuMax, 0.0f, 0.0f, kTol};
    const float v = bcu::linear_tyre_anchor_mps(w, 1U, kMass, 50.0f, zero);
    EXPECT_TRUE(v == -1.0f || (v >= 0.0f && v <= bcu::kSpeedPlausibleMax_mps)) << v;
}
