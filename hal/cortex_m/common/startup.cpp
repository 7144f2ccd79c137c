// Cortex-M startup shared by every board: vector table, reset handler (FPU enable through CPACR, .data copy,
// .bss clear, constant-initialisation check), default exception handlers. No C runtime start files are linked.
#include <cstdint>

#include "cm_mmio.hpp"
#include "cm_target.hpp"

extern "C" {
// Linker-script symbols (sections.ld).
extern uint32_t __data_load__;
extern uint32_t __data_start__;
extern uint32_t __data_end__;
extern uint32_t __bss_start__;
extern uint32_t __bss_end__;
extern uint32_t __stack_top__;
extern uint32_t __init_array_start;
extern uint32_t __init_array_end;

[[noreturn]] void Reset_Handler();
void Default_Handler();
void NMI_Handler() __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler() __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler() __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler() __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler() __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
}

namespace {

using Handler = void (*)();
constexpr uint32_t kExternalIrqs = 48U;

struct VectorTable {
    const uint32_t* initial_sp;
    Handler system[15];
    Handler irq[kExternalIrqs];
};

}  // namespace

// Constant-initialised (addresses only), so it is placed in .isr_vector without any run-time initialisation.
extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable g_vector_table = {
    &__stack_top__,
    {&Reset_Handler, &NMI_Handler, &HardFault_Handler, &MemManage_Handler, &BusFault_Handler, &UsageFault_Handler,
     nullptr, nullptr, nullptr, nullptr, &SVC_Handler, nullptr, nullptr, &PendSV_Handler, &SysTick_Handler},
    {&Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler,
     &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler,
     &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler,
     &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler,
     &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler,
     &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler,
     &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler,
     &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler, &Default_Handler},
};

extern "C" void Default_Handler() { hal::cm::stop(false); }

extern "C" void Reset_Handler() {
#if defined(__ARM_FP)
    // CP10/CP11 full access before the first floating-point instruction (the FPU is off out of reset).
    hal::cm::reg(hal::cm::kScbCpacr) |= (0xFU << 20U);
    hal::cm::dsb();
    hal::cm::isb();
#endif  // an FPU-less core (Cortex-M3, fixed-point build) has no CPACR

    // Linker-defined bounds are distinct symbols by construction (CODING_RULES.md deviation D2).
    const uint32_t* src = &__data_load__;
    // cppcheck-suppress comparePointers
    for (uint32_t* dst = &__data_start__; dst < &__data_end__; ++dst) {
        *dst = *src;
        ++src;
    }
    // cppcheck-suppress comparePointers
    for (uint32_t* dst = &__bss_start__; dst < &__bss_end__; ++dst) {
        *dst = 0U;
    }
    // Every static object must be constant-initialised: a dynamic initialiser is a build error caught by the
    // image gate (tools/gates/check_image.sh), and stops the target here if one slipped through.
    if (&__init_array_start != &__init_array_end) {
        hal::cm::stop(false);
    }
    // ISO C++ forbids calling main(): the run mode's entry point is bcu_target_main().
    const int rc = bcu_target_main();
    hal::cm::stop(rc == 0);
}
