// exp_fma must give std::exp's bits (glibc's FMA exp, which this machine's libm selects): the wheel's friction
// evaluation calls it instead of std::exp, and every trace depends on those bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "plant/exp_fma.hpp"

namespace {

uint64_t bits_of(double x) {
    uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

// Count of x in [lo, hi] (uniform, `count` draws) where exp_fma(x) and std::exp(x) differ in any bit.
[[gnu::target("fma")]] int mismatches(double lo, double hi, int count, uint32_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    int bad = 0;
    for (int i = 0; i < count; ++i) {
        const double x = u(rng);
        bad += bits_of(sim::exp_fma(x)) != bits_of(std::exp(x)) ? 1 : 0;
    }
    return bad;
}

[[gnu::target("fma")]] double exp_fma_of(double x) { return sim::exp_fma(x); }

TEST(ExpFma, BitEqualToStdExpOverTheFrictionRange) {
    if (!sim::cpu_has_fma()) {
        GTEST_SKIP() << "CPU without FMA: the wheel uses std::exp";
    }
    // The friction curves' arguments -c2 |lambda| over the slips a wheel reaches, small arguments near free
    // rolling, and beyond the algorithm's fast range on both sides.
    EXPECT_EQ(mismatches(-250.0, 0.0, 2000000, 1U), 0);
    EXPECT_EQ(mismatches(-1e-3, 0.0, 500000, 2U), 0);
    EXPECT_EQ(mismatches(-1e-12, 1e-12, 200000, 3U), 0);
    EXPECT_EQ(mismatches(-700.0, 700.0, 500000, 4U), 0);
}

TEST(ExpFma, SpecialArgumentsGoToStdExp) {
    if (!sim::cpu_has_fma()) {
        GTEST_SKIP() << "CPU without FMA";
    }
    for (const double x : {0.0, -0.0, 1e-300, -1e-20, -745.2, -800.0, 710.0, 720.0, HUGE_VAL, -HUGE_VAL}) {
        EXPECT_EQ(bits_of(exp_fma_of(x)), bits_of(std::exp(x))) << x;
    }
    EXPECT_TRUE(std::isnan(exp_fma_of(NAN)));
}

}  // namespace
