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

inline int64_t saturated(const bool negative) {
    note_saturation();
    return negative ? kRaw64Min : kRaw64Max;
}

// a + b saturated: the wrapped unsigned sum overflowed when both inputs share a sign the sum lacks.
constexpr int64_t add(const int64_t a, const int64_t b) {
    const uint64_t s = static_cast<uint64_t>(a) + static_cast<uint64_t>(b);
    const bool a_neg = a < 0;
    const bool s_neg = (s >> 63U) != 0U;
    if ((a_neg == (b < 0)) && (a_neg != s_neg)) {
        return saturated(a_neg);
    }
    if (s == (static_cast<uint64_t>(1) << 63U)) {
        return saturated(true);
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

// The 128-bit product hi:lo of two magnitudes from four 32x32 -> 64 partial products (no __int128 on the M3).
constexpr uint64_t kLow32 = 0xFFFFFFFFULL;
constexpr uint64_t product_hi(const uint64_t a, const uint64_t b, uint64_t& lo) {
    const uint64_t ll = (a & kLow32) * (b & kLow32);
    const uint64_t lh = (a & kLow32) * (b >> 32U);
    const uint64_t hl = (a >> 32U) * (b & kLow32);
    const uint64_t mid = (ll >> 32U) + (lh & kLow32) + (hl & kLow32);
    lo = (mid << 32U) | (ll & kLow32);
    return ((a >> 32U) * (b >> 32U)) + (lh >> 32U) + (hl >> 32U) + (mid >> 32U);
}

// (a * b) / 2^F rounded half away from zero (on the magnitudes), saturated.
constexpr int64_t mul(const int64_t a, const int64_t b) {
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

// (u1 * 2^32 + u0) / v for u1 < v, with the rest: two 16-bit digit steps on 32-bit divisions (the Cortex-M3's
// UDIV), each digit estimate corrected at most twice (Hacker's Delight, divlu).
constexpr uint32_t divlu(const uint32_t u1, const uint32_t u0, const uint32_t v_in, uint32_t& rest) {
    constexpr uint32_t kB = 65536U;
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
constexpr uint64_t udivmod64(const uint64_t n, const uint64_t d, uint64_t& rest) {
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
constexpr uint64_t fraction_of(const uint64_t r, const uint64_t d, bool& round_up) {
    constexpr uint32_t kF = static_cast<uint32_t>(kFracBits64);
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
__attribute__((noinline)) constexpr int64_t div(const int64_t a, const int64_t b) {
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
    constexpr uint32_t kF = static_cast<uint32_t>(kFracBits64);
    if ((whole >> (63U - kF)) != 0U) {
        return saturated(negative);
    }
    bool round_up = false;
    const uint64_t frac = fraction_of(rest, ub, round_up);
    const uint64_t q = (whole << kF) + frac + (round_up ? 1U : 0U);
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
