// Carbon brake: torque proportional to pressure, T_b = K_b * gain_factor * fault_gain_factor * p (the control
// variable of eq. 2). gain_factor is this brake's nominal gain (PlantConfig::brake_gain_factor, fixed at
// construction); fault_gain_factor is an injected fault's (WheelFaults::brake_gain_factor, 1 when healthy).
// The torque is a friction torque: its sign handling (it opposes rotation and holds a locked wheel, never drives
// it backwards) lives in the wheel rotation integrator (braked_wheel.cpp).
#ifndef SIM_PLANT_BRAKE_HPP
#define SIM_PLANT_BRAKE_HPP

#include "plant/aircraft_params.hpp"

namespace sim {

class Brake {
public:
    explicit Brake(double gain_factor)
        : nominal_Nm_per_Pa_(params::kBrakeGain_NmPerPa * gain_factor), gain_Nm_per_Pa_(nominal_Nm_per_Pa_) {}
    void set_fault_gain_factor(double fault_gain_factor) { gain_Nm_per_Pa_ = nominal_Nm_per_Pa_ * fault_gain_factor; }
    double torque_Nm(double pressure_Pa) const { return gain_Nm_per_Pa_ * pressure_Pa; }
    double gain_Nm_per_Pa() const { return gain_Nm_per_Pa_; }

private:
    double nominal_Nm_per_Pa_;
    double gain_Nm_per_Pa_;
};

}  // namespace sim

#endif  // SIM_PLANT_BRAKE_HPP
