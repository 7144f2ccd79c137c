// Puts a finished file in place of its final name in one step: readers see the former file or the new one,
// never a part.
#ifndef SIM_RUNNER_REPLACE_FILE_HPP
#define SIM_RUNNER_REPLACE_FILE_HPP

#include <string>

namespace sim {

// Moves tmp_path to final_path, replacing any file there; false with error set (tmp_path is then removed).
bool replace_file(const std::string& tmp_path, const std::string& final_path, std::string& error);

}  // namespace sim

#endif  // SIM_RUNNER_REPLACE_FILE_HPP
