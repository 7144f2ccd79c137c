#include "supervisor/slip_setpoint.hpp"

namespace bcu {

void SlipSetpoint::configure(const Real setpoint, const Real tau_s, const Real dt_s) {
    target_ = clamp(setpoint, 0.0f, 0.5f);
    // Forward-Euler first-order lag; dt / tau <= 1 keeps it monotone.
    approach_per_tick_ = clamp(clamp(dt_s, 1.0e-4f, 0.1f) / clamp(tau_s, 1.0e-4f, 10.0f), 0.0f, 1.0f);
    value_ = 0.0f;
}

void SlipSetpoint::start() { value_ = 0.0f; }

Real SlipSetpoint::update() {
    value_ = min_of(value_ + ((target_ - value_) * approach_per_tick_), target_);
    return value_;
}

}  // namespace bcu
