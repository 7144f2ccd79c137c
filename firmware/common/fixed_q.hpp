// Saturating Q-format fixed-point arithmetic for a BCU without an FPU (Cortex-M3): the foundation of the
// fixed-point build. The scaling of each signal class is planned in firmware/common/FIXED_POINT.md.
//
// Q<F> holds value * 2^F in an int32_t (F fractional bits, 0..31). Every operation is total:
//  - The range is symmetric, [-(2^31 - 1), 2^31 - 1] raw: INT32_MIN is never produced, so negation and abs
//    never overflow.
//  - Results are computed exactly in 64 bits and rounded once. A result outside the range saturates and
//    increments the saturation counter (saturation_count()), which the supervisor or the run summary reads:
//    a fixed build that was at its limits says so.
//  - Rounding is half away from zero: rnd(-x) = -rnd(x). The slip and torque laws are odd in their errors,
//    so a sign-symmetric rounding adds no offset at zero error; the tie bias (0.5 LSB on exact ties only, at a
//    rate of 2^-s for s discarded bits) is far below one LSB of drift. Half-even would remove that bias but
//    costs a parity test per operation on the M3.
//  - Division by zero saturates by the sign of the numerator (0 / 0 gives 0) and counts; sqrt of a negative
//    value gives 0 and counts; exp_neg of a negative argument gives exp(0) = 1 and counts.
// No floating-point code runs: from_float() is for compile-time constants only (constexpr initialisers);
// the M3 evidence check (tests/common/fixed_q_m3_check.sh) links every other operation and finds no
// soft-float routine. There is no to_float(): the host tests convert raw() themselves.
#ifndef BCU_COMMON_FIXED_Q_HPP
#define BCU_COMMON_FIXED_Q_HPP

#include <cstdint>

namespace bcu {
namespace fixed {

// The saturation counter: every clipped result, division by zero and domain error adds one (it stops at
// UINT32_MAX). Single execution context: the tick. An interrupt handler using Q arithmetic would need an
// exclusive-access increment.
void note_saturation();
uint32_t saturation_count();
void reset_saturation_count();

// floor(sqrt(n)) in 32 fixed iterations, and the nearest integer to sqrt(n) (exact on perfect squares).
uint32_t isqrt_floor_u64(uint64_t n);
uint64_t isqrt_round_u64(uint64_t n);
// exp(-x) in Q1.30 for x >= 0 given at 32 fractional bits: integer and 1/32 tables and a 4-term series.
int32_t exp_neg_q30(uint64_t x_q32);

constexpr int32_t kRawMax = 2147483647;
constexpr int32_t kRawMin = -kRawMax;

namespace detail {

constexpr int64_t pow2(const int32_t n) { return static_cast<int64_t>(1) << static_cast<uint32_t>(n); }

constexpr int32_t saturate(const int64_t v) {
    if (v > kRawMax) {
        note_saturation();
        return kRawMax;
    }
    if (v < kRawMin) {
        note_saturation();
        return kRawMin;
    }
    return static_cast<int32_t>(v);
}

// v / 2^s rounded half away from zero, s in [1, 62], |v| < 2^63 - 2^61 (the callers' products and sums are).
// Shifts only non-negative values: no implementation-defined right shift of a negative number.
constexpr int64_t shift_right_round(const int64_t v, const int32_t s) {
    const int64_t half = pow2(s - 1);
    const uint32_t us = static_cast<uint32_t>(s);
    return (v >= 0) ? ((v + half) >> us) : -(((-v) + half) >> us);
}

// v * 2^k saturated to the raw range, k in [0, 62]; the product is formed only when it fits.
constexpr int32_t shift_left_saturate(const int64_t v, const int32_t k) {
    const int64_t limit = static_cast<int64_t>(kRawMax) / pow2(k);
    if (v > limit) {
        note_saturation();
        return kRawMax;
    }
    if (v < -limit) {
        note_saturation();
        return kRawMin;
    }
    return static_cast<int32_t>(v * pow2(k));
}

// v at 2^-from resolution rescaled to 2^-to: rounded when bits are dropped, saturated when it does not fit.
constexpr int32_t rescale(const int64_t v, const int32_t from, const int32_t to) {
    if (from > to) {
        return saturate(shift_right_round(v, from - to));
    }
    return shift_left_saturate(v, to - from);
}

constexpr int32_t larger(const int32_t a, const int32_t b) { return (a > b) ? a : b; }

constexpr uint64_t magnitude(const int64_t v) {
    return (v >= 0) ? static_cast<uint64_t>(v) : (static_cast<uint64_t>(-(v + 1)) + 1U);
}

// n / d rounded half away from zero and saturated; d = 0 saturates by the sign of n (0 / 0 is 0) and counts.
constexpr int32_t div_round(const int64_t n, const int64_t d) {
    const bool negative = (n < 0) != (d < 0);
    if (d == 0) {
        note_saturation();
        if (n == 0) {
            return 0;
        }
        return (n > 0) ? kRawMax : kRawMin;
    }
    const uint64_t ud = magnitude(d);
    const uint64_t q = (magnitude(n) + (ud / 2U)) / ud;
    if (q > static_cast<uint64_t>(kRawMax)) {
        note_saturation();
        return negative ? kRawMin : kRawMax;
    }
    const int32_t q32 = static_cast<int32_t>(q);
    return negative ? -q32 : q32;
}

}  // namespace detail

template <int32_t F>
class Q {
    static_assert((F >= 0) && (F <= 31), "Q<F>: 0 to 31 fractional bits in an int32_t");

public:
    static constexpr int32_t frac_bits() { return F; }

    constexpr Q() = default;

    // The raw value, saturated to the symmetric range (INT32_MIN counts and becomes -INT32_MAX).
    static constexpr Q from_raw(const int32_t raw) { return Q(detail::saturate(raw)); }
    static constexpr Q from_int(const int32_t n) { return Q(detail::shift_left_saturate(n, F)); }
    static constexpr Q max() { return Q(kRawMax); }
    static constexpr Q min() { return Q(kRawMin); }

    // Compile-time constant from a float literal: constexpr initialisers only (at run time this is float
    // code). Exact to the float literal (the 2^F scaling is exact), rounded half away from zero; out of range
    // or NaN is a saturation, which is not a constant expression: a constant that does not fit fails to build.
    static constexpr Q from_float(const float x) {
        const float scaled = x * static_cast<float>(detail::pow2(F));
        const float top = static_cast<float>(detail::pow2(31));
        if (!((scaled > -top) && (scaled < top))) {
            note_saturation();
            return (scaled > 0.0f) ? max() : ((scaled < 0.0f) ? min() : Q());
        }
        const float mag = (scaled < 0.0f) ? -scaled : scaled;
        const int64_t whole = static_cast<int64_t>(mag);
        const int64_t rounded = ((mag - static_cast<float>(whole)) >= 0.5f) ? (whole + 1) : whole;
        return Q(detail::saturate((scaled < 0.0f) ? -rounded : rounded));
    }

    constexpr int32_t raw() const { return raw_; }
    // The nearest integer, half away from zero.
    constexpr int32_t to_int() const { return (F == 0) ? raw_ : detail::rescale(raw_, F, 0); }

    constexpr Q operator-() const { return Q(-raw_); }
    constexpr bool operator==(const Q o) const { return raw_ == o.raw_; }
    constexpr bool operator!=(const Q o) const { return raw_ != o.raw_; }
    constexpr bool operator<(const Q o) const { return raw_ < o.raw_; }
    constexpr bool operator<=(const Q o) const { return raw_ <= o.raw_; }
    constexpr bool operator>(const Q o) const { return raw_ > o.raw_; }
    constexpr bool operator>=(const Q o) const { return raw_ >= o.raw_; }

private:
    constexpr explicit Q(const int32_t raw) : raw_(raw) {}
    int32_t raw_{0};
};

// --- Mixed-format arithmetic: the result format R is explicit; the exact result is rounded once. ---

// a + b: both aligned exactly to the finer input format in 64 bits, summed, then rescaled to R.
template <int32_t R, int32_t A, int32_t B>
constexpr Q<R> add(const Q<A> a, const Q<B> b) {
    constexpr int32_t kM = detail::larger(A, B);
    const int64_t sum = (static_cast<int64_t>(a.raw()) * detail::pow2(kM - A)) +
                        (static_cast<int64_t>(b.raw()) * detail::pow2(kM - B));
    return Q<R>::from_raw(detail::rescale(sum, kM, R));
}

template <int32_t R, int32_t A, int32_t B>
constexpr Q<R> sub(const Q<A> a, const Q<B> b) {
    return add<R>(a, -b);
}

// a * b: the exact 64-bit product has A + B fractional bits.
template <int32_t R, int32_t A, int32_t B>
constexpr Q<R> mul(const Q<A> a, const Q<B> b) {
    const int64_t product = static_cast<int64_t>(a.raw()) * static_cast<int64_t>(b.raw());
    return Q<R>::from_raw(detail::rescale(product, A + B, R));
}

// a / b: raw a * 2^(R - A + B) / raw b, the alignment put on whichever side keeps it exact in 64 bits.
// Per-tick code should multiply by a reciprocal computed at configuration instead (one division per change).
template <int32_t R, int32_t A, int32_t B>
constexpr Q<R> div(const Q<A> a, const Q<B> b) {
    constexpr int32_t kShift = R - A + B;
    static_assert((kShift >= -31) && (kShift <= 32), "div: formats whose quotient alignment exceeds 64 bits");
    if constexpr (kShift >= 0) {
        return Q<R>::from_raw(detail::div_round(static_cast<int64_t>(a.raw()) * detail::pow2(kShift), b.raw()));
    } else {
        return Q<R>::from_raw(detail::div_round(a.raw(), static_cast<int64_t>(b.raw()) * detail::pow2(-kShift)));
    }
}

// 1 / x: 2^(R + A) / raw x.
template <int32_t R, int32_t A>
constexpr Q<R> reciprocal(const Q<A> x) {
    static_assert((R + A) <= 62, "reciprocal: R + A must not exceed 62");
    return Q<R>::from_raw(detail::div_round(detail::pow2(R + A), x.raw()));
}

template <int32_t R, int32_t A>
constexpr Q<R> convert(const Q<A> x) {
    return Q<R>::from_raw(detail::rescale(x.raw(), A, R));
}

// sqrt(x), rounded to nearest: raw = sqrt(raw x * 2^(2R - A)); exact when that is a perfect square.
template <int32_t R, int32_t A>
Q<R> sqrt(const Q<A> x) {
    constexpr int32_t kShift = (2 * R) - A;
    static_assert((kShift >= 0) && (kShift <= 32), "sqrt: needs 0 <= 2R - A <= 32");
    if (x.raw() < 0) {
        note_saturation();
        return Q<R>();
    }
    const uint64_t n = static_cast<uint64_t>(x.raw()) << static_cast<uint32_t>(kShift);
    const uint64_t root = isqrt_round_u64(n);
    if (root > static_cast<uint64_t>(kRawMax)) {
        note_saturation();
        return Q<R>::max();
    }
    return Q<R>::from_raw(static_cast<int32_t>(root));
}

// exp(-x) for x >= 0 (a negative x counts and gives 1), within 2 LSB of Q1.30 before the final rounding
// to R. Used where the firmware forms exp(-dt / tau) decay factors and the ZOH transition matrix.
template <int32_t R, int32_t A>
Q<R> exp_neg(const Q<A> x) {
    static_assert(R <= 30, "exp_neg: the result reaches 1, so at most 30 fractional bits");
    if (x.raw() < 0) {
        note_saturation();
        return Q<R>::from_int(1);
    }
    const uint64_t x_q32 = static_cast<uint64_t>(x.raw()) << static_cast<uint32_t>(32 - A);
    return convert<R>(Q<30>::from_raw(exp_neg_q30(x_q32)));
}

// --- Same-format operators and helpers. ---
template <int32_t F>
constexpr Q<F> operator+(const Q<F> a, const Q<F> b) {
    return add<F>(a, b);
}
template <int32_t F>
constexpr Q<F> operator-(const Q<F> a, const Q<F> b) {
    return sub<F>(a, b);
}
template <int32_t F>
constexpr Q<F> operator*(const Q<F> a, const Q<F> b) {
    return mul<F>(a, b);
}
template <int32_t F>
constexpr Q<F> operator/(const Q<F> a, const Q<F> b) {
    return div<F>(a, b);
}
template <int32_t F>
constexpr Q<F> abs_of(const Q<F> x) {
    return (x.raw() < 0) ? -x : x;
}
template <int32_t F>
constexpr Q<F> min_of(const Q<F> a, const Q<F> b) {
    return (a < b) ? a : b;
}
template <int32_t F>
constexpr Q<F> max_of(const Q<F> a, const Q<F> b) {
    return (a > b) ? a : b;
}
template <int32_t F>
constexpr Q<F> clamp(const Q<F> x, const Q<F> lo, const Q<F> hi) {
    return (x < lo) ? lo : ((x > hi) ? hi : x);
}

}  // namespace fixed
}  // namespace bcu

#endif  // BCU_COMMON_FIXED_Q_HPP
