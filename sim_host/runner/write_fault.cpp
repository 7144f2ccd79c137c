#include "runner/write_fault.hpp"

#include <cstdlib>

namespace sim {

bool write_fault_injected(const std::string& final_path) {
    const char* const name = std::getenv(kWriteFaultEnv);
    if (name == nullptr || *name == '\0') {
        return false;
    }
    const size_t slash = final_path.rfind('/');
    return final_path.compare(slash == std::string::npos ? 0U : slash + 1U, std::string::npos, name) == 0;
}

}  // namespace sim
