// The fixed-point Real of the BCU_NUMERIC=fixed build (common/real.hpp): a saturating signed Q31.32 number,
// value = raw / 2^32 with raw an int64_t. One format holds every signal of the parameter table at once (2e7 Pa
// beside 1e-4 of slip, gains spanning 1e6: firmware/common/FIXED_POINT.md, "Why one wide format"), so the
// float32 firmware runs on it unchanged in its source.
//
// Semantics (all integer; no floating-point operation runs except in constant expressions):
//  - Range symmetric, raw in [-(2^63 - 1), 2^63 - 1] (+-2.1e9, LSB 2.3e-10): INT64_MIN is never produced, so
//    negation is total. A result outside saturates and adds one to the saturation counter (fixed_q's counter:
//    fixed::saturation_count()), as do division by zero and a NaN or Inf decoded at the HAL boundary.
//  - + and - exact (or saturated). * and / formed exactly (96/128-bit intermediate from 32x32 partial
//    products: no __int128, which the Cortex-M3 lacks) and rounded once, half away from zero.
//  - Construction from a float literal is constexpr and exact to the literal (rounded half away from zero
//    below 2^-32): `Real x = 0.5f` folds at compile time; the M3 image gate shows no float code reaches run time.
//    Integers convert explicitly (static_cast<Real>(n) and static_cast<uint32_t>(x): truncation toward zero,
//    as float; saturated to the target range and counted).
//  - The HAL and link carry IEEE binary32: from_ieee_bits()/ieee_bits() convert with integer code only
//    (rounding to nearest, ties to even), so the host-fixed build and the Cortex-M3 give the same bits.
#ifndef BCU_COMMON_FIXED_REAL_HPP
#define BCU_COMMON_FIXED_REAL_HPP

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "common/fixed_q.hpp"

namespace bcu {
namespace fixed {

constexpr int64_t kRaw64Max = 9223372036854775807LL;
constexpr int64_t kRaw64Min = -kRaw64Max;
// 32 fractional bits (Q31.32): FIXED_POINT.md gives the measurements behind the choice (28 and 36 bits tried).
constexpr int32_t kFracBits64 = 32;

namespace wide {

// The saturated result, counted. It and add_edge() are the rare paths of the inlined operations: out of line,
// they keep each inlined multiply and add to its common path (flash, and registers for the caller).
__attribute__((noinline)) inline int64_t saturated(const bool negative) {
    note_saturation();
    return negative ? kRaw64Min : kRaw64Max;
}

// The rare sums of add(): an overflow saturates by the inputs' sign, -2^63 (in range, but not a value) to the
// negative end; the other sums within 2^32 of -2^63 are values.
__attribute__((noinline)) constexpr int64_t add_edge(const int64_t a, const uint64_t s, const bool overflow) {
    if (overflow) {
        return saturated(a < 0);
    }
    if (s == (static_cast<uint64_t>(1) << 63U)) {
        return saturated(true);
    }
    return static_cast<int64_t>(s);
}

// a + b saturated: the wrapped sum overflowed when it differs in sign from both inputs. One test of the top
// word sends the overflows and the sums near -2^63 to add_edge().
constexpr int64_t add(const int64_t a, const int64_t b) {
    const uint64_t s = static_cast<uint64_t>(a) + static_cast<uint64_t>(b);
    const bool overflow = (((static_cast<uint64_t>(a) ^ s) & (static_cast<uint64_t>(b) ^ s)) >> 63U) != 0U;
    if (overflow || ((s >> 32U) == 0x80000000U)) {
        return add_edge(a, s, overflow);
    }
    return static_cast<int64_t>(s);
}

constexpr uint64_t magnitude(const int64_t v) {
    return (v >= 0) ? static_cast<uint64_t>(v) : (static_cast<uint64_t>(-(v + 1)) + 1U);
}

constexpr int64_t with_sign(const uint64_t mag, const bool negative) {
    if (mag > static_cast<uint64_t>(kRaw64Max)) {
        return saturated(negative);
    }
    const int64_t m = static_cast<int64_t>(mag);
    return negative ? -m : m;
}

// The 32 x 32 -> 64 multiply (the Cortex-M3's UMULL).
constexpr uint64_t umul32(const uint32_t x, const uint32_t y) { return static_cast<uint64_t>(x) * y; }

constexpr uint64_t kLow32 = 0xFFFFFFFFULL;
constexpr uint64_t kHalf = static_cast<uint64_t>(1) << static_cast<uint32_t>(kFracBits64 - 1);

// (ua * ub + 2^31) / 2^32 for two magnitudes of two digits, accumulated from the four 32 x 32 -> 64 partial
// products low to high (each sum fits its 64 bits: UMLAL on the M3); 2^63 or more means the result saturates.
constexpr uint64_t product_rounded(const uint64_t ua, const uint64_t ub) {
    const uint32_t al = static_cast<uint32_t>(ua);
    const uint32_t ah = static_cast<uint32_t>(ua >> 32U);
    const uint32_t bl = static_cast<uint32_t>(ub);
    const uint32_t bh = static_cast<uint32_t>(ub >> 32U);
    const uint64_t low = umul32(al, bl) + kHalf;
    const uint64_t mid = umul32(al, bh) + (low >> 32U);
    const uint64_t mid2 = umul32(ah, bl) + (mid & kLow32);
    const uint64_t high = umul32(ah, bh) + (mid >> 32U) + (mid2 >> 32U);
    if ((high >> 31U) != 0U) {
        return static_cast<uint64_t>(1) << 63U;
    }
    return (high << 32U) | (mid2 & kLow32);
}

// (digit * other + 2^31) / 2^32 for a one-digit magnitude: two partial products, below 2^63 (no saturation).
constexpr uint64_t product_by_digit(const uint32_t digit, const uint64_t other) {
    const uint64_t low = umul32(digit, static_cast<uint32_t>(other)) + kHalf;
    return umul32(digit, static_cast<uint32_t>(other >> 32U)) + (low >> 32U);
}

// (a * b) / 2^F rounded half away from zero (on the magnitudes), saturated. A magnitude below 2^32 (|x| < 1:
// three products in four of the firmware's) is one digit (product_by_digit); each order has its own branch,
// so the inlined code moves no operand.
constexpr int64_t mul(const int64_t a, const int64_t b) {
    static_assert(kFracBits64 == 32, "the partial products drop exactly the low digit");
    const bool negative = (a < 0) != (b < 0);
    const uint64_t ua = magnitude(a);
    const uint64_t ub = magnitude(b);
    if ((ua >> 32U) == 0U) {
        const int64_t m = static_cast<int64_t>(product_by_digit(static_cast<uint32_t>(ua), ub));
        return negative ? -m : m;
    }
    if ((ub >> 32U) == 0U) {
        const int64_t m = static_cast<int64_t>(product_by_digit(static_cast<uint32_t>(ub), ua));
        return negative ? -m : m;
    }
    return with_sign(product_rounded(ua, ub), negative);
}

// Division: the quotient (a * 2^F) / b of the magnitudes in 32-bit digits (Knuth, TAOCP 4.3.1, algorithm D):
// the divisor normalised once (top bit set), each quotient digit from 32/32 divisions (the Cortex-M3's UDIV),
// corrected against the divisor's next digit, the rest kept normalised for the rounding.

// (u1 * 2^32 + u0) / v for a normalised v (top bit set) and u1 < v, with the rest: two 16-bit digit steps on
// 32-bit divisions, each digit estimate corrected at most twice (Hacker's Delight, divlu).
constexpr uint32_t div_2by1(const uint32_t u1, const uint32_t u0, const uint32_t v, uint32_t& rest) {
    constexpr uint32_t kB = 65536U;
    const uint32_t vn1 = v >> 16U;
    const uint32_t vn0 = v & 0xFFFFU;
    const uint32_t un[2] = {u0 >> 16U, u0 & 0xFFFFU};
    uint32_t top = u1;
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
    rest = top;
    return q;
}

// (x2 * 2^64 + x1 * 2^32 + x0) / dn for a normalised two-digit dn with x2:x1 < dn: the one quotient digit and
// the rest (< dn). The estimate from the top digit is never low and at most two high; the test against the
// second digit makes it exact (a two-digit divisor has no further digit).
constexpr uint32_t div_3by2(const uint64_t x21, const uint32_t x0, const uint64_t dn, uint64_t& rest) {
    const uint32_t x2 = static_cast<uint32_t>(x21 >> 32U);
    const uint32_t d1 = static_cast<uint32_t>(dn >> 32U);
    const uint64_t d0 = dn & kLow32;
    uint32_t q = 0xFFFFFFFFU;
    uint64_t rhat = x21 - (static_cast<uint64_t>(q) * d1);   // x2 == d1: the estimate B - 1
    if (x2 < d1) {
        uint32_t r32 = 0U;
        q = div_2by1(x2, static_cast<uint32_t>(x21), d1, r32);
        rhat = r32;
    }
    for (uint32_t k = 0U; (k < 2U) && ((rhat >> 32U) == 0U) && ((q * d0) > ((rhat << 32U) | x0)); ++k) {
        --q;
        rhat += d1;
    }
    rest = ((rhat << 32U) | x0) - (q * d0);   // exact modulo 2^64, and the rest is below dn
    return q;
}

// The quotient of n2:n1:0 (a magnitude times 2^32) by a divisor d below 2^32, rounded half away from zero;
// 2^63 when the quotient is at least that (the caller saturates). A numerator below 2^32 (n2 = 0) has its
// top quotient digit from one 32-bit division.
constexpr uint64_t quotient_by_digit(const uint32_t n2, const uint32_t n1, const uint32_t d) {
    constexpr uint64_t kOver = static_cast<uint64_t>(1) << 63U;
    if (n2 >= d) {
        return kOver;
    }
    const uint32_t s = static_cast<uint32_t>(__builtin_clz(d));
    const uint32_t v = d << s;
    uint32_t q1 = n1 / d;
    uint32_t r = (n1 - (q1 * d)) << s;
    if (n2 != 0U) {
        const uint32_t w2 = (s == 0U) ? n2 : ((n2 << s) | (n1 >> (32U - s)));
        q1 = div_2by1(w2, n1 << s, v, r);
    }
    if ((q1 >> 31U) != 0U) {
        return kOver;
    }
    const uint32_t q0 = div_2by1(r, 0U, v, r);
    const uint64_t q = (static_cast<uint64_t>(q1) << 32U) | q0;
    return q + ((r >= (v - r)) ? 1U : 0U);
}

// The same for a divisor of two digits (d >= 2^32): the numerator shifted by the divisor's normalisation
// into u3:u2:u1:0, two digit steps; a numerator below the divisor has the top digit 0 and needs one.
constexpr uint64_t quotient_by_two_digits(const uint64_t ua, const uint64_t d) {
    constexpr uint64_t kOver = static_cast<uint64_t>(1) << 63U;
    const uint32_t s = static_cast<uint32_t>(__builtin_clzll(d));
    const uint64_t dn = d << s;
    uint64_t r = ua << s;
    uint32_t q1 = 0U;
    if (ua >= d) {
        const uint64_t u3 = (s == 0U) ? 0U : (ua >> (64U - s));
        const uint64_t top = (u3 << 32U) | (r >> 32U);
        if (top >= dn) {
            return kOver;
        }
        q1 = div_3by2(top, static_cast<uint32_t>(r), dn, r);
        if ((q1 >> 31U) != 0U) {
            return kOver;
        }
    }
    const uint32_t q0 = div_3by2(r, 0U, dn, r);
    const uint64_t q = (static_cast<uint64_t>(q1) << 32U) | q0;
    return q + ((r >= (dn - r)) ? 1U : 0U);
}

// (a * 2^F) / b rounded half away from zero, saturated; b = 0 saturates by the sign of a (0 / 0 gives 0).
// Out of line where it runs (one copy in flash, not one per division of the firmware).
__attribute__((noinline)) constexpr int64_t div(const int64_t a, const int64_t b) {
    static_assert(kFracBits64 == 32, "the digit steps place the numerator's fraction one 32-bit digit up");
    if (b == 0) {
        if (a == 0) {
            note_saturation();
            return 0;
        }
        return saturated(a < 0);
    }
    const bool negative = (a < 0) != (b < 0);
    const uint64_t ua = magnitude(a);
    const uint64_t ub = magnitude(b);
    const uint64_t q = ((ub >> 32U) == 0U)
                           ? quotient_by_digit(static_cast<uint32_t>(ua >> 32U), static_cast<uint32_t>(ua),
                                               static_cast<uint32_t>(ub))
                           : quotient_by_two_digits(ua, ub);
    return with_sign(q, negative);
}


// IEEE binary32 bit pattern <-> raw, integer only (the HAL boundary).
int64_t from_ieee_bits(uint32_t bits);
uint32_t to_ieee_bits(int64_t raw);

// Truncation toward zero to an integer in [lo, hi], saturated and counted outside it.
constexpr int64_t to_integer(const int64_t raw, const int64_t lo, const int64_t hi) {
    const uint64_t whole = magnitude(raw) >> static_cast<uint32_t>(kFracBits64);
    const int64_t n = (raw < 0) ? -static_cast<int64_t>(whole) : static_cast<int64_t>(whole);
    if (n > hi) {
        note_saturation();
        return hi;
    }
    if (n < lo) {
        note_saturation();
        return lo;
    }
    return n;
}

// An integer times 2^32, saturated.
constexpr int64_t from_integer(const int64_t n) {
    constexpr int64_t kLimit = kRaw64Max >> static_cast<uint32_t>(kFracBits64);
    if ((n > kLimit) || (n < -kLimit)) {
        return saturated(n < 0);
    }
    return n * (static_cast<int64_t>(1) << static_cast<uint32_t>(kFracBits64));
}

// A float (compile-time constant) times 2^32, rounded half away from zero. Beyond the range it folds to the
// range end, uncounted (it is a constant: the firmware's clamp bounds of 1e10 become 2.1e9); NaN gives 0.
constexpr int64_t from_float(const float x) {
    const float scaled = x * static_cast<float>(static_cast<int64_t>(1) << static_cast<uint32_t>(kFracBits64));
    constexpr float kTop = 9223372036854775808.0f;
    if (scaled >= kTop) {
        return kRaw64Max;
    }
    if (scaled <= -kTop) {
        return kRaw64Min;
    }
    if (!(scaled == scaled)) {
        return 0;
    }
    const float mag = (scaled < 0.0f) ? -scaled : scaled;
    const int64_t whole = static_cast<int64_t>(mag);
    const int64_t rounded = ((mag - static_cast<float>(whole)) >= 0.5f) ? (whole + 1) : whole;
    return (scaled < 0.0f) ? -rounded : rounded;
}

}  // namespace wide

class Real64 {
public:
    constexpr Real64() = default;
    // Not explicit: float literals in the firmware ("0.5f") become Real constants at compile time (deviation D9).
    // cppcheck-suppress noExplicitConstructor ; deviation D9 (CODING_RULES.md)
    constexpr Real64(const float x) : raw_(wide::from_float(x)) {}  // NOLINT(google-explicit-constructor)
    template <typename T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
    constexpr explicit Real64(const T n) : raw_(wide::from_integer(static_cast<int64_t>(n))) {}

    static constexpr Real64 from_raw(const int64_t raw) {
        Real64 r;
        r.raw_ = (raw == (-kRaw64Max - 1)) ? wide::saturated(true) : raw;
        return r;
    }
    static Real64 from_ieee_bits(const uint32_t bits) { return from_raw(wide::from_ieee_bits(bits)); }
    constexpr int64_t raw() const { return raw_; }
    uint32_t ieee_bits() const { return wide::to_ieee_bits(raw_); }

    template <typename T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
    constexpr explicit operator T() const {
        constexpr int64_t kLo = static_cast<int64_t>(std::numeric_limits<T>::min());
        constexpr int64_t kHi = static_cast<int64_t>(std::numeric_limits<T>::max() >> (sizeof(T) == 8U ? 1U : 0U));
        return static_cast<T>(wide::to_integer(raw_, kLo, kHi));
    }

    // The nearest binary32 (integer code, as at the HAL), and that value widened: for the host tools and tests.
    explicit operator float() const {
        const uint32_t bits = ieee_bits();
        float f = 0.0f;
        std::memcpy(&f, &bits, sizeof(f));
        return f;
    }
    explicit operator double() const { return static_cast<double>(static_cast<float>(*this)); }

    constexpr Real64 operator-() const { return from_raw(-raw_); }
    constexpr Real64 operator+() const { return *this; }
    constexpr Real64& operator+=(const Real64 o) { raw_ = wide::add(raw_, o.raw_); return *this; }
    constexpr Real64& operator-=(const Real64 o) { raw_ = wide::add(raw_, -o.raw_); return *this; }
    constexpr Real64& operator*=(const Real64 o) { raw_ = wide::mul(raw_, o.raw_); return *this; }
    constexpr Real64& operator/=(const Real64 o) { raw_ = wide::div(raw_, o.raw_); return *this; }

    friend constexpr Real64 operator+(Real64 a, const Real64 b) { return a += b; }
    friend constexpr Real64 operator-(Real64 a, const Real64 b) { return a -= b; }
    friend constexpr Real64 operator*(Real64 a, const Real64 b) { return a *= b; }
    friend constexpr Real64 operator/(Real64 a, const Real64 b) { return a /= b; }
    friend constexpr bool operator==(const Real64 a, const Real64 b) { return a.raw_ == b.raw_; }
    friend constexpr bool operator!=(const Real64 a, const Real64 b) { return a.raw_ != b.raw_; }
    friend constexpr bool operator<(const Real64 a, const Real64 b) { return a.raw_ < b.raw_; }
    friend constexpr bool operator<=(const Real64 a, const Real64 b) { return a.raw_ <= b.raw_; }
    friend constexpr bool operator>(const Real64 a, const Real64 b) { return a.raw_ > b.raw_; }
    friend constexpr bool operator>=(const Real64 a, const Real64 b) { return a.raw_ >= b.raw_; }

private:
    int64_t raw_{0};
};

}  // namespace fixed
}  // namespace bcu

#endif  // BCU_COMMON_FIXED_REAL_HPP
