// The scenario text of one campaign run, composed section by section in the order of the scenario schema; each
// line remembers the spec line it comes from, so that a bad drawn value is reported at its line of the spec.
#ifndef TOOLS_CAMPAIGN_SCENARIO_COMPOSER_HPP
#define TOOLS_CAMPAIGN_SCENARIO_COMPOSER_HPP

#include <algorithm>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace campaign {

class Composer {
public:
    void add(const std::string& section, const std::string& key, const std::string& value, int spec_line) {
        auto it = std::find_if(sections_.begin(), sections_.end(), [&](const Sec& s) { return s.name == section; });
        if (it == sections_.end()) {
            sections_.push_back(Sec{section, {}});
            it = sections_.end() - 1;
        }
        it->lines.push_back(Line{key + " = " + value, spec_line});
    }
    // Sections in the order of the scenario schema; returns the text and the origin of each text line.
    std::string text(const std::string& header, std::vector<int>& origin) const {
        std::string out = header;
        origin.assign(static_cast<size_t>(std::count(header.begin(), header.end(), '\n')), 0);
        std::vector<std::string> order;
        for (const sim::ScenarioKey& k : sim::scenario_keys()) {
            if (std::find(order.begin(), order.end(), k.section) == order.end()) {
                order.emplace_back(k.section);
            }
        }
        for (const std::string& name : order) {
            for (const Sec& s : sections_) {
                if (s.name != name) {
                    continue;
                }
                out += "[" + s.name + "]\n";
                origin.push_back(s.lines.front().spec_line);
                for (const Line& l : s.lines) {
                    out += l.text + "\n";
                    origin.push_back(l.spec_line);
                }
            }
        }
        return out;
    }

private:
    struct Line {
        std::string text;
        int spec_line;
    };
    struct Sec {
        std::string name;
        std::vector<Line> lines;
    };
    std::vector<Sec> sections_;
};

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_SCENARIO_COMPOSER_HPP
