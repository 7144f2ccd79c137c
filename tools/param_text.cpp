#include "param_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "config/param_table.hpp"

namespace tools {

std::string float_text(const float v) {
    char buf[32];
    int digits = 1;
    for (; digits < 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
        if (std::strtof(buf, nullptr) == v) {
            break;
        }
    }
    // Up to 10^9 the integer digits are written out (100, not 1e+02).
    const double mag = std::fabs(static_cast<double>(v));
    const int int_digits = mag >= 1.0 ? static_cast<int>(std::floor(std::log10(mag))) + 1 : 0;
    if (int_digits > digits && int_digits <= 9) {
        digits = int_digits;
    }
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    return buf;
}

std::string param_list_text() {
    std::ostringstream out;
    char line[512];
    std::snprintf(line, sizeof line, "%-30s %12s %12s %12s %-8s %s\n", "name", "default", "min", "max", "unit",
                  "description");
    out << line;
    for (const bcu::ParamEntry& e : bcu::kParamTable) {
        std::snprintf(line, sizeof line, "%-30s %12s %12s %12s %-8s %s\n", e.name, float_text(bcu::real_to_hal(e.default_value)).c_str(),
                      float_text(bcu::real_to_hal(e.min_value)).c_str(), float_text(bcu::real_to_hal(e.max_value)).c_str(), e.unit, e.source);
        out << line;
    }
    return out.str();
}

std::string parameters_markdown() {
    std::ostringstream out;
    out << "# BCU firmware parameters\n\n"
           "Generated from the parameter table `firmware/config/param_table.hpp` by `build/host/tools/param_doc`\n"
           "(`cmake --build --preset host --target parameters_md` rewrites this file; the CTest test\n"
           "`parameters_md_fresh` fails when it is stale). Do not edit by hand. "
        << bcu::kParamCount
        << " parameters; `params_valid()` checks each against its range and the cross-field rules of\n"
           "`params_cross_valid()` (`firmware/config/bcu_params.cpp`). Host studies override any of them by name:\n"
           "`build/host/tools/bcu_tune NAME=VALUE ... SCENARIO.ini` (`bcu_tune --list` prints this table as text).\n"
           "How to add a parameter: `firmware/config/README.md`.\n\n"
           "| name | default | min | max | unit | source / reason |\n"
           "|---|---:|---:|---:|---|---|\n";
    for (const bcu::ParamEntry& e : bcu::kParamTable) {
        out << "| `" << e.name << "` | " << float_text(bcu::real_to_hal(e.default_value)) << " | " << float_text(bcu::real_to_hal(e.min_value)) << " | "
            << float_text(bcu::real_to_hal(e.max_value)) << " | " << e.unit << " | " << e.source << " |\n";
    }
    return out.str();
}

}  // namespace tools
