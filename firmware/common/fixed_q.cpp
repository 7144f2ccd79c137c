// The non-template part of the Q-format arithmetic: the saturation counter, the integer square root and the
// exp(-x) kernel (integer only: no floating-point operation, no libm).
#include "common/fixed_q.hpp"

namespace bcu {
namespace fixed {

namespace {

uint32_t g_saturations = 0U;

// exp(-n) * 2^30, n = 0..21, rounded to nearest (exp(-22) * 2^30 < 0.5).
constexpr int32_t kExpNegWhole[22] = {1073741824, 395007542, 145315154, 53458458, 19666268, 7234816,
                                      2661540,    979126,    360200,    132510,   48748,    17933,
                                      6597,       2427,      893,       328,      121,      44,
                                      16,         6,         2,         1};
constexpr uint32_t kWholeCount = 22U;

// exp(-i / 32) * 2^30, i = 0..31, rounded to nearest.
constexpr int32_t kExpNegThirtySecond[32] = {
    1073741824, 1040706261, 1008687096, 977653056, 947573834, 918420052, 890163238, 862775794,
    836230973,  810502851,  785566300,  761396966, 737971244, 715266256, 693259826, 671930464,
    651257337,  631220255,  611799650,  592976553, 574732583, 557049920, 539911296, 523299971,
    507199724,  491594829,  476470046,  461810604, 447602185, 433830914, 420483340, 407546428};

constexpr int64_t kOneQ30 = static_cast<int64_t>(1) << 30U;

// a * b of two Q1.30 values, rounded half away from zero (both non-negative here: plain add-and-shift).
int64_t mul_q30(const int64_t a, const int64_t b) { return ((a * b) + (kOneQ30 / 2)) >> 30U; }

// exp(-g) for 0 <= g < 1/32 in Q1.30 by Horner on 1 - g (1 - g/2 (1 - g/3 (1 - g/4))): the truncation
// g^5 / 120 < 2.5e-10 is below a quarter LSB of Q1.30.
int64_t exp_neg_small_q30(const int64_t g_q30) {
    int64_t acc = kOneQ30 - ((g_q30 + 2) / 4);
    acc = kOneQ30 - ((mul_q30(g_q30, acc) + 1) / 3);
    acc = kOneQ30 - ((mul_q30(g_q30, acc) + 1) / 2);
    return kOneQ30 - mul_q30(g_q30, acc);
}

}  // namespace

void note_saturation() {
    if (g_saturations < UINT32_MAX) {
        ++g_saturations;
    }
}

uint32_t saturation_count() { return g_saturations; }

void reset_saturation_count() { g_saturations = 0U; }

uint32_t isqrt_floor_u64(const uint64_t n) {
    // Digit-by-digit square root, two bits of n per step: exactly 32 steps for 64 bits.
    uint64_t rem = n;
    uint64_t root = 0U;
    uint64_t bit = static_cast<uint64_t>(1) << 62U;
    for (uint32_t step = 0U; step < 32U; ++step) {
        if (rem >= (root + bit)) {
            rem -= root + bit;
            root = (root >> 1U) + bit;
        } else {
            root >>= 1U;
        }
        bit >>= 2U;
    }
    return static_cast<uint32_t>(root);
}

uint64_t isqrt_round_u64(const uint64_t n) {
    // (r + 1/2)^2 = r^2 + r + 1/4: an integer n rounds up exactly when n - r^2 > r (no ties exist).
    const uint64_t r = isqrt_floor_u64(n);
    return ((n - (r * r)) > r) ? (r + 1U) : r;
}

int32_t exp_neg_q30(const uint64_t x_q32) {
    const uint64_t whole = x_q32 >> 32U;
    if (whole >= kWholeCount) {
        return 0;
    }
    const uint32_t frac = static_cast<uint32_t>(x_q32 & 0xFFFFFFFFU);
    const uint32_t index = frac >> 27U;                   // the 1/32 step
    const uint32_t rest_q32 = frac & ((1U << 27U) - 1U);  // below 1/32
    const int64_t rest_q30 = static_cast<int64_t>((rest_q32 + 2U) >> 2U);
    int64_t e = mul_q30(kExpNegWhole[whole], kExpNegThirtySecond[index]);
    e = mul_q30(e, exp_neg_small_q30(rest_q30));
    return static_cast<int32_t>(e);
}

}  // namespace fixed
}  // namespace bcu
