// Text of user origin (a scenario description, an error quoting the user's value) made safe for the output
// files, which must always be valid UTF-8 and valid JSON or CSV whatever bytes the scenario held.
#ifndef SIM_RUNNER_OUTPUT_TEXT_HPP
#define SIM_RUNNER_OUTPUT_TEXT_HPP

#include <string>

namespace sim {

// s with every byte that does not belong to a well-formed UTF-8 sequence (a stray continuation byte, a cut or
// overlong sequence, a surrogate, a code point above U+10FFFF) replaced by U+FFFD; valid text is unchanged.
std::string utf8_text(const std::string& s);
// s as a JSON string literal, quotes included: valid UTF-8 (utf8_text), '"' and '\' escaped, control
// characters as \u00XX.
std::string json_string(const std::string& s);

}  // namespace sim

#endif  // SIM_RUNNER_OUTPUT_TEXT_HPP
