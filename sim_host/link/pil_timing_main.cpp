// bcu_pil_timing [--ticks N] [--csv PATH] [--image ELF] [--machine M]
// Runs the synthetic deceleration sequence on the PIL link with the instruction-count plugin and writes one CSV
// row per tick (tick, insns, law mix) for tools/timing_report.py. Exit status 0 on a complete run, 1 otherwise.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "link/firmware_link.hpp"
#include "link/synthetic_sensors.hpp"

int main(int argc, char** argv) {
    sim::PilOptions o = sim::default_pil_options();
    o.insn_report = true;
    long ticks = 2000;
    std::string csv = "tick_insns.csv";
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--ticks") {
            ticks = std::strtol(argv[i + 1], nullptr, 10);
        } else if (a == "--csv") {
            csv = argv[i + 1];
        } else if (a == "--image") {
            o.image_path = argv[i + 1];
        } else if (a == "--machine") {
            o.machine = argv[i + 1];
        } else {
            std::fprintf(stderr, "bcu_pil_timing: unknown option %s\n", a.c_str());
            return 2;
        }
    }
    std::unique_ptr<sim::FirmwareLink> pil = sim::make_pil_link(o);
    sim::SyntheticSensors sensors;
    bcu::BcuOutput out{};
    for (long i = 0; i < ticks; ++i) {
        if (!pil->exchange(sensors.next(), out)) {
            std::fprintf(stderr, "bcu_pil_timing: %s\n", pil->error().c_str());
            return 1;
        }
    }
    sim::TickTiming t;
    if (!sim::pil_tick_timing(*pil, t) || !sim::write_tick_timing_csv(t, csv)) {
        std::fprintf(stderr, "bcu_pil_timing: no instruction counts (plugin output missing)\n");
        return 1;
    }
    std::printf("%s: %llu ticks, tick_insns_max %llu (tick %llu), tick_insns_mean %.1f -> %s\n", pil->name().c_str(),
                static_cast<unsigned long long>(t.ticks), static_cast<unsigned long long>(t.tick_insns_max),
                static_cast<unsigned long long>(t.max_tick_index), t.tick_insns_mean, csv.c_str());
    return 0;
}
