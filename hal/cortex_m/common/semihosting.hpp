// ARM semihosting (BKPT 0xAB) calls used by the PIL transport and by stop() under QEMU or a debugger.
#ifndef HAL_CORTEX_M_SEMIHOSTING_HPP
#define HAL_CORTEX_M_SEMIHOSTING_HPP

#include <cstddef>
#include <cstdint>

namespace hal {
namespace cm {
namespace semihost {

// Opens a host file; mode follows fopen indices (0 "r", 1 "rb", 4 "w", 5 "wb"). Returns -1 on failure.
int32_t open(const char* name, uint32_t mode);
// Both return the number of bytes NOT transferred (semihosting convention); -1 on error.
int32_t read(int32_t handle, uint8_t* buf, size_t len);
int32_t write(int32_t handle, const uint8_t* buf, size_t len);
[[noreturn]] void exit(bool success);

}  // namespace semihost
}  // namespace cm
}  // namespace hal

#endif  // HAL_CORTEX_M_SEMIHOSTING_HPP
