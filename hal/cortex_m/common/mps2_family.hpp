// What every ARM MPS2 FPGA board shares as QEMU emulates it: UART0 address, link baud rate, and the real-time
// mode sensor drivers. Included by each mps2_*/board.hpp after it has set its name and core clock.
#ifndef HAL_CORTEX_M_MPS2_FAMILY_HPP
#define HAL_CORTEX_M_MPS2_FAMILY_HPP

#include <cstdint>

#include "hal/hal_frames.hpp"

namespace hal {
namespace board {

constexpr uintptr_t kUart0Base = 0x40004000U;  // CMSDK APB UART0
constexpr uint32_t kLinkBaud = 115200U;

// QEMU's MPS2 has no wheel-speed or pressure hardware: the board reports idle sensors (no tooth edges, zero
// pressure, pedals released, on ground). A real board reads its capture timers, ADCs and discrete inputs here.
inline void sample_sensors(SensorFrame& f) {
    f.discretes.weight_on_wheels = true;
    f.discretes.brake_enable = false;
}

}  // namespace board
}  // namespace hal

#endif  // HAL_CORTEX_M_MPS2_FAMILY_HPP
