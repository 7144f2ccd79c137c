// Board: ARM MPS2 FPGA image AN385 (Cortex-M3, no FPU), QEMU -M mps2-an385. Runs the fixed-point build only
// (BCU_NUMERIC=fixed, firmware/common/FIXED_POINT.md): the image links no floating-point routine.
#ifndef HAL_CORTEX_M_BOARD_HPP
#define HAL_CORTEX_M_BOARD_HPP

#include <cstdint>

namespace hal {
namespace board {
constexpr const char* kName = "mps2-an385 (Cortex-M3)";
constexpr uint32_t kCoreClockHz = 25000000U;  // SYSCLK of this FPGA image: core and SysTick clock
}  // namespace board
}  // namespace hal

#include "mps2_family.hpp"

#endif  // HAL_CORTEX_M_BOARD_HPP
