// Board: ARM MPS2 FPGA image AN500 (Cortex-M7), QEMU -M mps2-an500.
#ifndef HAL_CORTEX_M_BOARD_HPP
#define HAL_CORTEX_M_BOARD_HPP

#include <cstdint>

namespace hal {
namespace board {
constexpr const char* kName = "mps2-an500 (Cortex-M7)";
constexpr uint32_t kCoreClockHz = 50000000U;  // SYSCLK of this FPGA image: core and SysTick clock
}  // namespace board
}  // namespace hal

#include "mps2_family.hpp"

#endif  // HAL_CORTEX_M_BOARD_HPP
