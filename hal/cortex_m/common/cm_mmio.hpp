// Memory-mapped register access for the Cortex-M target HAL. The only place integer-to-pointer casts appear
// (CODING_RULES.md, deviation D1).
#ifndef HAL_CORTEX_M_CM_MMIO_HPP
#define HAL_CORTEX_M_CM_MMIO_HPP

#include <cstdint>

namespace hal {
namespace cm {

inline volatile uint32_t& reg(const uintptr_t address) {
    return *reinterpret_cast<volatile uint32_t*>(address);  // NOLINT(performance-no-int-to-ptr): MMIO, deviation D1
}

// Architectural System Control Space registers (ARMv7-M), identical on Cortex-M4 and Cortex-M7.
constexpr uintptr_t kScbCpacr = 0xE000ED88U;
constexpr uintptr_t kSysTickCsr = 0xE000E010U;
constexpr uintptr_t kSysTickRvr = 0xE000E014U;
constexpr uintptr_t kSysTickCvr = 0xE000E018U;
constexpr uintptr_t kDemcr = 0xE000EDFCU;
constexpr uintptr_t kDwtCtrl = 0xE0001000U;
constexpr uintptr_t kDwtCyccnt = 0xE0001004U;

inline void dsb() { asm volatile("dsb" ::: "memory"); }
inline void isb() { asm volatile("isb" ::: "memory"); }
inline void wfi() { asm volatile("wfi" ::: "memory"); }

}  // namespace cm
}  // namespace hal

#endif  // HAL_CORTEX_M_CM_MMIO_HPP
