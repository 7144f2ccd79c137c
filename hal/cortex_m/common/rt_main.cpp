// Real-time run mode: every tick starts on the 7 ms SysTick interrupt. Time is derived from SysTick (QEMU
// implements no DWT; a board with DWT may use DWT_CYCCNT instead, see PORTING.md). hal::cycle_counter() counts the
// cycles spent inside ticks only, so the difference the application takes from one tick start to the next is the
// previous tick's execution time (not the 7 ms period), which the overrun monitor compares with this
// board's budget (board_params.hpp). The loop also keeps its own overrun count and reports it on UART0 about
// once per second.
#include "common/app_entry.hpp"
#include "board.hpp"
#include "board_params.hpp"
#include "cm_mmio.hpp"
#include "cm_target.hpp"
#include "uart_cmsdk.hpp"

namespace hal {
namespace cm {
namespace {

constexpr uint32_t kReload = kTickBudgetCycles;  // cycles per tick
static_assert((kReload - 1U) <= 0x00FFFFFFU, "SysTick reload must fit 24 bits");
constexpr uint32_t kReportEvery = 143U;                                  // ~1 s

volatile uint32_t g_systicks = 0U;
uint32_t g_ticks_started = 0U;
bool g_tick_open = false;
uint32_t g_tick_start_cycles = 0U;
uint32_t g_busy_cycles = 0U;   // cycles spent in completed ticks

struct RtStats {
    uint32_t last_cycles;
    uint32_t max_cycles;
    uint32_t overruns;
};
RtStats g_rt{};

uint32_t systick_cycles() {
    uint32_t ticks = 0U;
    uint32_t current = 0U;
    do {
        ticks = g_systicks;
        current = reg(kSysTickCvr);
    } while (ticks != g_systicks);
    return (ticks * kReload) + ((kReload - 1U) - current);
}

void start_systick() {
    reg(kSysTickRvr) = kReload - 1U;
    reg(kSysTickCvr) = 0U;
    reg(kSysTickCsr) = 7U;  // processor clock, interrupt, enable
}

// Blocks until the next SysTick edge, then samples the board's sensors into the tick's frame.
void begin_tick() {
    const uint32_t seen = g_ticks_started;
    while (g_systicks == seen) {
        wfi();
    }
    g_ticks_started = g_systicks;
    g_tick_start_cycles = systick_cycles();
    SensorFrame& f = sensor_frame();
    f.tick = g_ticks_started;
    f.timer_us = g_ticks_started * kTickUs;
    f.last_tick_cycles = g_rt.last_cycles;
    board::sample_sensors(f);
    g_tick_open = true;
}

void end_tick() {
    g_tick_open = false;
    g_rt.last_cycles = systick_cycles() - g_tick_start_cycles;
    g_busy_cycles += g_rt.last_cycles;
    g_rt.max_cycles = (g_rt.last_cycles > g_rt.max_cycles) ? g_rt.last_cycles : g_rt.max_cycles;
    if ((g_rt.last_cycles >= kReload) || (g_systicks != g_ticks_started)) {
        ++g_rt.overruns;
    }
}

void report() {
    const uintptr_t u = board::kUart0Base;
    uart::put_text(u, "rt tick=");
    uart::put_decimal(u, g_ticks_started);
    uart::put_text(u, " last_cycles=");
    uart::put_decimal(u, g_rt.last_cycles);
    uart::put_text(u, " max_cycles=");
    uart::put_decimal(u, g_rt.max_cycles);
    uart::put_text(u, " budget_cycles=");
    uart::put_decimal(u, kReload);
    uart::put_text(u, " overruns=");
    uart::put_decimal(u, g_rt.overruns);
    uart::put_text(u, "\r\n");
}

}  // namespace

// The application calls hal::wait_for_tick() at the start of app_step(): inside a tick the main loop has
// already opened it returns at once, otherwise it waits for the next SysTick edge.
void mode_wait_for_tick() {
    if (!g_tick_open) {
        begin_tick();
    }
}

uint32_t mode_cycle_counter() {
    return g_tick_open ? (g_busy_cycles + (systick_cycles() - g_tick_start_cycles)) : g_busy_cycles;
}

}  // namespace cm
}  // namespace hal

extern "C" void SysTick_Handler() { hal::cm::g_systicks = hal::cm::g_systicks + 1U; }

extern "C" int bcu_target_main() {
    using namespace hal::cm;
    uart::init(hal::board::kUart0Base, hal::board::kCoreClockHz, hal::board::kLinkBaud);
    uart::put_text(hal::board::kUart0Base, "BCU real-time mode on ");
    uart::put_text(hal::board::kUart0Base, hal::board::kName);
    uart::put_text(hal::board::kUart0Base, "\r\n");
    static_cast<void>(bcu::app_init_board(hal::cm::kTickBudgetCycles));
    start_systick();
    for (;;) {
        begin_tick();
        bcu_tick_begin();
        bcu::app_step();
        bcu_tick_end();
        end_tick();
        if ((g_ticks_started % kReportEvery) == 0U) {
            report();
        }
    }
}
