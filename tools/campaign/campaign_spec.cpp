#include "campaign_spec.hpp"

#include <algorithm>
#include <sstream>

#include "campaign_format.hpp"
#include "campaign_landing_draw.hpp"
#include "campaign_sampler.hpp"
#include "config/bcu_params.hpp"
#include "param_overrides.hpp"
#include "scenario/ini_file.hpp"
#include "scenario/scenario.hpp"

namespace campaign {

namespace {

using Ctx = sim::IniErrorSink;

std::vector<std::string> tokens(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> t;
    std::string w;
    while (in >> w) {
        t.push_back(w);
    }
    return t;
}

bool is_scenario_section(const std::string& section) {
    const auto& keys = sim::scenario_keys();
    return std::any_of(keys.begin(), keys.end(), [&](const sim::ScenarioKey& k) { return section == k.section; });
}

const char* const kDistForms =
    "uniform LO HI [digits D] | normal MEAN SD LO HI [digits D] | int LO HI | choice A B ...";

bool parse_distribution(Ctx& c, const sim::IniEntry& e, Distribution& d) {
    std::vector<std::string> t = tokens(e.value);
    const std::string bad = "expected " + e.key + " = " + kDistForms + ", got '" + e.value + "'";
    if (t.empty()) {
        return c.fail(e.line, bad);
    }
    const std::string kind = t[0];
    if (kind == "choice") {
        if (t.size() < 2U) {
            return c.fail(e.line, "expected at least one value after 'choice' for " + e.key);
        }
        d.kind = Distribution::Kind::kChoice;
        d.choices.assign(t.begin() + 1, t.end());
        return true;
    }
    // Trailing "digits D" for the continuous forms.
    if (t.size() >= 3U && t[t.size() - 2U] == "digits") {
        int64_t digits = 0;
        if (!parse_int(t.back(), digits) || digits < 0 || digits > 12) {
            return c.fail(e.line, "expected 'digits' followed by an integer in [0, 12] for " + e.key);
        }
        d.digits = static_cast<int>(digits);
        t.resize(t.size() - 2U);
    }
    std::vector<double> n;
    for (size_t i = 1; i < t.size(); ++i) {
        double v = 0.0;
        if (!parse_double(t[i], v)) {
            return c.fail(e.line, bad + " ('" + t[i] + "' is not a number)");
        }
        n.push_back(v);
    }
    if (kind == "uniform" && n.size() == 2U) {
        d.kind = Distribution::Kind::kUniform;
        d.lo = n[0];
        d.hi = n[1];
    } else if (kind == "normal" && n.size() == 4U) {
        d.kind = Distribution::Kind::kNormal;
        d.mean = n[0];
        d.sd = n[1];
        d.lo = n[2];
        d.hi = n[3];
        if (d.sd <= 0.0 || d.mean < d.lo || d.mean > d.hi) {
            return c.fail(e.line, "expected SD > 0 and LO <= MEAN <= HI for " + e.key);
        }
    } else if (kind == "int" && n.size() == 2U && d.digits < 0) {
        d.kind = Distribution::Kind::kInt;
        d.lo = n[0];
        d.hi = n[1];
        if (n[0] != static_cast<double>(static_cast<int64_t>(n[0])) ||
            n[1] != static_cast<double>(static_cast<int64_t>(n[1]))) {
            return c.fail(e.line, "expected integer bounds for 'int' in " + e.key);
        }
    } else {
        return c.fail(e.line, bad);
    }
    if (d.lo > d.hi) {
        return c.fail(e.line, "expected LO <= HI for " + e.key + ", got '" + e.value + "'");
    }
    return true;
}

bool parse_campaign_key(Ctx& c, const sim::IniEntry& e, Spec& s) {
    if (e.key == "name") {
        const bool ok = !e.value.empty() && std::all_of(e.value.begin(), e.value.end(), [](char ch) {
            return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
        });
        if (!ok) {
            return c.fail(e.line, "expected campaign.name of letters, digits, '_', '-', got '" + e.value + "'");
        }
        s.name = e.value;
    } else if (e.key == "description") {
        s.description = e.value;
    } else if (e.key == "runs") {
        if (!parse_int(e.value, s.runs) || s.runs < 1 || s.runs > kRunsMax) {
            return c.fail(e.line, "expected campaign.runs an integer in [1, " + fmt(kRunsMax) + "], got '" + e.value + "'");
        }
    } else if (e.key == "seed") {
        int64_t seed = 0;
        if (!parse_int(e.value, seed) || seed < 0) {
            return c.fail(e.line, "expected campaign.seed a non-negative integer, got '" + e.value + "'");
        }
        s.seed = static_cast<uint64_t>(seed);
    } else if (e.key == "model") {
        if (e.value != "aircraft" && e.value != "single_wheel") {
            return c.fail(e.line, "expected campaign.model = aircraft | single_wheel, got '" + e.value + "'");
        }
        s.model = e.value;
    } else if (e.key == "law") {
        std::string why;
        if (!law_usable(e.value, why)) {
            return c.fail(e.line, "campaign.law: " + why);
        }
        s.law = e.value;
    } else {
        return c.fail(e.line, "unknown key '" + e.key +
                                  "' in [campaign]; expected name, description, runs, seed, model, law");
    }
    return true;
}

bool parse_entry(Ctx& c, const sim::IniEntry& e, Spec& s, std::vector<std::string>& seen) {
    const std::string id = e.section + "." + e.key;
    if (e.section == "campaign" || e.section == "params" || e.section == "sample" ||
        !sim::find_scenario_key(e.section, e.key)->repeatable) {
        if (std::find(seen.begin(), seen.end(), id) != seen.end()) {
            return c.fail(e.line, "key " + id + " given twice");
        }
        seen.push_back(id);
    }
    if (e.section == "campaign") {
        return parse_campaign_key(c, e, s);
    }
    if (e.section == "params") {
        if (e.key == "law_select") {
            // The law of a run is its scenario's [bcu] law (campaign.law, --law or a [bcu] law key).
            return c.fail(e.line, "expected the law as campaign.law = slip | baseline, not [params] law_select");
        }
        double v = 0.0;
        bcu::BcuParams p = bcu::default_params();
        if (!tools::set_param_override(p, e.key, 0.0f)) {
            return c.fail(e.line, "unknown firmware parameter '" + e.key + "' (bcu_tune names)");
        }
        if (!parse_double(e.value, v)) {
            return c.fail(e.line, "expected a number for parameter " + e.key + ", got '" + e.value + "'");
        }
        s.params.push_back(ParamOverride{e.key, e.value, e.line});
        return true;
    }
    if (e.section == "sample") {
        const auto dot = e.key.find('.');
        const sim::ScenarioKey* k =
            (dot == std::string::npos) ? nullptr : sim::find_scenario_key(e.key.substr(0, dot), e.key.substr(dot + 1));
        const bool scenario_ok = k != nullptr && !k->repeatable && e.key != "scenario.name" &&
                                 e.key != "scenario.model" && e.key != "aircraft.bus_weight_kg";
        if (!scenario_ok && !is_generator_key(e.key)) {
            return c.fail(e.line, "cannot sample '" + e.key + "'; expected a single-valued scenario key "
                                  "<section>.<key> (bcu_sim --keys, except scenario.name and scenario.model) or "
                                  "one of " + generator_key_list());
        }
        SampledKey sk;
        sk.name = e.key;
        sk.line = e.line;
        if (!parse_distribution(c, e, sk.dist)) {
            return false;
        }
        s.sample.push_back(sk);
        return true;
    }
    if (e.key == "name" && e.section == "scenario") {
        return c.fail(e.line, "scenario.name is set by the campaign (<campaign name>_<run index>)");
    }
    if (e.key == "model" && e.section == "scenario") {
        return c.fail(e.line, "set the plant model with [campaign] model");
    }
    s.fixed.push_back(FixedEntry{e.section, e.key, e.value, e.line});
    return true;
}

}  // namespace

bool law_usable(const std::string& law, std::string& why) {
    if (law != "slip" && law != "baseline") {
        why = "expected slip | baseline, got '" + law + "'";
        return false;
    }
    if (law != "slip" && sim::find_scenario_key("bcu", "law") == nullptr) {
        why = "law " + law + " needs the scenario key [bcu] law, which this build of the scenario parser does not have";
        return false;
    }
    return true;
}

const SampledKey* find_sampled(const Spec& spec, const std::string& name) {
    for (const SampledKey& k : spec.sample) {
        if (k.name == name) {
            return &k;
        }
    }
    return nullptr;
}

bool parse_spec(const std::string& path, const std::string& text, Spec& out, std::string& error) {
    sim::IniFile ini;
    if (!sim::parse_ini(path, text, ini, error)) {
        return false;
    }
    Ctx c{path, error};
    Spec s;
    s.path = path;
    s.text = text;
    int campaign_line = 0;
    for (const sim::IniSection& sec : ini.sections) {
        if (sec.name == "campaign") {
            campaign_line = sec.line;
        }
        if (sec.name != "campaign" && sec.name != "sample" && sec.name != "params" && !is_scenario_section(sec.name)) {
            return c.fail(sec.line, "unknown section [" + sec.name +
                                        "]; expected [campaign], [sample], [params] or a scenario section "
                                        "(bcu_sim --keys)");
        }
    }
    std::vector<std::string> seen;
    for (const sim::IniEntry& e : ini.entries) {
        if (e.section != "campaign" && e.section != "sample" && e.section != "params" &&
            sim::find_scenario_key(e.section, e.key) == nullptr) {
            return c.fail(e.line, "unknown key '" + e.key + "' in [" + e.section + "] (see bcu_sim --keys)");
        }
        if (!parse_entry(c, e, s, seen)) {
            return false;
        }
    }
    if (campaign_line == 0) {
        return c.fail(1, "missing section [campaign] (name, runs, seed, model)");
    }
    if (s.name.empty()) {
        return c.fail(campaign_line, "missing required key 'name' in [campaign]");
    }
    if (s.runs == 0) {
        return c.fail(campaign_line, "missing required key 'runs' in [campaign]");
    }
    for (const FixedEntry& f : s.fixed) {
        if (find_sampled(s, f.section + "." + f.key) != nullptr) {
            return c.fail(f.line, f.section + "." + f.key + " is both fixed and sampled");
        }
    }
    if (!s.params.empty()) {
        bcu::BcuParams p = bcu::default_params();
        for (const ParamOverride& o : s.params) {
            double v = 0.0;
            parse_double(o.value, v);
            tools::set_param_override(p, o.name, static_cast<float>(v));
        }
        if (!bcu::params_valid(p)) {
            return c.fail(s.params.front().line, "the [params] overrides give a set that fails params_valid()");
        }
    }
    // The generator keys' own ranges, then every bound of every distribution must make a valid scenario (the
    // schema's ranges, generator rules).
    if (!check_generator_ranges(s, error) || !(error = landing_spec_error(s)).empty() ||
        !check_spec_bounds(s, error)) {
        return false;
    }
    out = s;
    return true;
}

bool load_spec(const std::string& path, Spec& out, std::string& error) {
    std::string text;
    if (!sim::read_text_file(path, text, error)) {
        error = path + ":0: cannot open the campaign spec";
        return false;
    }
    return parse_spec(path, text, out, error);
}

}  // namespace campaign
