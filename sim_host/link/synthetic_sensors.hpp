// Synthetic, open-loop sensor sequence for link tests and timing runs: an aircraft decelerating from 70 m/s with
// four braked wheels (tooth edges of a 64-tooth wheel, brake pressure ramps, pedals, autobrake, discretes).
// Deterministic and independent of the firmware's answers, so two links see exactly the same inputs.
#ifndef SIM_LINK_SYNTHETIC_SENSORS_HPP
#define SIM_LINK_SYNTHETIC_SENSORS_HPP

#include <cstdint>

#include "hal/hal_frames.hpp"

namespace sim {

class SyntheticSensors {
public:
    SyntheticSensors();
    // Frame of the next tick (tick 0, 1, ...).
    hal::SensorFrame next();

private:
    uint32_t tick_ = 0U;
    double angle_rad_[hal::kWheelChannels] = {};
    uint32_t edges_[hal::kWheelChannels] = {};
    uint32_t last_edge_us_[hal::kWheelChannels] = {};
};

}  // namespace sim

#endif  // SIM_LINK_SYNTHETIC_SENSORS_HPP
