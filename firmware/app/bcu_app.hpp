// Application layer: the only firmware code that touches the HAL. One call runs one tick (BcuParams::tick_s):
// read every input through the HAL, run the BCU core, write every command through the HAL. The entry points a
// target's run loop calls are declared in common/app_entry.hpp; the host tools add the parameter-set variants.
#ifndef BCU_APP_BCU_APP_HPP
#define BCU_APP_BCU_APP_HPP

#include "common/app_entry.hpp"
#include "common/bcu_io.hpp"
#include "config/bcu_params.hpp"

namespace bcu {

// Power-up with the flight parameter set (default_params()).
void app_init();
// Power-up with another parameter set (host parameter studies); false when it fails params_valid(), in which
// case the unit runs the defaults and its power-up test fails (degraded mode).
bool app_init(const BcuParams& p);

}  // namespace bcu

#endif  // BCU_APP_BCU_APP_HPP
