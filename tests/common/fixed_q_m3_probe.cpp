// Evidence translation unit for the FPU-less target: every operation of common/fixed_q.hpp on run-time inputs
// (volatile, so nothing folds away), built with the firmware's strict warnings. Compiled for the host (the
// fixed_q_strict_probe object: -Wconversion and friends on every template) and, by fixed_q_m3_check.sh, for a
// Cortex-M3 with soft float, where the linked image must reference no floating-point routine.
#include <cstdint>

#include "common/fixed_q.hpp"

extern "C" int32_t fixed_q_probe_entry();

namespace {

using bcu::fixed::Q;
namespace fx = bcu::fixed;

volatile int32_t g_in[4] = {123456, -98765, 4321, 77};
volatile uint32_t g_out = 0U;

// Constants from float literals: compile-time only.
constexpr Q<29> kSlip = Q<29>::from_float(0.07f);
constexpr Q<16> kGainKnm = Q<16>::from_float(4.5f);
constexpr Q<31> kTick_s = Q<31>::from_float(0.007f);

// Results are folded with unsigned (wrapping, defined) addition.
uint32_t u(const int32_t v) { return static_cast<uint32_t>(v); }

uint32_t same_format(const Q<16> a, const Q<16> b) {
    const Q<16> c = fx::clamp((a + b) - (a * b), fx::min_of(a, b), fx::max_of(a, b));
    const Q<16> d = (a / b) + fx::abs_of(-c) + Q<16>::from_int(g_in[3]) + kGainKnm;
    const uint32_t order = ((a < b) ? 1U : 0U) | ((a <= b) ? 2U : 0U) | ((a > b) ? 4U : 0U) |
                           ((a >= b) ? 8U : 0U) | ((a == b) ? 16U : 0U) | ((a != b) ? 32U : 0U);
    return u(d.raw()) + u(c.to_int()) + order + u(Q<16>::max().raw()) + u(Q<16>::min().raw());
}

uint32_t mixed_format(const Q<16> a, const Q<29> s) {
    const Q<20> sum = fx::add<20>(a, s);
    const Q<12> diff = fx::sub<12>(s, a);
    const Q<24> prod = fx::mul<24>(s, kSlip);
    const Q<8> quot = fx::div<8>(a, s);
    const Q<0> quot_low = fx::div<0>(fx::convert<30>(s), a);  // alignment on the divisor's side
    const Q<16> rate = fx::reciprocal<16>(kTick_s);
    const Q<30> conv = fx::convert<30>(s);
    return u(sum.raw()) + u(diff.raw()) + u(prod.raw()) + u(quot.raw()) + u(quot_low.raw()) + u(rate.raw()) + u(conv.raw());
}

uint32_t kernels(const Q<16> a, const Q<29> s) {
    const Q<16> root = fx::sqrt<16>(a);
    const Q<29> root_s = fx::sqrt<29>(s);
    const Q<30> decay = fx::exp_neg<30>(a);
    const uint64_t n = static_cast<uint64_t>(static_cast<uint32_t>(a.raw()));
    return u(root.raw()) + u(root_s.raw()) + u(decay.raw()) + fx::isqrt_floor_u64(n * n);
}

}  // namespace

int32_t fixed_q_probe_entry() {
    fx::reset_saturation_count();
    const Q<16> a = Q<16>::from_raw(g_in[0]);
    const Q<16> b = Q<16>::from_raw(g_in[1]);
    const Q<29> s = Q<29>::from_raw(g_in[2]);
    const uint32_t total = same_format(a, b) + mixed_format(a, s) + kernels(a, s);
    g_out = total;
    return static_cast<int32_t>(fx::saturation_count());
}
