// Writes a run's outputs: summary.json, trace.csv. Files are written beside their final name and renamed into
// place only when complete, so an interrupted or failed run never leaves a half-written file.
#ifndef SIM_RUNNER_RUN_OUTPUTS_HPP
#define SIM_RUNNER_RUN_OUTPUTS_HPP

#include <map>
#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace sim {

std::string summary_json(const Scenario& sc, const RunResult& r, const std::map<std::string, double>& extra);
// The text of trace.csv of a run that kept its rows (bcu_sim streams its own: trace_csv_writer.hpp).
std::string trace_csv(const RunResult& r);
std::string human_summary(const Scenario& sc, const RunResult& r);
// Writes text to dir/name atomically (tmp + rename). Returns false with error set.
bool write_file_atomic(const std::string& dir, const std::string& name, const std::string& text, std::string& error);

}  // namespace sim

#endif  // SIM_RUNNER_RUN_OUTPUTS_HPP
