#include "config/bcu_params.hpp"

#include "config/limits.hpp"

#include <cstring>

#include "config/param_table.hpp"

namespace bcu {

namespace {
bool in_range(const Real x, const Real lo, const Real hi) { return (x >= lo) && (x <= hi); }

// Filters and leaky sums discretised as x += (dt / tau) (u - x): stable only with tau >= dt.
bool filters_not_faster_than_tick(const BcuParams& p) {
    const Real taus[] = {p.grip_trust_tau_s,     p.grip_peak_tau_s,       p.autobrake_decel_filter_s,
                         p.ref_trusted_tau_s,    p.monitor_erratic_tau_s, p.monitor_chain_tau_s,
                         p.monitor_track_tau_s};
    bool ok = true;
    for (const Real tau : taus) {
        ok = ok && (tau >= p.tick_s);
    }
    return ok;
}
}  // namespace

BcuParams default_params() { return kDefaultParams; }

Real param_value(const BcuParams& p, const ParamEntry& e) {
    return (e.real != nullptr) ? (p.*(e.real)) : static_cast<Real>(p.*(e.count));
}

uint32_t param_index_out_of_range(const BcuParams& p) {
    for (uint32_t i = 0U; i < kParamCount; ++i) {
        const ParamLimit& l = kParamLimits.entry[i];
        const Real v = (l.real != nullptr) ? (p.*(l.real)) : static_cast<Real>(p.*(l.count));
        if (!in_range(v, l.min_value, l.max_value)) {
            return i;
        }
    }
    return kParamCount;
}

const ParamEntry* param_first_out_of_range(const BcuParams& p) {
    const uint32_t i = param_index_out_of_range(p);
    return (i < kParamCount) ? &kParamTable[i] : nullptr;
}

const char* params_cross_rule_broken(const BcuParams& p) {
    struct Rule {
        bool holds;
        const char* what;
    };
    const Rule rules[] = {
        {filters_not_faster_than_tick(p), "every filter time constant (grip_trust_tau_s, grip_peak_tau_s, "
                                          "autobrake_decel_filter_s, ref_trusted_tau_s, monitor_*_tau_s) >= tick_s"},
        {(p.slip_setpoint + p.hysteresis_slip) < 0.5f, "slip_setpoint + hysteresis_slip < 0.5"},
        {(p.setpoint_min <= p.slip_setpoint) && (p.slip_setpoint <= p.setpoint_max),
         "setpoint_min <= slip_setpoint <= setpoint_max"},
        {p.probe_min_speed_mps >= p.antiskid_cutout_mps, "probe_min_speed_mps >= antiskid_cutout_mps"},
        {p.probe_period_min_s <= p.probe_period_s, "probe_period_min_s <= probe_period_s"},
        {p.scale_ratio_min < p.scale_ratio_max, "scale_ratio_min < scale_ratio_max"},
        {p.grip_scale_est_min < p.grip_scale_est_max, "grip_scale_est_min < grip_scale_est_max"},
        {p.gross_weight_min_kg < p.gross_weight_max_kg, "gross_weight_min_kg < gross_weight_max_kg"},
        {in_range(p.gross_weight_default_kg, p.gross_weight_min_kg, p.gross_weight_max_kg),
         "gross_weight_min_kg <= gross_weight_default_kg <= gross_weight_max_kg"},
        {p.autobrake_med_mps2 > p.autobrake_lo_mps2, "autobrake_med_mps2 > autobrake_lo_mps2"},
        {p.alternate_pressure_max_Pa <= p.pressure_max_Pa, "alternate_pressure_max_Pa <= pressure_max_Pa"},
        {(p.ref_hold_decel_min_mps2 <= p.ref_hold_decel_mps2) && (p.ref_hold_decel_mps2 <= p.ref_decel_max_mps2),
         "ref_hold_decel_min_mps2 <= ref_hold_decel_mps2 <= ref_decel_max_mps2"},
        {p.grip_scale_min < p.grip_scale_max, "grip_scale_min < grip_scale_max"},
        {p.locked_wheel_ratio < p.locked_reapply_ratio, "locked_wheel_ratio < locked_reapply_ratio"},
        {p.spinup_slip < p.spindown_slip, "spinup_slip < spindown_slip"},
        {p.spinup_slip < p.lowspeed_spindown_slip, "spinup_slip < lowspeed_spindown_slip"},
        {p.chain_test_ticks < p.chain_test_period_ticks, "chain_test_ticks < chain_test_period_ticks"},
        {p.bit_bad_samples <= p.bit_test_ticks, "bit_bad_samples <= bit_test_ticks"},
        {p.bl_ref_margin_mps2 <= p.bl_ref_decel_mps2, "bl_ref_margin_mps2 <= bl_ref_decel_mps2"},
    };
    for (const Rule& r : rules) {
        if (!r.holds) {
            return r.what;
        }
    }
    return nullptr;
}

bool params_cross_valid(const BcuParams& p) { return params_cross_rule_broken(p) == nullptr; }

bool params_valid(const BcuParams& p) { return (param_index_out_of_range(p) == kParamCount) && params_cross_valid(p); }

bool param_count_valid(uint32_t BcuParams::*const field, const uint32_t value) {
    for (const ParamLimit& l : kParamLimits.entry) {
        if ((l.count != nullptr) && (l.count == field)) {
            return in_range(static_cast<Real>(value), l.min_value, l.max_value);
        }
    }
    return false;
}

const ParamEntry* param_find(const char* name) {
    if (name == nullptr) {
        return nullptr;
    }
    for (const ParamEntry& e : kParamTable) {
        if (std::strcmp(e.name, name) == 0) {
            return &e;
        }
    }
    return nullptr;
}

bool param_set_by_name(BcuParams& p, const char* name, const Real value) {
    const ParamEntry* const e = param_find(name);
    if ((e == nullptr) || !is_finite(value)) {
        return false;
    }
    if (e->real != nullptr) {
        p.*(e->real) = value;
        return true;
    }
    // A count must be a whole number that a uint32_t holds exactly (below 2^24 for a float).
    if (!in_range(value, 0.0f, limits::kExactCountMax)) {
        return false;
    }
    const uint32_t n = static_cast<uint32_t>(value);
    if (static_cast<Real>(n) != value) {
        return false;
    }
    p.*(e->count) = n;
    return true;
}

}  // namespace bcu
