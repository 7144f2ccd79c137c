// Crew pedal profile of a scenario ([crew] pedal_profile): parsing and linear interpolation.
#include <sstream>

#include "scenario/scenario.hpp"
#include "scenario/value_text.hpp"

namespace sim {

bool parse_pedal_profile(const std::string& text, std::vector<double>& out, std::string& what) {
    std::istringstream ss(text);
    std::string tok;
    std::vector<double> pts;
    while (ss >> tok) {
        const bool is_time = pts.size() % 2U == 0U;
        double x = 0.0;
        const bool number = parse_number(tok, x);
        if (!number || x < 0.0 || x > (is_time ? kPedalProfileTimeMax_s : 1.0) ||
            (is_time && !pts.empty() && x <= pts[pts.size() - 2U])) {
            what = "got " + shown(tok);
            return false;
        }
        pts.push_back(x);
    }
    if (pts.empty() || pts.size() % 2U != 0U) {
        what = "pairs of time and pedal expected, got " + shown(text);
        return false;
    }
    out = pts;
    return true;
}

double pedal_at(const CrewInputs& crew, double t_s) {
    const std::vector<double>& p = crew.pedal_profile;
    if (p.size() < 2U) {
        return crew.pedal_01;
    }
    if (t_s <= p[0]) {
        return p[1];
    }
    for (size_t k = 2; k + 1 < p.size(); k += 2) {
        if (t_s < p[k]) {
            const double w = (t_s - p[k - 2]) / (p[k] - p[k - 2]);
            return p[k - 1] + w * (p[k + 1] - p[k - 1]);
        }
    }
    return p[p.size() - 1];
}

}  // namespace sim
