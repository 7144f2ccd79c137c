#include "semihosting.hpp"

namespace hal {
namespace cm {
namespace semihost {
namespace {

constexpr uint32_t kSysOpen = 0x01U;
constexpr uint32_t kSysWrite = 0x05U;
constexpr uint32_t kSysRead = 0x06U;
constexpr uint32_t kSysExit = 0x18U;
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026U;
constexpr uint32_t kAdpStoppedRunTimeError = 0x20023U;

int32_t call(const uint32_t op, const uint32_t* args) {
    uint32_t result = 0U;
    asm volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xAB\n\tmov %0, r0"
                 : "=r"(result)
                 : "r"(op), "r"(args)
                 : "r0", "r1", "memory");
    return static_cast<int32_t>(result);
}

uint32_t addr(const void* p) { return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(p)); }

size_t length(const char* s) {
    size_t n = 0U;
    while (s[n] != '\0') {
        ++n;
    }
    return n;
}

}  // namespace

int32_t open(const char* name, const uint32_t mode) {
    const uint32_t args[3] = {addr(name), mode, static_cast<uint32_t>(length(name))};
    return call(kSysOpen, args);
}

int32_t read(const int32_t handle, uint8_t* buf, const size_t len) {
    const uint32_t args[3] = {static_cast<uint32_t>(handle), addr(buf), static_cast<uint32_t>(len)};
    return call(kSysRead, args);
}

int32_t write(const int32_t handle, const uint8_t* buf, const size_t len) {
    const uint32_t args[3] = {static_cast<uint32_t>(handle), addr(buf), static_cast<uint32_t>(len)};
    return call(kSysWrite, args);
}

void exit(const bool success) {
    // AArch32 SYS_EXIT takes the reason code itself in r1 (not a pointer).
    const uint32_t reason = success ? kAdpStoppedApplicationExit : kAdpStoppedRunTimeError;
    uint32_t dummy = 0U;
    asm volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xAB\n\tmov %0, r0"
                 : "=r"(dummy)
                 : "r"(kSysExit), "r"(reason)
                 : "r0", "r1", "memory");
    for (;;) {
        asm volatile("" ::: "memory");
    }
}

}  // namespace semihost
}  // namespace cm
}  // namespace hal
