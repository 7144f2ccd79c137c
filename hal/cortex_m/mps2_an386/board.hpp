// Board description: ARM MPS2 FPGA image AN386 (Cortex-M4F), as emulated by QEMU (-M mps2-an386).
#ifndef HAL_CORTEX_M_BOARD_HPP
#define HAL_CORTEX_M_BOARD_HPP

#include <cstdint>

#include "hal/hal_frames.hpp"

namespace hal {
namespace board {

constexpr const char* kName = "mps2-an386 (Cortex-M4F)";
constexpr uint32_t kCoreClockHz = 25000000U;   // MPS2 SYSCLK driving the core and SysTick in QEMU
constexpr uintptr_t kUart0Base = 0x40004000U;  // CMSDK APB UART0
constexpr uint32_t kLinkBaud = 115200U;

// Real-time mode sensor drivers. QEMU's MPS2 has no wheel-speed or pressure hardware: the board reports idle
// sensors (no tooth edges, zero pressure, pedals released, on ground). A real board reads its capture timers,
// ADCs and discrete inputs here.
inline void sample_sensors(SensorFrame& f) {
    f.discretes.weight_on_wheels = true;
    f.discretes.brake_enable = false;
}

}  // namespace board
}  // namespace hal

#endif  // HAL_CORTEX_M_BOARD_HPP
