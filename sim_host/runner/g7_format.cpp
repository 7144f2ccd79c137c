#include "runner/g7_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sim {

namespace {

using u128 = unsigned __int128;

constexpr int kDigits = 7;
constexpr uint64_t kLow = 1000000U;     // 10^(kDigits - 1)
constexpr uint64_t kHigh = 10000000U;   // 10^kDigits
constexpr int kMaxPow = 22;             // 10^22 < 2^74: m 10^k stays below 2^127 for m < 2^53
constexpr double kPow10[] = {1e-16, 1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6,
                             1e-5,  1e-4,  1e-3,  1e-2,  1e-1,  1e0,   1e1,   1e2,  1e3,  1e4,  1e5,
                             1e6,   1e7,   1e8,   1e9,   1e10,  1e11,  1e12,  1e13, 1e14, 1e15};   // kPow10[k+16] = 10^k

constexpr uint64_t kPow10U64[20] = {1ULL,
                                    10ULL,
                                    100ULL,
                                    1000ULL,
                                    10000ULL,
                                    100000ULL,
                                    1000000ULL,
                                    10000000ULL,
                                    100000000ULL,
                                    1000000000ULL,
                                    10000000000ULL,
                                    100000000000ULL,
                                    1000000000000ULL,
                                    10000000000000ULL,
                                    100000000000000ULL,
                                    1000000000000000ULL,
                                    10000000000000000ULL,
                                    100000000000000000ULL,
                                    1000000000000000000ULL,
                                    10000000000000000000ULL};

u128 pow10(int k) {
    static const auto table = [] {
        struct T {
            u128 p[kMaxPow + 1];
        } t{};
        t.p[0] = 1U;
        for (int i = 1; i <= kMaxPow; ++i) {
            t.p[i] = t.p[i - 1] * 10U;
        }
        return t;
    }();
    return table.p[k];
}

// round_half_even(a / 2^s), 0 < s < 128, by shifts (the common case: no 128-bit division).
uint64_t shift_round(u128 a, int s) {
    const u128 q = a >> s;
    const u128 r = a & ((static_cast<u128>(1) << s) - 1U);
    const u128 half = static_cast<u128>(1) << (s - 1);
    const bool up = r > half || (r == half && (q & 1U) != 0U);
    return static_cast<uint64_t>(q + (up ? 1U : 0U));
}

// q = round_half_even(num / den) for den > 0.
uint64_t div_round(u128 num, u128 den) {
    const u128 q = num / den;
    const u128 r = num - q * den;
    const u128 twice = r * 2U;
    const bool up = twice > den || (twice == den && (q & 1U) != 0U);
    return static_cast<uint64_t>(q + (up ? 1U : 0U));
}

// The nearest integer to m 2^e 10^k, in exact arithmetic; false when it does not fit 128 bits.
bool scaled(uint64_t m, int e, int k, uint64_t& out) {
    // The common case in 64 bits: a float's mantissa (24 bits) times 10^k, then a right shift.
    uint64_t a64 = 0;
    if (k >= 0 && k < 20 && e < 0 && e > -64 && !__builtin_mul_overflow(m, kPow10U64[k], &a64)) {
        const int sh = -e;
        const uint64_t q = a64 >> sh;
        const uint64_t r = a64 & ((1ULL << sh) - 1U);
        const uint64_t half = 1ULL << (sh - 1);
        out = q + ((r > half || (r == half && (q & 1U) != 0U)) ? 1U : 0U);
        return true;
    }
    if (k > kMaxPow || k < -kMaxPow || e > 20 || e < -120) {
        return false;
    }
    if (k >= 0) {
        const u128 a = static_cast<u128>(m) * pow10(k);
        if (e >= 0) {
            if ((a >> (127 - e)) != 0U) {
                return false;
            }
            out = static_cast<uint64_t>(a << e);
            return (a << e) >> 64 == 0U;
        }
        out = shift_round(a, -e);
        return true;
    }
    const u128 den = pow10(-k);
    if (e >= 0) {
        out = div_round(static_cast<u128>(m) << e, den);
        return true;
    }
    if (-e + 74 > 127) {   // den << -e must fit
        return false;
    }
    out = div_round(m, den << (-e));
    return true;
}

// The kDigits digits of v < 10^kDigits, two at a time.
void put_seven(char* p, uint64_t v) {
    static const char kPairs[] =
        "00010203040506070809101112131415161718192021222324252627282930313233343536373839404142434445464748495051525354"
        "555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";
    const uint64_t hi = v / 10000U;   // three digits
    const uint64_t lo = v % 10000U;   // four digits
    p[0] = static_cast<char>('0' + hi / 100U);
    std::memcpy(p + 1, kPairs + 2U * (hi % 100U), 2U);
    std::memcpy(p + 3, kPairs + 2U * (lo / 100U), 2U);
    std::memcpy(p + 5, kPairs + 2U * (lo % 100U), 2U);
}

char* put_digits(char* p, uint64_t v, int n) {
    for (int i = n - 1; i >= 0; --i) {
        p[i] = static_cast<char>('0' + v % 10U);
        v /= 10U;
    }
    return p + n;
}

// The %.7g layout of the significant digits digits[0..len) of a value with decimal exponent x.
char* put_layout(char* out, const char* digits, int len, int x, bool negative) {
    if (negative) {
        *out++ = '-';
    }
    if (x < -4 || x >= kDigits) {   // %e form: d[.ddd]e[+-]XX
        *out++ = digits[0];
        if (len > 1) {
            *out++ = '.';
            std::memcpy(out, digits + 1, 7U);
            out += len - 1;
        }
        *out++ = 'e';
        *out++ = x < 0 ? '-' : '+';
        const int ax = x < 0 ? -x : x;
        return put_digits(out, static_cast<uint64_t>(ax), ax >= 100 ? 3 : 2);
    }
    if (x < 0) {   // 0.000ddd
        *out++ = '0';
        *out++ = '.';
        for (int i = 0; i < -x - 1; ++i) {
            *out++ = '0';
        }
        std::memcpy(out, digits, 8U);
        return out + len;
    }
    const int int_digits = x + 1;
    std::memcpy(out, digits, 8U);   // x < kDigits: the integer part is at most kDigits digits
    out += int_digits < len ? int_digits : len;
    for (int i = len; i < int_digits; ++i) {
        *out++ = '0';
    }
    if (len > int_digits) {
        *out++ = '.';
        std::memcpy(out, digits + int_digits, 8U - static_cast<size_t>(int_digits));
        out += len - int_digits;
    }
    return out;
}

}  // namespace

char* format_g7(char* out, double v) {
    if (!(std::fabs(v) < 1.0e15) || std::fabs(v) < 1.0e-15 || v == 0.0) {
        if (v == 0.0) {   // %.7g: "0" or "-0"
            if (std::signbit(v)) {
                *out++ = '-';
            }
            *out++ = '0';
            return out;
        }
        return std::to_chars(out, out + 32, v, std::chars_format::general, kDigits).ptr;
    }
    uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    const int biased = static_cast<int>((bits >> 52U) & 0x7FFU);   // normal: |v| >= 1e-15 is far from subnormal
    uint64_t m = (bits & ((1ULL << 52U) - 1U)) | (1ULL << 52U);
    int e = biased - 1075;                                           // |v| = m 2^e
    const int tz = __builtin_ctzll(m);                               // a float's mantissa: 24 bits are left
    m >>= static_cast<unsigned>(tz);
    e += tz;
    // Decimal exponent x of |v| (floor log10): an estimate from the binary exponent, one comparison with a power
    // of ten, and the exact digit count below settles any case the inexact negative powers get wrong.
    int x = ((biased - 1023) * 78913) >> 18;   // floor(k log10 2) for |k| < 1700 (78913 / 2^18 ~ log10 2)
    if (x >= -16 && x < 15 && std::fabs(v) >= kPow10[x + 17]) {
        ++x;
    }
    uint64_t n = 0;
    for (int tries = 0;; ++tries) {
        if (tries > 3 || !scaled(m, e, kDigits - 1 - x, n)) {
            return std::to_chars(out, out + 32, v, std::chars_format::general, kDigits).ptr;
        }
        if (n >= kHigh) {
            ++x;
        } else if (n < kLow) {
            --x;
        } else {
            break;
        }
    }
    // A value that rounds up to 10^kDigits was caught above: rounding again at x + 1 gives exactly kLow.
    char digits[8] = {};   // fixed-size copies below: the caller's 32 bytes hold any over-copy
    put_seven(digits, n);
    int len = kDigits;
    while (len > 1 && digits[len - 1] == '0') {
        --len;
    }
    return put_layout(out, digits, len, x, v < 0.0);
}

}  // namespace sim
