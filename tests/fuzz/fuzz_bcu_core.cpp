// libFuzzer harness (R-01, R-02 and the supervisor invariants of fuzz_invariants.hpp): arbitrary input sequences
// into bcu::app_step() through a fuzzing HAL (fuzz_hal.hpp), so the HAL-to-input mapping of the application layer
// is fuzzed with the core. An input is
//   header: parameter variations (each a field of BcuParams scaled by 2^((b - 128) / 32), kept only when the set
//           still passes params_valid(); one input in 16 keeps an invalid set, which must fail the power-up test),
//           the start time (near the 2^32 wrap one time in four) and the program pins;
//   records: 1 op byte (3 bits: which input changes, 5 bits: how many ticks the input is then held, 1..962) and
//            0-6 payload bytes, so a 4 kB input reaches the 20 000-tick cap.
// Wheels roll like (possibly absurd) wheels: each keeps a tooth step per tick and an edge-time mode, fresh (edge a
// little before the tick), stale (edge up to ~35 min old: an open sensor), future (edge after the tick) or raw.
// Every tick the checker asserts the invariants; a violation prints the rule and traps.
// Built with clang++ -fsanitize=fuzzer,address,undefined when BCU_FUZZ=ON (tools/fuzz.sh); without libFuzzer the
// same entry point is driven by a fixed pseudo-random budget (fuzz_replay_main.cpp) as a CTest entry.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "app/bcu_app.hpp"
#include "config/bcu_params.hpp"
#include "config/param_table.hpp"
#include "fuzz_hal.hpp"
#include "fuzz_invariants.hpp"

namespace {

constexpr uint64_t kTickCap = 20000U;
uint64_t g_ticks = 0;
uint64_t g_capped = 0;
uint64_t g_inputs = 0;
bool g_registered = false;
uint64_t g_mode_ticks[8] = {};   // ticks per unit mode, and (index 6, 7) with a wheel in kAntiskid / kReleased

void report_ticks() {
    std::fprintf(stderr, "fuzz_bcu_core: %llu ticks checked over %llu inputs (%llu reached the %llu-tick cap), "
                 "0 violations\n", static_cast<unsigned long long>(g_ticks), static_cast<unsigned long long>(g_inputs),
                 static_cast<unsigned long long>(g_capped), static_cast<unsigned long long>(kTickCap));
    std::fprintf(stderr, "fuzz_bcu_core: ticks per mode: power-up %llu, air %llu, touchdown %llu, ground %llu, "
                 "low speed %llu, degraded %llu; with a wheel in antiskid %llu, released %llu\n",
                 static_cast<unsigned long long>(g_mode_ticks[0]), static_cast<unsigned long long>(g_mode_ticks[1]),
                 static_cast<unsigned long long>(g_mode_ticks[2]), static_cast<unsigned long long>(g_mode_ticks[3]),
                 static_cast<unsigned long long>(g_mode_ticks[4]), static_cast<unsigned long long>(g_mode_ticks[5]),
                 static_cast<unsigned long long>(g_mode_ticks[6]), static_cast<unsigned long long>(g_mode_ticks[7]));
}

void count_modes(const bcu::BcuOutput& out) {
    ++g_mode_ticks[out.mode & 7U];
    bool antiskid = false;
    bool released = false;
    for (const bcu::WheelDiag& w : out.wheel) {
        antiskid = antiskid || (w.mode == 1U);
        released = released || (w.mode == 2U);
    }
    g_mode_ticks[6] += antiskid ? 1U : 0U;
    g_mode_ticks[7] += released ? 1U : 0U;
}

struct Reader {
    const uint8_t* data;
    size_t size;
    size_t pos;
    bool more() const { return pos < size; }
    uint8_t u8() { return (pos < size) ? data[pos++] : 0U; }
    uint16_t u16() { return static_cast<uint16_t>((u8() << 8U) | u8()); }
    uint32_t u32() { return (static_cast<uint32_t>(u16()) << 16U) | u16(); }
    // Selector byte: a special (NaN, Inf, denormal, out of range), a plausible value (2 bytes) or raw bits (4).
    float f32(const float scale) {
        static const float kSpecials[] = {NAN, INFINITY, -INFINITY, -1e30f, 1e30f, 0.0f, -0.0f, 1e-40f,
                                          -1.0f, 1.0f, 0.5f, 2.0f, 20e6f, 25e6f, -5e6f, 64500.0f};
        const uint8_t sel = u8();
        if (sel < 48U) return kSpecials[sel % 16U];
        if (sel < 240U) return static_cast<float>(u16()) * (scale / 65535.0f) * ((sel & 1U) ? 1.0f : 1.25f);
        const uint32_t bits = u32();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
};

bcu::BcuParams fuzz_params(Reader& r) {
    bcu::BcuParams p = bcu::default_params();
    const uint8_t n = static_cast<uint8_t>(r.u8() % 8U);
    const bool keep_invalid = (n == 7U) && ((r.u8() & 1U) != 0U);
    for (uint8_t k = 0U; k < n; ++k) {
        const uint8_t which = r.u8();
        const float scale = std::exp2((static_cast<float>(r.u8()) - 128.0f) / 32.0f);
        bcu::BcuParams trial = p;
        // Any entry of the parameter table (firmware/config/param_table.hpp): a real field is scaled, a count is
        // scaled in float and held inside uint32_t before the conversion (repeated scaling overflowed it).
        const bcu::ParamEntry& e = bcu::kParamTable[which % bcu::kParamCount];
        if (e.real != nullptr) {
            trial.*e.real *= scale;
        } else {
            const float counted = std::min(static_cast<float>(trial.*e.count) * scale, 4.0e9f);
            trial.*e.count = static_cast<uint32_t>(counted);
        }
        if (keep_invalid || bcu::params_valid(trial)) p = trial;
    }
    return p;
}

enum class EdgeMode : uint8_t { kFresh = 0U, kStale = 1U, kFuture = 2U, kRaw = 3U };

struct WheelSim {
    uint32_t teeth_per_tick;
    EdgeMode mode;
    uint32_t edge_offset_us;
};

uint32_t edge_time(const WheelSim& w, const uint32_t now_us, const uint32_t raw) {
    switch (w.mode) {
        case EdgeMode::kFresh: return now_us - (w.edge_offset_us % 7000U);
        case EdgeMode::kStale: return now_us - 500000U - w.edge_offset_us * 997U;
        case EdgeMode::kFuture: return now_us + 1U + w.edge_offset_us;
        case EdgeMode::kRaw:
        default: return raw;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (!g_registered) {
        g_registered = true;
        std::atexit(report_ticks);
    }
    ++g_inputs;
    Reader r{data, size, 0U};
    const bcu::BcuParams p = fuzz_params(r);
    fuzz_hal::Bus& bus = fuzz_hal::bus();
    bus = fuzz_hal::Bus{};
    const bool ok = bcu::app_init(p);
    if (ok != bcu::params_valid(p)) fuzz_inv::violation("app_init result differs from params_valid", 0U, -1, 0.0);
    const bcu::BcuParams used = ok ? p : bcu::default_params();
    hal::SensorFrame& in = bus.in;
    const uint8_t start = r.u8();
    in.timer_us = ((start & 3U) == 0U) ? (0xFFFFFFFFU - r.u16() * 100U) : r.u32();
    in.tick = r.u32();
    in.discretes.program_pins_wheels = r.u8();
    in.discretes.weight_on_wheels = true;
    in.discretes.gross_weight_kg = 64500.0f;
    fuzz_inv::Checker checker;
    WheelSim sim[4] = {{10U, EdgeMode::kFresh, 0U}, {10U, EdgeMode::kFresh, 0U}, {10U, EdgeMode::kFresh, 0U},
                       {10U, EdgeMode::kFresh, 0U}};
    uint32_t time_step_us = 7000U;
    uint32_t tick_cycles = 100000U;
    const bcu::BcuOutput& out = bcu::app_last_output();
    uint64_t local = 0U;
    while (r.more() && local < kTickCap) {
        const uint8_t op = r.u8();
        const uint32_t code = op >> 3U;
        const uint32_t hold = 1U + code * code;
        switch (op & 7U) {
            case 0U: {   // one wheel: tooth step, edge mode and offset
                const uint8_t w = r.u8();
                sim[w & 3U].mode = static_cast<EdgeMode>((w >> 2U) & 3U);
                sim[w & 3U].teeth_per_tick = (w & 0x10U) ? r.u16() : r.u8();
                sim[w & 3U].edge_offset_us = r.u16();
                break;
            }
            case 1U: {   // one wheel's pressure transducer
                const uint8_t w = r.u8();
                in.pressure_Pa[w & 3U] = r.f32(25e6f);
                break;
            }
            case 2U:     // pedals
                in.pilot.pedal_left_01 = r.f32(1.0f);
                in.pilot.pedal_right_01 = r.f32(1.0f);
                break;
            case 3U: {   // discretes and selector (the selector byte is raw: invalid enumerators included)
                const uint8_t f = r.u8();
                in.discretes.weight_on_wheels = (f & 1U) != 0U;
                in.discretes.brake_enable = (f & 2U) != 0U;
                const uint8_t sel = static_cast<uint8_t>(f >> 2U);
                std::memcpy(&in.pilot.autobrake, &sel, sizeof sel);
                in.discretes.program_pins_wheels = r.u8();   // latched at power-up: later changes must not matter
                break;
            }
            case 4U: in.discretes.gross_weight_kg = r.f32(100000.0f); break;
            case 5U: tick_cycles = ((op & 0x08U) != 0U) ? r.u32() : (static_cast<uint32_t>(r.u16()) * 40U); break;
            case 6U: {   // tick period (jitter, stalls) or a timer jump
                const uint8_t t = r.u8();
                if ((t & 0x80U) != 0U) in.timer_us += r.u32();
                time_step_us = static_cast<uint32_t>(t & 0x7FU) * 110U;
                break;
            }
            default: break;   // hold the inputs
        }
        for (uint32_t k = 0U; k < hold && local < kTickCap; ++k) {
            if (local == 0U) {   // the unit latches its wheel count from the pins of its first tick
                const uint8_t pins = in.discretes.program_pins_wheels;
                checker.start(used, (pins >= 1U && pins <= 4U) ? pins : used.braked_wheels);
            }
            bus.valve_writes = 0U;
            bcu::app_step();
            ++g_ticks;
            ++local;
            checker.check(out, bus, g_ticks);
            count_modes(out);
            bus.cycles += tick_cycles;
            in.timer_us += time_step_us;
            in.tick += 1U;
            for (int i = 0; i < 4; ++i) {
                in.wheel[i].edge_count += sim[i].teeth_per_tick;
                in.wheel[i].last_edge_time_us =
                    edge_time(sim[i], in.timer_us, in.wheel[i].last_edge_time_us + sim[i].edge_offset_us);
            }
        }
    }
    g_capped += (local >= kTickCap) ? 1U : 0U;
    return 0;
}
