// Processor-in-the-loop run mode: each tick is paced by one sensor frame from the host. The loop decodes the
// frame, runs bcu::app_step() between the tick markers and answers with the full BcuOutput.
//
// Link-error rule (target side): a frame that fails magic/length/CRC/field checks is lost sensor data. The tick
// still runs, on the last good frame advanced by one tick (tick + 1, timer + 7 ms, edge counts held), and the
// answer carries the expected sequence number. A good frame with an unexpected sequence number is counted; a
// newer one is used (frames were missed), an older or repeated one is replaced as above. Counters travel in
// every output frame (hal::link::LinkCounters).
#include "common/app_entry.hpp"
#include "board_params.hpp"
#include "cm_target.hpp"
#include "link/link_frame.hpp"

namespace hal {
namespace cm {

namespace {
uint32_t g_pil_cycles = 0U;   // sum of the frames' last_tick_cycles: the host decides what a tick "took"
}  // namespace

// PIL: the frame has arrived before the tick starts. The cycle counter advances by each frame's last_tick_cycles,
// exactly as the host build's bus does, so the firmware sees the same inputs on both (and the host can inject a
// tick overrun); the real tick cost is measured by the QEMU plugin instead.
void mode_wait_for_tick() {}
uint32_t mode_cycle_counter() { return g_pil_cycles; }

namespace {

struct PilState {
    link::LinkCounters counters;
    SensorFrame last_good;
    uint32_t expected_seq;
};

PilState g_pil{};
uint8_t g_rx_chunk[link::kSensorFrameBytes];
uint8_t g_tx[link::kOutputFrameBytes];

SensorFrame substitute(const SensorFrame& last) {
    SensorFrame f = last;
    f.tick = last.tick + 1U;
    f.timer_us = last.timer_us + kTickUs;
    return f;
}

// Decides the inputs of this tick and the sequence number of the answer.
uint32_t accept(const uint8_t* frame) {
    uint32_t seq = 0U;
    SensorFrame f{};
    const link::DecodeStatus st = link::decode_sensor(frame, seq, f);
    g_pil.counters.last_status = static_cast<uint32_t>(st);
    uint32_t answer_seq = g_pil.expected_seq;
    uint32_t next_expected = g_pil.expected_seq + 1U;
    if (st != link::DecodeStatus::kOk) {
        ++g_pil.counters.crc_errors;
        ++g_pil.counters.substituted;
        f = substitute(g_pil.last_good);
    } else if (seq == g_pil.expected_seq) {
        ++g_pil.counters.frames_good;
    } else if (seq > g_pil.expected_seq) {
        ++g_pil.counters.seq_errors;  // frames were missed; this one is newer and valid: use it, resynchronise
        ++g_pil.counters.frames_good;
        answer_seq = seq;
        next_expected = seq + 1U;
    } else {
        ++g_pil.counters.seq_errors;  // stale or repeated frame: its data is not used, the expectation holds
        ++g_pil.counters.substituted;
        answer_seq = seq;
        next_expected = g_pil.expected_seq;
        f = substitute(g_pil.last_good);
    }
    g_pil.last_good = f;
    g_pil.expected_seq = next_expected;
    g_pil_cycles += f.last_tick_cycles;
    sensor_frame() = f;
    return answer_seq;
}

}  // namespace
}  // namespace cm
}  // namespace hal

extern "C" int bcu_target_main() {
    using namespace hal;
    if (!cm::transport_open()) {
        return 1;
    }
    static_cast<void>(bcu::app_init_board(cm::kTickBudgetCycles));
    link::Framer framer(link::kSensorMagic, link::kSensorFrameBytes);
    for (;;) {
        const size_t n = cm::transport_read(cm::g_rx_chunk, sizeof(cm::g_rx_chunk));
        if (n == 0U) {
            return 0;  // host closed the link: normal end of run
        }
        for (size_t i = 0U; i < n; ++i) {
            if (!framer.push(cm::g_rx_chunk[i])) {
                continue;
            }
            const uint32_t seq = cm::accept(framer.frame());
            bcu_tick_begin();
            bcu::app_step();
            bcu_tick_end();
            link::encode_output(seq, bcu::app_last_output(), cm::g_pil.counters, cm::g_tx);
            if (!cm::transport_write(cm::g_tx, sizeof(cm::g_tx))) {
                return 1;
            }
        }
    }
}
