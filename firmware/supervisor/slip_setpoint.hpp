// Slip setpoint lambda_c. At brake onset it ramps from 0 to the configured value so that the PI meets the
// slip dynamics in the fast, stable region rather than driving a cold integrator through the peak
// (prototype finding 1: a step setpoint from u = 0 falls into a relaxation cycle).
#ifndef BCU_SUPERVISOR_SLIP_SETPOINT_HPP
#define BCU_SUPERVISOR_SLIP_SETPOINT_HPP

#include "common/real.hpp"

namespace bcu {

class SlipSetpoint {
public:
    SlipSetpoint() = default;
    void configure(Real setpoint, Real ramp_s, Real dt_s);
    void start();
    Real update();
    Real value() const { return value_; }

private:
    Real target_{0.07f};
    Real step_per_tick_{0.0016f};
    Real value_{0.0f};
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_SLIP_SETPOINT_HPP
