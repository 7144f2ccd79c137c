// A test hook for the output writers: with the environment variable BCU_TEST_WRITE_FAULT set to a file name
// (summary.json, trace.csv, runs.csv, campaign.json, speeds.png, ...), every write of a file of that name fails
// as it would on a full disk, so that tests can prove that each write's failure leaves the folder honest. Unset
// (always, outside tests) it changes nothing.
#ifndef SIM_RUNNER_WRITE_FAULT_HPP
#define SIM_RUNNER_WRITE_FAULT_HPP

#include <string>

namespace sim {

constexpr const char* kWriteFaultEnv = "BCU_TEST_WRITE_FAULT";

// True when the write of final_path (its last path component) is to fail.
bool write_fault_injected(const std::string& final_path);

}  // namespace sim

#endif  // SIM_RUNNER_WRITE_FAULT_HPP
