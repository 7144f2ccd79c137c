// Power-up built-in test (supervisor/power_up_test.hpp): the unit fails on an invalid parameter set or an
// unstable observer discretisation (Schur test |det| < 1, |trace| < 1 + det), a transducer fails on
// bit_bad_samples implausible rest pressures within bit_test_ticks; the verdict comes when the test is done.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include "common/counter.hpp"
#include "supervisor/power_up_test.hpp"

namespace {

constexpr uint32_t kTicks = 10U;
constexpr uint32_t kBad = 5U;
constexpr float kRestMax_Pa = 1.0e6f;
const bcu::Mat2 kStable{0.9f, 0.007f, -0.5f, 0.8f};

bcu::PowerUpTest make_test(bool params_ok = true, const bcu::Mat2& phi = kStable) {
    bcu::PowerUpTest t;
    t.configure(bcu::PowerUpTestConfig{kTicks, kBad, kRestMax_Pa});
    t.reset(params_ok, phi);
    return t;
}

// Runs the whole test with wheel w reading bad_Pa for bad_ticks ticks, the others at rest.
bcu::PowerUpTest run(uint8_t wheels, int w, float bad_Pa, uint32_t bad_ticks) {
    bcu::PowerUpTest t = make_test();
    for (uint32_t k = 0U; k < kTicks; ++k) {
        float p[bcu::kMaxWheels] = {0.0f, 1000.0f, -1000.0f, 0.0f};
        if (k < bad_ticks) p[w] = bad_Pa;
        t.update(p, wheels);
    }
    return t;
}

TEST(PowerUpTest, DoneAfterItsTicksAndAHealthyUnitPasses) {
    bcu::PowerUpTest t = make_test();
    const float rest[bcu::kMaxWheels] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (uint32_t k = 0U; k < kTicks; ++k) {
        EXPECT_FALSE(t.done()) << k;
        t.update(rest, 4U);
    }
    EXPECT_TRUE(t.done());
    EXPECT_FALSE(t.unit_failed());
    EXPECT_EQ(t.transducer_failed(), 0U);
}

TEST(PowerUpTest, InvalidParametersOrAnUnstableObserverFailTheUnit) {
    const float rest[bcu::kMaxWheels] = {0.0f, 0.0f, 0.0f, 0.0f};
    bcu::PowerUpTest bad_params = make_test(false);
    bad_params.update(rest, 4U);
    EXPECT_TRUE(bad_params.unit_failed());
    bcu::PowerUpTest unstable = make_test(true, bcu::Mat2{1.01f, 0.0f, 0.0f, 0.5f});
    unstable.update(rest, 4U);
    EXPECT_TRUE(unstable.unit_failed());
}

TEST(PowerUpTest, ATransducerFailsOnItsBadSampleCountNotOneLess) {
    EXPECT_EQ(run(4U, 2, 2.0f * kRestMax_Pa, kBad).transducer_failed(), 0x04U);
    EXPECT_EQ(run(4U, 2, 2.0f * kRestMax_Pa, kBad - 1U).transducer_failed(), 0U);
    EXPECT_EQ(run(4U, 1, -2.0f * kRestMax_Pa, kBad).transducer_failed(), 0x02U);
    EXPECT_EQ(run(4U, 0, std::numeric_limits<float>::quiet_NaN(), kBad).transducer_failed(), 0x01U);
    EXPECT_EQ(run(4U, 3, 0.99f * kRestMax_Pa, kTicks).transducer_failed(), 0U);   // within the rest window
    EXPECT_EQ(run(2U, 3, 2.0f * kRestMax_Pa, kTicks).transducer_failed(), 0U);    // wheel 3 not installed
    EXPECT_FALSE(run(4U, 2, 2.0f * kRestMax_Pa, kTicks).unit_failed());          // a wheel, not the unit
}

TEST(PowerUpTest, TheVerdictComesOnlyWhenTheTestIsDone) {
    bcu::PowerUpTest t = make_test();
    const float bad[bcu::kMaxWheels] = {5.0e6f, 0.0f, 0.0f, 0.0f};
    for (uint32_t k = 0U; k + 1U < kTicks; ++k) {
        t.update(bad, 4U);
        EXPECT_EQ(t.transducer_failed(), 0U) << k;
    }
    t.update(bad, 4U);
    EXPECT_EQ(t.transducer_failed(), 0x01U);
}

TEST(PowerUpTest, TestLengthIsBoundedByWhatItsCounterHolds) {
    bcu::PowerUpTest t;
    t.configure(bcu::PowerUpTestConfig{100000U, kBad, kRestMax_Pa});
    EXPECT_EQ(t.test_ticks(), static_cast<uint32_t>(bcu::kTickRunMax));
}

TEST(DiscreteMatrixStable, AgreesWithTheSpectralRadiusOverRandomMatrices) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    int checked = 0, stable = 0;
    for (int k = 0; k < 20000; ++k) {
        const bcu::Mat2 m{u(rng), u(rng), u(rng), u(rng)};
        const std::complex<double> tr = double(m.a11) + double(m.a22);
        const std::complex<double> det = double(m.a11) * m.a22 - double(m.a12) * m.a21;
        const std::complex<double> disc = std::sqrt(tr * tr - 4.0 * det);
        const double rho = std::max(std::abs((tr + disc) / 2.0), std::abs((tr - disc) / 2.0));
        if (std::fabs(rho - 1.0) < 1e-3) continue;   // on the boundary float rounding decides
        ++checked;
        stable += rho < 1.0 ? 1 : 0;
        ASSERT_EQ(bcu::discrete_matrix_stable(m), rho < 1.0) << m.a11 << " " << m.a12 << " " << m.a21 << " " << m.a22;
    }
    EXPECT_GT(stable, 1000);
    EXPECT_GT(checked - stable, 1000);
    EXPECT_FALSE(bcu::discrete_matrix_stable(bcu::Mat2{std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.5f}));
    EXPECT_FALSE(bcu::discrete_matrix_stable(bcu::Mat2{0.5f, std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.5f}));
}

}  // namespace
