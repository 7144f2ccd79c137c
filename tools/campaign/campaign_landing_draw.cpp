#include "campaign_landing_draw.hpp"

#include <algorithm>

#include "campaign_format.hpp"

namespace campaign {

namespace {

const char* const kLandingKeys[] = {"crew.braking", "crew.pedal_start_s", "crew.pedal_ramp_s", "crew.pedal_level",
                                    "aircraft.reverse"};
const char* const kPedalKeys[] = {"crew.pedal_start_s", "crew.pedal_ramp_s", "crew.pedal_level"};

// A drawn number of key `name`, or its default when the spec does not sample it (the column stays empty then).
double drawn_number(const Spec& spec, const KeyPicker& pick, const char* name, double fallback,
                    std::map<std::string, std::string>& gen) {
    const SampledKey* k = find_sampled(spec, name);
    if (k == nullptr) {
        return fallback;
    }
    const std::string text = pick(*k);
    gen[name] = text;
    double v = fallback;
    return parse_double(text, v) ? v : fallback;
}

}  // namespace

bool is_landing_generator_key(const std::string& name) {
    return std::any_of(std::begin(kLandingKeys), std::end(kLandingKeys), [&](const char* k) { return name == k; });
}

std::string landing_generator_key_list() {
    std::string s;
    for (const char* k : kLandingKeys) {
        s += std::string(s.empty() ? "" : ", ") + k;
    }
    return s;
}

void apply_landing_overrides(const Spec& spec, const KeyPicker& pick, std::map<std::string, std::string>& drawn,
                             std::map<std::string, std::string>& gen) {
    const SampledKey* rev = find_sampled(spec, "aircraft.reverse");
    if (rev == nullptr) {
        return;
    }
    const std::string on = pick(*rev);
    gen[rev->name] = on;
    if (on == "off") {
        drawn["aircraft.reverse_thrust_N"] = "0";
    }
}

std::vector<ScenarioLine> landing_braking_lines(const Spec& spec, const KeyPicker& pick,
                                                std::map<std::string, std::string>& gen) {
    std::vector<ScenarioLine> out;
    const SampledKey* mode_key = find_sampled(spec, "crew.braking");
    if (mode_key == nullptr) {
        return out;
    }
    const std::string mode = pick(*mode_key);
    gen[mode_key->name] = mode;
    const int line = mode_key->line;
    // The profile's keys are drawn in every run (one draw per key and run keeps the streams aligned across modes).
    const double start_s = drawn_number(spec, pick, "crew.pedal_start_s", 2.0, gen);
    const double ramp_s = std::max(drawn_number(spec, pick, "crew.pedal_ramp_s", 2.0, gen), 0.01);
    const double level = std::clamp(drawn_number(spec, pick, "crew.pedal_level", 1.0, gen), 0.0, 1.0);
    out.push_back(ScenarioLine{"crew", "brake_enable", "false", line});
    if (mode == "lo" || mode == "med" || mode == "max") {
        out.push_back(ScenarioLine{"crew", "autobrake", mode, line});
    } else if (mode == "pedals") {
        out.push_back(ScenarioLine{"crew", "pedal_01", "1", line});
    } else {   // profile (landing_spec_error admits no other choice)
        const std::string t0 = fmt_fixed(std::max(start_s, 0.0), 3);
        const std::string t1 = fmt_fixed(std::max(start_s, 0.0) + ramp_s, 3);
        out.push_back(ScenarioLine{"crew", "pedal_profile", "0 0 " + t0 + " 0 " + t1 + " " + fmt_fixed(level, 3), line});
    }
    return out;
}

void add_landing_keys(const Spec& spec, const KeyPicker& pick, std::map<std::string, std::string>& drawn,
                      std::map<std::string, std::string>& gen, const std::function<void(const ScenarioLine&)>& add) {
    apply_landing_overrides(spec, pick, drawn, gen);
    for (const ScenarioLine& l : landing_braking_lines(spec, pick, gen)) {
        add(l);
    }
}

std::string landing_spec_error(const Spec& spec) {
    for (const char* k : kPedalKeys) {
        const SampledKey* s = find_sampled(spec, k);
        if (s != nullptr && find_sampled(spec, "crew.braking") == nullptr) {
            return spec.path + ":" + fmt(static_cast<int64_t>(s->line)) + ": " + k + " needs crew.braking in [sample]";
        }
    }
    if (const SampledKey* m = find_sampled(spec, "crew.braking")) {
        for (const std::string& c : m->dist.choices) {
            if (c != "lo" && c != "med" && c != "max" && c != "pedals" && c != "profile") {
                return spec.path + ":" + fmt(static_cast<int64_t>(m->line)) +
                       ": expected crew.braking choices of lo med max pedals profile, got '" + c + "'";
            }
        }
        if (m->dist.kind != Distribution::Kind::kChoice) {
            return spec.path + ":" + fmt(static_cast<int64_t>(m->line)) + ": crew.braking needs a choice";
        }
    }
    if (const SampledKey* r = find_sampled(spec, "aircraft.reverse")) {
        if (find_sampled(spec, "aircraft.reverse_thrust_N") == nullptr) {
            return spec.path + ":" + fmt(static_cast<int64_t>(r->line)) +
                   ": aircraft.reverse needs aircraft.reverse_thrust_N in [sample]";
        }
        for (const std::string& c : r->dist.choices) {
            if (c != "off" && c != "on") {
                return spec.path + ":" + fmt(static_cast<int64_t>(r->line)) +
                       ": expected aircraft.reverse choices of off on, got '" + c + "'";
            }
        }
        if (r->dist.kind != Distribution::Kind::kChoice) {
            return spec.path + ":" + fmt(static_cast<int64_t>(r->line)) + ": aircraft.reverse needs a choice";
        }
    }
    return "";
}

}  // namespace campaign
