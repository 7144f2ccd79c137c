#include <gtest/gtest.h>

#include <cstring>

#include "link/link_frame.hpp"

namespace {

using namespace hal::link;

hal::SensorFrame sample_frame() {
    hal::SensorFrame f{};
    f.tick = 42U;
    f.timer_us = 294000U;
    f.last_tick_cycles = 1234U;
    for (uint32_t i = 0U; i < hal::kWheelChannels; ++i) {
        f.wheel[i] = {1000U + i, 293000U + i};
        f.pressure_Pa[i] = 1.5e6f * static_cast<float>(i + 1U);
    }
    f.pilot = {0.25f, 0.75f, hal::AutobrakeSelector::kRto};
    f.discretes = {true, false, 61234.5f, 4U};
    return f;
}

TEST(LinkCodec, Crc32KnownAnswer) {
    const char* s = "123456789";
    EXPECT_EQ(crc32(reinterpret_cast<const uint8_t*>(s), 9U), 0xCBF43926U);
}

TEST(LinkCodec, SensorRoundTripIsBitExact) {
    hal::SensorFrame in = sample_frame();
    in.pressure_Pa[2] = -0.0f;
    uint8_t buf[kSensorFrameBytes];
    encode_sensor(7U, in, buf);
    uint32_t seq = 0U;
    hal::SensorFrame out{};
    ASSERT_EQ(decode_sensor(buf, seq, out), DecodeStatus::kOk);
    EXPECT_EQ(seq, 7U);
    EXPECT_EQ(out.tick, in.tick);
    EXPECT_EQ(out.timer_us, in.timer_us);
    EXPECT_EQ(out.last_tick_cycles, in.last_tick_cycles);
    for (uint32_t i = 0U; i < hal::kWheelChannels; ++i) {
        EXPECT_EQ(out.wheel[i].edge_count, in.wheel[i].edge_count);
        EXPECT_EQ(out.wheel[i].last_edge_time_us, in.wheel[i].last_edge_time_us);
        EXPECT_EQ(std::memcmp(&out.pressure_Pa[i], &in.pressure_Pa[i], sizeof(float)), 0);
    }
    EXPECT_EQ(out.pilot.autobrake, hal::AutobrakeSelector::kRto);
    EXPECT_TRUE(out.discretes.weight_on_wheels);
    EXPECT_FALSE(out.discretes.brake_enable);
    EXPECT_EQ(out.discretes.gross_weight_kg, 61234.5f);
    EXPECT_EQ(out.discretes.program_pins_wheels, 4U);
}

TEST(LinkCodec, OutputRoundTripCarriesCounters) {
    bcu::BcuOutput o{};
    o.valve_cmd_Pa[3] = 1.0e7f;
    o.wheel[1].law = bcu::ActiveLaw::kNdiLaw;
    o.wheel[2].slip_hat = 0.125f;
    o.v_hat_mps = 55.5f;
    o.alerts = 0x80000001U;
    const LinkCounters c{10U, 1U, 2U, 3U, 4U};
    uint8_t buf[kOutputFrameBytes];
    encode_output(99U, o, c, buf);
    uint32_t seq = 0U;
    bcu::BcuOutput r{};
    LinkCounters rc{};
    ASSERT_EQ(decode_output(buf, seq, r, rc), DecodeStatus::kOk);
    EXPECT_EQ(seq, 99U);
    EXPECT_EQ(std::memcmp(&r.valve_cmd_Pa, &o.valve_cmd_Pa, sizeof(o.valve_cmd_Pa)), 0);
    EXPECT_EQ(r.wheel[1].law, bcu::ActiveLaw::kNdiLaw);
    EXPECT_EQ(r.wheel[2].slip_hat, 0.125f);
    EXPECT_EQ(r.alerts, 0x80000001U);
    EXPECT_EQ(rc.frames_good, 10U);
    EXPECT_EQ(rc.last_status, 4U);
}

TEST(LinkCodec, EveryFlippedBitIsDetected) {
    const hal::SensorFrame in = sample_frame();
    uint8_t good[kSensorFrameBytes];
    encode_sensor(1U, in, good);
    for (size_t byte = 0U; byte < kSensorFrameBytes; ++byte) {
        for (uint32_t bit = 0U; bit < 8U; ++bit) {
            uint8_t bad[kSensorFrameBytes];
            std::memcpy(bad, good, sizeof(bad));
            bad[byte] = static_cast<uint8_t>(bad[byte] ^ (1U << bit));
            uint32_t seq = 0U;
            hal::SensorFrame out = sample_frame();
            out.tick = 0U;
            EXPECT_NE(decode_sensor(bad, seq, out), DecodeStatus::kOk) << byte << ":" << bit;
            EXPECT_EQ(out.tick, 0U);  // untouched on error
        }
    }
}

TEST(LinkCodec, OutOfRangeFieldWithValidCrcIsRejected) {
    uint8_t buf[kSensorFrameBytes];
    encode_sensor(1U, sample_frame(), buf);
    const size_t autobrake_at = kHeaderBytes + 68U;
    buf[autobrake_at] = 9U;
    const uint32_t crc = crc32(buf, kSensorFrameBytes - kCrcBytes);
    for (uint32_t i = 0U; i < 4U; ++i) {
        buf[kSensorFrameBytes - kCrcBytes + i] = static_cast<uint8_t>(crc >> (8U * i));
    }
    uint32_t seq = 0U;
    hal::SensorFrame out{};
    EXPECT_EQ(decode_sensor(buf, seq, out), DecodeStatus::kBadField);
}

TEST(LinkCodec, FramerResynchronisesAfterGarbage) {
    uint8_t frame[kSensorFrameBytes];
    encode_sensor(5U, sample_frame(), frame);
    Framer framer(kSensorMagic, kSensorFrameBytes);
    const uint8_t garbage[] = {0x42U, 0x00U, 0x42U, 0x43U, 0x55U, 0x11U, 0x42U};
    for (const uint8_t b : garbage) {
        EXPECT_FALSE(framer.push(b));
    }
    bool complete = false;
    for (size_t i = 0U; i < kSensorFrameBytes; ++i) {
        complete = framer.push(frame[i]);
        EXPECT_EQ(complete, i + 1U == kSensorFrameBytes);
    }
    ASSERT_TRUE(complete);
    EXPECT_EQ(framer.skipped_bytes(), sizeof(garbage));
    uint32_t seq = 0U;
    hal::SensorFrame out{};
    EXPECT_EQ(decode_sensor(framer.frame(), seq, out), DecodeStatus::kOk);
    EXPECT_EQ(seq, 5U);
}

}  // namespace
