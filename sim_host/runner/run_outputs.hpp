// Writes a run's outputs: summary.json, trace.csv. Files are written beside their final name and renamed into
// place only when complete, so an interrupted or failed run never leaves a half-written file.
#ifndef SIM_RUNNER_RUN_OUTPUTS_HPP
#define SIM_RUNNER_RUN_OUTPUTS_HPP

#include <map>
#include <string>
#include <vector>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace sim {

std::string summary_json(const Scenario& sc, const RunResult& r, const std::map<std::string, double>& extra);
// The text of trace.csv of a run that kept its rows (bcu_sim streams its own: trace_csv_writer.hpp).
std::string trace_csv(const RunResult& r);
std::string human_summary(const Scenario& sc, const RunResult& r);
// Writes text to dir/name atomically (tmp + rename). Returns false with error set, and nothing (no .tmp) left.
bool write_file_atomic(const std::string& dir, const std::string& name, const std::string& text, std::string& error);

// Every file a bcu_sim run may write into its folder (tools/plot_run.py's figures among them). A run removes them
// all before it starts, so that a reused folder never shows a former run's file beside this run's.
const std::vector<std::string>& run_output_files();
void remove_run_outputs(const std::string& dir);

}  // namespace sim

#endif  // SIM_RUNNER_RUN_OUTPUTS_HPP
