// A campaign spec (SPEC.ini): what is held fixed, what is sampled and how, and the firmware parameter
// overrides. Sections:
//   [campaign]  name, runs, seed, model (aircraft | single_wheel), law (slip | baseline), description
//   [sample]    <key> = uniform LO HI [digits D] | normal MEAN SD LO HI [digits D] | int LO HI | choice A B ...
//               over any single-valued scenario key (bcu_sim --keys) and the generator keys of
//               campaign_sampler.hpp (bus-weight error, runway segments, one fault)
//   [params]    <firmware parameter> = <value> (bcu_tune names)
//   [maneuver], [aircraft], ... : scenario keys held fixed in every run.
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_SPEC_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_SPEC_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace campaign {

// Largest campaign: [campaign] runs and --runs.
constexpr int64_t kRunsMax = 100000000;

struct Distribution {
    enum class Kind { kUniform, kNormal, kInt, kChoice } kind = Kind::kUniform;
    double lo = 0.0, hi = 0.0;        // bounds (uniform, normal: truncation, int: inclusive)
    double mean = 0.0, sd = 0.0;      // normal
    int digits = -1;                  // decimals the value is rounded to (-1: the shortest text that reads back)
    std::vector<std::string> choices;
};

struct SampledKey {
    std::string name;                 // "section.key"
    Distribution dist;
    int line = 0;
};

struct FixedEntry {
    std::string section, key, value;
    int line = 0;
};

struct ParamOverride {
    std::string name;
    std::string value;                // as written; applied as float
    int line = 0;
};

struct Spec {
    std::string path;
    std::string text;                 // the file verbatim (copied to DIR/spec.ini)
    std::string name;
    std::string description;
    std::string model = "aircraft";
    std::string law = "slip";         // [campaign] law: the default of every run
    int64_t runs = 0;
    uint64_t seed = 1;
    std::vector<FixedEntry> fixed;    // scenario sections, in file order
    std::vector<SampledKey> sample;   // in file order
    std::vector<ParamOverride> params;
};

// Parses and validates (including every bound of every distribution against the scenario schema); on error
// returns false with error = "<file>:<line>: <what was expected>".
bool parse_spec(const std::string& path, const std::string& text, Spec& out, std::string& error);
bool load_spec(const std::string& path, Spec& out, std::string& error);

const SampledKey* find_sampled(const Spec& spec, const std::string& name);
// A law the runs can use: slip always, baseline where the scenario parser has [bcu] law.
bool law_usable(const std::string& law, std::string& why);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_SPEC_HPP
