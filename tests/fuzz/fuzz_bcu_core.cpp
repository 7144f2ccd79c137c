// libFuzzer harness: arbitrary input sequences into BcuCore::tick, checked every tick.
// Each input is a sequence of 48-byte records; a record sets every BcuInput field (floats from a table of
// specials or raw bits: NaN, Inf, denormals, out of range; counters and timers raw, so they wrap) and is held
// for 1..64 ticks, so short inputs still drive the state machines through their timers.
// Every tick: each valve command finite and within [0, p_max], v_hat and v_ref finite. A violation traps.
// Built with clang++ -fsanitize=fuzzer,address,undefined when BCU_FUZZ=ON (tools/fuzz.sh); without libFuzzer the
// same entry point is driven by a fixed pseudo-random budget (fuzz_replay_main.cpp) as a CTest entry.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/bcu_core.hpp"

namespace {

uint64_t g_ticks = 0;
bool g_registered = false;

void report_ticks() { std::fprintf(stderr, "fuzz_bcu_core: %llu ticks checked, 0 violations\n",
                                   static_cast<unsigned long long>(g_ticks)); }

struct Reader {
    const uint8_t* data;
    size_t size;
    size_t pos;
    uint8_t u8() { return (pos < size) ? data[pos++] : 0U; }
    uint32_t u32() {
        uint32_t v = 0U;
        for (int k = 0; k < 4; ++k) v = (v << 8U) | u8();
        return v;
    }
    float f32() {
        // One selector byte: specials, scaled plausible values, or raw bits.
        static const float kSpecials[] = {NAN, INFINITY, -INFINITY, -1e30f, 1e30f, 0.0f, -0.0f, 1e-40f,
                                          -1.0f, 1.0f, 0.5f, 2.0f, 20e6f, 25e6f, -5e6f, 64500.0f};
        const uint8_t sel = u8();
        const uint32_t bits = u32();
        if (sel < 64U) {
            return kSpecials[sel % 16U];
        }
        if (sel < 192U) {
            return static_cast<float>(bits % 2000001U) * 1e-6f * ((sel & 1U) ? 1.0f : 25e6f);
        }
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
};

[[noreturn]] void violation(const char* what, uint64_t tick, int wheel, float value) {
    std::fprintf(stderr, "fuzz_bcu_core: VIOLATION %s at tick %llu wheel %d value %g\n", what,
                 static_cast<unsigned long long>(tick), wheel, static_cast<double>(value));
    __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (!g_registered) {
        g_registered = true;
        std::atexit(report_ticks);
    }
    static bcu::BcuCore core;   // reconfigured per input: abnormal initialisation is part of the input
    Reader r{data, size, 0U};
    const bool params_ok = core.configure(bcu::default_params());
    if (!params_ok) {
        violation("default params invalid", 0U, -1, 0.0f);
    }
    const float p_max = core.params().pressure_max_Pa;
    bcu::BcuOutput out{};
    uint64_t local = 0U;
    while (r.pos < r.size && local < 20000U) {
        bcu::BcuInput in{};
        in.time_us = r.u32();
        in.tick = r.u32();
        const uint32_t time_step = r.u8() * 100U;
        for (int i = 0; i < 4; ++i) {
            in.wheel[i].tooth_count = r.u32();
            in.wheel[i].last_edge_time_us = in.time_us - (r.u8() * 40U);
            in.wheel[i].pressure_Pa = r.f32();
            in.pedal_01[i] = r.f32();
        }
        const uint8_t flags = r.u8();
        in.autobrake = static_cast<bcu::AutobrakeSelect>(flags % 7U);
        in.weight_on_wheels = (flags & 0x10U) != 0U;
        in.brake_enable = (flags & 0x20U) != 0U;
        in.gross_weight_kg = r.f32();
        in.program_pins_wheels = r.u8();
        in.last_tick_cycles = r.u32();
        const uint8_t teeth_step = r.u8();
        const uint32_t hold = 1U + (r.u8() % 64U);
        for (uint32_t k = 0U; k < hold; ++k) {
            core.tick(in, out);
            ++g_ticks;
            ++local;
            for (int i = 0; i < 4; ++i) {
                const float c = out.valve_cmd_Pa[i];
                if (!std::isfinite(c) || c < 0.0f || c > p_max) {
                    violation("valve command", g_ticks, i, c);
                }
                if (!std::isfinite(out.wheel[i].torque_cmd_Nm) || !std::isfinite(out.wheel[i].slip_hat)) {
                    violation("wheel diagnostics", g_ticks, i, out.wheel[i].torque_cmd_Nm);
                }
            }
            if (!std::isfinite(out.v_hat_mps) || !std::isfinite(out.v_ref_mps)) {
                violation("speed estimate", g_ticks, -1, out.v_hat_mps);
            }
            // Advance time and teeth like a (possibly absurd) rolling wheel, so counters wrap.
            in.time_us += time_step;
            in.tick += 1U;
            for (int i = 0; i < 4; ++i) {
                in.wheel[i].tooth_count += teeth_step;
                in.wheel[i].last_edge_time_us = in.time_us - static_cast<uint32_t>(i * 13U);
            }
        }
    }
    return 0;
}
