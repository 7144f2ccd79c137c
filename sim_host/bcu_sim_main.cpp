// bcu_sim SCENARIO.ini [--out DIR] [--no-plots] [--no-trace] [--keys]
// Runs one scenario with the BCU firmware in the loop and writes summary.json, trace.csv and plots.
// Exit status: 0 run completed, 1 run failed (link broke, v_end not reached), 2 bad command line or scenario.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>

#include "runner/lockstep_runner.hpp"
#include "runner/run_outputs.hpp"
#include "scenario/scenario.hpp"

#ifndef BCU_SOURCE_DIR
#define BCU_SOURCE_DIR "."
#endif

namespace {

void usage(std::ostream& o) {
    o << "usage: bcu_sim SCENARIO.ini [--out DIR] [--no-plots] [--no-trace]\n"
         "       bcu_sim --keys      (documents every scenario key)\n";
}

void print_keys() {
    std::string section;
    for (const auto& k : sim::scenario_keys()) {
        if (section != k.section) {
            section = k.section;
            std::cout << "[" << section << "]\n";
        }
        std::cout << "  " << k.key << " (" << k.type << (k.required ? ", required" : "")
                  << (k.repeatable ? ", repeatable" : "") << (k.default_value[0] ? ", default " : "")
                  << k.default_value << ")\n      " << k.doc << "\n";
    }
}

bool make_dirs(const std::string& path, std::string& error) {
    std::string cur;
    for (size_t i = 0; i <= path.size(); ++i) {
        if (i == path.size() || path[i] == '/') {
            if (!cur.empty() && ::mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST) {
                error = "cannot create directory " + cur + ": " + std::strerror(errno);
                return false;
            }
        }
        if (i < path.size()) {
            cur += path[i];
        }
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::string scenario_path;
    std::string out_dir;
    bool plots = true;
    bool trace = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--keys") {
            print_keys();
            return 0;
        } else if (a == "--help" || a == "-h") {
            usage(std::cout);
            return 0;
        } else if (a == "--out") {
            if (i + 1 >= argc) {
                std::cerr << "bcu_sim: --out needs a directory\n";
                return 2;
            }
            out_dir = argv[++i];
        } else if (a == "--no-plots") {
            plots = false;
        } else if (a == "--no-trace") {
            trace = false;
            plots = false;
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "bcu_sim: unknown option " << a << "\n";
            usage(std::cerr);
            return 2;
        } else if (scenario_path.empty()) {
            scenario_path = a;
        } else {
            std::cerr << "bcu_sim: one scenario file expected, got a second: " << a << "\n";
            return 2;
        }
    }
    if (scenario_path.empty()) {
        usage(std::cerr);
        return 2;
    }
    sim::Scenario sc;
    std::string error;
    if (!sim::load_scenario(scenario_path, sc, error)) {
        std::cerr << "bcu_sim: " << error << "\n";
        return 2;
    }
    if (out_dir.empty()) {
        out_dir = "runs/" + sc.name;
    }

    sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), trace);
    r.min_distance_m = sim::run_min_distance(sc);
    std::cout << sim::human_summary(sc, r);

    if (!make_dirs(out_dir, error) || !sim::write_file_atomic(out_dir, "summary.json", sim::summary_json(sc, r, {}), error) ||
        (trace && !sim::write_file_atomic(out_dir, "trace.csv", sim::trace_csv(r), error))) {
        std::cerr << "bcu_sim: " << error << "\n";
        return 1;
    }
    std::cout << "  outputs in " << out_dir << "/\n";
    if (plots) {
        // Debian's interpreter carries python3-matplotlib; a user's own python3 on PATH may not.
        const char* py = (::access("/usr/bin/python3", X_OK) == 0) ? "/usr/bin/python3" : "python3";
        const std::string cmd = std::string(py) + " \"" + BCU_SOURCE_DIR + "/tools/plot_run.py\" \"" + out_dir + "\"";
        std::cout << std::flush;
        if (std::system(cmd.c_str()) != 0) {
            std::cerr << "bcu_sim: plots not written (needs python3-matplotlib; use --no-plots to skip)\n";
        }
    }
    if (!r.ok || !r.reached_v_end) {
        std::cerr << "bcu_sim: run failed: " << r.error << "\n";
        return 1;
    }
    return 0;
}
