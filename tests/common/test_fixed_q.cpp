// Saturating Q-format arithmetic (common/fixed_q.hpp) against long-double references: sampled inputs within 0.5 LSB
// (one rounding of the exact result), saturation at both ends with the counter, half-away-from-zero ties,
// division by zero, sqrt exact on squares and within 1 LSB elsewhere, exp(-x) within 2 LSB of Q1.30.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>

#include "common/fixed_q.hpp"

namespace {

using bcu::fixed::Q;
namespace fx = bcu::fixed;

// long double (64-bit mantissa on x86-64) holds every product of two raws exactly.
using Ref = long double;

template <int32_t F>
Ref value(const Q<F> q) {
    return std::ldexp(static_cast<Ref>(q.raw()), -F);
}

// Deterministic raw samples spanning the whole int32 range, small values included (xorshift).
struct Sampler {
    uint64_t s = 0x9E3779B97F4A7C15ULL;
    int32_t next_raw() {
        s ^= s << 13U;
        s ^= s >> 7U;
        s ^= s << 17U;
        const int32_t bits = static_cast<int32_t>((s >> 40U) % 31U);  // magnitude 2^0 .. 2^31
        const int64_t mag = static_cast<int64_t>((s >> 8U) & ((1ULL << static_cast<uint32_t>(bits)) - 1U));
        const int64_t r = ((s & 1U) != 0U) ? -mag : mag;
        return static_cast<int32_t>(r < -fx::kRawMax ? -fx::kRawMax : r);
    }
};

constexpr int kSamples = 20000;

// The reference: the exact real result rounded half away from zero to R bits and clipped to the range.
int64_t expected_raw(const Ref exact, const int32_t r) {
    const Ref scaled = std::ldexp(exact, r);
    const Ref rounded = std::round(scaled);  // half away from zero, as the type
    const Ref top = static_cast<Ref>(fx::kRawMax);
    return static_cast<int64_t>(std::fmax(std::fmin(rounded, top), -top));
}

class FixedQ : public ::testing::Test {
protected:
    void SetUp() override { fx::reset_saturation_count(); }
};

TEST_F(FixedQ, ConstantsFromFloatLiteralsAreExactAndRoundHalfAwayFromZero) {
    static_assert(Q<16>::from_float(1.5f).raw() == 98304, "1.5 in Q15.16");
    static_assert(Q<0>::from_float(2.5f).raw() == 3, "tie rounds away from zero");
    static_assert(Q<0>::from_float(-2.5f).raw() == -3, "tie rounds away from zero (negative)");
    static_assert(Q<0>::from_float(2.49f).raw() == 2, "below the tie rounds down");
    static_assert(Q<29>::from_float(0.07f).raw() == 37580964, "slip set point 0.07 in Q2.29");
    static_assert(Q<0>::from_float(16777217.0f).raw() == 16777216, "exact to the float literal");
    static_assert(Q<31>::from_float(-0.999999f).raw() < 0, "Q0.31 holds negative fractions");
    EXPECT_EQ(fx::saturation_count(), 0U);
    // Out of range at run time saturates and counts (in a constant expression it does not compile).
    volatile float big = 1.0e6f;
    EXPECT_EQ(Q<16>::from_float(big).raw(), fx::kRawMax);
    EXPECT_EQ(Q<16>::from_float(-big).raw(), fx::kRawMin);
    EXPECT_EQ(Q<16>::from_float(std::nanf("")).raw(), 0);
    EXPECT_EQ(fx::saturation_count(), 3U);
}

TEST_F(FixedQ, RangeIsSymmetricAndRawIntMinSaturates) {
    EXPECT_EQ(Q<16>::min().raw(), -Q<16>::max().raw());
    EXPECT_EQ((-Q<16>::min()).raw(), fx::kRawMax);
    EXPECT_EQ(fx::abs_of(Q<16>::min()).raw(), fx::kRawMax);
    EXPECT_EQ(fx::saturation_count(), 0U);
    EXPECT_EQ(Q<16>::from_raw(INT32_MIN).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 1U);
}

TEST_F(FixedQ, FromIntSaturatesAtBothEndsAndCountsEachClip) {
    EXPECT_EQ(Q<16>::from_int(32767).raw(), 32767 * 65536);
    EXPECT_EQ(Q<16>::from_int(-32767).raw(), -32767 * 65536);
    EXPECT_EQ(fx::saturation_count(), 0U);
    EXPECT_EQ(Q<16>::from_int(32768).raw(), fx::kRawMax);
    EXPECT_EQ(fx::saturation_count(), 1U);
    EXPECT_EQ(Q<16>::from_int(-32768).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 2U);
    EXPECT_EQ(Q<0>::from_int(INT32_MIN).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 3U);
    EXPECT_EQ(Q<16>::from_int(-3).to_int(), -3);
    EXPECT_EQ(Q<1>::from_raw(5).to_int(), 3);    // 2.5 -> 3
    EXPECT_EQ(Q<1>::from_raw(-5).to_int(), -3);  // -2.5 -> -3
    EXPECT_EQ(Q<2>::from_raw(-5).to_int(), -1);  // -1.25 -> -1
}

TEST_F(FixedQ, AddAndSubOfMixedFormatsRoundOnceWithinHalfLsb) {
    Sampler s;
    for (int i = 0; i < kSamples; ++i) {
        const Q<20> a = Q<20>::from_raw(s.next_raw());
        const Q<8> b = Q<8>::from_raw(s.next_raw());
        EXPECT_EQ(fx::add<12>(a, b).raw(), expected_raw(value(a) + value(b), 12)) << value(a) << " + " << value(b);
        EXPECT_EQ(fx::sub<24>(a, b).raw(), expected_raw(value(a) - value(b), 24)) << value(a) << " - " << value(b);
        const Q<20> c = Q<20>::from_raw(s.next_raw());
        EXPECT_EQ((a + c).raw(), expected_raw(value(a) + value(c), 20));
        EXPECT_EQ((a - c).raw(), expected_raw(value(a) - value(c), 20));
    }
}

TEST_F(FixedQ, AddSaturatesAtBothEndsAndCounts) {
    const Q<16> big = Q<16>::from_int(30000);
    EXPECT_EQ((big + big).raw(), fx::kRawMax);
    EXPECT_EQ(fx::saturation_count(), 1U);
    EXPECT_EQ(((-big) - big).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 2U);
    EXPECT_EQ((Q<16>::max() + Q<16>::min()).raw(), 0);
    EXPECT_EQ((big - big).raw(), 0);
    EXPECT_EQ(fx::saturation_count(), 2U);
    // Widening into a format with fewer integer bits saturates.
    EXPECT_EQ(fx::add<30>(Q<16>::from_int(1), Q<16>::from_int(1)).raw(), fx::kRawMax);
    EXPECT_EQ(fx::saturation_count(), 3U);
}

TEST_F(FixedQ, MulOfMixedFormatsWithinHalfLsbAndSaturates) {
    Sampler s;
    for (int i = 0; i < kSamples; ++i) {
        const Q<29> slip = Q<29>::from_raw(s.next_raw());
        const Q<12> gain = Q<12>::from_raw(s.next_raw());
        const Ref exact = value(slip) * value(gain);
        EXPECT_EQ(fx::mul<16>(slip, gain).raw(), expected_raw(exact, 16)) << value(slip) << " * " << value(gain);
        EXPECT_EQ(fx::mul<31>(slip, gain).raw(), expected_raw(exact, 31));
    }
    fx::reset_saturation_count();
    EXPECT_EQ((Q<16>::from_int(300) * Q<16>::from_int(300)).raw(), fx::kRawMax);
    EXPECT_EQ((Q<16>::from_int(-300) * Q<16>::from_int(300)).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 2U);
}

TEST_F(FixedQ, MulTiesRoundHalfAwayFromZero) {
    const Q<1> half = Q<1>::from_raw(1);  // 0.5 * 0.5 = 0.25 is a tie between 0 and 0.5 in Q.1
    EXPECT_EQ((half * half).raw(), 1);
    EXPECT_EQ(((-half) * half).raw(), -1);
    const Q<2> three_q = Q<2>::from_raw(3);  // 0.75 * 0.5 = 0.375 is a tie between 0.25 and 0.5 in Q.2
    EXPECT_EQ(fx::mul<2>(three_q, half).raw(), 2);
    EXPECT_EQ(fx::mul<2>(-three_q, half).raw(), -2);
    EXPECT_EQ(fx::convert<0>(Q<4>::from_raw(24)).raw(), 2);    // 1.5 -> 2
    EXPECT_EQ(fx::convert<0>(Q<4>::from_raw(-24)).raw(), -2);  // -1.5 -> -2
    EXPECT_EQ(fx::convert<0>(Q<4>::from_raw(23)).raw(), 1);
    EXPECT_EQ(fx::saturation_count(), 0U);
}

TEST_F(FixedQ, DivOfMixedFormatsWithinHalfLsb) {
    Sampler s;
    for (int i = 0; i < kSamples; ++i) {
        const Q<16> a = Q<16>::from_raw(s.next_raw());
        const Q<24> b = Q<24>::from_raw(s.next_raw());
        if (b.raw() == 0) {
            continue;
        }
        const Ref exact = value(a) / value(b);
        EXPECT_EQ(fx::div<16>(a, b).raw(), expected_raw(exact, 16)) << value(a) << " / " << value(b);
        EXPECT_EQ(fx::div<4>(a, b).raw(), expected_raw(exact, 4));
        if (a.raw() != 0) {
            EXPECT_EQ(fx::div<30>(b, a).raw(), expected_raw(value(b) / value(a), 30));
        }
        // Alignment on the divisor's side (R - A + B < 0).
        const Q<30> c = Q<30>::from_raw(s.next_raw());
        const Q<2> d = Q<2>::from_raw(s.next_raw());
        if (d.raw() != 0) {
            EXPECT_EQ(fx::div<8>(c, d).raw(), expected_raw(value(c) / value(d), 8)) << value(c) << " / " << value(d);
        }
    }
}

TEST_F(FixedQ, DivTiesAndSaturation) {
    EXPECT_EQ(fx::div<0>(Q<0>::from_int(5), Q<0>::from_int(2)).raw(), 3);
    EXPECT_EQ(fx::div<0>(Q<0>::from_int(-5), Q<0>::from_int(2)).raw(), -3);
    EXPECT_EQ(fx::div<0>(Q<0>::from_int(5), Q<0>::from_int(-2)).raw(), -3);
    EXPECT_EQ(fx::div<0>(Q<0>::from_int(7), Q<0>::from_int(3)).raw(), 2);
    EXPECT_EQ(fx::saturation_count(), 0U);
    EXPECT_EQ((Q<16>::from_int(30000) / Q<16>::from_raw(1)).raw(), fx::kRawMax);
    EXPECT_EQ((Q<16>::from_int(-30000) / Q<16>::from_raw(1)).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 2U);
}

TEST_F(FixedQ, DivisionByZeroSaturatesBySignAndCounts) {
    const Q<16> zero{};
    EXPECT_EQ((Q<16>::from_int(3) / zero).raw(), fx::kRawMax);
    EXPECT_EQ(fx::saturation_count(), 1U);
    EXPECT_EQ((Q<16>::from_int(-3) / zero).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 2U);
    EXPECT_EQ((zero / zero).raw(), 0);
    EXPECT_EQ(fx::saturation_count(), 3U);
    EXPECT_EQ(fx::reciprocal<16>(zero).raw(), fx::kRawMax);
    EXPECT_EQ(fx::saturation_count(), 4U);
}

TEST_F(FixedQ, ReciprocalWithinHalfLsb) {
    Sampler s;
    for (int i = 0; i < kSamples; ++i) {
        const Q<16> x = Q<16>::from_raw(s.next_raw());
        if (x.raw() == 0) {
            continue;
        }
        EXPECT_EQ(fx::reciprocal<20>(x).raw(), expected_raw(1.0 / value(x), 20)) << value(x);
    }
    // 1 / tick: 0.007 s in Q0.31 -> 142.857 1/s in Q16.
    constexpr Q<31> kTick = Q<31>::from_float(0.007f);
    EXPECT_NEAR(static_cast<double>(value(fx::reciprocal<16>(kTick))), 1.0 / 0.007, 1.0 / 65536.0);
}

TEST_F(FixedQ, ConvertRoundsDownAndSaturatesUp) {
    Sampler s;
    for (int i = 0; i < kSamples; ++i) {
        const Q<24> x = Q<24>::from_raw(s.next_raw());
        EXPECT_EQ(fx::convert<9>(x).raw(), expected_raw(value(x), 9));
        EXPECT_EQ(fx::convert<30>(x).raw(), expected_raw(value(x), 30));
    }
    fx::reset_saturation_count();
    EXPECT_EQ(fx::convert<30>(Q<16>::from_int(2)).raw(), fx::kRawMax);
    EXPECT_EQ(fx::convert<30>(Q<16>::from_int(-2)).raw(), fx::kRawMin);
    EXPECT_EQ(fx::saturation_count(), 2U);
}

TEST_F(FixedQ, SqrtIsExactOnSquares) {
    for (int32_t k = 0; k <= 46340; ++k) {
        ASSERT_EQ(fx::sqrt<0>(Q<0>::from_raw(k * k)).raw(), k);
        // Q15.16 -> Q15.16: raw k^2 is (k / 256)^2 in value.
        ASSERT_EQ(fx::sqrt<16>(Q<16>::from_raw(k * k)).raw(), 256 * k);
    }
    EXPECT_EQ(fx::isqrt_floor_u64(UINT64_MAX), 4294967295U);
    EXPECT_EQ(fx::isqrt_round_u64(UINT64_MAX), 4294967296ULL);
    EXPECT_EQ(fx::saturation_count(), 0U);
}

TEST_F(FixedQ, SqrtWithinOneLsbElsewhereAndTotalOnBadInput) {
    Sampler s;
    for (int i = 0; i < kSamples; ++i) {
        const int32_t raw = s.next_raw();
        const Q<20> x = Q<20>::from_raw(raw < 0 ? -raw : raw);
        EXPECT_LE(std::fabs(fx::sqrt<20>(x).raw() - std::ldexp(std::sqrt(value(x)), 20)), 1.0L) << value(x);
        EXPECT_LE(std::fabs(fx::sqrt<12>(x).raw() - std::ldexp(std::sqrt(value(x)), 12)), 1.0L) << value(x);
    }
    EXPECT_EQ(fx::saturation_count(), 0U);
    EXPECT_EQ(fx::sqrt<16>(Q<16>::from_int(-1)).raw(), 0);
    EXPECT_EQ(fx::saturation_count(), 1U);
    EXPECT_EQ(fx::sqrt<31>(Q<30>::from_int(1)).raw(), fx::kRawMax);  // sqrt(1) = 1 is not in Q0.31
    EXPECT_EQ(fx::saturation_count(), 2U);
}

TEST_F(FixedQ, ExpNegWithinTwoLsbOfQ130) {
    Ref worst_lsb = 0.0L;
    for (int32_t i = 0; i <= 200000; ++i) {
        const Q<24> x = Q<24>::from_raw(i * 2683);  // 0 .. ~32 in irregular steps
        const Ref err = std::fabs(fx::exp_neg<30>(x).raw() - std::ldexp(std::exp(-value(x)), 30));
        worst_lsb = std::fmax(worst_lsb, err);
    }
    EXPECT_LE(worst_lsb, 2.0L);
    std::printf("exp_neg<30>: worst error %.2f LSB of Q1.30 over x in [0, 32]\n", static_cast<double>(worst_lsb));
    EXPECT_EQ(fx::exp_neg<30>(Q<24>{}).raw(), 1 << 30);
    EXPECT_EQ(fx::exp_neg<30>(Q<0>::from_int(1000000)).raw(), 0);
    // The NDI blend decay exp(-dt / tau) = exp(-0.35), within 1 LSB of Q1.14.
    EXPECT_NEAR(static_cast<double>(value(fx::exp_neg<14>(Q<29>::from_float(0.35f)))), std::exp(-0.35), 1.0 / 16384.0);
    EXPECT_EQ(fx::saturation_count(), 0U);
    EXPECT_EQ(fx::exp_neg<30>(Q<16>::from_int(-1)).raw(), 1 << 30);
    EXPECT_EQ(fx::saturation_count(), 1U);
}

TEST_F(FixedQ, ComparisonsAndHelpers) {
    const Q<16> a = Q<16>::from_int(2);
    const Q<16> b = Q<16>::from_int(-3);
    EXPECT_TRUE(b < a && a > b && a >= a && b <= b && a != b && a == Q<16>::from_float(2.0f));
    EXPECT_EQ(fx::min_of(a, b), b);
    EXPECT_EQ(fx::max_of(a, b), a);
    EXPECT_EQ(fx::abs_of(b).to_int(), 3);
    EXPECT_EQ(fx::clamp(Q<16>::from_int(9), b, a), a);
    EXPECT_EQ(fx::clamp(Q<16>::from_int(-9), b, a), b);
    EXPECT_EQ(fx::clamp(Q<16>{}, b, a), Q<16>{});
    EXPECT_EQ(fx::saturation_count(), 0U);
}

TEST_F(FixedQ, CounterCountsEachNoteAndResets) {
    for (int i = 0; i < 3; ++i) {
        fx::note_saturation();
    }
    EXPECT_EQ(fx::saturation_count(), 3U);
    fx::reset_saturation_count();
    EXPECT_EQ(fx::saturation_count(), 0U);
}

}  // namespace
