// The ranges of the generator keys (campaign_sampler.hpp) that a drawn value must keep to: a draw outside them
// would be dropped or changed without a word (a 17th segment, a negative segment start), so the spec is refused.
#include <cmath>

#include "campaign_format.hpp"
#include "campaign_sampler.hpp"

namespace campaign {

namespace {

// Every value a distribution can give, as its bounds (continuous, int) or its words (choice).
std::vector<std::string> extremes(const Distribution& d) {
    if (d.kind == Distribution::Kind::kChoice) {
        return d.choices;
    }
    return {fmt(d.lo), fmt(d.hi)};
}

bool refuse(const Spec& spec, const SampledKey& k, const std::string& value, const std::string& expected,
            std::string& error) {
    error = spec.path + ":" + fmt(k.line) + ": expected " + k.name + " " + expected + ", got '" + value + "'";
    return false;
}

}  // namespace

bool check_generator_ranges(const Spec& spec, std::string& error) {
    for (const SampledKey& k : spec.sample) {
        if (k.name == "runway.segments") {
            if (k.dist.kind != Distribution::Kind::kInt && k.dist.kind != Distribution::Kind::kChoice) {
                return refuse(spec, k, "a continuous distribution", "= int LO HI | choice N ...", error);
            }
            for (const std::string& v : extremes(k.dist)) {
                int64_t n = 0;
                if (!parse_int(v, n) || n < 1 || n > kRunwaySegmentsMax) {
                    return refuse(spec, k, v, "to be an integer in [1, " + fmt(kRunwaySegmentsMax) + "]", error);
                }
            }
        } else if (k.name == "runway.start_m" || k.name == "fault.after_onset_s") {
            for (const std::string& v : extremes(k.dist)) {
                double x = 0.0;
                if (!parse_double(v, x) || x < 0.0) {
                    return refuse(spec, k, v, "to be a number >= 0 (" +
                                                  std::string(k.name == "runway.start_m"
                                                                  ? "metres after brake onset; 0 adds no segment"
                                                                  : "seconds after brake onset") + ")", error);
                }
            }
        }
    }
    return true;
}

}  // namespace campaign
