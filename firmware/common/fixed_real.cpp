// The out-of-line part of the Q31.32 Real (common/fixed_real.hpp): division and the IEEE binary32 codec of the
// HAL boundary. Integer only: the same bits on the host and on an FPU-less Cortex-M3.
#include "common/fixed_real.hpp"

namespace bcu {
namespace fixed {
namespace wide {

namespace {

// The 32 fraction bits of r / d for r < d (r * 2^32 / d), and whether the rest is at least half of d.
// One 64-bit division when r * 2^32 fits, else 32 restoring steps (d > 2^32 there, so 2r never wraps).
uint64_t fraction_of(const uint64_t r, const uint64_t d, bool& round_up) {
    constexpr uint32_t kF = static_cast<uint32_t>(kFracBits64);
    if ((r >> (64U - kF)) == 0U) {
        const uint64_t n = r << kF;
        const uint64_t rest = n % d;
        round_up = rest >= (d - rest);
        return n / d;
    }
    uint64_t rest = r;
    uint64_t q = 0U;
    for (uint32_t i = 0U; i < kF; ++i) {
        const bool carry = (rest >> 63U) != 0U;
        rest <<= 1U;
        q <<= 1U;
        if (carry || (rest >= d)) {
            rest -= d;
            q |= 1U;
        }
    }
    round_up = (rest >= (d - rest));
    return q;
}

}  // namespace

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
    const uint64_t whole = ua / ub;
    constexpr uint32_t kF = static_cast<uint32_t>(kFracBits64);
    if ((whole >> (63U - kF)) != 0U) {
        return saturated(negative);
    }
    bool round_up = false;
    const uint64_t frac = fraction_of(ua % ub, ub, round_up);
    const uint64_t q = (whole << kF) + frac + (round_up ? 1U : 0U);
    return with_sign(q, negative);
}

// value = 1.m * 2^(e - 127) = M * 2^(e - 150); raw = M * 2^(e - 118). NaN gives 0, Inf the range end (counted);
// subnormals (below 1.2e-38) are far below one LSB and give 0.
int64_t from_ieee_bits(const uint32_t bits) {
    const bool negative = (bits >> 31U) != 0U;
    const int32_t e = static_cast<int32_t>((bits >> 23U) & 0xFFU);
    const uint64_t m = static_cast<uint64_t>(bits & 0x7FFFFFU) | 0x800000U;
    if (e == 255) {
        if ((bits & 0x7FFFFFU) != 0U) {
            note_saturation();
            return 0;
        }
        return saturated(negative);
    }
    if (e == 0) {
        return 0;
    }
    const int32_t shift = (e - 150) + kFracBits64;
    uint64_t mag = 0U;
    if (shift >= 0) {
        if (shift > 39) {   // 2^24 * 2^39 = 2^63
            return saturated(negative);
        }
        mag = m << static_cast<uint32_t>(shift);
    } else if (shift > -26) {
        const uint32_t s = static_cast<uint32_t>(-shift);
        mag = (m + (static_cast<uint64_t>(1) << (s - 1U))) >> s;
    } else {
        mag = 0U;
    }
    return with_sign(mag, negative);
}

uint32_t to_ieee_bits(const int64_t raw) {
    const uint32_t sign = (raw < 0) ? 0x80000000U : 0U;
    uint64_t mag = magnitude(raw);
    if (mag == 0U) {
        return 0U;
    }
    uint32_t top = 63U - static_cast<uint32_t>(__builtin_clzll(mag));
    // Keep 24 significant bits, round to nearest, ties to even (the conversion a float build would make).
    if (top > 23U) {
        const uint32_t s = top - 23U;
        const uint64_t rest = mag & ((static_cast<uint64_t>(1) << s) - 1U);
        const uint64_t half = static_cast<uint64_t>(1) << (s - 1U);
        mag >>= s;
        if ((rest > half) || ((rest == half) && ((mag & 1U) != 0U))) {
            ++mag;
        }
        if ((mag >> 24U) != 0U) {
            mag >>= 1U;
            ++top;
        }
    } else {
        mag <<= (23U - top);
    }
    const uint32_t biased = (top + 127U) - static_cast<uint32_t>(kFracBits64);
    return sign | (biased << 23U) | static_cast<uint32_t>(mag & 0x7FFFFFU);
}

}  // namespace wide
}  // namespace fixed
}  // namespace bcu
