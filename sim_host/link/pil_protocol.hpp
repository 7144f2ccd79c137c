// Frame protocol of the PIL link, host side: sequence numbering of the sensor frames and the link-error rule for
// the output frames. Every output frame is checked (magic, length, CRC, field ranges, sequence number), and so are
// the target's own counters in it. Each error is counted; beyond max_link_errors the run fails; within it the
// previous output is repeated.
#ifndef SIM_LINK_PIL_PROTOCOL_HPP
#define SIM_LINK_PIL_PROTOCOL_HPP

#include <cstdint>
#include <string>

#include "common/bcu_io.hpp"
#include "hal/hal_frames.hpp"
#include "link/firmware_link.hpp"

namespace sim {

class PilProtocol {
public:
    explicit PilProtocol(const uint32_t max_link_errors) : max_link_errors_(max_link_errors) {}

    // Sequence number of the next sensor frame.
    uint32_t next_seq() const { return seq_; }
    // The host leaves one sequence number out (fault injection).
    void skip_seq() { ++seq_; }
    // Encodes the next sensor frame (hal::link::kSensorFrameBytes into tx).
    void encode(const hal::SensorFrame& in, uint8_t* tx) const;
    // Checks the candidate output frame answering the latest sensor frame; out receives its record (or the
    // previous one after a tolerated error). False (error set) once the link errors exceed the tolerance.
    bool accept(const uint8_t* frame, bcu::BcuOutput& out, std::string& error);

    const LinkHealth& health() const { return health_; }

private:
    bool link_error(const std::string& what, std::string& error);

    uint32_t max_link_errors_;
    uint32_t seq_ = 0U;
    uint32_t link_errors_ = 0U;
    LinkHealth health_;
    bcu::BcuOutput last_out_{};
};

}  // namespace sim

#endif  // SIM_LINK_PIL_PROTOCOL_HPP
