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

// The division and the product as they were before the digit-step algorithms (three 64/32 divisions, each normalising again): the
// new one must give the same bits and the same saturation counts.
namespace previous {

using bcu::fixed::wide::kLow32;
using bcu::fixed::wide::magnitude;
using bcu::fixed::wide::saturated;
using bcu::fixed::wide::with_sign;
using bcu::fixed::note_saturation;
using bcu::fixed::kFracBits64;

uint64_t product_hi(const uint64_t a, const uint64_t b, uint64_t& lo) {
    const uint64_t ll = (a & kLow32) * (b & kLow32);
    const uint64_t lh = (a & kLow32) * (b >> 32U);
    const uint64_t hl = (a >> 32U) * (b & kLow32);
    const uint64_t mid = (ll >> 32U) + (lh & kLow32) + (hl & kLow32);
    lo = (mid << 32U) | (ll & kLow32);
    return ((a >> 32U) * (b >> 32U)) + (lh >> 32U) + (hl >> 32U) + (mid >> 32U);
}

// (u1 * 2^32 + u0) / v for u1 < v, with the rest: two 16-bit digit steps on 32-bit divisions (the Cortex-M3's
// UDIV), each digit estimate corrected at most twice (Hacker's Delight, divlu).
uint32_t divlu(const uint32_t u1, const uint32_t u0, const uint32_t v_in, uint32_t& rest) {
    uint32_t kB = 65536U;
    const uint32_t s = static_cast<uint32_t>(__builtin_clz(v_in));
    const uint32_t v = v_in << s;
    const uint32_t vn1 = v >> 16U;
    const uint32_t vn0 = v & 0xFFFFU;
    const uint32_t un32 = (s == 0U) ? u1 : ((u1 << s) | (u0 >> (32U - s)));
    const uint32_t un10 = u0 << s;
    const uint32_t un[2] = {un10 >> 16U, un10 & 0xFFFFU};
    uint32_t top = un32;
    uint32_t q = 0U;
    for (const uint32_t digit : un) {
        uint32_t qd = top / vn1;
        uint32_t rhat = top - (qd * vn1);
        for (uint32_t k = 0U; (k < 2U) && (rhat < kB) && ((qd >= kB) || ((qd * vn0) > ((kB * rhat) + digit))); ++k) {
            --qd;
            rhat += vn1;
        }
        q = (q * kB) + qd;
        top = ((top * kB) + digit) - (qd * v);
    }
    rest = top >> s;
    return q;
}

// n / d and n % d of 64-bit values (d != 0) on 32-bit divisions: libgcc's __udivmoddi4 is a bit loop on the M3.
uint64_t udivmod64(const uint64_t n, const uint64_t d, uint64_t& rest) {
    if ((d >> 32U) == 0U) {
        const uint32_t d32 = static_cast<uint32_t>(d);
        const uint32_t n_hi = static_cast<uint32_t>(n >> 32U);
        const uint32_t q_hi = n_hi / d32;
        uint32_t r = 0U;
        const uint32_t q_lo = divlu(n_hi - (q_hi * d32), static_cast<uint32_t>(n), d32, r);
        rest = r;
        return (static_cast<uint64_t>(q_hi) << 32U) | q_lo;
    }
    // d >= 2^32: the quotient has 32 bits; estimated from the normalised top digit of d, at most one low.
    const uint32_t s = static_cast<uint32_t>(__builtin_clzll(d));
    const uint32_t v1 = static_cast<uint32_t>((d << s) >> 32U);
    const uint64_t half = n >> 1U;
    uint32_t r = 0U;
    const uint32_t q1 = divlu(static_cast<uint32_t>(half >> 32U), static_cast<uint32_t>(half), v1, r);
    uint64_t q = (static_cast<uint64_t>(q1) << s) >> 31U;
    q = (q != 0U) ? (q - 1U) : q;
    uint64_t rem = n - (q * d);
    if (rem >= d) {
        ++q;
        rem -= d;
    }
    rest = rem;
    return q;
}

// The F fraction bits of r / d for r < d (r * 2^F / d), and whether the rest is at least half of d.
// One 64-bit division when r * 2^F fits; else (d >= 2^(64-F)) one step of Knuth's algorithm D with 32-bit
// digits: d normalised (top bit set), the quotient digit estimated from the divisor's top digit (never low,
// at most 2 high) and corrected against the exact 128-bit remainder.
uint64_t fraction_of(const uint64_t r, const uint64_t d, bool& round_up) {
    uint32_t kF = static_cast<uint32_t>(kFracBits64);
    if ((r >> (64U - kF)) == 0U) {
        uint64_t rest = 0U;
        const uint64_t q = udivmod64(r << kF, d, rest);
        round_up = rest >= (d - rest);
        return q;
    }
    const uint32_t norm = static_cast<uint32_t>(__builtin_clzll(d));
    const uint64_t dn = d << norm;
    const uint64_t rn = r << norm;   // < dn
    // Numerator rn * 2^F as hi:lo; digit estimate rn * 2^(F-32) / top digit of dn.
    const uint64_t n_hi = rn >> (64U - kF);
    const uint64_t n_lo = rn << kF;
    uint64_t unused = 0U;
    uint64_t q = udivmod64(rn, dn >> 32U, unused);
    q = (q >> kF) != 0U ? ((static_cast<uint64_t>(1) << kF) - 1U) : q;
    uint64_t p_lo = 0U;
    uint64_t p_hi = product_hi(q, dn, p_lo);
    // While q * dn exceeds the numerator, step q down (at most twice).
    for (uint32_t i = 0U; (i < 3U) && ((p_hi > n_hi) || ((p_hi == n_hi) && (p_lo > n_lo))); ++i) {
        --q;
        p_hi -= (p_lo < dn) ? 1U : 0U;
        p_lo -= dn;
    }
    const uint64_t rest = n_lo - p_lo;   // < dn: the high words agree
    round_up = rest >= (dn - rest);
    return q;
}

// (a * 2^F) / b rounded half away from zero, saturated; b = 0 saturates by the sign of a (0 / 0 gives 0).
// Out of line where it runs (one copy in flash, not one per division of the firmware).
int64_t div(const int64_t a, const int64_t b) {
    const bool negative = (a < 0) != (b < 0);
    if (b == 0) {
        if (a == 0) {
            note_saturation();
            return 0;
        }
        return saturated(a < 0);
    }
    const uint64_t ua = magnitude(a);
    const uint64_t ub = magnitude(b);
    uint64_t rest = 0U;
    const uint64_t whole = udivmod64(ua, ub, rest);
    uint32_t kF = static_cast<uint32_t>(kFracBits64);
    if ((whole >> (63U - kF)) != 0U) {
        return saturated(negative);
    }
    bool round_up = false;
    const uint64_t frac = fraction_of(rest, ub, round_up);
    const uint64_t q = (whole << kF) + frac + (round_up ? 1U : 0U);
    return with_sign(q, negative);
}

// The product as it was before the one-digit path and the low-to-high accumulation.
int64_t mul(const int64_t a, const int64_t b) {
    const bool negative = (a < 0) != (b < 0);
    uint64_t lo = 0U;
    uint64_t hi = product_hi(magnitude(a), magnitude(b), lo);
    constexpr uint64_t kHalf = static_cast<uint64_t>(1) << static_cast<uint32_t>(kFracBits64 - 1);
    const uint64_t lo_r = lo + kHalf;
    hi += (lo_r < lo) ? 1U : 0U;
    if ((hi >> static_cast<uint32_t>(kFracBits64 - 1)) != 0U) {
        return saturated(negative);
    }
    const uint64_t q = (hi << static_cast<uint32_t>(64 - kFracBits64)) | (lo_r >> static_cast<uint32_t>(kFracBits64));
    return with_sign(q, negative);
}

}  // namespace previous


TEST(FixedReal, AddSubExactOrSaturatedAndCounted) {
    for (int i = 0; i < 400000; ++i) {
        const int64_t near = static_cast<int64_t>(next_u64() % (1ULL << 34U)) - (int64_t{1} << 33);   // sums by -2^63
        const int64_t a = ((i & 1) != 0) ? sample() : (-(int64_t{1} << 62) + near);
        const int64_t b = ((i & 1) != 0) ? sample() : (-(int64_t{1} << 62) - (next_u64() % (1ULL << 33U)));
        const I128 exact = static_cast<I128>(a) + b;
        bcu::fixed::reset_saturation_count();
        const Real64 s = Real64::from_raw(a) + Real64::from_raw(b);
        ASSERT_EQ(static_cast<I128>(s.raw()), saturate(exact)) << a << " + " << b;
        ASSERT_EQ(bcu::fixed::saturation_count(), (saturate(exact) != exact) ? 1U : 0U);
        const Real64 d = Real64::from_raw(a) - Real64::from_raw(b);
        ASSERT_EQ(static_cast<I128>(d.raw()), saturate(static_cast<I128>(a) - b));
    }
    bcu::fixed::reset_saturation_count();   // -2^63 exactly: in the wrapped range, not a value
    EXPECT_EQ((Real64::from_raw(-(int64_t{1} << 62)) + Real64::from_raw(-(int64_t{1} << 62))).raw(), -kRaw64Max);
    EXPECT_EQ(bcu::fixed::saturation_count(), 1U);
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

// A value of the firmware's scales: a 1- to 63-bit magnitude with a random sign.
int64_t scaled_sample() {
    const uint32_t bits = 1U + static_cast<uint32_t>(next_u64() % 63U);
    const int64_t m = static_cast<int64_t>(next_u64() >> (64U - bits));
    return ((next_u64() & 1U) != 0U) ? -m : m;
}

void expect_same_division(const int64_t a, const int64_t b) {
    bcu::fixed::reset_saturation_count();
    const int64_t was = previous::div(a, b);
    const uint32_t was_count = bcu::fixed::saturation_count();
    bcu::fixed::reset_saturation_count();
    const int64_t now = (Real64::from_raw(a) / Real64::from_raw(b)).raw();
    ASSERT_EQ(now, was) << a << " / " << b;
    ASSERT_EQ(bcu::fixed::saturation_count(), was_count) << a << " / " << b;
}

TEST(FixedReal, DigitStepDivisionGivesThePreviousBitsAndCounts) {
    for (int i = 0; i < 400000; ++i) {
        expect_same_division(scaled_sample(), scaled_sample());
        expect_same_division(sample(), sample());
    }
    // The edges of the digit steps: divisors at the digit boundary and at 2^k - 1, numerators whose quotient
    // lies at the saturation threshold or rounds up across it, zero and the range ends.
    const int64_t edges[] = {0, 1, 2, 3, 0x7FFFFFFFLL, 0x80000000LL, 0xFFFFFFFFLL, 0x100000000LL, 0x100000001LL,
                             0x180000000LL, 0xFFFFFFFFFFFFLL, 0x7FFFFFFF00000000LL, 0x7FFFFFFF80000000LL,
                             0x7FFFFFFFFFFFFFFFLL, 0x4000000000000000LL, 0x3FFFFFFFFFFFFFFFLL};
    for (const int64_t a : edges) {
        for (const int64_t b : edges) {
            for (const int64_t sa : {int64_t{1}, int64_t{-1}}) {
                for (const int64_t db : {int64_t{-1}, int64_t{0}, int64_t{1}}) {
                    const int64_t bd = (b == kRaw64Max) ? (b - (db * db)) : (b + db);   // within the range
                    expect_same_division(sa * a, bd);
                    expect_same_division(sa * (a - 1), -bd);
                }
            }
        }
    }
    // Quotients at the saturation threshold 2^63 and half an LSB below it: b * 2^31 (+- a few) over b.
    for (int i = 0; i < 100000; ++i) {
        const int64_t b = (scaled_sample() >> 31) | 1;
        const int64_t a = (b * (int64_t{1} << 31)) + static_cast<int64_t>(next_u64() % 5U) - 2;
        expect_same_division(a, b);
        expect_same_division(-a, b);
    }
}

void expect_same_product(const int64_t a, const int64_t b) {
    bcu::fixed::reset_saturation_count();
    const int64_t was = previous::mul(a, b);
    const uint32_t was_count = bcu::fixed::saturation_count();
    bcu::fixed::reset_saturation_count();
    const int64_t now = (Real64::from_raw(a) * Real64::from_raw(b)).raw();
    ASSERT_EQ(now, was) << a << " * " << b;
    ASSERT_EQ(bcu::fixed::saturation_count(), was_count) << a << " * " << b;
}

// Both paths (a factor below 1 is one digit), products at the saturation threshold and the range ends.
TEST(FixedReal, DigitProductGivesThePreviousBitsAndCounts) {
    for (int i = 0; i < 400000; ++i) {
        expect_same_product(scaled_sample(), scaled_sample());
        expect_same_product(sample(), sample());
        const int64_t b = (scaled_sample() >> 1) | 1;   // a * b near 2^63 * 2^32: a = 2^94 / b (+- a few)
        const int64_t a = static_cast<int64_t>((static_cast<I128>(1) << 94) / b) + (static_cast<int64_t>(next_u64() % 5U) - 2);
        if ((a > 0) && (a <= kRaw64Max)) {
            expect_same_product(a, b);
            expect_same_product(-a, b);
        }
    }
    const int64_t edges[] = {0, 1, 0x7FFFFFFFLL, 0x80000000LL, 0xFFFFFFFFLL, 0x100000000LL, 0x100000001LL,
                             0xB504F333F9DE6484LL >> 1, 0x7FFFFFFFFFFFFFFFLL};
    for (const int64_t a : edges) {
        for (const int64_t b : edges) {
            expect_same_product(a, b);
            expect_same_product(-a, b);
            expect_same_product(a, -b);
        }
    }
}

// The digit steps alone against __int128, including the estimate's clamp at B - 1 (top digits equal), which a
// division reaches only when a rest lies within 2^-32 of the divisor.
TEST(FixedReal, DigitStepsAreExact) {
    using U128 = unsigned __int128;
    for (int i = 0; i < 200000; ++i) {
        const uint32_t v = static_cast<uint32_t>(next_u64()) | 0x80000000U;
        const uint32_t u1 = static_cast<uint32_t>(next_u64() % v);
        const uint32_t u0 = ((i & 1) != 0) ? static_cast<uint32_t>(next_u64()) : 0U;
        uint32_t r32 = 0U;
        const uint64_t n = (static_cast<uint64_t>(u1) << 32U) | u0;
        ASSERT_EQ(bcu::fixed::wide::div_2by1(u1, u0, v, r32), n / v) << n << " / " << v;
        ASSERT_EQ(r32, n % v);
        const uint64_t dn = next_u64() | (static_cast<uint64_t>(1) << 63U);
        uint64_t x21 = next_u64() % dn;
        if ((i % 4) < 2) {   // top digits equal, x21 < dn
            x21 = (dn & ~0xFFFFFFFFULL) | (next_u64() % ((dn & 0xFFFFFFFFULL) + 1U));
            x21 = (x21 >= dn) ? (dn - 1U) : x21;
        }
        const uint32_t x0 = ((i & 1) != 0) ? static_cast<uint32_t>(next_u64()) : 0U;
        const U128 x = (static_cast<U128>(x21) << 32U) | x0;
        uint64_t rest = 0U;
        ASSERT_EQ(bcu::fixed::wide::div_3by2(x21, x0, dn, rest), static_cast<uint64_t>(x / dn)) << x21 << " " << dn;
        ASSERT_EQ(rest, static_cast<uint64_t>(x % dn));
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
