// The out-of-line part of the Q31.32 Real (common/fixed_real.hpp): division and the IEEE binary32 codec of the
// HAL boundary. Integer only: the same bits on the host and on an FPU-less Cortex-M3.
#include "common/fixed_real.hpp"

namespace bcu {
namespace fixed {
namespace wide {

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
    // Keep 24 significant bits, rounding to nearest, ties to even (the conversion a float build would make).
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
