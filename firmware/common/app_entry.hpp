// The application's entry points as a target's run loop calls them (hal/cortex_m/common/pil_main.cpp,
// rt_main.cpp). Declared here, in common/, the one firmware folder the HAL may include (core/DESIGN.md, "Layers";
// gate tools/gates/hal_includes.sh), and defined by the application layer (app/bcu_app.cpp): the run loops start
// and pace the application without seeing a firmware internal.
#ifndef BCU_COMMON_APP_ENTRY_HPP
#define BCU_COMMON_APP_ENTRY_HPP

#include <cstdint>

#include "common/bcu_io.hpp"

namespace bcu {

// Power-up with the flight parameter set and this board's tick-overrun budget in CPU cycles, which the
// board derives from its own clock. False when the budget is outside the parameter table's range: the unit then
// runs the flight set as it is and its power-up test fails (degraded mode).
bool app_init_board(uint32_t tick_budget_cycles);
// One tick (BcuParams::tick_s): every input read through the HAL, the core run, every command written.
void app_step();
// Last tick's full output (commands, estimates, alerts) for logging; the host and PIL links report it.
const BcuOutput& app_last_output();

}  // namespace bcu

#endif  // BCU_COMMON_APP_ENTRY_HPP
