// Processor-in-the-loop link faults: corrupted, truncated, cut, garbled and oversized frames, a dead or stalled
// QEMU and a missing image each end the run cleanly and within the timeout, counted on both sides.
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

TEST(PilLink, CorruptedSensorFrameIsCountedByTargetAndHost) {
    sim::PilOptions o = pil_options();
    REQUIRE_PIL(o);
    o.max_link_errors = 10U;
    sim::PilFirmwareLink pil(o);
    ASSERT_TRUE(pil.error().empty()) << pil.error();
    sim::SyntheticSensors sensors;
    bcu::BcuOutput out{};
    for (int i = 0; i < 20; ++i) {
        if (i == 5) pil.inject_fault(sim::LinkFault::kCorruptPayload);
        if (i == 10) pil.inject_fault(sim::LinkFault::kSkipSequence);
        if (i == 15) pil.inject_fault(sim::LinkFault::kRepeatSequence);
        ASSERT_TRUE(pil.exchange(sensors.next(), out)) << pil.error();
    }
    const sim::LinkHealth& h = pil.health();
    EXPECT_EQ(h.target_crc_errors, 1U);
    EXPECT_EQ(h.target_seq_errors, 3U);   // skip: 1; repeat: the stale frame and then the gap after it
    EXPECT_EQ(h.target_substituted, 2U);  // the corrupt frame and the stale frame
    EXPECT_EQ(h.rx_seq_errors, 1U);       // the answer to the stale frame carries the stale sequence number
}

// Runs n ticks of the synthetic sequence on the PIL link with one fault injected before tick `at`.
sim::LinkHealth run_with_fault(const sim::LinkFault fault, const int at, const int n, bool bit_identical) {
    sim::PilOptions o = pil_options();
    o.max_link_errors = 10U;
    o.timeout_ms = 3000;
    sim::PilFirmwareLink pil(o);
    EXPECT_TRUE(pil.error().empty()) << pil.error();
    const std::vector<bcu::BcuOutput> ref = bit_identical ? host_run(static_cast<size_t>(n)) : std::vector<bcu::BcuOutput>{};
    sim::SyntheticSensors sensors;
    bcu::BcuOutput out{};
    for (int i = 0; i < n; ++i) {
        if (i == at) pil.inject_fault(fault);
        const bool ok = pil.exchange(sensors.next(), out);
        EXPECT_TRUE(ok) << "tick " << i << ": " << pil.error();
        if (!ok) break;
        if (bit_identical) {
            EXPECT_TRUE(same_bits(ref[static_cast<size_t>(i)], out, static_cast<size_t>(i)));
        }
    }
    EXPECT_EQ(pil.health().frames, static_cast<uint64_t>(n));
    return pil.health();
}

TEST(PilLink, TruncatedSensorFrameThenSilenceEndsWithinTheTimeout) {
    sim::PilOptions o = pil_options();
    REQUIRE_PIL(o);
    o.timeout_ms = 3000;   // also bounds QEMU start-up, slow on a loaded machine
    o.max_link_errors = 10U;
    const auto t0 = std::chrono::steady_clock::now();
    {
        sim::PilFirmwareLink pil(o);
        sim::SyntheticSensors sensors;
        bcu::BcuOutput out{};
        ASSERT_TRUE(pil.exchange(sensors.next(), out)) << pil.error();
        pil.inject_fault(sim::LinkFault::kTruncate);
        const auto t1 = std::chrono::steady_clock::now();
        EXPECT_FALSE(pil.exchange(sensors.next(), out));  // the target waits for the rest: no answer
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        EXPECT_GE(s, 2.9);
        EXPECT_LT(s, 4.5);
        EXPECT_NE(pil.error().find("stalled"), std::string::npos) << pil.error();
    }  // closing the link: the target reads end of file with half a frame buffered and exits
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(total, 9.0);
}

TEST(PilLink, SensorFrameCutInTheMiddleThenGoodFrameIsOneLostFrame) {
    REQUIRE_PIL(pil_options());
    const sim::LinkHealth h = run_with_fault(sim::LinkFault::kTruncateThenFrame, 5, 20, false);
    EXPECT_EQ(h.target_crc_errors, 1U);   // half frame + first half of the good one: CRC error, one substituted tick
    EXPECT_EQ(h.target_substituted, 1U);  // the rest of the good frame holds no magic and is skipped
    EXPECT_EQ(h.target_seq_errors, 0U);
    EXPECT_EQ(h.rx_crc_errors + h.rx_seq_errors, 0U);
}

TEST(PilLink, GarbageWithoutMagicBeforeASensorFrameIsSkippedBitIdentically) {
    REQUIRE_PIL(pil_options());
    const sim::LinkHealth h = run_with_fault(sim::LinkFault::kGarbagePrefix, 7, 40, true);
    EXPECT_EQ(h.target_crc_errors + h.target_seq_errors + h.target_substituted, 0U);
}

TEST(PilLink, OversizedLengthFieldIsRejectedByTheTarget) {
    REQUIRE_PIL(pil_options());
    const sim::LinkHealth h = run_with_fault(sim::LinkFault::kOversizedLength, 3, 20, false);
    EXPECT_EQ(h.target_crc_errors, 1U);
    EXPECT_EQ(h.target_substituted, 1U);
    EXPECT_EQ(h.target_seq_errors, 0U);
}

TEST(PilLink, LinkErrorFailsTheRunByDefault) {
    const sim::PilOptions o = pil_options();
    REQUIRE_PIL(o);
    sim::PilFirmwareLink pil(o);
    sim::SyntheticSensors sensors;
    bcu::BcuOutput out{};
    ASSERT_TRUE(pil.exchange(sensors.next(), out)) << pil.error();
    pil.inject_fault(sim::LinkFault::kCorruptPayload);
    EXPECT_FALSE(pil.exchange(sensors.next(), out));
    EXPECT_NE(pil.error().find("target rejected sensor frame 1"), std::string::npos) << pil.error();
    EXPECT_FALSE(pil.exchange(sensors.next(), out));  // stays broken
}

// Starts a PIL link with a 3 s limit (the same limit bounds QEMU's start-up, which takes well over 1 s on a loaded
// 2-core machine), completes one exchange, sends QEMU `sig`, and times the exchanges that follow until one fails
// (at most ten). A stopped QEMU is continued afterwards so that the link can tear it down.
struct SignalledRun {
    bool failed = false;
    double seconds = 0.0;
    std::string error;
};

// True when /proc/PID/stat shows the process stopped (state T).
bool process_stopped(const pid_t pid) {
    std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
    if (f == nullptr) {
        return false;
    }
    char buf[512] = {0};
    const size_t n = std::fread(buf, 1, sizeof(buf) - 1U, f);
    std::fclose(f);
    const std::string stat(buf, n);
    const size_t close = stat.rfind(')');
    return (close != std::string::npos) && (close + 2U < stat.size()) && (stat[close + 2U] == 'T');
}

SignalledRun run_after_signal(const int sig) {
    sim::PilOptions o = pil_options();
    o.timeout_ms = 3000;
    sim::PilFirmwareLink pil(o);
    sim::SyntheticSensors sensors;
    bcu::BcuOutput out{};
    SignalledRun r;
    EXPECT_TRUE(pil.exchange(sensors.next(), out)) << pil.error();
    kill(pil.qemu_pid(), sig);
    if (sig == SIGSTOP) {
        // The stop is asynchronous: wait (bounded) until the kernel shows QEMU stopped, so that the exchanges below
        // meet a stalled target and not one still answering (this test failed about once in six runs without it).
        for (int k = 0; k < 200 && !process_stopped(pil.qemu_pid()); ++k) {
            usleep(1000);
        }
    }
    const auto t0 = std::chrono::steady_clock::now();
    bool ok = true;
    // Frames the target had already answered before it stopped may still be read at once; the stall shows on the
    // first exchange it cannot answer.
    for (int i = 0; i < 10 && ok; ++i) {
        ok = pil.exchange(sensors.next(), out);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sig == SIGSTOP) {
        kill(pil.qemu_pid(), SIGCONT);
    }
    r.failed = !ok;
    r.error = pil.error();
    return r;
}

TEST(PilLink, DeadQemuEndsTheRunWithinTheTimeout) {
    REQUIRE_PIL(pil_options());
    const SignalledRun r = run_after_signal(SIGKILL);
    EXPECT_TRUE(r.failed);
    EXPECT_LT(r.seconds, 3.0);
    EXPECT_NE(r.error.find("QEMU"), std::string::npos) << r.error;
    std::printf("dead QEMU reported after %.3f s: %s\n", r.seconds, r.error.c_str());
}

TEST(PilLink, StalledQemuEndsTheRunWithinTheTimeout) {
    REQUIRE_PIL(pil_options());
    const SignalledRun r = run_after_signal(SIGSTOP);
    EXPECT_TRUE(r.failed);
    EXPECT_GE(r.seconds, 2.9);
    EXPECT_LT(r.seconds, 4.5);
    EXPECT_NE(r.error.find("stalled"), std::string::npos) << r.error;
}

TEST(PilLink, MissingImageIsAClearError) {
    sim::PilOptions o = pil_options();
    o.image_path = "/nonexistent/bcu_pil.elf";
    std::unique_ptr<sim::FirmwareLink> pil = sim::make_pil_link(o);
    bcu::BcuOutput out{};
    EXPECT_FALSE(pil->exchange(hal::SensorFrame{}, out));
    EXPECT_NE(pil->error().find("PIL image not found"), std::string::npos) << pil->error();
}

}  // namespace
