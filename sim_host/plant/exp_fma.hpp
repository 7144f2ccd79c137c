// exp(x) by the same table-driven algorithm as glibc's x86-64 FMA exp (glibc >= 2.28; the table is computed
// here, in exp_fma.cpp), fused operation for fused operation, so that it returns std::exp's bits on a CPU with FMA
// while skipping the call, the PLT, the errno wrapper and the ifunc, and can be inlined into the wheel's sub-step.
// Only for code compiled for FMA (braked_wheel.cpp dispatches on cpu_has_fma()); arguments outside the fast range
// go to std::exp. tests/plant/test_exp_fma.cpp holds it bit-equal to std::exp.
#ifndef SIM_PLANT_EXP_FMA_HPP
#define SIM_PLANT_EXP_FMA_HPP

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sim {

namespace exp_fma_detail {
constexpr int kTableBits = 7;  // N = 128 table entries
constexpr uint64_t kIndexMask = (1U << kTableBits) - 1U;
constexpr int kTopShift = 52 - kTableBits;
constexpr uint32_t kFastTopLow = 0x3c9U;  // biased exponent of 2^-54: below it exp(x) is 1 + x once rounded
constexpr uint32_t kFastTopSpan = 0x3eU;  // up to the exponent of 2^9 = 512 (overflow and underflow are beyond)
constexpr double kInvLn2N = 0x1.71547652b82fep0 * (1 << kTableBits);
constexpr double kNegLn2HiN = -0x1.62e42fefa0000p-8;
constexpr double kNegLn2LoN = -0x1.cf79abc9e3b3ap-47;
constexpr double kShift = 0x1.8p52;  // the sum is an integer in the low mantissa bits
constexpr double kC2 = 0x1.ffffffffffdbdp-2;
constexpr double kC3 = 0x1.555555555543cp-3;
constexpr double kC4 = 0x1.55555cf172b91p-5;
constexpr double kC5 = 0x1.1111167a4d017p-7;
// Two words per index i < N: first the bits of the relative rounding residual (2^(i/N) - H_i) / H_i, where H_i
// is 2^(i/N) rounded to a double, then the bits of H_i less i << kTopShift, so that adding k << kTopShift for
// k = qN + i gives the bits of 2^q H_i directly.
using Table = std::array<uint64_t, 2U << kTableBits>;
extern const Table kTable;

inline uint64_t bits(double x) {
    uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
inline double from_bits(uint64_t u) {
    double x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}
}  // namespace exp_fma_detail

// True when the CPU executes FMA instructions (checked once).
bool cpu_has_fma();
// True when it also executes AVX2 (the four-wheel sub-steps).
bool cpu_has_avx2_fma();

[[gnu::always_inline]] inline double exp_fma(double x) {
    using namespace exp_fma_detail;
    const uint32_t abstop = static_cast<uint32_t>(bits(x) >> 52U) & 0x7ffU;
    if (abstop - kFastTopLow > kFastTopSpan) {
        return std::exp(x);
    }
    // k is x N / ln2 to the nearest integer and r what remains of x, so exp(x) = 2^(k/N) e^r with |r| at most
    // ln2 / 2N; the operations and their order are glibc's, which the bit equality needs.
    const double z = __builtin_fma(x, kInvLn2N, kShift);
    const uint64_t ki = bits(z);
    const double kd = z - kShift;
    double r = __builtin_fma(kd, kNegLn2HiN, x);
    r = __builtin_fma(kd, kNegLn2LoN, r);
    const uint64_t idx = 2U * (ki & kIndexMask);
    const uint64_t sbits = kTable[idx + 1U] + (ki << kTopShift);
    const double r_tail = r + from_bits(kTable[idx]);
    const double p23 = __builtin_fma(r, kC3, kC2);
    const double r2 = r * r;
    const double p45 = __builtin_fma(r, kC5, kC4);
    const double tmp = __builtin_fma(r2 * r2, p45, __builtin_fma(p23, r2, r_tail));
    const double scale = from_bits(sbits);
    return __builtin_fma(scale, tmp, scale);
}

// std::exp's bits from any code: exp_fma out of line on a CPU with FMA (no libm wrapper), std::exp otherwise.
double exp_same_bits(double x);

}  // namespace sim

#endif  // SIM_PLANT_EXP_FMA_HPP
