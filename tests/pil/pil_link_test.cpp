// Processor-in-the-loop tests: the Cortex-M4F and M7 images in QEMU against the host build of the same firmware
// (bit identity over both transports, each board's overrun budget, deterministic instruction counts).
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "pil_test_common.hpp"

namespace {

using pil_test::expect_bit_identical;
using pil_test::host_run;
using pil_test::on_path;
using pil_test::pil_options;
using pil_test::same_bits;

TEST(PilLink, TwoThousandTicksBitIdenticalToHost) {
    const sim::PilOptions o = pil_options();
    REQUIRE_PIL(o);
    std::unique_ptr<sim::FirmwareLink> pil = sim::make_pil_link(o);
    ASSERT_TRUE(pil->error().empty()) << pil->error();
    const auto t0 = std::chrono::steady_clock::now();
    expect_bit_identical(*pil, 2000U);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("PIL (semihosting FIFOs): 2000 ticks in %.2f s including the host reference = %.0f ticks/s\n", s,
                2000.0 / s);
    sim::LinkHealth h;
    ASSERT_TRUE(sim::pil_link_health(*pil, h));
    EXPECT_EQ(h.frames, 2000U);
    EXPECT_EQ(h.target_crc_errors + h.target_seq_errors + h.rx_crc_errors + h.rx_seq_errors, 0U);
}

TEST(PilLink, CortexM7ImageBitIdenticalToHost) {
    sim::PilOptions o = pil_options();
    o.image_path = BCU_PIL_M7_IMAGE;
    o.machine = "mps2-an500";
    REQUIRE_PIL(o);
    std::unique_ptr<sim::FirmwareLink> pil = sim::make_pil_link(o);
    ASSERT_TRUE(pil->error().empty()) << pil->error();
    expect_bit_identical(*pil, 2000U);
}

// R-12 on the QEMU boards: the overrun budget is the board's own 7 ms (board.hpp clock x tick; board_params.hpp),
// so a tick reported one cycle over it, four times in a row, reverts the unit, and one exactly at it never does.
// (Before, both boards counted against 7 ms at 168 MHz and tripped only at 6.7 x / 3.4 x the tick.)
uint32_t first_overrun_tick(sim::FirmwareLink& pil, const uint32_t tick_cycles) {
    sim::SyntheticSensors sensors;
    bcu::BcuOutput out{};
    for (uint32_t i = 0U; i < 60U; ++i) {
        hal::SensorFrame f = sensors.next();
        f.last_tick_cycles = tick_cycles;
        EXPECT_TRUE(pil.exchange(f, out)) << pil.error();
        if ((out.faults & (1U << 25U)) != 0U) return i;   // fault::kOverrun
    }
    return 0xFFFFFFFFU;
}

TEST(PilLink, R12_OverrunBudgetIsEachBoardsOwnTick) {
    struct Board {
        const char* image;
        const char* machine;
        double clock_hz;   // hal/cortex_m/mps2_*/board.hpp kCoreClockHz
    };
    const sim::PilOptions base = pil_options();
    for (const Board& b : {Board{"", "mps2-an386", 25.0e6}, Board{BCU_PIL_M7_IMAGE, "mps2-an500", 50.0e6}}) {
        sim::PilOptions o = base;
        if (b.image[0] != '\0') o.image_path = b.image;
        o.machine = b.machine;
        REQUIRE_PIL(o);
        const uint32_t budget = static_cast<uint32_t>(b.clock_hz * 0.007);
        for (const uint32_t cycles : {budget, budget + 1U}) {
            std::unique_ptr<sim::FirmwareLink> pil = sim::make_pil_link(o);
            ASSERT_TRUE(pil->error().empty()) << pil->error();
            const uint32_t k = first_overrun_tick(*pil, cycles);
            std::printf("R-12 %s: %u cycles per tick (%.6f x the 7 ms tick at %.0f MHz): overrun %s\n", b.machine,
                        cycles, static_cast<double>(cycles) / budget, b.clock_hz / 1e6,
                        (k == 0xFFFFFFFFU) ? "never" : ("at tick " + std::to_string(k)).c_str());
            if (cycles == budget) {
                EXPECT_EQ(k, 0xFFFFFFFFU) << b.machine << ": tripped at exactly the budget";
            } else {
                EXPECT_EQ(k, 3U) << b.machine << ": more than 3 overruns in a row must trip on the 4th";
            }
        }
    }
}

TEST(PilLink, UartTransportBitIdenticalToHost) {
    sim::PilOptions o = pil_options();
    o.transport = sim::PilTransport::kUart;
    o.image_path.clear();
    std::unique_ptr<sim::FirmwareLink> pil = sim::make_pil_link(o);
    if (pil->error().find("not found") != std::string::npos) {
        GTEST_SKIP() << pil->error();
    }
    ASSERT_TRUE(pil->error().empty()) << pil->error();
    const auto t0 = std::chrono::steady_clock::now();
    expect_bit_identical(*pil, 200U);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("PIL (CMSDK UART): 200 ticks in %.2f s = %.0f ticks/s\n", s, 200.0 / s);
}

TEST(PilLink, InstructionCountsAreDeterministic) {
    sim::PilOptions o = pil_options();
    REQUIRE_PIL(o);
    o.insn_report = true;
    std::vector<uint64_t> first;
    for (int run = 0; run < 2; ++run) {
        std::unique_ptr<sim::FirmwareLink> pil = sim::make_pil_link(o);
        ASSERT_TRUE(pil->error().empty()) << pil->error();
        sim::SyntheticSensors sensors;
        bcu::BcuOutput out{};
        for (int i = 0; i < 300; ++i) {
            ASSERT_TRUE(pil->exchange(sensors.next(), out)) << pil->error();
        }
        sim::TickTiming t;
        ASSERT_TRUE(sim::pil_tick_timing(*pil, t));
        ASSERT_EQ(t.ticks, 300U);
        EXPECT_GT(t.tick_insns_max, 0U);
        if (run == 0) {
            first = t.per_tick;
        } else {
            EXPECT_EQ(first, t.per_tick);
        }
    }
}

}  // namespace
