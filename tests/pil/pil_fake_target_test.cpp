// Host side of the PIL link against a fake target (fake_pil_target, in place of qemu-system-arm) that sends
// truncated, cut, garbled, oversized or endless answers. Each case must end with a clear result within the link
// timeout: never a hang, never a crash, never an accepted bad frame.
#include <gtest/gtest.h>

#include <cstdlib>
#include <chrono>
#include <string>

#include "link/firmware_link.hpp"
#include "link/pil_link_internal.hpp"

namespace {

constexpr int kTimeoutMs = 1000;

struct FakeRun {
    bool ok = true;
    int exchanges = 0;
    double seconds = 0.0;
    std::string error;
    sim::LinkHealth health;
    float last_v = -1.0f;
};

// Runs up to n exchanges against the fake target in the given mode; stops at the first failed exchange.
FakeRun run_fake(const char* mode, const int n, const uint32_t tolerated) {
    setenv("BCU_FAKE_TARGET", mode, 1);
    sim::PilOptions o = sim::default_pil_options();
    o.qemu_path = BCU_FAKE_TARGET;
    o.image_path = BCU_FAKE_TARGET;  // must exist; the fake ignores it
    o.timeout_ms = kTimeoutMs;
    o.max_link_errors = tolerated;
    FakeRun r;
    const auto t0 = std::chrono::steady_clock::now();
    {
        sim::PilFirmwareLink link(o);
        EXPECT_TRUE(link.error().empty()) << link.error();
        bcu::BcuOutput out{};
        for (int i = 0; i < n && r.ok; ++i) {
            hal::SensorFrame in{};
            in.tick = static_cast<uint32_t>(i);
            r.ok = link.exchange(in, out);
            if (r.ok) {
                ++r.exchanges;
                r.last_v = out.v_hat_mps;
            }
        }
        r.error = link.error();
        r.health = link.health();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    unsetenv("BCU_FAKE_TARGET");
    return r;
}

TEST(PilFakeTarget, GoodTargetRunsClean) {
    const FakeRun r = run_fake("good", 20, 0U);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.exchanges, 20);
    EXPECT_EQ(r.last_v, 19.0f);
    EXPECT_EQ(r.health.rx_crc_errors + r.health.rx_seq_errors, 0U);
}

// The first answer never completes: the run must fail as a stalled link within the timeout (+ teardown).
void expect_stall(const char* mode) {
    const FakeRun r = run_fake(mode, 5, 10U);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.exchanges, 0);
    EXPECT_NE(r.error.find("stalled"), std::string::npos) << r.error;
    EXPECT_LT(r.seconds, kTimeoutMs / 1000.0 + 1.0);
}

TEST(PilFakeTarget, TruncatedAnswerThenSilenceEndsWithinTheTimeout) { expect_stall("truncate"); }

TEST(PilFakeTarget, AnswerCutInTheMiddleIsALinkError) {
    const FakeRun r = run_fake("cut_then_good", 5, 0U);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("corrupt output frame for tick 0"), std::string::npos) << r.error;
}

TEST(PilFakeTarget, AnswerCutInTheMiddleIsToleratedAndTheLinkResynchronises) {
    const FakeRun r = run_fake("cut_then_good", 10, 1U);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.exchanges, 10);
    EXPECT_EQ(r.health.rx_crc_errors, 1U);  // the cut frame only; the rest of the good one is skipped
    EXPECT_EQ(r.health.rx_seq_errors, 0U);
    EXPECT_EQ(r.last_v, 9.0f);
}

TEST(PilFakeTarget, GarbageWithoutMagicIsSkipped) {
    const FakeRun r = run_fake("garbage_then_good", 10, 0U);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.exchanges, 10);
    EXPECT_EQ(r.last_v, 9.0f);
}

TEST(PilFakeTarget, OversizedLengthFieldIsRejected) {
    const FakeRun r = run_fake("oversized", 5, 0U);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("status 2"), std::string::npos) << r.error;  // DecodeStatus::kBadLength
}

TEST(PilFakeTarget, EndlessGarbageEndsWithinTheTimeout) { expect_stall("babble"); }

TEST(PilFakeTarget, TargetDyingMidFrameIsReported) {
    const FakeRun r = run_fake("die_mid_frame", 5, 10U);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("exited"), std::string::npos) << r.error;
    EXPECT_LT(r.seconds, kTimeoutMs / 1000.0 + 1.0);
}

}  // namespace
