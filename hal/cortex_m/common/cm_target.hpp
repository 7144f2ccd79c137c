// Internal interface between the pieces of the Cortex-M target HAL: the sensor/command store behind the
// bcu_hal.hpp accessors, the run-mode tick source (PIL or real time), the PIL transport and the tick markers.
#ifndef HAL_CORTEX_M_CM_TARGET_HPP
#define HAL_CORTEX_M_CM_TARGET_HPP

#include <cstddef>
#include <cstdint>

#include "hal/hal_frames.hpp"

namespace hal {
namespace cm {

constexpr uint32_t kTickUs = 7000U;

// Inputs the accessors of the current tick read, and the commands the application wrote.
SensorFrame& sensor_frame();
CommandFrame& command_frame();

// Run-mode hooks behind hal::wait_for_tick() and hal::cycle_counter().
void mode_wait_for_tick();
uint32_t mode_cycle_counter();

// PIL byte transport (semihosting files or CMSDK UART). read returns the count read, 0 at end of stream.
bool transport_open();
size_t transport_read(uint8_t* buf, size_t len);
bool transport_write(const uint8_t* buf, size_t len);

// Ends the program: semihosting exit under an emulator / debugger, otherwise a parked core.
[[noreturn]] void stop(bool success);

}  // namespace cm
}  // namespace hal

// Tick markers: one call each around every application tick. The QEMU instruction-count plugin measures the
// guest instructions executed between the entry of bcu_tick_begin and the entry of bcu_tick_end.
extern "C" {
// Entry point of the run mode (PIL or real time), called by Reset_Handler; returns 0 on a normal end.
int bcu_target_main();
// Exception handlers a run mode may override (weak defaults in startup.cpp).
void SysTick_Handler();
void bcu_tick_begin();
void bcu_tick_end();
}

#endif  // HAL_CORTEX_M_CM_TARGET_HPP
