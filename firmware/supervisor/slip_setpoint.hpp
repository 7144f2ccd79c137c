// Slip setpoint lambda_c. At brake onset it approaches the configured value as a first-order response
// lambda_c (1 - e^{-t/tau}): fast where the friction curve is steep and the slip dynamics stable and fast, slow
// near the peak where the loop is slowest (eq. 10) and an overshoot would cross into the unstable region.
// A step from u = 0 falls into a relaxation cycle (prototype finding 1).
#ifndef BCU_SUPERVISOR_SLIP_SETPOINT_HPP
#define BCU_SUPERVISOR_SLIP_SETPOINT_HPP

#include "common/real.hpp"

namespace bcu {

class SlipSetpoint {
public:
    SlipSetpoint() = default;
    void configure(Real setpoint, Real tau_s, Real dt_s);
    void start();
    Real update();
    Real value() const { return value_; }

private:
    Real target_{0.07f};
    Real approach_per_tick_{0.05f};   // dt / tau
    Real value_{0.0f};
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_SLIP_SETPOINT_HPP
