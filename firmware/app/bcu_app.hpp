// Application layer: the only firmware code that touches the HAL. One call runs one 7 ms tick:
// read every input through the HAL, run the BCU core, write every command through the HAL.
#ifndef BCU_APP_BCU_APP_HPP
#define BCU_APP_BCU_APP_HPP

#include "core/bcu_io.hpp"

namespace bcu {

void app_init();
void app_step();
// Last tick's full output (commands, estimates, alerts) for logging; the host and PIL links report it.
const BcuOutput& app_last_output();

}  // namespace bcu

#endif  // BCU_APP_BCU_APP_HPP
