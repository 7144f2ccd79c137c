// PilFirmwareLink class, visible to the link library and to the PIL tests (fault injection, QEMU pid).
#ifndef SIM_LINK_PIL_LINK_INTERNAL_HPP
#define SIM_LINK_PIL_LINK_INTERNAL_HPP

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include "link/firmware_link.hpp"
#include "link/link_frame.hpp"

namespace sim {

// Test hook: damage the next sensor frame on its way to the target.
//   kCorruptPayload   one payload bit flipped (CRC error)
//   kSkipSequence     well-formed frame one sequence number ahead (the host really skips one)
//   kRepeatSequence   well-formed frame with the previous sequence number
//   kTruncate         only the first half of the frame is written, then silence (the target waits for bytes)
//   kTruncateThenFrame  the first half of the frame, then the whole frame (a frame cut in the middle)
//   kGarbagePrefix    64 bytes that hold no magic byte, then the frame (must be skipped silently)
//   kOversizedLength  payload length field 0xFFFF with a valid CRC (the target must not read past the frame)
enum class LinkFault {
    kNone, kCorruptPayload, kSkipSequence, kRepeatSequence, kTruncate, kTruncateThenFrame, kGarbagePrefix,
    kOversizedLength
};

class PilFirmwareLink final : public FirmwareLink {
public:
    explicit PilFirmwareLink(const PilOptions& options);
    ~PilFirmwareLink() override;
    PilFirmwareLink(const PilFirmwareLink&) = delete;
    PilFirmwareLink& operator=(const PilFirmwareLink&) = delete;

    bool exchange(const hal::SensorFrame& in, bcu::BcuOutput& out) override;
    const std::string& error() const override { return error_; }
    std::string name() const override { return "pil:" + opt_.machine; }

    bool tick_timing(TickTiming& timing) const;
    const LinkHealth& health() const { return health_; }
    void inject_fault(const LinkFault fault) { fault_ = fault; }
    pid_t qemu_pid() const { return pid_; }
    const std::string& command_line() const { return command_line_; }

private:
    using Clock = std::chrono::steady_clock;
    bool spawn(bool uart);
    bool qemu_alive();
    std::string exit_text() const;
    std::string log_tail() const;
    void fail(const std::string& message);
    bool write_all(const uint8_t* data, size_t len, Clock::time_point deadline);
    bool receive(hal::link::Framer& framer, Clock::time_point deadline);
    bool link_error(const std::string& what);
    // Builds the bytes to send for one frame (the frame itself, or the injected fault); returns their number.
    size_t apply_fault(uint8_t* frame, uint8_t* wire);

    PilOptions opt_;
    std::string error_;
    std::string dir_, tx_path_, rx_path_, insn_path_, log_path_, command_line_;
    pid_t pid_ = -1;
    int exit_status_ = 0;
    bool exited_ = false;
    bool broken_ = false;
    int tx_fd_ = -1;
    int rx_fd_ = -1;
    uint8_t rx_buf_[4096] = {};
    size_t rx_len_ = 0U;
    size_t rx_pos_ = 0U;
    uint32_t seq_ = 0U;
    uint32_t link_errors_ = 0U;
    LinkHealth health_;
    bcu::BcuOutput last_out_{};
    LinkFault fault_ = LinkFault::kNone;
    std::vector<std::string> laws_;
    std::vector<std::string> modes_;
};

}  // namespace sim

#endif  // SIM_LINK_PIL_LINK_INTERNAL_HPP
