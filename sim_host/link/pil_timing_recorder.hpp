// Per-tick instruction statistics of a PIL run (PilOptions::insn_report): the law mix and brake mode of every
// answered tick, joined with the QEMU plugin's per-tick instruction counts.
#ifndef SIM_LINK_PIL_TIMING_RECORDER_HPP
#define SIM_LINK_PIL_TIMING_RECORDER_HPP

#include <string>
#include <vector>

#include "common/bcu_io.hpp"
#include "link/firmware_link.hpp"

namespace sim {

class PilTimingRecorder {
public:
    void record(const bcu::BcuOutput& out);
    // Reads the plugin's counts from insn_path; false (timing untouched) when no tick has both.
    bool report(const std::string& insn_path, TickTiming& timing) const;

private:
    std::vector<std::string> laws_;
    std::vector<std::string> modes_;
};

}  // namespace sim

#endif  // SIM_LINK_PIL_TIMING_RECORDER_HPP
