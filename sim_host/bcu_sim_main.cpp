// bcu_sim SCENARIO.ini [--out DIR] [--no-plots] [--no-trace] [--pil [--uart] [--no-insn]] [--keys]
// Runs one scenario with the BCU firmware in the loop (in this process, or with --pil inside qemu-system-arm on
// the Cortex-M4F image) and writes summary.json, trace.csv and plots (and, in PIL, the tick-timing report).
// Exit status: 0 run completed, 1 run failed (link broke, v_end not reached, plant state not finite) or an output
// was not written (summary.json "error" says which), 2 bad command line, scenario, output folder or missing PIL
// image / QEMU: checked before the run, nothing written. A reused folder loses every file of a former run first.
// Children (plots, timing report) are started with an argument vector, never through a shell.
#include <unistd.h>

#include <cstdio>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "link/firmware_link.hpp"
#include "runner/child_process.hpp"
#include "runner/lockstep_runner.hpp"
#include "runner/out_dir.hpp"
#include "runner/run_outputs.hpp"
#include "runner/trace_csv_writer.hpp"
#include "runner/write_fault.hpp"
#include "scenario/scenario.hpp"

#ifndef BCU_SOURCE_DIR
#define BCU_SOURCE_DIR "."
#endif

namespace {

void usage(std::ostream& o) {
    o << "usage: bcu_sim SCENARIO.ini [--out DIR] [--no-plots] [--no-trace] [--pil [--uart] [--no-insn]]\n"
         "       bcu_sim --keys      (documents every scenario key)\n"
         "  --pil      run the firmware in qemu-system-arm (mps2-an386 image of the cortex-m4f preset)\n"
         "  --uart     PIL over the emulated UART instead of semihosting (realistic, slow)\n"
         "  --no-insn  PIL without the per-tick instruction count\n";
}

// Debian's interpreter carries python3-matplotlib; a user's own python3 on PATH may not.
std::string python() { return (::access("/usr/bin/python3", X_OK) == 0) ? "/usr/bin/python3" : "python3"; }

// Faults whose trigger lies beyond the end of the run (it ended at v_end first): not an error, but said.
void warn_unapplied_faults(const sim::Scenario& sc, const sim::RunResult& r) {
    for (const sim::FaultEvent& f : sc.faults) {
        const bool late_s = (f.at_s >= 0.0) && (f.at_s > r.sim_time_s);
        const bool late_m = (f.at_m >= 0.0) && (f.at_m > r.stopping_distance_m);
        if (late_s || late_m) {
            std::cerr << "bcu_sim: warning: " << sc.source_path << ":" << f.line << ": fault "
                      << sim::fault_kind_name(f.kind) << " never applied: the run ended at "
                      << (late_s ? r.sim_time_s : r.stopping_distance_m) << (late_s ? " s" : " m")
                      << (r.reached_v_end ? " (v_end reached)" : "") << "\n";
        }
    }
}

struct Options {
    std::string scenario_path;
    std::string out_dir;
    bool plots = true;
    bool trace = true;
    bool pil = false;
    bool uart = false;
    bool insn = true;
};

constexpr int kContinue = -1;

// The command line into opt; kContinue, or the exit status (0 after --keys / --help, 2 on a bad command line).
int parse_args(int argc, char** argv, Options& opt) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--keys") {
            sim::write_scenario_keys(std::cout);
            return 0;
        } else if (a == "--help" || a == "-h") {
            usage(std::cout);
            return 0;
        } else if (a == "--out") {
            if (i + 1 >= argc || argv[i + 1][0] == '-' || argv[i + 1][0] == '\0') {
                std::cerr << "bcu_sim: --out needs a directory, got "
                          << ((i + 1 < argc) ? "'" + std::string(argv[i + 1]) + "'" : std::string("nothing"))
                          << " (a folder starting with '-': write ./-name)\n";
                return 2;
            }
            opt.out_dir = argv[++i];
        } else if (a == "--pil") {
            opt.pil = true;
        } else if (a == "--uart") {
            opt.uart = true;
        } else if (a == "--no-insn") {
            opt.insn = false;
        } else if (a == "--no-plots") {
            opt.plots = false;
        } else if (a == "--no-trace") {
            opt.trace = false;
            opt.plots = false;
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "bcu_sim: unknown option " << a << "\n";
            usage(std::cerr);
            return 2;
        } else if (opt.scenario_path.empty()) {
            opt.scenario_path = a;
        } else {
            std::cerr << "bcu_sim: one scenario file expected, got a second: " << a << "\n";
            return 2;
        }
    }
    if (opt.scenario_path.empty()) {
        usage(std::cerr);
        return 2;
    }
    if (!opt.pil && (opt.uart || !opt.insn)) {
        std::cerr << "bcu_sim: " << (opt.uart ? "--uart" : "--no-insn") << " needs --pil\n";
        return 2;
    }
    return kContinue;
}

// Everything checked before the run (scenario, PIL image and QEMU, output folder); kContinue or exit status 2.
int prepare(Options& opt, sim::Scenario& sc, sim::PilOptions& pil, sim::OutDir& out) {
    std::string error;
    if (!sim::load_scenario(opt.scenario_path, sc, error)) {
        std::cerr << "bcu_sim: " << error << "\n";
        return 2;
    }
    if (opt.out_dir.empty()) {
        opt.out_dir = "runs/" + sc.name;
    }
    if (opt.pil && sc.law != sim::BcuLaw::kSlip) {
        // The PIL image powers up with the flight parameter set; the law selection reaches host firmware only.
        std::cerr << "bcu_sim: " << opt.scenario_path << ": bcu.law = " << sim::bcu_law_name(sc.law)
                  << " runs on the host firmware only; expected no --pil\n";
        return 2;
    }
    pil = sim::default_pil_options();
    if (opt.pil) {
        pil.transport = opt.uart ? sim::PilTransport::kUart : sim::PilTransport::kSemihosting;
        if (opt.uart) {
            pil.image_path.clear();   // resolved to the UART image
        }
        pil.insn_report = opt.insn;
        if (!sim::pil_preflight(pil, error)) {
            std::cerr << "bcu_sim: " << error << "\n";
            return 2;
        }
    }
    if (!out.prepare(opt.out_dir, error)) {
        std::cerr << "bcu_sim: " << error << "\n";
        return 2;
    }
    return kContinue;
}

// The PIL link's figures for summary.json (nothing on the host link).
std::map<std::string, double> link_figures(bool pil, sim::FirmwareLink& link, sim::TickTiming& timing,
                                           bool& have_timing) {
    std::map<std::string, double> extra;
    have_timing = pil && sim::pil_tick_timing(link, timing);
    if (have_timing) {
        extra["tick_insns_max"] = static_cast<double>(timing.tick_insns_max);
        extra["tick_insns_mean"] = timing.tick_insns_mean;
    }
    sim::LinkHealth health;
    if (pil && sim::pil_link_health(link, health)) {
        extra["pil_frames"] = static_cast<double>(health.frames);
        extra["pil_host_rx_errors"] = static_cast<double>(health.rx_crc_errors + health.rx_seq_errors);
        extra["pil_target_rx_errors"] = static_cast<double>(health.target_crc_errors + health.target_seq_errors);
    }
    return extra;
}

// tick_timing.csv and the budget report of a PIL run; false with error set when a file was not written (a
// budget exceeded is said, and is no write failure).
bool timing_report(const std::string& out_dir, const sim::TickTiming& timing, std::string& error) {
    const std::string csv = out_dir + "/tick_timing.csv";
    if (!sim::write_tick_timing_csv(timing, csv) || sim::write_fault_injected(csv)) {
        std::remove(csv.c_str());
        error = "tick_timing.csv not written: write failed: " + csv;
        return false;
    }
    std::cout << std::flush;
    // The budget at the board's own clock: tools/timing_budget_<board>.txt where one exists (an385, Cortex-M3).
    const std::string board = sim::pil_board_of_image(sim::resolve_pil_options(sim::default_pil_options()).image_path);
    const std::string tools_dir = std::string(BCU_SOURCE_DIR) + "/tools/";
    const std::string budget = (board == "an385") ? tools_dir + "timing_budget_an385.txt" : tools_dir + "timing_budget.txt";
    const int rc = sim::run_child({python(), tools_dir + "timing_report.py", csv, "--budget", budget},
                                  out_dir + "/timing_report.txt", error);
    if (rc < 0) {
        std::remove((out_dir + "/timing_report.txt").c_str());
        error = "timing_report.txt not written: " + error;
        return false;
    }
    if (rc != 0) {
        std::cerr << "bcu_sim: tick-timing budget exceeded or report failed (see timing_report.txt)\n";
    }
    std::cout << "  tick instructions: max " << timing.tick_insns_max << ", mean " << timing.tick_insns_mean
              << " (timing_report.txt)\n";
    return true;
}

// The figures of tools/plot_run.py; false with error set (and no figure left: a part of a set is none).
bool plot(const std::string& out_dir, std::string& error) {
    std::cout << std::flush;
    if (sim::run_child({python(), std::string(BCU_SOURCE_DIR) + "/tools/plot_run.py", out_dir}, "", error) == 0) {
        return true;
    }
    for (const std::string& name : sim::run_output_files()) {
        if (name.size() > 4U && name.compare(name.size() - 4U, 4U, ".png") == 0) {
            std::remove((out_dir + "/" + name).c_str());
        }
    }
    error = "plots not written (tools/plot_run.py failed; it needs python3-matplotlib; --no-plots skips them)";
    return false;
}

// trace.csv, the timing files, the plots, then summary.json: the summary comes last and says in "error" what
// was not written. A summary that cannot be written takes every other output of the run with it. The exit status.
int write_outputs(const Options& opt, const sim::Scenario& sc, sim::RunResult& r, sim::TraceCsvWriter* trace,
                  const std::map<std::string, double>& extra, const sim::TickTiming* timing) {
    const bool run_ok = r.ok && r.reached_v_end;
    std::vector<std::string> failed;   // what was not written
    std::string error;
    const bool trace_ok = (trace == nullptr) || trace->commit(error);
    if (!trace_ok) {
        failed.push_back("trace.csv not written: " + error);
    }
    if (timing != nullptr && !timing_report(opt.out_dir, *timing, error)) {
        failed.push_back(error);
    }
    if (opt.plots && trace_ok && !plot(opt.out_dir, error)) {
        failed.push_back(error);
    }
    for (const std::string& f : failed) {
        std::cerr << "bcu_sim: " << f << "\n";
        r.error += (r.error.empty() ? "" : "; ") + f;
    }
    if (!sim::write_file_atomic(opt.out_dir, "summary.json", sim::summary_json(sc, r, extra), error)) {
        sim::remove_run_outputs(opt.out_dir);
        std::cerr << "bcu_sim: summary.json not written: " << error << " (no output of this run kept)\n";
        return 1;
    }
    std::cout << "  outputs in " << opt.out_dir << "/\n";
    if (!run_ok) {
        std::cerr << "bcu_sim: run failed: " << r.error << "\n";
    }
    return (run_ok && failed.empty()) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    sim::Scenario sc;
    sim::PilOptions pil_opt;
    sim::OutDir out;
    int rc = parse_args(argc, argv, opt);
    if (rc == kContinue) {
        rc = prepare(opt, sc, pil_opt, out);
    }
    if (rc != kContinue) {
        return rc;
    }
    sim::remove_run_outputs(opt.out_dir);   // a reused folder: no former run's file stays beside this run's
    std::unique_ptr<sim::FirmwareLink> link =
        opt.pil ? sim::make_pil_link(pil_opt) : sim::make_host_link(sim::scenario_firmware_params(sc));
    // The minimum-distance reference needs no firmware: it runs beside the closed loop (in line if no thread).
    std::future<double> min_distance =
        std::async(std::launch::async | std::launch::deferred, [&sc] { return sim::run_min_distance(sc); });
    // trace.csv is made beside the run as its rows come (and put in place by write_outputs, before summary.json).
    std::unique_ptr<sim::TraceCsvWriter> trace;
    if (opt.trace) {
        trace = std::make_unique<sim::TraceCsvWriter>(opt.out_dir);
    }
    const sim::FirmwareStep step = sim::link_firmware_step(*link);
    sim::RunResult r = trace ? sim::run_closed_loop(sc, step, *trace) : sim::run_closed_loop(sc, step, false);
    r.min_distance_m = min_distance.get();
    std::cout << sim::human_summary(sc, r);

    sim::TickTiming timing;
    bool have_timing = false;
    const std::map<std::string, double> extra = link_figures(opt.pil, *link, timing, have_timing);
    warn_unapplied_faults(sc, r);
    std::cout << "  firmware: " << link->name() << "\n";
    return write_outputs(opt, sc, r, trace.get(), extra, have_timing ? &timing : nullptr);
}
