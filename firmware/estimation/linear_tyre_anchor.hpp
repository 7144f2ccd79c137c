// Speed anchor from a braked wheel far below its friction peak. A deceleration-regulated autobrake (or a light
// pedal) gives every wheel its whole demand, so no wheel is released by the reference probe (a release would dent
// the regulated deceleration) and the speed estimate has no free-rolling anchor for the whole stop: it drifts with
// the integrated inertial word's bias or with eq. 43's model errors, and near the cut-out a 1.5 m/s drift reads as
// 10 % slip, so the slip loop takes the brakes off a dry runway. A wheel that transmits a small share of its load
// sits on the linear start of its mu-slip curve: its slip is mu / C (C the tyre's slip stiffness, the slope of
// mu(slip) at zero: 15-30 over the Burckhardt fits from ice to dry), so r omega (1 + mu / C) is the aircraft speed
// within (mu / C) (1 - C / C_true), 0.7 % of speed at mu = 0.2 with C anywhere in 15-30. Above mu_max the wheel may
// be near its peak (ice, snow) and gives nothing. Below it the curve may still bend where the peak itself is low (a
// wet runway at speed): a wheel whose slip against the present estimate, 1 - r omega / v_hat, is further than
// slip_tol from mu / C is off the linear start (or v_hat is already off by that much) and gives nothing either, so
// that an anchor moves the estimate by at most slip_tol of the speed.
#ifndef BCU_ESTIMATION_LINEAR_TYRE_ANCHOR_HPP
#define BCU_ESTIMATION_LINEAR_TYRE_ANCHOR_HPP

#include <cstdint>

#include "common/bcu_types.hpp"
#include "common/real.hpp"
#include "config/bcu_params.hpp"

namespace bcu {

struct LinearTyreConfig {
    Real slip_stiffness;   // C: mu per unit slip at zero slip
    Real mu_max;           // above this share of its load a wheel is not taken
    Real main_load_share;  // share of the weight the braked wheels carry (the rest on the nose gear)
    Real radius_m;         // nominal rolling radius r
    Real slip_tol;         // largest distance between the wheel's estimated and modelled slip
};

constexpr LinearTyreConfig linear_tyre_config(const BcuParams& p) {
    return LinearTyreConfig{p.linear_slip_stiffness, p.linear_anchor_mu_max, p.main_load_share, p.rolling_radius_m,
                            p.linear_anchor_slip_tol};
}

struct LinearTyreWheel {
    Real omega_rad_s;   // validated wheel speed
    Real psi_Nm;        // its grip moment (eq. 41)
    bool demand_met;    // it receives its whole braking demand (the slip loop does not limit it), on a trusted sensor
};

// The aircraft speed (nominal-radius units, as v_hat) the wheels below their peak give: the fastest of their
// r omega (1 + mu / C), mu = Psi / (r m g share / n), against the present estimate v_hat_mps. -1 when no wheel
// qualifies (or v_hat is below 1 m/s).
Real linear_tyre_anchor_mps(const LinearTyreWheel (&wheels)[kMaxWheels], uint8_t n_wheels, Real mass_kg,
                            Real v_hat_mps, const LinearTyreConfig& c);

}  // namespace bcu

#endif  // BCU_ESTIMATION_LINEAR_TYRE_ANCHOR_HPP
