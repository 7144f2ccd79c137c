#include "estimation/linear_tyre_anchor.hpp"

#include "config/limits.hpp"

namespace bcu {

Real linear_tyre_anchor_mps(const LinearTyreWheel (&wheel)[kMaxWheels], const uint8_t n_wheels,
                            const Real mass_kg, const Real v_hat_mps, const LinearTyreConfig& c) {
    // Most ticks no wheel qualifies (every RTO, every pedal stop): nothing is divided then.
    bool any_met = false;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        any_met = any_met || ((i < n_wheels) && wheel[i].demand_met);
    }
    const Real v_hat = clamp(finite_or(v_hat_mps, 0.0f), 0.0f, kSpeedPlausibleMax_mps);
    if (!any_met || (v_hat < 1.0f)) {
        return -1.0f;
    }
    const Real inv_v_hat = 1.0f / v_hat;
    // The braked wheels sharing the load: at least one, since a wheel below n_wheels met its demand.
    const Real wheels = static_cast<Real>((n_wheels < kMaxWheels) ? n_wheels : kMaxWheels);
    const Real m = clamp(finite_or(mass_kg, limits::kMassMin_kg), limits::kMassMin_kg, limits::kMassMax_kg);
    // The configuration comes from the parameter table (params_valid bounds r, the share and C away from zero);
    // the floors below keep the function total whatever it is given. Two divisions a tick:
    // mu = Psi / (r Fz), Fz = m g share / n per braked wheel.
    const Real r = max_of(c.radius_m, 0.0f);
    const Real load_Nm = (r * m * kGravity_mps2 * max_of(c.main_load_share, 0.0f)) / wheels;
    const Real mu_per_Nm = 1.0f / max_of(load_Nm, 1.0f);
    const Real slip_per_mu = 1.0f / max_of(c.slip_stiffness, 1.0f);
    Real best_mps = -1.0f;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        const LinearTyreWheel& w = wheel[i];
        const bool braked = i < n_wheels;
        const Real mu = finite_or(w.psi_Nm, -1.0f) * mu_per_Nm;
        const Real wheel_mps = clamp(finite_or(w.omega_rad_s, 0.0f) * r, 0.0f, kSpeedPlausibleMax_mps);
        const Real slip_model = mu * slip_per_mu;
        const Real slip_off = (1.0f - (wheel_mps * inv_v_hat)) - slip_model;
        if (braked && w.demand_met && (mu >= 0.0f) && (mu <= c.mu_max) && (wheel_mps > 0.0f) && (abs_of(slip_off) <= c.slip_tol)) {
            best_mps = max_of(best_mps, wheel_mps * (1.0f + slip_model));
        }
    }
    return best_mps;
}

}  // namespace bcu
