// The Q31.32 Real of the fixed-point build (common/fixed_real.hpp) against exact references: __int128 products
// and quotients rounded half away from zero, saturation at the symmetric range with the counter, the IEEE
// binary32 codec of the HAL boundary against the compiler's own conversions. Built in every preset (the type
// is plain integer code); the firmware uses it as Real only under BCU_NUMERIC=fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/fixed_real.hpp"

namespace {

using bcu::fixed::Real64;
using bcu::fixed::kFracBits64;
using bcu::fixed::kRaw64Max;
using I128 = __int128;

uint64_t g_state = 0x9E3779B97F4A7C15ULL;
uint64_t next_u64() {
    g_state ^= g_state << 13U;
    g_state ^= g_state >> 7U;
    g_state ^= g_state << 17U;
    return g_state;
}
// Magnitudes spread over every scale: a random value shifted right by a random count.
int64_t sample() {
    const uint64_t v = next_u64() >> (next_u64() % 64U);
    const int64_t m = static_cast<int64_t>(v >> 1U);
    return ((next_u64() & 1U) != 0U) ? -m : m;
}

I128 round_div(const I128 n, const I128 d) {
    const bool neg = (n < 0) != (d < 0);
    const I128 un = (n < 0) ? -n : n;
    const I128 ud = (d < 0) ? -d : d;
    const I128 q = (un + (ud / 2)) / ud;
    return neg ? -q : q;
}

I128 saturate(const I128 v) {
    if (v > kRaw64Max) {
        return kRaw64Max;
    }
    return (v < -static_cast<I128>(kRaw64Max)) ? -static_cast<I128>(kRaw64Max) : v;
}

constexpr I128 kOne = static_cast<I128>(1) << kFracBits64;

TEST(FixedReal, AddSubExactOrSaturatedAndCounted) {
    for (int i = 0; i < 20000; ++i) {
        const int64_t a = sample();
        const int64_t b = sample();
        const I128 exact = static_cast<I128>(a) + b;
        bcu::fixed::reset_saturation_count();
        const Real64 s = Real64::from_raw(a) + Real64::from_raw(b);
        ASSERT_EQ(static_cast<I128>(s.raw()), saturate(exact)) << a << " + " << b;
        ASSERT_EQ(bcu::fixed::saturation_count(), (saturate(exact) != exact) ? 1U : 0U);
        const Real64 d = Real64::from_raw(a) - Real64::from_raw(b);
        ASSERT_EQ(static_cast<I128>(d.raw()), saturate(static_cast<I128>(a) - b));
    }
}

TEST(FixedReal, MultiplyIsTheExactProductRoundedOnce) {
    for (int i = 0; i < 20000; ++i) {
        const int64_t a = sample();
        const int64_t b = sample();
        const I128 p = static_cast<I128>(a) * b;
        const bool neg = p < 0;
        const unsigned __int128 up = static_cast<unsigned __int128>(neg ? -p : p);
        const unsigned __int128 q = (up + (static_cast<unsigned __int128>(1) << (kFracBits64 - 1))) >> kFracBits64;
        const I128 expect = saturate(q > static_cast<unsigned __int128>(kRaw64Max) ? (neg ? -(kOne << 64) : (kOne << 64))
                                                                               : (neg ? -static_cast<I128>(q) : static_cast<I128>(q)));
        bcu::fixed::reset_saturation_count();
        const Real64 r = Real64::from_raw(a) * Real64::from_raw(b);
        ASSERT_EQ(static_cast<I128>(r.raw()), expect) << a << " * " << b;
        ASSERT_EQ(bcu::fixed::saturation_count(), (std::abs(static_cast<double>(expect)) >= 9.2e18) ? 1U : 0U);
    }
}

TEST(FixedReal, DivideIsTheExactQuotientRoundedOnce) {
    for (int i = 0; i < 200000; ++i) {
        const int64_t a = sample();
        int64_t b = sample();
        b = (b == 0) ? 1 : b;
        const I128 expect = saturate(round_div(static_cast<I128>(a) * kOne, b));
        const Real64 r = Real64::from_raw(a) / Real64::from_raw(b);
        ASSERT_EQ(static_cast<I128>(r.raw()), expect) << a << " / " << b;
    }
    bcu::fixed::reset_saturation_count();
    EXPECT_EQ((Real64(3) / Real64(0)).raw(), kRaw64Max);
    EXPECT_EQ((Real64(-3) / Real64(0)).raw(), -kRaw64Max);
    EXPECT_EQ((Real64(0) / Real64(0)).raw(), 0);
    EXPECT_EQ(bcu::fixed::saturation_count(), 3U);
}

TEST(FixedReal, WideDivisionOn32BitDivisionsIsExact) {
    for (int i = 0; i < 200000; ++i) {
        const uint64_t n = next_u64() >> (next_u64() % 64U);
        uint64_t d = next_u64() >> (next_u64() % 64U);
        d = (d == 0U) ? 1U : d;
        uint64_t rest = 0U;
        const uint64_t q = bcu::fixed::wide::udivmod64(n, d, rest);
        ASSERT_EQ(q, n / d) << n << " / " << d;
        ASSERT_EQ(rest, n % d) << n << " % " << d;
    }
}

TEST(FixedReal, ConstantsFoldFromFloatLiterals) {
    constexpr Real64 half = 0.5f;
    static_assert(half.raw() == (static_cast<int64_t>(1) << (kFracBits64 - 1)), "0.5f is exact");
    constexpr Real64 big = 1.0e10f;   // beyond the range: folds to the range end
    static_assert(big.raw() == kRaw64Max, "a constant beyond the range folds to its end");
    EXPECT_EQ(Real64(-2.25f).raw(), -(static_cast<int64_t>(9) << (kFracBits64 - 2)));
}

TEST(FixedReal, IntegerConversionsTruncateTowardZeroAndSaturate) {
    EXPECT_EQ(static_cast<int32_t>(Real64(-2.75f)), -2);
    EXPECT_EQ(static_cast<uint32_t>(Real64(7.9f)), 7U);
    bcu::fixed::reset_saturation_count();
    EXPECT_EQ(static_cast<uint32_t>(Real64(-1.0f)), 0U);
    EXPECT_EQ(static_cast<uint8_t>(Real64(300)), 255U);
    EXPECT_EQ(bcu::fixed::saturation_count(), 2U);
    EXPECT_EQ(Real64(static_cast<uint32_t>(123456U)).raw(), static_cast<int64_t>(123456) << kFracBits64);
}

TEST(FixedReal, Binary32CodecMatchesTheCompilersConversions) {
    for (int i = 0; i < 20000; ++i) {
        uint32_t bits = static_cast<uint32_t>(next_u64());
        float f = 0.0f;
        std::memcpy(&f, &bits, sizeof(f));
        if (!std::isfinite(f) || std::fabs(f) >= 2.0e9f) {
            continue;
        }
        const Real64 r = Real64::from_ieee_bits(bits);
        const long double exact = std::ldexp(static_cast<long double>(f), kFracBits64);
        ASSERT_LE(std::fabs(static_cast<long double>(r.raw()) - exact), 0.5L) << f;
        // Back to binary32: the float nearest the raw value (ties to even), as the compiler converts.
        const float back = static_cast<float>(std::ldexp(static_cast<long double>(r.raw()), -kFracBits64));
        ASSERT_EQ(static_cast<float>(r), back) << f;
    }
    bcu::fixed::reset_saturation_count();
    EXPECT_EQ(Real64::from_ieee_bits(0x7FC00000U).raw(), 0);           // NaN: 0, counted
    EXPECT_EQ(Real64::from_ieee_bits(0xFF800000U).raw(), -kRaw64Max);  // -Inf: the range end, counted
    EXPECT_EQ(bcu::fixed::saturation_count(), 2U);
}

}  // namespace
