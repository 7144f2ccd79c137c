// This board's tick-overrun budget, from its core clock (board.hpp): the application takes it in place of
// the flight set's (bcu::app_init_board), so the overrun monitor trips when a tick takes longer than its 7 ms on
// this board, whatever clock the flight set assumes. The HAL sees no parameter set.
#ifndef HAL_CORTEX_M_BOARD_PARAMS_HPP
#define HAL_CORTEX_M_BOARD_PARAMS_HPP

#include <cstdint>

#include "board.hpp"
#include "cm_target.hpp"

namespace hal {
namespace cm {

constexpr uint32_t kTickBudgetCycles = (board::kCoreClockHz / 1000000U) * kTickUs;

}  // namespace cm
}  // namespace hal

#endif  // HAL_CORTEX_M_BOARD_PARAMS_HPP
