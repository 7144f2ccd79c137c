// Firmware link: how the simulator runner drives one BCU tick, either in process (host build of the firmware) or
// processor-in-the-loop (the Cortex-M image running in QEMU). Both links carry the same records, so a run can be
// repeated on either and compared bit for bit.
#ifndef SIM_LINK_FIRMWARE_LINK_HPP
#define SIM_LINK_FIRMWARE_LINK_HPP

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/bcu_params.hpp"
#include "common/bcu_io.hpp"
#include "hal/hal_frames.hpp"

namespace sim {

// Link-health counters of a PIL link (host side and the target's own, from the latest output frame).
struct LinkHealth {
    uint64_t frames = 0U;            // exchanges completed
    uint64_t rx_crc_errors = 0U;     // output frames rejected by the host (magic/length/CRC/field)
    uint64_t rx_seq_errors = 0U;     // output frames with the wrong sequence number
    uint64_t target_crc_errors = 0U; // sensor frames the target rejected
    uint64_t target_seq_errors = 0U;
    uint64_t target_substituted = 0U;  // ticks the target ran on substituted inputs
};

// Guest instructions per tick (PilOptions::insn_report), split by the control laws active in the tick.
struct TickTiming {
    struct Group {
        std::string key;          // sorted law mix of the four wheels, e.g. "NDI+NDI+PI+PI"
        uint64_t ticks = 0U;
        uint64_t insns_max = 0U;
        double insns_mean = 0.0;
    };
    uint64_t ticks = 0U;
    uint64_t tick_insns_max = 0U;
    double tick_insns_mean = 0.0;
    uint64_t max_tick_index = 0U;  // exchange index of the worst tick
    std::vector<uint64_t> per_tick;         // instructions of every tick, in order
    std::vector<std::string> per_tick_laws; // the law mix of every tick
    std::vector<std::string> per_tick_modes; // the unit brake mode of every tick (mode_name)
    std::vector<Group> by_law;
};

class FirmwareLink {
public:
    virtual ~FirmwareLink() = default;
    // Sends one tick's sensor frame, returns false (with error()) if the link broke; out receives the firmware's
    // BcuOutput.
    virtual bool exchange(const hal::SensorFrame& in, bcu::BcuOutput& out) = 0;
    virtual const std::string& error() const = 0;
    virtual std::string name() const = 0;
    // PIL reports (see pil_tick_timing, pil_link_health); a link without them answers false.
    virtual bool tick_timing(TickTiming& timing) const {
        static_cast<void>(timing);
        return false;
    }
    virtual bool link_health(LinkHealth& health) const {
        static_cast<void>(health);
        return false;
    }
};

enum class PilTransport { kSemihosting, kUart };

struct PilOptions {
    std::string qemu_path;    // default: $BCU_QEMU or "qemu-system-arm" from PATH
    std::string image_path;   // default: $BCU_PIL_IMAGE or the cortex-m4f build tree's bcu_pil_an386.elf
    std::string machine = "mps2-an386";
    int timeout_ms = 5000;    // start-up and per-tick response limit; a stalled or dead QEMU fails the run
    bool insn_report = false; // count guest instructions per tick with the QEMU plugin (tick_timing())
    std::string plugin_path;  // default: the plugin built beside this library
    PilTransport transport = PilTransport::kSemihosting;
    uint32_t max_link_errors = 0U;  // link errors tolerated before the run fails (0: the first one fails it)
};

// Defaults resolved from the build tree and the environment (BCU_QEMU, BCU_PIL_IMAGE, BCU_PIL_UART_IMAGE).
PilOptions default_pil_options();
// The board of a bcu_pil[_uart]_<board>.elf image name ("an385", "an386", "an500"), "" for another name.
std::string pil_board_of_image(const std::string& image_path);
// Empty paths replaced by the defaults (the UART image for the UART transport); the default machine replaced by
// the image's board (mps2-<board>).
PilOptions resolve_pil_options(const PilOptions& options);
// Before a run writes anything: false (error set) when the image, QEMU or (with insn_report) the plugin is missing.
bool pil_preflight(const PilOptions& options, std::string& error);

std::unique_ptr<FirmwareLink> make_host_link();
// Host firmware powered up with another parameter set (law selection, parameter studies); the set must pass
// params_valid() (otherwise the unit powers up degraded, as the real one would).
std::unique_ptr<FirmwareLink> make_host_link(const bcu::BcuParams& params);
std::unique_ptr<FirmwareLink> make_pil_link(const PilOptions& options);

// For the runner's summary.json: false (and timing untouched) unless link is a PIL link run with insn_report.
bool pil_tick_timing(const FirmwareLink& link, TickTiming& timing);
bool pil_link_health(const FirmwareLink& link, LinkHealth& health);
// Writes per-tick rows (index, insns, law of each wheel) for tools/timing_report.py.
bool write_tick_timing_csv(const TickTiming& timing, const std::string& path);

const char* law_name(bcu::ActiveLaw law);
// Unit brake mode (BcuOutput::mode, supervisor BrakeMode) as a short upper-case name.
const char* mode_name(uint8_t mode);

}  // namespace sim

#endif  // SIM_LINK_FIRMWARE_LINK_HPP
