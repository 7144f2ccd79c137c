// Processor-in-the-loop frame codec, shared by the host link (sim_host/link) and the target PIL loop
// (hal/cortex_m/common). Firmware-grade: no heap, no exceptions, fixed sizes, explicit little-endian layout,
// float32 carried as its IEEE-754 bit pattern (so the codec itself can never change a value).
//
// Frame layout (all fields little-endian):
//   u32 magic | u32 seq | u16 payload_len | u16 kind-specific word | payload | u32 CRC-32 (IEEE 802.3 over all
//   preceding bytes)
// Sensor frame (host -> target): payload = hal::SensorFrame, field by field.
// Output frame (target -> host): payload = bcu::BcuOutput field by field, then the target's LinkCounters.
#ifndef HAL_LINK_LINK_FRAME_HPP
#define HAL_LINK_LINK_FRAME_HPP

#include <cstddef>
#include <cstdint>

#include "common/bcu_io.hpp"
#include "hal/hal_frames.hpp"

namespace hal {
namespace link {

constexpr uint32_t kSensorMagic = 0x53554342U;  // "BCUS" in memory order
constexpr uint32_t kOutputMagic = 0x4F554342U;  // "BCUO"
constexpr size_t kHeaderBytes = 12U;
constexpr size_t kCrcBytes = 4U;
constexpr size_t kSensorPayloadBytes = 76U + 29U + 6U + 7U;   // ..., hydraulic block, inertial, reversers
constexpr size_t kOutputPayloadBytes = 132U + 8U + 10U + 20U + 18U + 1U;   // outputs, wheel modes/faults, unit
                                                                            // state, link, hydraulic block, inertial
constexpr size_t kSensorFrameBytes = kHeaderBytes + kSensorPayloadBytes + kCrcBytes;
constexpr size_t kOutputFrameBytes = kHeaderBytes + kOutputPayloadBytes + kCrcBytes;
constexpr size_t kMaxFrameBytes = kOutputFrameBytes;

// Target-side link health, returned in every output frame.
struct LinkCounters {
    uint32_t frames_good;     // sensor frames accepted
    uint32_t crc_errors;      // frames rejected for CRC, length or field-range errors
    uint32_t seq_errors;      // frames whose sequence number was not the expected one (missing or out of order)
    uint32_t substituted;     // ticks run on substituted inputs (last good frame, time-advanced)
    uint32_t last_status;     // DecodeStatus of the frame that produced this output
};

enum class DecodeStatus : uint8_t { kOk = 0U, kBadMagic = 1U, kBadLength = 2U, kBadCrc = 3U, kBadField = 4U };

uint32_t crc32(const uint8_t* data, size_t len);

// Encoders write exactly k*FrameBytes bytes into out.
void encode_sensor(uint32_t seq, const SensorFrame& in, uint8_t* out);
void encode_output(uint32_t seq, const bcu::BcuOutput& out_rec, const LinkCounters& counters, uint8_t* out);
// Decoders read exactly k*FrameBytes bytes; on anything but kOk the record is left untouched.
DecodeStatus decode_sensor(const uint8_t* frame, uint32_t& seq, SensorFrame& in);
DecodeStatus decode_output(const uint8_t* frame, uint32_t& seq, bcu::BcuOutput& out_rec, LinkCounters& counters);

// Byte-stream framer for transports that can lose or insert bytes (UART): hunts for the magic word, then
// collects one fixed-size frame. push() returns true when frame() holds a complete candidate frame.
class Framer {
public:
    Framer(uint32_t magic, size_t frame_bytes);
    bool push(uint8_t byte);
    const uint8_t* frame() const { return buf_; }
    uint32_t skipped_bytes() const { return skipped_; }

private:
    uint8_t buf_[kMaxFrameBytes];
    uint32_t magic_;
    size_t frame_bytes_;
    size_t fill_;
    uint32_t skipped_;
};

}  // namespace link
}  // namespace hal

#endif  // HAL_LINK_LINK_FRAME_HPP
