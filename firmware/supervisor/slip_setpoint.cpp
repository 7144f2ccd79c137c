#include "supervisor/slip_setpoint.hpp"

namespace bcu {

void SlipSetpoint::configure(const Real setpoint, const Real ramp_s, const Real dt_s) {
    target_ = clamp(setpoint, 0.0f, 0.5f);
    const Real ticks = clamp(ramp_s, 0.0f, 10.0f) / clamp(dt_s, 1.0e-4f, 0.1f);
    step_per_tick_ = (ticks >= 1.0f) ? (target_ / ticks) : target_;
    value_ = 0.0f;
}

void SlipSetpoint::start() { value_ = 0.0f; }

Real SlipSetpoint::update() {
    value_ = min_of(value_ + step_per_tick_, target_);
    return value_;
}

}  // namespace bcu
