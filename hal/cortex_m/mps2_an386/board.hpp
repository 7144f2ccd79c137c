// Board: ARM MPS2 FPGA image AN386 (Cortex-M4F), QEMU -M mps2-an386.
#ifndef HAL_CORTEX_M_BOARD_HPP
#define HAL_CORTEX_M_BOARD_HPP

#include <cstdint>

namespace hal {
namespace board {
constexpr const char* kName = "mps2-an386 (Cortex-M4F)";
constexpr uint32_t kCoreClockHz = 25000000U;  // SYSCLK of this FPGA image: core and SysTick clock
}  // namespace board
}  // namespace hal

#include "mps2_family.hpp"

#endif  // HAL_CORTEX_M_BOARD_HPP
