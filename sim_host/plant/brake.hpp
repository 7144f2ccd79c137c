// Carbon brake: torque proportional to pressure, T_b = K_b * gain_factor * p (the control variable of eq. 2).
// The torque is a friction torque: its sign handling (it opposes rotation and holds a locked wheel, never drives
// it backwards) lives in the wheel rotation integrator (braked_wheel.cpp).
#ifndef SIM_PLANT_BRAKE_HPP
#define SIM_PLANT_BRAKE_HPP

#include "plant/aircraft_params.hpp"

namespace sim {

class Brake {
public:
    // config_gain_factor: PlantConfig::brake_gain_factor; fault_gain_factor: WheelFaults::brake_gain_factor.
    void set_gain_factors(double config_gain_factor, double fault_gain_factor) {
        gain_Nm_per_Pa_ = params::kBrakeGain_NmPerPa * config_gain_factor * fault_gain_factor;
    }
    double torque_Nm(double pressure_Pa) const { return gain_Nm_per_Pa_ * pressure_Pa; }
    double gain_Nm_per_Pa() const { return gain_Nm_per_Pa_; }

private:
    double gain_Nm_per_Pa_ = params::kBrakeGain_NmPerPa;
};

}  // namespace sim

#endif  // SIM_PLANT_BRAKE_HPP
