// Numeric type and total (never NaN/Inf-producing) arithmetic helpers for the BCU firmware.
// The numeric type lives here only, so a fixed-point build can replace it in one place.
#ifndef BCU_COMMON_REAL_HPP
#define BCU_COMMON_REAL_HPP

#include <cstdint>
#include <cstring>

#if defined(BCU_NUMERIC_FIXED)
#include "common/fixed_real.hpp"
#endif

namespace bcu {

#if defined(BCU_NUMERIC_FIXED)
// BCU_NUMERIC=fixed: saturating Q31.32 in an int64_t (common/fixed_real.hpp, common/FIXED_POINT.md).
using Real = fixed::Real64;
constexpr bool kRealIsFixed = true;

// The HAL and link carry IEEE binary32: converted by integer code only (no float operation at run time).
inline Real real_from_hal(const float x) {
    uint32_t bits = 0U;
    std::memcpy(&bits, &x, sizeof(bits));
    return Real::from_ieee_bits(bits);
}
inline float real_to_hal(const Real x) { return static_cast<float>(x); }
// Results clipped to the range, divisions by zero and non-finite HAL inputs since the last reset.
inline uint32_t real_saturation_count() { return fixed::saturation_count(); }
inline void reset_real_saturation_count() { fixed::reset_saturation_count(); }
#else
using Real = float;
constexpr bool kRealIsFixed = false;

inline Real real_from_hal(const float x) { return x; }
inline float real_to_hal(const Real x) { return x; }
// float32 clips nothing silently (every clip is an explicit clamp): the count is 0.
inline uint32_t real_saturation_count() { return 0U; }
inline void reset_real_saturation_count() {}
#endif

constexpr Real kPi = 3.14159265358979f;
constexpr Real kTwoPi = 6.28318530717959f;
constexpr Real kGravity_mps2 = 9.80665f;
constexpr Real kSecondsPerUs = 1.0e-6f;
// Bound of every speed the firmware reasons about (above any aircraft's ground speed): a plausibility clip.
constexpr Real kSpeedPlausibleMax_mps = 150.0f;

// Bit-level finiteness test: independent of -ffast-math and of the C library.
inline bool is_finite(const Real x) {
    // x - x is NaN for Inf and NaN inputs, 0 otherwise; the comparison is false for NaN.
    const Real d = x - x;
    return d == d;
}

inline Real finite_or(const Real x, const Real fallback) { return is_finite(x) ? x : fallback; }

inline Real clamp(const Real x, const Real lo, const Real hi) {
    // NaN maps to lo: a corrupt value never escapes a clamp.
    if (!(x >= lo)) {
        return lo;
    }
    return (x > hi) ? hi : x;
}

// True when bit i of mask is set (no integer promotion surprises: all unsigned 32-bit).
inline bool bit_set(const uint32_t mask, const uint32_t i) { return ((mask >> (i & 31U)) & 1U) != 0U; }

inline Real max_of(const Real a, const Real b) { return (a > b) ? a : b; }
inline Real min_of(const Real a, const Real b) { return (a < b) ? a : b; }
inline Real abs_of(const Real x) { return (x < 0.0f) ? -x : x; }

// a / b with |b| bounded away from zero; result clamped to +-limit.
inline Real safe_div(const Real a, const Real b, const Real min_abs_b, const Real limit) {
    Real den = b;
    if (!(abs_of(den) >= min_abs_b)) {
        den = (den < 0.0f) ? -min_abs_b : min_abs_b;
    }
    return clamp(a / den, -limit, limit);
}

}  // namespace bcu

#endif  // BCU_COMMON_REAL_HPP
