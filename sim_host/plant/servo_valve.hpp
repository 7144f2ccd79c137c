// Brake servo-valve: eq. 11 second-order lag from pressure command to brake pressure, exact zero-order-hold
// discretisation per sub-step, pressure clamped to the return pressure and the supply port's pressure, with the
// stuck and slow faults.
#ifndef SIM_PLANT_SERVO_VALVE_HPP
#define SIM_PLANT_SERVO_VALVE_HPP

#include <algorithm>

#include "plant/aircraft_params.hpp"
#include "plant/plant.hpp"

namespace sim {

struct WheelLanes;

class ServoValve {
public:
    using Mode = WheelFaults::Valve;  // kOk, kStuck (output frozen), kSlow (omega0 / slow factor)

    ServoValve();
    // Sub-step length; recomputes the transition matrix only when it or the fault changes.
    void set_step(double h_s);
    void set_fault(Mode mode, double slow_factor);
    void set_command(double p_cmd_Pa) { cmd_Pa_ = p_cmd_Pa; }
    // Pressure at the valve's supply port (hydraulic_system.hpp), its upper limit: the 20 MPa circuit limit when
    // the supply is full, lower when the supply is lost or its selector shut; a stuck spool vents down to it.
    void set_supply_Pa(double supply_Pa) { supply_Pa_ = std::min(std::max(supply_Pa, 0.0), params::kPressureMax_Pa); }
    double supply_Pa() const { return supply_Pa_; }
    // One sub-step of length h (exact for a command held over the sub-step).
    void step();

    double pressure_Pa() const { return p_Pa_; }
    double rate_Pa_s() const { return dp_Pa_s_; }
    double command_Pa() const { return cmd_Pa_; }
    double omega0_rad_s() const { return omega0_; }

private:
    friend class BrakedWheel;  // its four-wheel sub-steps (braked_wheel_x4.cpp) step the valve in vector lanes
    friend struct WheelLanes;  // ... and load and store those lanes
    void update_matrix();

    Mode mode_ = Mode::kOk;
    double omega0_;  // current natural frequency (nominal / slow factor when slow)
    double h_s_ = 0.0;
    double phi_[2][2] = {{1.0, 0.0}, {0.0, 1.0}};  // e^(A h)
    double cmd_Pa_ = 0.0;
    double p_Pa_ = 0.0;
    double dp_Pa_s_ = 0.0;
    double supply_Pa_ = params::kPressureMax_Pa;
};

}  // namespace sim

#endif  // SIM_PLANT_SERVO_VALVE_HPP
