// bcu_table1: the paper's Table 1 beside ours. Runs the two shipped aircraft RTO scenarios with the firmware in
// the loop (host build) and prints both columns as a Markdown table.
//   bcu_table1 [SCENARIO_DIR]      (default: the source tree's sim_host/scenarios)
// Exit status 0 when both runs reach v_end, 1 otherwise, 2 on a bad command line or scenario.
#include <cstdio>
#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

#ifndef BCU_SOURCE_DIR
#define BCU_SOURCE_DIR "."
#endif

namespace {

struct PaperColumn {
    const char* file;
    const char* title;
    double efficiency_pct;   // Table 1
    double distance_m;
    double min_distance_m;
};

constexpr PaperColumn kPaper[2] = {
    {"rto_dry.ini", "Dry runway", 95.67, 571.0, 535.0},
    {"rto_dry_to_very_wet.ini", "Heterogeneous runway", 94.51, 1095.0, 1000.0},
};

}  // namespace

int main(int argc, char** argv) {
    const char* const usage = "usage: bcu_table1 [SCENARIO_DIR]   (default: the source tree's sim_host/scenarios)\n";
    if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
        std::fputs(usage, stdout);
        return 0;
    }
    if (argc > 2 || (argc > 1 && argv[1][0] == '-')) {
        std::fprintf(stderr, "bcu_table1: %s %s\n%s", argc > 2 ? "one folder expected, got a second:" : "unknown option",
                     argv[argc > 2 ? 2 : 1], usage);
        return 2;
    }
    const std::string dir = (argc > 1) ? argv[1] : std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios";
    sim::RunResult ours[2];
    bool ok = true;
    for (int i = 0; i < 2; ++i) {
        sim::Scenario sc;
        std::string err;
        if (!sim::load_scenario(dir + "/" + kPaper[i].file, sc, err)) {
            std::fprintf(stderr, "bcu_table1: %s\n", err.c_str());
            return 2;
        }
        ours[i] = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
        ours[i].min_distance_m = sim::run_min_distance(sc);
        ok = ok && ours[i].ok && ours[i].reached_v_end;
    }
    std::printf("| Table 1 (70 -> 10 m/s, A320-class aircraft) | %s: paper | %s: ours | %s: paper | %s: ours |\n",
                kPaper[0].title, kPaper[0].title, kPaper[1].title, kPaper[1].title);
    std::printf("|---|---:|---:|---:|---:|\n");
    std::printf("| e%% [%%] (eq. 47) | %.2f | %.2f | %.2f | %.2f |\n", kPaper[0].efficiency_pct,
                ours[0].efficiency_pct, kPaper[1].efficiency_pct, ours[1].efficiency_pct);
    std::printf("| Realised braking distance [m] | %.0f | %.1f | %.0f | %.1f |\n", kPaper[0].distance_m,
                ours[0].stopping_distance_m, kPaper[1].distance_m, ours[1].stopping_distance_m);
    std::printf("| Minimum braking distance attainable [m] | %.0f | %.1f | %.0f | %.1f |\n",
                kPaper[0].min_distance_m, ours[0].min_distance_m, kPaper[1].min_distance_m,
                ours[1].min_distance_m);
    std::printf("| Realised / minimum | %.4f | %.4f | %.4f | %.4f |\n",
                kPaper[0].distance_m / kPaper[0].min_distance_m, ours[0].stopping_distance_m / ours[0].min_distance_m,
                kPaper[1].distance_m / kPaper[1].min_distance_m, ours[1].stopping_distance_m / ours[1].min_distance_m);
    std::printf("| Longest wheel lock (slip >= 0.9) [s] | < 0.1 | %.3f | < 0.1 | %.3f |\n", ours[0].max_lock_s,
                ours[1].max_lock_s);
    std::printf("| Time with NDI active [%%] | - | %.1f | - | %.1f |\n", 100.0 * sim::mean_ndi_share(ours[0]), 100.0 * sim::mean_ndi_share(ours[1]));
    std::printf("| Max aircraft-speed estimate error [%%] | - | %.2f | - | %.2f |\n", ours[0].max_speed_error_pct,
                ours[1].max_speed_error_pct);
    return ok ? 0 : 1;
}
