#include "campaign_sampler.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>

#include "campaign_format.hpp"
#include "campaign_landing_draw.hpp"
#include "campaign_rng.hpp"
#include "scenario_composer.hpp"
#include "scenario/fault_spec.hpp"
#include "scenario/scenario.hpp"

namespace campaign {

namespace {

const char* const kGeneratorKeys[] = {"aircraft.bus_weight_error", "runway.segments", "runway.start_m",
                                      "runway.condition", "runway.layout", "fault.class", "fault.wheel",
                                      "fault.after_onset_s"};
const char* const kFaultLevelPrefix = "fault.level.";
bool is_runway_segment_key(const std::string& n) { return n == "runway.start_m" || n == "runway.condition"; }
bool is_fault_level_key(const std::string& n) { return n.rfind(kFaultLevelPrefix, 0) == 0; }

// One value of a sampled key: random for a run, a chosen bound for the spec check.
using Picker = std::function<std::string(const SampledKey&)>;

std::string random_value(const Distribution& d, Stream& s) {
    switch (d.kind) {
        case Distribution::Kind::kChoice:
            return d.choices[static_cast<size_t>(s.integer(0, static_cast<int64_t>(d.choices.size()) - 1))];
        case Distribution::Kind::kInt:
            return fmt(s.integer(static_cast<int64_t>(d.lo), static_cast<int64_t>(d.hi)));
        case Distribution::Kind::kNormal: {
            double x = d.mean;
            for (int k = 0; k < 1000; ++k) {   // truncation by rejection; the mean after 1000 misses
                const double y = d.mean + d.sd * s.standard_normal();
                if (y >= d.lo && y <= d.hi) {
                    x = y;
                    break;
                }
            }
            return d.digits >= 0 ? fmt_fixed(x, d.digits) : fmt(x);
        }
        case Distribution::Kind::kUniform:
        default: {
            const double x = d.lo + (d.hi - d.lo) * s.uniform01();
            return d.digits >= 0 ? fmt_fixed(x, d.digits) : fmt(x);
        }
    }
}

std::vector<std::string> bounds(const Distribution& d) {
    if (d.kind == Distribution::Kind::kChoice) {
        return d.choices;
    }
    if (d.kind == Distribution::Kind::kInt) {
        return {fmt(static_cast<int64_t>(d.lo)), fmt(static_cast<int64_t>(d.hi))};
    }
    const auto q = [&](double v) { return d.digits >= 0 ? fmt_fixed(v, d.digits) : fmt(v); };
    return {q(d.lo), q(d.hi)};
}

std::string value_of(const Spec& spec, const std::map<std::string, std::string>& drawn, const std::string& id,
                     const std::string& fallback) {
    const auto it = drawn.find(id);
    if (it != drawn.end()) {
        return it->second;
    }
    for (const FixedEntry& f : spec.fixed) {
        if (f.section + "." + f.key == id) {
            return f.value;
        }
    }
    return fallback;
}

int line_of(const Spec& spec, const std::string& id) {
    const SampledKey* k = find_sampled(spec, id);
    return k != nullptr ? k->line : 0;
}

bool has_law_key() {
    const auto& keys = sim::scenario_keys();
    return std::any_of(keys.begin(), keys.end(),
                       [](const sim::ScenarioKey& k) { return std::string(k.section) == "bcu" && std::string(k.key) == "law"; });
}

std::string runway_layout(const Spec& spec, const Picker& pick, Composer& ini) {
    const SampledKey* layout = find_sampled(spec, "runway.layout");
    std::vector<std::pair<std::string, std::string>> segs;   // (start, condition)
    int line = 0;        // spec line of the first segment, and of the further ones
    int start_line = 0;
    if (layout != nullptr) {
        line = start_line = layout->line;
        std::string text = pick(*layout);
        size_t pos = 0;
        while (pos <= text.size()) {
            const size_t end = std::min(text.find(';', pos), text.size());
            const std::string seg = text.substr(pos, end - pos);
            const size_t colon = seg.find(':');
            segs.emplace_back(seg.substr(0, colon), colon == std::string::npos ? "" : seg.substr(colon + 1));
            pos = end + 1;
        }
    } else {
        const SampledKey* n_key = find_sampled(spec, "runway.segments");
        const SampledKey* start_key = find_sampled(spec, "runway.start_m");
        const SampledKey* cond_key = find_sampled(spec, "runway.condition");
        if (cond_key == nullptr) {
            return "";
        }
        line = cond_key->line;
        start_line = start_key != nullptr ? start_key->line : line;
        int64_t n = 1;
        if (n_key != nullptr && (!parse_int(pick(*n_key), n) || n < 1 || n > kRunwaySegmentsMax)) {
            n = 1;
        }
        std::vector<double> starts(static_cast<size_t>(start_key != nullptr ? n - 1 : 0), 0.0);
        for (double& v : starts) {
            parse_double(pick(*start_key), v);
        }
        std::sort(starts.begin(), starts.end());
        double prev = 0.0;
        segs.emplace_back("0", pick(*cond_key));
        for (const double s : starts) {
            const std::string cond = pick(*cond_key);
            if (s > prev) {   // a repeated start (or one at 0) adds no segment
                segs.emplace_back(fmt(s), cond);
                prev = s;
            }
        }
    }
    std::string col;
    for (const auto& s : segs) {
        // A condition written left/right is a split runway: the segment line takes both halves.
        std::string halves = s.second;
        std::replace(halves.begin(), halves.end(), '/', ' ');
        ini.add("runway", "segment", s.first + " " + halves, &s == &segs.front() ? line : start_line);
        col += (col.empty() ? "" : ";") + s.first + ":" + s.second;
    }
    return col;
}

struct Built {
    RunDraw draw;
    std::vector<int> origin;
};

// One fault of the sampled class on the sampled wheel, its time counted from the brake onset, and its columns.
void draw_fault(const Spec& spec, const std::map<std::string, std::string>& drawn, const Picker& pick, Composer& ini,
                std::map<std::string, std::string>& gen) {
    if (const SampledKey* c = find_sampled(spec, "fault.class")) {
        const std::string cls = pick(*c);
        const SampledKey* w = find_sampled(spec, "fault.wheel");
        const SampledKey* t = find_sampled(spec, "fault.after_onset_s");
        const SampledKey* lv = find_sampled(spec, kFaultLevelPrefix + cls);
        const std::string wheel_drawn = w != nullptr ? pick(*w) : "0";
        // A unit-wide class (the hydraulic supplies) takes 'all'; the wheel is still drawn, for its stream.
        const std::string wheel = sim::fault_class_unit_wide(cls) ? "all" : wheel_drawn;
        const std::string after = t != nullptr ? pick(*t) : "0";
        const std::string level = lv != nullptr ? pick(*lv) : "";
        double onset = 0.0;
        double after_s = 0.0;
        parse_double(value_of(spec, drawn, "maneuver.brake_onset_s", "0.5"), onset);
        parse_double(after, after_s);
        ini.add("faults", "inject", fmt_fixed(onset + after_s, 6) + "s " + wheel + " " + cls +
                                        (level.empty() ? "" : " " + level), lv != nullptr ? lv->line : c->line);
        gen["fault.class"] = cls;
        gen["fault.wheel"] = wheel;
        gen["fault.after_onset_s"] = after;
        gen["fault.level"] = level;
    }
}

// The comment heading a run's scenario: where it comes from and, with parameter overrides, how to replay it.
std::string replay_header(const Spec& spec, const int64_t index) {
    std::string header = "; campaign " + spec.name + ", run " + fmt(index) + ", campaign seed " + fmt(spec.seed) +
                         ": a scenario for bcu_sim\n";
    if (!spec.params.empty()) {
        header += "; firmware parameter overrides of the campaign; replay with bcu_tune";
        for (const ParamOverride& o : spec.params) {
            header += " " + o.name + "=" + o.value;
        }
        header += " THIS_FILE\n";
    }
    return header;
}

Built build(const Spec& spec, int64_t index, const Picker& pick) {
    Built b;
    RunDraw& r = b.draw;
    r.index = index;
    Composer ini;
    std::map<std::string, std::string> drawn;
    for (const SampledKey& k : spec.sample) {
        if (!is_generator_key(k.name)) {
            drawn[k.name] = pick(k);
        }
    }
    std::map<std::string, std::string> gen;   // generator columns
    add_landing_keys(spec, pick, drawn, gen, [&](const ScenarioLine& l) { ini.add(l.section, l.key, l.value, l.spec_line); });
    const std::string number = fmt(index);
    ini.add("scenario", "name", spec.name + "_" + std::string(6U - std::min<size_t>(6U, number.size()), '0') + number, 0);
    ini.add("scenario", "model", spec.model, 0);
    const std::string seed_text = value_of(spec, drawn, "scenario.seed", "");
    int64_t seed = 0;
    if (seed_text.empty() || !parse_int(seed_text, seed)) {
        seed = static_cast<int64_t>(Stream(spec.seed, static_cast<uint64_t>(index), "scenario.seed").next_u64() &
                                    0xFFFFFFFFULL);
    }
    r.scenario_seed = static_cast<uint32_t>(seed);
    if (seed_text.empty()) {
        ini.add("scenario", "seed", fmt(seed), 0);
    }
    for (const FixedEntry& f : spec.fixed) {
        ini.add(f.section, f.key, f.value, f.line);
    }
    for (const SampledKey& k : spec.sample) {
        if (!is_generator_key(k.name)) {
            const auto dot = k.name.find('.');
            ini.add(k.name.substr(0, dot), k.name.substr(dot + 1), drawn[k.name], k.line);
        }
    }
    if (const SampledKey* e = find_sampled(spec, "aircraft.bus_weight_error")) {
        const std::string err_text = pick(*e);
        double mass = 0.0;
        double err = 0.0;
        parse_double(value_of(spec, drawn, "aircraft.mass_kg", ""), mass);
        parse_double(err_text, err);
        gen[e->name] = err_text;
        ini.add("aircraft", "bus_weight_kg", fmt_fixed(mass * (1.0 + err), 1), e->line);
    }
    gen["runway.layout"] = runway_layout(spec, pick, ini);
    draw_fault(spec, drawn, pick, ini, gen);
    if (const SampledKey* n = find_sampled(spec, "runway.segments")) {
        gen[n->name] = fmt(static_cast<int64_t>(std::count(gen["runway.layout"].begin(), gen["runway.layout"].end(), ';') + 1));
    }
    r.law = value_of(spec, drawn, "bcu.law", spec.law);
    if (has_law_key() && value_of(spec, drawn, "bcu.law", "").empty()) {
        ini.add("bcu", "law", r.law, 0);
    }
    for (const std::string& col : sample_columns(spec)) {
        const std::string id = col.substr(7);   // after "sample."
        r.values.push_back(drawn.count(id) != 0U ? drawn[id] : gen[id]);
    }
    r.scenario_text = ini.text(replay_header(spec, index), b.origin);
    return b;
}

}  // namespace

bool is_generator_key(const std::string& name) {
    return is_fault_level_key(name) || is_landing_generator_key(name) ||
           std::any_of(std::begin(kGeneratorKeys), std::end(kGeneratorKeys), [&](const char* k) { return name == k; });
}

std::string generator_key_list() {
    std::string s;
    for (const char* k : kGeneratorKeys) {
        s += std::string(s.empty() ? "" : ", ") + k;
    }
    return s + ", fault.level.<class>, " + landing_generator_key_list();
}

std::vector<std::string> sample_columns(const Spec& spec) {
    std::vector<std::string> cols;
    const auto add = [&](const std::string& c) {
        if (std::find(cols.begin(), cols.end(), c) == cols.end()) {
            cols.push_back(c);
        }
    };
    for (const SampledKey& k : spec.sample) {
        if (is_runway_segment_key(k.name)) {
            add("sample.runway.layout");
        } else if (is_fault_level_key(k.name)) {
            add("sample.fault.level");
        } else {
            add("sample." + k.name);
        }
    }
    return cols;
}

std::string run_source_name(const Spec& spec, int64_t index) { return spec.name + "#run" + fmt(index); }

RunDraw draw_run(const Spec& spec, int64_t index) {
    std::map<std::string, std::unique_ptr<Stream>> streams;
    const Picker pick = [&](const SampledKey& k) {
        auto& s = streams[k.name];
        if (!s) {
            s = std::make_unique<Stream>(spec.seed, static_cast<uint64_t>(index), k.name);
        }
        return random_value(k.dist, *s);
    };
    return build(spec, index, pick).draw;
}

bool check_spec_bounds(const Spec& spec, std::string& error) {
    for (const char* need : {"runway.start_m", "runway.segments"}) {
        const bool has = find_sampled(spec, need) != nullptr;
        if (has && find_sampled(spec, "runway.condition") == nullptr) {
            error = spec.path + ":" + fmt(line_of(spec, need)) + ": " + need + " needs runway.condition in [sample]";
            return false;
        }
    }
    if (find_sampled(spec, "runway.layout") != nullptr && find_sampled(spec, "runway.condition") != nullptr) {
        error = spec.path + ":" + fmt(line_of(spec, "runway.layout")) +
                ": runway.layout and runway.condition exclude each other";
        return false;
    }
    if (find_sampled(spec, "aircraft.bus_weight_error") != nullptr &&
        value_of(spec, {}, "aircraft.mass_kg", "").empty() && find_sampled(spec, "aircraft.mass_kg") == nullptr) {
        error = spec.path + ":" + fmt(line_of(spec, "aircraft.bus_weight_error")) +
                ": aircraft.bus_weight_error needs aircraft.mass_kg (fixed or sampled)";
        return false;
    }
    for (const SampledKey& k : spec.sample) {
        if ((k.name.rfind("fault.", 0) == 0) && find_sampled(spec, "fault.class") == nullptr) {
            error = spec.path + ":" + fmt(k.line) + ": " + k.name + " needs fault.class in [sample]";
            return false;
        }
    }
    // Base probe: every key at its first bound; then each key at each of its bounds, the others at the first.
    std::vector<std::pair<const SampledKey*, std::string>> probes{{nullptr, ""}};
    for (const SampledKey& k : spec.sample) {
        for (const std::string& v : bounds(k.dist)) {
            probes.emplace_back(&k, v);
        }
    }
    for (const auto& probe : probes) {
        const bool probing_starts = probe.first != nullptr && probe.first->name == "runway.start_m";
        const Picker pick = [&](const SampledKey& k) {
            if (probing_starts && k.name == "runway.segments") {
                return bounds(k.dist).back();   // a start is only written when there is a further segment
            }
            return (&k == probe.first) ? probe.second : bounds(k.dist).front();
        };
        const Built b = build(spec, 0, pick);
        sim::Scenario sc;
        std::string err;
        if (!sim::parse_scenario_text("probe", b.draw.scenario_text, sc, err)) {
            // err = "probe:<line>: what"; name the spec line that wrote that scenario line.
            const size_t c1 = err.find(':');
            const size_t c2 = err.find(':', c1 + 1);
            int64_t text_line = 0;
            parse_int(err.substr(c1 + 1, c2 - c1 - 1), text_line);
            int spec_line = (text_line >= 1 && static_cast<size_t>(text_line) <= b.origin.size())
                                ? b.origin[static_cast<size_t>(text_line - 1)]
                                : 0;
            const SampledKey* culprit = probe.first;
            for (const SampledKey& k : spec.sample) {
                culprit = (culprit == nullptr && k.line == spec_line) ? &k : culprit;
            }
            if (culprit != nullptr && spec_line == 0) {
                spec_line = culprit->line;
            }
            const std::string value = probe.first != nullptr ? probe.second
                                      : culprit != nullptr  ? bounds(culprit->dist).front()
                                                            : "";
            error = spec.path + ":" + fmt(std::max(spec_line, 1)) + ": " +
                    (culprit != nullptr ? "with " + culprit->name + " = " + value + ": " : "") + err.substr(c2 + 2);
            return false;
        }
    }
    return true;
}

}  // namespace campaign
