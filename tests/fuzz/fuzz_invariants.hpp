// Supervisor invariants the fuzz harness asserts on every tick of app_step(), from the outputs alone:
//  - every command finite and within [0, p_max], every estimate finite, the HAL got exactly what the core output;
//  - an alert for every fault bit, latched fault bits never clear;
//  - the unit mode changes only along a row of the mode table (supervisor/mode_machine.cpp, R-06 cut-out);
//  - no antiskid (slip-controlled or released wheel) outside kGround, kGround kept only above the cut-out;
//  - a wheel of a pair slower than locked_wheel_ratio x its partner above locked_wheel_min_mps is released,
//    and a released wheel gets no torque.
#ifndef TESTS_FUZZ_FUZZ_INVARIANTS_HPP
#define TESTS_FUZZ_FUZZ_INVARIANTS_HPP

#include <cstdint>

#include "config/bcu_params.hpp"
#include "common/bcu_io.hpp"
#include "fuzz_hal.hpp"

namespace fuzz_inv {

class Checker {
public:
    void start(const bcu::BcuParams& p, uint8_t wheels);
    // Traps (after printing the rule) on the first violated invariant.
    void check(const bcu::BcuOutput& out, const fuzz_hal::Bus& bus, uint64_t tick);

private:
    void check_ranges(const bcu::BcuOutput& out, const fuzz_hal::Bus& bus, uint64_t tick) const;
    void check_alerts(const bcu::BcuOutput& out, uint64_t tick) const;
    void check_modes(const bcu::BcuOutput& out, uint64_t tick) const;
    void check_locked_pairs(const bcu::BcuOutput& out, uint64_t tick) const;

    bcu::BcuParams p_{};
    uint8_t wheels_ = 0U;
    bool have_prev_ = false;
    uint8_t prev_mode_ = 0U;
    uint32_t prev_faults_ = 0U;
    float prev_v_ref_mps_ = 0.0f;
};

[[noreturn]] void violation(const char* what, uint64_t tick, int wheel, double value);

}  // namespace fuzz_inv

#endif  // TESTS_FUZZ_FUZZ_INVARIANTS_HPP
