// Host HAL backend: the lockstep simulator writes the sensor frame before a tick and reads the commands after.
#ifndef HAL_HOST_HAL_HOST_HPP
#define HAL_HOST_HAL_HOST_HPP

#include "hal/hal_frames.hpp"

namespace hal {
namespace host {

// The one host bus. The simulator owns the timing: nothing here reads a wall clock.
struct Bus {
    SensorFrame in;
    CommandFrame out;
    uint32_t cycles;   // simulated cycle counter: the runner advances it by in.last_tick_cycles per tick
};

Bus& bus();

}  // namespace host
}  // namespace hal

#endif  // HAL_HOST_HAL_HOST_HPP
