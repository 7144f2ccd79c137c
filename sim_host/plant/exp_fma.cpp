#include "plant/exp_fma.hpp"

namespace sim {

bool cpu_has_fma() {
    static const bool has = [] {
        __builtin_cpu_init();  // also when first asked from a static initialiser
        return __builtin_cpu_supports("fma") != 0;
    }();
    return has;
}

bool cpu_has_avx2_fma() {
    static const bool has = cpu_has_fma() && __builtin_cpu_supports("avx2") != 0;
    return has;
}

namespace {
[[gnu::target("fma"), gnu::noinline]] double exp_fma_call(double x) { return exp_fma(x); }
}  // namespace

double exp_same_bits(double x) { return cpu_has_fma() ? exp_fma_call(x) : std::exp(x); }

namespace exp_fma_detail {
namespace {
// The compiler computes the table from 2^(i/N) = e^(i ln2 / N) in unsigned 128-bit fixed point with kFracBits
// fraction bits, by integer operations only, so the result is the same with every compiler and no static
// initialiser can see the table unfilled. Truncation leaves an error of a few dozen units in the last fixed-point
// bit, about an eighth of what the tail closest to a rounding tie can bear (a quad-precision exp2 rounds a few
// tails the other way). Once built, this table was compared word for word with the one this machine's libm uses.
__extension__ typedef unsigned __int128 U128;
constexpr int kFracBits = 127;
constexpr U128 kOne = static_cast<U128>(1U) << kFracBits;
constexpr int kMantBits = 52;                      // stored mantissa bits of a double
constexpr int kDropBits = kFracBits - kMantBits;   // fixed-point bits below a double's last in [1, 2)
constexpr uint64_t kHidden = uint64_t{1} << kMantBits;
constexpr uint64_t kOneBits = 0x3ff0000000000000U;  // the bits of 1.0
constexpr int kExpBias = 1023;
constexpr uint64_t kSignBit = uint64_t{1} << 63U;
constexpr unsigned kHalfBits = 64U;  // one limb of a U128

// floor(a b / 2^kFracBits) for a b < 2^(128 + kFracBits), from the four kHalfBits x kHalfBits-bit partial products.
constexpr U128 mul(U128 a, U128 b) {
    const U128 a0 = static_cast<uint64_t>(a);
    const U128 a1 = a >> kHalfBits;
    const U128 b0 = static_cast<uint64_t>(b);
    const U128 b1 = b >> kHalfBits;
    const U128 p01 = a0 * b1;
    const U128 p10 = a1 * b0;
    const U128 p00 = a0 * b0;
    const U128 mid = (p00 >> kHalfBits) + static_cast<uint64_t>(p01) + static_cast<uint64_t>(p10);
    const U128 low = (mid << kHalfBits) | static_cast<uint64_t>(p00);
    const U128 high = a1 * b1 + (p01 >> kHalfBits) + (p10 >> kHalfBits) + (mid >> kHalfBits);
    return (high << (2U * kHalfBits - kFracBits)) | (low >> kFracBits);
}

// ln 2 = 2 atanh(1/3) = 2 sum_k 3^-(2k+1) / (2k+1): a few dozen terms to the last fixed-point bit.
constexpr U128 ln2() {
    U128 sum = 0U;
    U128 power = kOne / 3U;
    for (uint64_t odd = 1U; power != 0U; odd += 2U) {
        sum += power / odd;
        power /= 9U;
    }
    return 2U * sum;
}

// e^x by its Taylor series, 0 <= x < 1.
constexpr U128 exp_series(U128 x) {
    U128 sum = kOne;
    U128 term = kOne;
    for (uint64_t n = 1U; term != 0U; ++n) {
        term = mul(term, x) / n;
        sum += term;
    }
    return sum;
}

constexpr int bit_length(U128 v) {
    int n = 0;
    for (; v != 0U; v >>= 1U) {
        ++n;
    }
    return n;
}

// The double nearest to (num / den) 2^-scale, for 0 < num < kOne and kHidden <= den < 2 kHidden (ties to even).
constexpr uint64_t quotient_bits(U128 num, uint64_t den, int scale) {
    const int lift = kFracBits - bit_length(num);  // the quotient keeps some twenty bits beyond a mantissa
    const U128 q = (num << lift) / den;
    const bool rest = (num << lift) % den != 0U;
    const int top = bit_length(q) - 1;
    const int drop = top - kMantBits;
    U128 mant = q >> drop;
    const U128 below = q & ((static_cast<U128>(1U) << drop) - 1U);
    const U128 half = static_cast<U128>(1U) << (drop - 1);
    if (below > half || (below == half && (rest || (mant & 1U) != 0U))) {
        ++mant;
    }
    int exponent = top - lift - scale;
    if (mant == (static_cast<U128>(kHidden) << 1U)) {
        mant >>= 1U;
        ++exponent;
    }
    const uint64_t biased = static_cast<uint64_t>(exponent + kExpBias);
    return (biased << kMantBits) | (static_cast<uint64_t>(mant) - kHidden);
}

constexpr Table make_table() {
    Table table{};
    const U128 ln_2 = ln2();
    for (uint64_t i = 0U; i <= kIndexMask; ++i) {
        // i/N in fixed point is exact; one rounding in the product with ln 2.
        const U128 v = exp_series(mul(ln_2, static_cast<U128>(i) << (kFracBits - kTableBits)));
        const U128 round_half = static_cast<U128>(1U) << (kDropBits - 1);
        const uint64_t m = static_cast<uint64_t>((v + round_half) >> kDropBits);  // H, v to a double's precision
        const U128 h = static_cast<U128>(m) << kDropBits;
        // The relative residual (v - H) / H, as the tail that the polynomial adds to exp(r) - 1.
        uint64_t tail = 0U;
        if (v > h) {
            tail = quotient_bits(v - h, m, kDropBits);
        } else if (v < h) {
            tail = quotient_bits(h - v, m, kDropBits) | kSignBit;
        }
        table[2U * i] = tail;
        table[2U * i + 1U] = kOneBits + (m - kHidden) - (i << kTopShift);
    }
    return table;
}
}  // namespace

constexpr Table kTable = make_table();
}  // namespace exp_fma_detail

}  // namespace sim
