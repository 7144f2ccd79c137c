// Polled driver for the ARM CMSDK APB UART (MPS2 boards; QEMU -serial).
#ifndef HAL_CORTEX_M_UART_CMSDK_HPP
#define HAL_CORTEX_M_UART_CMSDK_HPP

#include <cstddef>
#include <cstdint>

namespace hal {
namespace cm {
namespace uart {

void init(uintptr_t base, uint32_t clock_hz, uint32_t baud);
void put(uintptr_t base, uint8_t byte);
uint8_t get(uintptr_t base);  // blocks until a byte is received
void put_text(uintptr_t base, const char* text);
void put_decimal(uintptr_t base, uint32_t value);

}  // namespace uart
}  // namespace cm
}  // namespace hal

#endif  // HAL_CORTEX_M_UART_CMSDK_HPP
