// The one parameter table of the BCU: per field of BcuParams its name, default, range, unit and source. From it
// come default_params() (kDefaultParams), params_valid(), the by-name overrides of the host tools (bcu_tune) and
// firmware/config/PARAMETERS.md (tools/param_doc). It is constant data: on the target it lives in flash.
// How to add a parameter: firmware/config/README.md.
#ifndef BCU_CONFIG_PARAM_TABLE_HPP
#define BCU_CONFIG_PARAM_TABLE_HPP

#include <cstdint>

#include "common/real.hpp"
#include "config/bcu_params.hpp"

namespace bcu {

struct ParamEntry {
    const char* name;              // the field name, as the host tools spell it
    Real BcuParams::*real;         // the field when it is a Real (else nullptr) ...
    uint32_t BcuParams::*count;    // ... or when it is a count (ticks, teeth, cycles)
    Real default_value;
    Real min_value;                // inclusive range checked by params_valid()
    Real max_value;
    const char* unit;              // "1" for a ratio or a slip
    const char* source;            // one line: where the value comes from, or why
};

constexpr ParamEntry real_param(const char* name, Real BcuParams::*field, const Real def, const Real lo,
                                const Real hi, const char* unit, const char* source) {
    return ParamEntry{name, field, nullptr, def, lo, hi, unit, source};
}

constexpr ParamEntry count_param(const char* name, uint32_t BcuParams::*field, const Real def, const Real lo,
                                 const Real hi, const char* source) {
    return ParamEntry{name, nullptr, field, def, lo, hi, "count", source};
}


// clang-format off
inline constexpr ParamEntry kParamTable[] = {
    // --- Timing and wheel hardware ---
    real_param("tick_s", &BcuParams::tick_s, 0.007f, 0.0068f, 0.0078f, "s", "fixed BCU tick (paper, eq. 12 context). range: the gains, filters and tick counts of this table are tuned for the 7 ms tick; at 0.5 ms e% 5 (ratio 8.9), at 10 ms e% 70 on the dry RTO"),
    count_param("braked_wheels", &BcuParams::braked_wheels, 4.0f, 1.0f, 4.0f, "braked wheels served when the program pins are not wired"),
    count_param("teeth_per_rev", &BcuParams::teeth_per_rev, 100.0f, 98.0f, 115.0f, "speedometer resolution N (paper, eq. 12). range: the tone ring of the wheel (N = 100) this counts: at 8, 4.7 s lock and 700 % speed error; at 1000 a 96 % speed error"),
    count_param("tooth_interval_max_us", &BcuParams::tooth_interval_max_us, 500000.0f, 12000.0f, 5.0e6f, "longest edge interval averaged [us]; slower wheels (~0.13 rad/s at N = 100) read stopped. range: at 1 ms (N = 100) every wheel under ~35 m/s reads stopped and v_end is never reached; from 12 ms only wheels under ~3 m/s do"),
    real_param("wheel_inertia_kgm2", &BcuParams::wheel_inertia_kgm2, 40.0f, 1.0f, 100.0f, "kg m^2", "J, rotating wheel + tyre + brake (data sheet 25-45, mid value). range: the installed wheel's J (40) within what the grip estimate of eq. 41 tolerates: ratio 1.66 on the single-wheel RTO at 250, 1.24 on the dry RTO at 500"),
    real_param("rolling_radius_m", &BcuParams::rolling_radius_m, 0.55f, 0.5f, 0.56f, "m", "nominal effective rolling radius r (data sheet tyre, gamma fit radius). range: the installed tyre's radius (0.55 m) within the speed-estimate budget; at 2 m a 3.4 s lock, at 0.1 m a 99 % speed error"),
    real_param("wheel_speed_max_rad_s", &BcuParams::wheel_speed_max_rad_s, 250.0f, 130.0f, 1000.0f, "rad/s", "~137 m/s at r; a faster reading is implausible. range: below 130 rad/s a healthy wheel at 70 m/s reads implausible (a 92 % speed error at 10)"),
    // --- Brake chain ---
    real_param("brake_gain_Nm_per_Pa", &BcuParams::brake_gain_Nm_per_Pa, 4.5e-3f, 4.4e-3f, 7.5e-3f, "Nm/Pa", "nominal K_b: 90 kNm at 20 MPa, above the plant's dry peak grip. range: the installed brake's K_b within -2 % / +67 %. Below it the brake gives more than the model: without the inertial word only the anchors learn that, and the single wheel has none (2 % low: speed error 13 %, 4 % low 25 %); above, a brake 0.6 x the model's is the loss-of-braking finding (BRAKES EFFICIENCY), not a healthy set"),
    real_param("pressure_max_Pa", &BcuParams::pressure_max_Pa, 20.0e6f, 1.0e6f, 50.0e6f, "Pa", "servo-valve command range (~2900 psi normal circuit)"),
    real_param("servo_omega0_rad_s", &BcuParams::servo_omega0_rad_s, 30.0f, 25.0f, 37.0f, "rad/s", "eq. 11 natural frequency of the monitor's valve model. range: the installed valve's (30 rad/s) within the chain monitor's tolerance; outside it alarms a healthy valve"),
    real_param("servo_zeta", &BcuParams::servo_zeta, 0.6f, 0.3f, 0.9f, "1", "eq. 11 damping of the monitor's valve model. range: the installed valve's (0.6) within the chain monitor's tolerance; outside it alarms a healthy valve"),
    // --- Extended state observer, eq. 41, and the momentum balance ---
    real_param("eso_l1_1_s", &BcuParams::eso_l1_1_s, 40.0f, 1.0f, 900.0f, "1/s", "L1 of eq. 41 (paper). range: above 900 1/s the observer turns the tooth quantisation into false alarms (a 3.4 s lock on the dry RTO at 1000)"),
    real_param("eso_l2_over_j_1_s2", &BcuParams::eso_l2_over_j_1_s2, 800.0f, 1.0f, 1.0e5f, "1/s^2", "L2 / J of eq. 41 (paper: L2 = 800 J)"),
    real_param("skid_slip", &BcuParams::skid_slip, 0.3f, 0.09f, 0.9f, "1", "a wheel past this slip skids toward lock: its momentum balance is not trusted. range: below 0.09 the normal braking slip counts as a skid and the speed estimate runs away (277 % at 0.05)"),
    real_param("grip_trust_tau_s", &BcuParams::grip_trust_tau_s, 0.05f, 0.007f, 1.0f, "s", "filter of the trusted grip moment: a few tooth-quantisation periods of J dw/dt"),
    real_param("free_grip_share", &BcuParams::free_grip_share, 0.08f, 0.01f, 0.5f, "1", "a wheel rolls unbraked when grip and brake torque are below this share of its recent peak grip"),
    real_param("free_grip_floor_Nm", &BcuParams::free_grip_floor_Nm, 1000.0f, 0.0f, 1.0e5f, "Nm", "floor of the grip a wheel must have shown before its unbraked-rolling test means anything (an ice peak is ~2.5 kNm)"),
    real_param("free_spinup_max_mps2", &BcuParams::free_spinup_max_mps2, 20.0f, 0.5f, 100.0f, "m/s^2", "a tread accelerating faster is still spinning up from a skid (an unbraked rolling wheel decelerates with the aircraft; sliding on ice at 45 t spins up at ~34)"),
    real_param("grip_peak_tau_s", &BcuParams::grip_peak_tau_s, 1.0f, 0.05f, 100.0f, "s", "decay of the recent peak grip (the friction level changes along the runway)"),
    // --- Aircraft speed and slip estimation, eqs. 43-46 ---
    real_param("kd_window_s", &BcuParams::kd_window_s, 0.2f, 0.01f, 1.0f, "s", "eq. 46 deceleration window (paper: e.g. 10 Ts); the estimator caps it at its buffer"),
    real_param("free_wheel_slip", &BcuParams::free_wheel_slip, 0.0005f, 0.0f, 0.016f, "1", "slip an unbraked rolling wheel still has (rolling resistance): its r omega is this much below the aircraft speed. range: above 0.016 every anchor pulls the estimate low (ratio 1.34 on the dry RTO at 0.05)"),
    real_param("free_wheel_gain", &BcuParams::free_wheel_gain, 1.0f, 0.01f, 1.0f, "1", "per-tick gain of the correction of v_hat towards an unbraked rolling wheel (its reading is good to ~0.5 %)"),
    real_param("anchor_min_drop_mps", &BcuParams::anchor_min_drop_mps, 3.0f, 0.1f, 50.0f, "m/s", "smallest predicted speed drop between anchors worth judging the grip scale on"),
    real_param("anchor_settled_mps", &BcuParams::anchor_settled_mps, 0.05f, 0.0f, 5.0f, "m/s", "an anchor closer than this to v_hat restarts the comparison window"),
    real_param("scale_ratio_min", &BcuParams::scale_ratio_min, 0.67f, 0.1f, 1.0f, "1", "lower bound of the grip-scale ratio one anchor may measure"),
    real_param("scale_ratio_max", &BcuParams::scale_ratio_max, 3.0f, 1.0f, 10.0f, "1", "upper bound of that ratio (3: brakes three times too strong are learnt in one anchor, and found: decel_high_scale; no healthy envelope run measures above 1.5)"),
    real_param("grip_scale_est_min", &BcuParams::grip_scale_est_min, 0.5f, 0.05f, 1.0f, "1", "range of the learnt scale on the grip term of eq. 43 (brake gain x bus weight errors of -50 %)"),
    real_param("grip_scale_est_max", &BcuParams::grip_scale_est_max, 4.0f, 1.0f, 20.0f, "1", "... and +300 % (brakes too strong: the core's torque model takes the scale past decel_high_scale and the scale restarts near 1)"),
    real_param("scale_prior_sigma", &BcuParams::scale_prior_sigma, 0.35f, 0.001f, 2.0f, "1", "spread of the grip scale before any anchor: brake gain +-30 % times bus weight +-10 % (the operating envelope)"),
    real_param("scale_sigma_min", &BcuParams::scale_sigma_min, 0.02f, 0.0f, 1.0f, "1", "floor of that spread after anchors"),
    real_param("anchor_noise_mps", &BcuParams::anchor_noise_mps, 0.3f, 0.01f, 10.0f, "m/s", "error of one anchor: loaded rolling radius and residual slip of the unbraked wheel"),
    real_param("scale_drift_sigma", &BcuParams::scale_drift_sigma, 0.01f, 0.0f, 1.0f, "1/sqrt(s)", "growth of the scale spread between anchors (brake heating)"),
    real_param("anchor_radius_share_per_N", &BcuParams::anchor_radius_share_per_N, 1.94e-8f, 0.0f, 1.0e-7f, "1/N", "rise of a main wheel's rolling radius per newton of braking force m a, as a share of r: load moves to the nose gear and the main tyres deflect less, so a probed wheel's r omega reads low (data sheet: CG height / wheelbase over four main tyres' stiffness, 1/3 of the deflection, over r). range: above 1e-7 the anchors' correction exceeds the tyre's deflection (ratio 1.22 on the dry RTO at 1.8e-7, 1.29 at 1e-6)"),
    real_param("landing_kd_prior_Ns2pm2", &BcuParams::landing_kd_prior_Ns2pm2, 4.9f, 0.0f, 50.0f, "N s^2/m^2", "after a touchdown the eq. 46 window may hold the wheels' spin-up or a bounce (no deceleration to measure): k_d is then at least this, the data sheet's ground-roll k_d (6-8) times the share before the ground spoilers are out (0.7); a unit braking fewer than four wheels (the quarter-aircraft single-wheel model) takes its share per braked wheel; 0 takes eq. 46 alone"),
    real_param("landing_bias_sigma_mps2", &BcuParams::landing_bias_sigma_mps2, 1.0f, 0.0f, 10.0f, "m/s^2", "landing: spread of the residual deceleration eq. 43 does not hold (reverse thrust, the spoilers' drag, rolling resistance) before any anchor; 0: no residual term (the grip scale learns instead, as in an RTO)"),
    real_param("landing_bias_drift_mps2", &BcuParams::landing_bias_drift_mps2, 0.7f, 0.0f, 10.0f, "m/s^2/sqrt(s)", "landing: growth of that spread per square-root second (the reverse deploys in ~2 s and stows at 70 kt)"),
    real_param("landing_bias_max_mps2", &BcuParams::landing_bias_max_mps2, 3.0f, 0.0f, 10.0f, "m/s^2", "landing: bound of the residual deceleration (80 kN of reverse on 30 t is 2.7)"),
    real_param("linear_slip_stiffness", &BcuParams::linear_slip_stiffness, 20.0f, 10.0f, 40.0f, "1", "speed anchor from a braked wheel below its peak (estimation/linear_tyre_anchor.hpp): the tyre's slip stiffness C, mu per unit slip at zero slip; the Burckhardt fits give 15 (ice) to 31 (dry), so the anchor's slip mu / C errs by at most half of itself. range: outside 10-40 it errs by more than its own size"),
    real_param("linear_anchor_mu_max", &BcuParams::linear_anchor_mu_max, 0.2f, 0.0f, 0.3f, "1", "... a wheel receiving its whole demand is taken while its grip is at most this share of its load (the snow fit's curve bends from mu 0.1; at 0.2 the dry and wet fits are still within 10 % of linear); 0: off"),
    real_param("linear_anchor_tau_s", &BcuParams::linear_anchor_tau_s, 2.0f, 0.1f, 30.0f, "s", "... time constant of the pull of v_hat towards that anchor (slow beside a friction change: a wheel whose grip rises past mu_max stops anchoring before v_hat moves by its error)"),
    real_param("linear_anchor_slip_tol", &BcuParams::linear_anchor_slip_tol, 0.02f, 0.002f, 0.05f, "1", "... a wheel is taken only while its slip against v_hat is within this of mu / C (off the linear start of the curve, or v_hat already that far off): the most an anchor moves v_hat by, as a share of the speed"),
    real_param("main_load_share", &BcuParams::main_load_share, 0.9f, 0.5f, 1.0f, "1", "share of the weight the braked main wheels carry at rest (data sheet: mains 1.3 m aft of the CG, nose 11.2 m ahead, ~10 % on the nose)"),
    real_param("radius_share_per_kg", &BcuParams::radius_share_per_kg, 6.7e-7f, 0.0f, 2.0e-6f, "1/kg", "fall of the main tyres' loaded rolling radius per kg of bus weight above radius_reference_mass_kg, as a share of r (data sheet: 2 MN/m per tyre, a third of the deflection, 90 % of the weight on four tyres, r 0.55 m): v_hat is kept in units of the nominal radius, the wheels' own; the inertial word is taken into them, and the reported speed out of them. range: 2e-6 is three times the tyre's"),
    real_param("radius_reference_mass_kg", &BcuParams::radius_reference_mass_kg, 64500.0f, 10000.0f, 200000.0f, "kg", "... the bus weight at which the tyres roll on rolling_radius_m (the gear's design mass)"),
    real_param("landing_bias_window_s", &BcuParams::landing_bias_window_s, 1.0f, 0.05f, 30.0f, "s", "landing: an anchor this long after the last one is judged (the residual over the window), even where the grip-term drop is too small to judge the scale (ice, low autobrake)"),
    real_param("inertial_accel_max_mps2", &BcuParams::inertial_accel_max_mps2, 15.0f, 5.0f, 40.0f, "m/s^2", "inertial word: beyond this along-track acceleration the value is out of range (friction and drag give at most ~1.7 g)"),
    real_param("inertial_dropout_s", &BcuParams::inertial_dropout_s, 0.1f, 0.02f, 1.0f, "s", "inertial word: not valid (status, range) for longer than this latches it out; the word refreshes every 20 ms (ARINC 429 label 362, 50 Hz)"),
    real_param("inertial_stuck_s", &BcuParams::inertial_stuck_s, 0.4f, 0.1f, 1.3f, "s", "inertial word: bit-identical for this long while rolling latches it out (20 words: a live word's runway vibration at 0.001 g resolution never repeats that long)"),
    real_param("inertial_noise_gain", &BcuParams::inertial_noise_gain, 0.05f, 0.005f, 0.5f, "1", "inertial word: filter gain per refreshed word of the anti-correlation of successive word-to-word changes (0.05: ~20 words, 0.4 s)"),
    real_param("inertial_noise_max_mps2", &BcuParams::inertial_noise_max_mps2, 1.0f, 0.2f, 5.0f, "m/s^2", "inertial word: white noise above this standard deviation latches it out (the anti-correlation of successive changes estimates its variance; healthy 0.05 of vibration; a touchdown's spin-up drag pulse adds at most ~0.6 m^2/s^4 at its peak)"),
    real_param("inertial_innovation_max_mps2", &BcuParams::inertial_innovation_max_mps2, 0.5f, 0.1f, 5.0f, "m/s^2", "inertial word: an anchor that finds the integrated word off by more than this (its correction over the window since the previous anchor) ..."),
    real_param("inertial_innovation_s", &BcuParams::inertial_innovation_s, 0.0f, 0.0f, 1.3f, "s", "... held for longer than this latches the word out (a bias or scale error the estimate must not integrate)"),
    real_param("inertial_window_s", &BcuParams::inertial_window_s, 4.0f, 0.1f, 30.0f, "s", "inertial word: shortest window an anchor's correction is spread over (one anchor's error of up to 1 m/s, a wheel still slipping on ice, is then at most 0.25 m/s^2 of apparent bias)"),
    real_param("inertial_residual_tau_s", &BcuParams::inertial_residual_tau_s, 0.5f, 0.05f, 5.0f, "s", "inertial word, landing: time constant of eq. 43's residual deceleration learnt against the word (reverse thrust, spoilers), the fallback's start value"),
    real_param("inertial_bias_gain", &BcuParams::inertial_bias_gain, 0.5f, 0.0f, 1.0f, "1", "inertial word: share of each anchor's finding taken into the word's bias estimate"),
    real_param("inertial_bias_max_mps2", &BcuParams::inertial_bias_max_mps2, 0.3f, 0.0f, 2.0f, "m/s^2", "inertial word: bound of that bias estimate (an ADIRU's accelerometer bias is ~25 ug, its attitude error's gravity leak ~0.01 m/s^2)"),
    real_param("inertial_drift_sigma_mps2", &BcuParams::inertial_drift_sigma_mps2, 0.09f, 0.0f, 2.0f, "m/s^2", "inertial word: likely error of the integrated word before any anchor has judged it, for the probe schedule and the anchor gate (the estimate's error grows as this times the time since the last anchor); each judgement shrinks it to the share of its finding the bias estimate did not take (inertial_bias_gain), down to anchor_noise_mps over the window. 0.05 held constant: landing speed error median / p99 2.20 / 11.2 %, 0.09 shrinking: 1.85 / 10.4 % (estimation/DESIGN.md)"),
    real_param("inertial_gate_sigmas", &BcuParams::inertial_gate_sigmas, 4.0f, 0.0f, 100.0f, "1", "inertial word used: the anchor gate of anchor_gate_sigmas at this many of the estimate's likely errors (the word's drift since the last anchor, the anchor noise, ...); 0: off"),
    real_param("reverser_thrust_max_N", &BcuParams::reverser_thrust_max_N, 200000.0f, 10000.0f, 1.0e6f, "N", "reverser input: a computed reverse thrust above this is out of range (two CFM56-5 class engines give ~25 % of 2 x 120 kN in reverse)"),
    real_param("reverser_stowed_thrust_max_N", &BcuParams::reverser_stowed_thrust_max_N, 5000.0f, 0.0f, 1.0e5f, "N", "reverser input: a reverse thrust above this with the reversers not deployed is inconsistent"),
    real_param("reverser_dropout_s", &BcuParams::reverser_dropout_s, 0.1f, 0.02f, 1.3f, "s", "reverser input: not valid (status, range, consistency) for longer than this latches it out"),
    real_param("contact_tau_s", &BcuParams::contact_tau_s, 0.3f, 0.02f, 5.0f, "s", "touchdown with the inertial word: time constant of the fastest wheel's speed predicted from the word (a wheel not decelerating with the aircraft runs this times the mismatch ahead of the prediction)"),
    real_param("contact_tol_mps", &BcuParams::contact_tol_mps, 0.12f, 0.01f, 2.0f, "m/s", "... the wheel rolls on the ground with the aircraft while within this of the prediction (0.4 m/s^2 of mismatch at 0.3 s)"),
    real_param("contact_decel_min_mps2", &BcuParams::contact_decel_min_mps2, 0.4f, 0.1f, 5.0f, "m/s^2", "... judged only while the word shows this deceleration (a wheel in the air then runs at least the tolerance ahead; 0.8 let the 4.5 s backstop brake wheels still spinning up on ice, the aircraft there decelerating at 0.5-0.7: landing campaign torque before spin-up 3 -> 0)"),
    real_param("anchor_gate_sigmas", &BcuParams::anchor_gate_sigmas, 0.0f, 0.0f, 100.0f, "1", "0: off. Else a probed wheel's anchor further below v_hat than this many of its likely errors (scale spread over the predicted drop, anchor noise, fastest-wheel lifts since the last anchor, the last anchor's correction) is refused once, and the next probe asked for and taken whatever it reads; never the first anchor of a stop or after a change of the trusted wheels. At 6: envelope speed-error max 23 -> 7 % (seed 2), 28 -> 8.6 % (seed 3), but nose-high touchdowns, whose estimate drifts 6 m/s high, lose up to 0.09 in distance ratio (estimation/DESIGN.md)"),
    real_param("speed_est_min_mps", &BcuParams::speed_est_min_mps, 1.0f, 0.1f, 10.0f, "m/s", "floor of v_hat in the eq. 45 divisions"),
    real_param("gross_weight_default_kg", &BcuParams::gross_weight_default_kg, 64500.0f, 1000.0f, 1.0e6f, "kg", "A320 max landing weight class (data sheet): used when the bus weight is invalid"),
    real_param("gross_weight_min_kg", &BcuParams::gross_weight_min_kg, 10000.0f, 1000.0f, 1.0e6f, "kg", "lightest plausible bus weight (single-wheel equivalent masses are ~16 t)"),
    real_param("gross_weight_max_kg", &BcuParams::gross_weight_max_kg, 105000.0f, 1000.0f, 1.0e6f, "kg", "heaviest plausible bus weight (above the A320 family MTOW: A321XLR 101 t; at 90 t the landing envelope's 90-100 t overweight landings fell back to the 64.5 t default, their grip terms a third low)"),
    // --- Slip control: scheduled PI (eqs. 23, 27, 29) ---
    real_param("pi_alpha_1_s", &BcuParams::pi_alpha_1_s, 10.0f, 0.9f, 60.0f, "1/s", "alpha of eqs. 23, 27 below the eq. 29 value: phase margin with valve and speedometer delay. range: below 0.9 the PI is too slow to reach the peak (ratio 2.5 at 0.1), above 60 too fast for the valve (ratio 1.35 at 1000)"),
    real_param("gamma0_Nm", &BcuParams::gamma0_Nm, 1.11e6f, 1.0e3f, 6.0e6f, "Nm", "eq. 24 dry-runway stable-region fit. range: above 6e6 the integral gain is too small to hold the peak (ratio 1.42 on the dry RTO at 1e9)"),
    real_param("gamma1_Nm", &BcuParams::gamma1_Nm, 1.48e7f, 1.0e3f, 1.0e10f, "Nm", "eq. 24 dry-runway stable-region fit"),
    real_param("fit_peak_grip_Nm", &BcuParams::fit_peak_grip_Nm, 36400.0f, 1000.0f, 1.0e6f, "Nm", "peak grip of the eq. 24 fit curve: r F_z mu_max = 0.55 m x 160 kN x 0.414 (data sheet 1)"),
    real_param("grip_scale_min", &BcuParams::grip_scale_min, 0.1f, 0.01f, 1.0f, "1", "floor of the wheel's grip level relative to fit_peak_grip_Nm (K_i scale)"),
    real_param("grip_scale_max", &BcuParams::grip_scale_max, 2.5f, 1.0f, 4.0f, "1", "ceiling of that grip level"),
    // --- NDI release (eqs. 37, 39) ---
    real_param("ndi_gamma_Nm_per_m", &BcuParams::ndi_gamma_Nm_per_m, 300.0f, 1.0f, 1.0e5f, "Nm s/m", "Gamma of K(v) = Gamma v (eq. 37); control/DESIGN.md"),
    real_param("ndi_transition_tau_s", &BcuParams::ndi_transition_tau_s, 0.02f, 0.001f, 10.0f, "s", "time constant of the eq. 39 transition operator T(u(t_k), Psi_hat)"),
    real_param("ndi_dump_slip", &BcuParams::ndi_dump_slip, 0.6f, 0.05f, 1.0f, "1", "past this slip the NDI dumps the brake (the ESO cannot see a lock)"),
    real_param("ndi_dump_decel_mps2", &BcuParams::ndi_dump_decel_mps2, 240.0f, 0.0f, 1.0e4f, "m/s^2", "a wheel falling behind the aircraft faster than this in NDI (slip rate x v) is a friction drop: the brake is dumped at once (0: off)"),
    real_param("pi_exit_grip_share", &BcuParams::pi_exit_grip_share, 0.0f, 0.0f, 1.0f, "1", "at NDI -> PI the PI's u(t_k) is led this share of the way up to Psi_hat over ndi_transition_tau_s (the valve lag leaves the release command below the grip). 0: the paper's eq. 38; 0.5 trades e% p1 for locks and speed error (control/DESIGN.md)"),
    // --- Switching (section 3.3) ---
    real_param("hysteresis_slip", &BcuParams::hysteresis_slip, 0.07f, 0.001f, 0.2f, "1", "h_lambda of section 3.3 at large setpoints (the paper: 0.03; control/DESIGN.md)"),
    real_param("hysteresis_full_speed_mps", &BcuParams::hysteresis_full_speed_mps, 30.0f, 1.0f, 150.0f, "m/s", "h_lambda is hysteresis_slip from this speed up and narrows in proportion below it"),
    real_param("hysteresis_low_speed_share", &BcuParams::hysteresis_low_speed_share, 0.43f, 0.05f, 1.0f, "1", "floor of that narrowing: 0.43 x 0.07 is the paper's 0.03 at low speed on dry"),
    real_param("hysteresis_ratio", &BcuParams::hysteresis_ratio, 1.0f, 0.01f, 10.0f, "1", "h_lambda = min(hysteresis_slip, ratio x lambda_c)"),
    // --- Setpoint (supervisor/slip_setpoint.hpp: creep and back off) ---
    real_param("slip_setpoint", &BcuParams::slip_setpoint, 0.07f, 0.001f, 0.3f, "1", "initial slip setpoint lambda_c0"),
    real_param("setpoint_tau_s", &BcuParams::setpoint_tau_s, 0.18f, 0.001f, 1.4f, "s", "setpoint approach at brake onset (slower near the peak, where a step from zero torque overshoots). range: above 1.4 s the setpoint takes too long to reach the peak (ratio 2.3 at 10 s)"),
    real_param("setpoint_creep_per_s", &BcuParams::setpoint_creep_per_s, 0.02f, 0.0f, 1.0f, "1/s", "creep toward the peak while the PI holds the wheel (0.01 took ~8 s back to the dry peak after a probe or an ice patch; 0.03 overshoots it more often on the mixed RTO)"),
    real_param("setpoint_backoff", &BcuParams::setpoint_backoff, 0.7f, 0.05f, 1.0f, "1", "lambda_c multiplied by this at each skid"),
    real_param("setpoint_min", &BcuParams::setpoint_min, 0.005f, 1.0e-4f, 0.1f, "1", "setpoint floor (ice peak ~0.015)"),
    real_param("setpoint_max", &BcuParams::setpoint_max, 0.10f, 0.01f, 0.49f, "1", "setpoint ceiling: beyond the peak the skid signal arrives only at low speed"),
    real_param("setpoint_ceiling_ratio", &BcuParams::setpoint_ceiling_ratio, 0.95f, 0.5f, 1.0f, "1", "after a skid at lambda_s the creep stops at ratio x lambda_s"),
    real_param("setpoint_ceiling_relax_per_s", &BcuParams::setpoint_ceiling_relax_per_s, 0.005f, 0.0f, 1.0f, "1/s", "that ceiling relaxes upward at this rate"),
    real_param("setpoint_step_up_ratio", &BcuParams::setpoint_step_up_ratio, 1.5f, 1.0f, 100.0f, "1", "grip this many times the grip at the last skid: the friction stepped up (ice patch ends), the ceiling is cleared"),
    real_param("setpoint_step_up_creep_per_s", &BcuParams::setpoint_step_up_creep_per_s, 0.05f, 0.0f, 1.0f, "1/s", "creep while re-seeking the peak after a step-up (the ice-to-dry peak is found in ~1.5 s, not ~8 s)"),
    // --- Reference-speed probe (estimation/reference_probe.hpp) ---
    real_param("probe_first_s", &BcuParams::probe_first_s, 1.5f, 0.0f, 1.0e4f, "s", "no probe sooner than this after brake onset (sooner, the first probe cuts the wheels' first approach to the peak before the grip term has dropped enough to teach anything); the estimate asks for them (100 turns the probe off in an RTO)"),
    real_param("probe_period_s", &BcuParams::probe_period_s, 15.0f, 0.1f, 1.0e4f, "s", "between probes (one symmetric wheel pair each) when the estimate has not asked for one: a backstop for a slow drift; the estimate asks for them (probe_error_budget)"),
    real_param("probe_period_min_s", &BcuParams::probe_period_min_s, 1.0f, 0.1f, 1.0e4f, "s", "shortest time between probes the speed estimate asks for"),
    real_param("probe_error_budget", &BcuParams::probe_error_budget, 0.03f, 0.001f, 0.5f, "1", "the estimate asks for a probe when its likely error exceeds this share of the speed (the slip error it makes)"),
    real_param("probe_error_budget_max_mps", &BcuParams::probe_error_budget_max_mps, 1.5f, 0.05f, 50.0f, "m/s", "cap of that budget at high speed"),
    real_param("probe_max_s", &BcuParams::probe_max_s, 0.12f, 0.0f, 1.0f, "s", "longest release of a probed pair"),
    real_param("probe_min_speed_mps", &BcuParams::probe_min_speed_mps, 25.0f, 0.0f, 150.0f, "m/s", "no probe (and no chain-test pulse) below this speed"),
    real_param("probe_resume_share", &BcuParams::probe_resume_share, 0.95f, 0.0f, 1.0f, "1", "a probed wheel resumes at this share of the torque it had: the probe then costs little braking"),
    real_param("probe_resume_lead_ratio", &BcuParams::probe_resume_lead_ratio, 2.0f, 1.0f, 4.0f, "1", "on the first tick of a probe's re-application the command is this multiple of the resume torque (within the demand): the servo valve (eq. 11, omega0 30 rad/s, damping 0.6) then rises about a tick sooner. 1: off; 2.5 and 3 added locks (estimation/DESIGN.md)"),
    real_param("probe_resume_target_share", &BcuParams::probe_resume_target_share, 0.8f, 0.1f, 1.0f, "1", "after a probe the slip setpoint re-approaches this share of its target (from the peak the re-application overshoots into a skid and an NDI cycle, which costs more than the creep back)"),
    real_param("setpoint_onset_backoff", &BcuParams::setpoint_onset_backoff, 0.85f, 0.1f, 1.0f, "1", "setpoint_backoff of the first skid of a stop while lambda_c still approaches lambda_c0 (the servo lag overshoots there)"),
    real_param("probe_settle_s", &BcuParams::probe_settle_s, 1.0f, 0.0f, 10.0f, "s", "a skid this soon after a probe ends is not a friction-peak signal"),
    // --- Law selection and the incumbent baseline (control/BASELINE.md: the published scheme, how each was chosen) ---
    count_param("law_select", &BcuParams::law_select, 0.0f, 0.0f, 1.0f, "antiskid law: 0 the paper's slip law (flight set), 1 the incumbent PBM baseline (bcu_tune law=, scenario [bcu] law)"),
    real_param("bl_ref_decel_mps2", &BcuParams::bl_ref_decel_mps2, 12.0f, 1.0f, 30.0f, "m/s^2", "baseline reference slope limit, upper bound (above the plant's 6.4 peak deceleration)"),
    real_param("bl_ref_margin_mps2", &BcuParams::bl_ref_margin_mps2, 1.0f, 0.01f, 30.0f, "m/s^2", "slope limit = this margin (> the unbraked rolling deceleration, 0.53 at 70 m/s) + ..."),
    real_param("bl_ref_allowance", &BcuParams::bl_ref_allowance, 1.3f, 1.0f, 5.0f, "1", "... this x the deceleration the measured pressures give (brake-gain, weight errors)"),
    real_param("bl_decel_threshold_mps2", &BcuParams::bl_decel_threshold_mps2, 30.0f, 0.1f, 1000.0f, "m/s^2", "wheel deceleration past this is a skid onset (BASELINE.md sweep)"),
    real_param("bl_slip_velocity_mps", &BcuParams::bl_slip_velocity_mps, 1.5f, 0.01f, 50.0f, "m/s", "slip velocity (reference - wheel) past this is a skid ..."),
    real_param("bl_slip_ratio", &BcuParams::bl_slip_ratio, 0.05f, 0.0f, 0.49f, "1", "... or past this share of the reference, whichever is larger"),
    real_param("bl_learn_share", &BcuParams::bl_learn_share, 0.97f, 0.01f, 1.0f, "1", "at a skid onset the PBM level drops to this share of the applied torque (skid-level memory)"),
    real_param("bl_pbm_gain_1_m", &BcuParams::bl_pbm_gain_1_m, 1.0f, 0.0f, 100.0f, "1/m", "PBM integrator: level x this x excess slip velocity, per second"),
    real_param("bl_creep_per_s", &BcuParams::bl_creep_per_s, 0.1f, 0.0f, 9.9f, "1/s", "without skid the level rises by this share of itself per second ..."),
    real_param("bl_creep_accel_per_s2", &BcuParams::bl_creep_accel_per_s2, 1.0f, 0.0f, 9.9f, "1/s^2", "... plus this much more per second since the last skid (friction step up)"),
    real_param("bl_transient_1_mps", &BcuParams::bl_transient_1_mps, 0.2f, 0.0f, 100.0f, "1/(m/s)", "transient release: level x this per m/s of excess slip velocity"),
    real_param("bl_lead_s2_m", &BcuParams::bl_lead_s2_m, 0.02f, 0.0f, 10.0f, "s^2/m", "lead release: level x this per m/s^2 of deceleration past the threshold"),
    real_param("bl_apply_rate_Nm_s", &BcuParams::bl_apply_rate_Nm_s, 300000.0f, 1.0f, 1.0e9f, "Nm/s", "command rise limit (adaptive brake application)"),
    real_param("bl_decel_tau_s", &BcuParams::bl_decel_tau_s, 0.014f, 0.0f, 1.0f, "s", "low-pass of the baseline's wheel deceleration: two ticks, so one tooth step is no skid, a real one is seen in ~15 ms"),
    real_param("bl_level_floor_share", &BcuParams::bl_level_floor_share, 0.01f, 0.0f, 0.5f, "1", "the PBM level never learns below this share of the maximum torque (ice peak grip ~4 %; a zero level never re-applies)"),
    real_param("bl_episode_memory_s", &BcuParams::bl_episode_memory_s, 0.3f, 0.0f, 10.0f, "s", "a skid episode is forgotten after this long without a threshold crossing"),
    // --- Brake-chain test pulse ---
    count_param("chain_test_period_ticks", &BcuParams::chain_test_period_ticks, 36.0f, 2.0f, 255.0f, "ticks between valve-command dips (four a second): the tracking monitor sees a known move"),
    count_param("chain_test_ticks", &BcuParams::chain_test_ticks, 2.0f, 0.0f, 10.0f, "ticks each dip lasts"),
    real_param("chain_test_dip_Pa", &BcuParams::chain_test_dip_Pa, 0.4e6f, 0.0f, 2.0e6f, "Pa", "depth of the dip (~0.1 % of the braking torque on average)"),
    real_param("chain_test_min_cmd_Pa", &BcuParams::chain_test_min_cmd_Pa, 2.0e6f, 0.0f, 20.0e6f, "Pa", "no dip of a command below this"),
    // --- Modes and demand ---
    real_param("antiskid_cutout_mps", &BcuParams::antiskid_cutout_mps, 10.0f, 1.0f, 30.0f, "m/s", "open-loop pedal braking below (paper section 5.2; R-06)"),
    real_param("cutout_hyst_mps", &BcuParams::cutout_hyst_mps, 2.0f, 0.0f, 20.0f, "m/s", "antiskid re-enabled above cut-out + this"),
    real_param("touchdown_spinup_mps", &BcuParams::touchdown_spinup_mps, 36.0f, 1.0f, 100.0f, "m/s", "70 kt spin-up of the touchdown protection (737NG, data sheet 4)"),
    real_param("touchdown_delay_s", &BcuParams::touchdown_delay_s, 0.7f, 0.0f, 10.0f, "s", "brakes released until this long after spin-up to 70 kt (737NG)"),
    real_param("touchdown_ground_s", &BcuParams::touchdown_ground_s, 3.0f, 0.1f, 30.0f, "s", "... or this long with weight on wheels (737NG)"),
    real_param("spinup_detect_mps", &BcuParams::spinup_detect_mps, 5.0f, 0.5f, 30.0f, "m/s", "a wheel faster than this is spinning (the wheels-alone vote's timers, no lift-off while spinning)"),
    real_param("touchdown_seen_mps", &BcuParams::touchdown_seen_mps, 2.0f, 0.0f, 30.0f, "m/s", "a wheel turning faster than this is a touchdown seen (air -> touchdown protection): in the air the wheels stand still; 0: spinup_detect_mps"),
    real_param("touchdown_spinup_alone_s", &BcuParams::touchdown_spinup_alone_s, 1.5f, 0.0f, 30.0f, "s", "the 70 kt spin-up ends the touchdown protection after touchdown_delay_s when the strut discretes have said weight on wheels since the touchdown, else after this long (wheels spun up in a bounce, or an aircraft too light to compress the struts); 0: the spin-up alone, after touchdown_delay_s"),
    real_param("liftoff_min_mps", &BcuParams::liftoff_min_mps, 40.0f, 0.0f, 100.0f, "m/s", "no lift-off below this reference speed (78 kt, below the class's lowest unstick speed): with the struts extended (a light aircraft) wheels stopped on the runway are a lock, not a lift-off; 0: the strut and wheel vote alone"),
    real_param("spinup_settle_s", &BcuParams::spinup_settle_s, 0.15f, 0.0f, 10.0f, "s", "the touchdown protection also waits until the fastest wheel has gained less than 0.5 m/s for this long (its spin-up is over: on ice the wheels take seconds to reach the aircraft speed, and torque on a wheel still spinning up is torque before spin-up); 0: not waited for"),
    real_param("liftoff_delay_s", &BcuParams::liftoff_delay_s, 0.5f, 0.0f, 10.0f, "s", "weight off wheels this long: airborne"),
    real_param("pedal_tolerance_01", &BcuParams::pedal_tolerance_01, 0.05f, 0.0f, 0.5f, "1", "a pedal reading further outside [0, 1] is invalid"),
    real_param("demand_min_Nm", &BcuParams::demand_min_Nm, 1.0f, 0.0f, 1000.0f, "Nm", "a smaller torque demand is no braking"),
    real_param("alternate_pressure_max_Pa", &BcuParams::alternate_pressure_max_Pa, 7.0e6f, 1.0e5f, 50.0e6f, "Pa", "~1000 psi limit of pilot-metered reversion (A320 alternate)"),
    real_param("paired_share", &BcuParams::paired_share, 0.93f, 0.0f, 1.0f, "1", "a wheel without speed takes this share of its same-side partner's command (below the peak torque: stable side). Faults campaign: 0.90 e% median 93.11, ratio p99 1.2450; 0.93 94.10, 1.2184 (locks > 0.1 s 37 -> 44, every one at a friction step); 0.95 94.46 with locks > 0.5 s"),
    count_param("paired_control", &BcuParams::paired_control, 1.0f, 0.0f, 1.0f, "1: a wheel without speed is controlled from its partner without the alternate limit (FAULTS.md: faults.ini side by side); 0: metered at the alternate limit"),
    real_param("brake_gain_min_cmd_Nm", &BcuParams::brake_gain_min_cmd_Nm, 2000.0f, 0.0f, 1.0e5f, "Nm", "brake-gain monitor: the partner's command must be at least this (ratios of small torques say nothing)"),
    real_param("brake_gain_low_ratio", &BcuParams::brake_gain_low_ratio, 1.5f, 1.05f, 10.0f, "1", "a wheel needing this multiple of its same-side partner's command per unit of speed deficit has a low brake gain (0.5 gives ~2; 1.5: no false alert in the 2000-run envelope campaign)"),
    real_param("brake_gain_min_deficit_mps", &BcuParams::brake_gain_min_deficit_mps, 0.2f, 0.01f, 10.0f, "m/s", "brake-gain monitor: the partner's speed deficit (v_ref - r omega) must be at least this, and a wheel's deficit is floored at it (ratios of tooth-counting noise say nothing)"),
    real_param("brake_gain_cap_share", &BcuParams::brake_gain_cap_share, 0.98f, 0.5f, 1.0f, "1", "brake-gain monitor: a command at least this share of its capped demand has reached the cap (the slip controller no longer sets it)"),
    real_param("brake_gain_held_min_ratio", &BcuParams::brake_gain_held_min_ratio, 1.2f, 1.0f, 10.0f, "1", "brake-gain monitor: deficits are compared only where the held wheel already commands this multiple of its partner (equal commands at a flat peak, a split runway, say nothing)"),
    real_param("brake_gain_pair_match", &BcuParams::brake_gain_pair_match, 0.5f, 0.0f, 1.0f, "1", "brake-gain monitor: deficits are compared only while the other side's two wheels read deficits within this share of each other (a yawing aircraft moves its outer and inner wheels at different ground speeds)"),
    real_param("brake_gain_firm_cmd_Nm", &BcuParams::brake_gain_firm_cmd_Nm, 8000.0f, 0.0f, 1.0e5f, "Nm", "brake-gain monitor: a partner command of at least this is firm grip: deficits are compared and the count holds across unsettled ticks (a few kNm is ice, where the friction curve is flat past a slip of ~0.015, deficits do not follow grip and PI/NDI cycles make command ratios noisy)"),
    real_param("brake_gain_tau_s", &BcuParams::brake_gain_tau_s, 0.3f, 0.007f, 10.0f, "s", "filter of that command ratio"),
    real_param("brake_gain_steady_rate_Nm_s", &BcuParams::brake_gain_steady_rate_Nm_s, 10000.0f, 0.0f, 1.0e6f, "Nm/s", "brake-gain monitor: commands moving faster than this are still finding their level, not judged"),
    count_param("brake_gain_low_ticks", &BcuParams::brake_gain_low_ticks, 72.0f, 1.0f, 200.0f, "ticks the filtered ratio must stay above it (0.5 s) before the fault is latched"),
    real_param("brake_gain_avg_tau_s", &BcuParams::brake_gain_avg_tau_s, 1.0f, 0.05f, 10.0f, "s", "brake-gain monitor, cycling wheels: average of each wheel's command under slip control (PI or NDI), over a few PI/NDI cycles (a weak brake on snow or ice cycles its command far more than its partner, never settled)"),
    count_param("brake_gain_avg_ticks", &BcuParams::brake_gain_avg_ticks, 144.0f, 1.0f, 200.0f, "ticks that average must stay above brake_gain_low_ratio times its partner's (1 s) before the fault is latched"),
    real_param("yaw_diff_max_Nm", &BcuParams::yaw_diff_max_Nm, 10000.0f, 0.0f, 1.0e9f, "Nm", "left/right brake torque difference the pilot can hold at standstill, x (1 + (v/70)^2) (supervisor/yaw_limit.hpp, LANDING.md)"),
    real_param("autobrake_limited_share", &BcuParams::autobrake_limited_share, 0.9f, 0.1f, 1.0f, "1", "an antiskid command below this share of the autobrake demand ..."),
    count_param("autobrake_limited_ticks", &BcuParams::autobrake_limited_ticks, 29.0f, 1.0f, 10000.0f, "... for this many ticks (0.2 s, past the PI's rise after an engage): the autobrake is limited"),
    real_param("probe_autobrake_share", &BcuParams::probe_autobrake_share, 0.95f, 0.1f, 1.0f, "1", "a wheel commanded this share of its regulated autobrake demand is below its peak: not probed"),
    real_param("fade_rate_Nm_s", &BcuParams::fade_rate_Nm_s, 60000.0f, 1000.0f, 1.0e7f, "Nm/s", "torque slew when a wheel reverts to metered braking (no step)"),
    real_param("fade_down_ratio", &BcuParams::fade_down_ratio, 4.0f, 1.0f, 100.0f, "1", "a metered wheel's torque may fall this many times faster than it rises"),
    // --- Autobrake ---
    real_param("autobrake_lo_mps2", &BcuParams::autobrake_lo_mps2, 1.7f, 0.1f, 10.0f, "m/s^2", "LO deceleration target (A320)"),
    real_param("autobrake_med_mps2", &BcuParams::autobrake_med_mps2, 3.0f, 0.1f, 10.0f, "m/s^2", "MED deceleration target (A320)"),
    real_param("autobrake_lo_delay_s", &BcuParams::autobrake_lo_delay_s, 4.0f, 0.0f, 30.0f, "s", "LO activation delay after touchdown (A320)"),
    real_param("autobrake_med_delay_s", &BcuParams::autobrake_med_delay_s, 2.0f, 0.0f, 30.0f, "s", "MED activation delay after touchdown (A320)"),
    real_param("autobrake_disarm_pedal_01", &BcuParams::autobrake_disarm_pedal_01, 0.15f, 0.01f, 0.99f, "1", "pedal input above this disarms the autobrake [est]"),
    real_param("autobrake_jerk_mps3", &BcuParams::autobrake_jerk_mps3, 2.9f, 0.1f, 100.0f, "m/s^3", "deceleration target ramp at activation (the reversers spooling up add their own: at 3.0 a MED landing with 71 kN of reverse on 44 t reached 3.55 m/s^3 of jerk; at 2.9 the landing campaign's worst is 3.46, at 2.7 3.23, but the shipped MED landings lose up to 0.30 of e%)"),
    real_param("autobrake_decel_kp", &BcuParams::autobrake_decel_kp, 1.0f, 0.0f, 10.0f, "1", "deceleration loop proportional gain"),
    real_param("autobrake_decel_ki_1_s", &BcuParams::autobrake_decel_ki_1_s, 1.0f, 0.0f, 10.0f, "1/s", "deceleration loop integral gain"),
    real_param("autobrake_decel_filter_s", &BcuParams::autobrake_decel_filter_s, 0.1f, 0.007f, 10.0f, "s", "filter of the measured deceleration"),
    // --- Reference guard and wheel protections ---
    real_param("ref_decel_max_mps2", &BcuParams::ref_decel_max_mps2, 10.0f, 1.0f, 20.0f, "m/s^2", "the reference never falls faster (~1 g; the plant reaches 6.4 m/s^2 at low speed) [est]"),
    real_param("ref_hold_decel_mps2", &BcuParams::ref_hold_decel_mps2, 6.0f, 0.1f, 20.0f, "m/s^2", "cap of the trusted deceleration held in a collective skid (1.7, A320, left a wet skid 6 % high)"),
    real_param("ref_hold_decel_min_mps2", &BcuParams::ref_hold_decel_min_mps2, 0.3f, 0.0f, 5.0f, "m/s^2", "a rolling aircraft always decelerates at least by its drag"),
    real_param("ref_trusted_tau_s", &BcuParams::ref_trusted_tau_s, 0.3f, 0.007f, 10.0f, "s", "filter of the trusted deceleration"),
    real_param("collective_skid_slip", &BcuParams::collective_skid_slip, 0.15f, 0.06f, 0.9f, "1", "every wheel deeper than this: the speed estimate is not trusted. range: below 0.06 normal braking distrusts the estimate on every wheel and raises the loss-of-braking alert"),
    real_param("locked_wheel_ratio", &BcuParams::locked_wheel_ratio, 0.3f, 0.05f, 0.59f, "1", "the slower wheel of a pair below this share of its partner is released (737NG)"),
    real_param("locked_reapply_ratio", &BcuParams::locked_reapply_ratio, 0.6f, 0.1f, 1.0f, "1", "a locked-wheel release ends above this share of the partner"),
    real_param("locked_wheel_min_mps", &BcuParams::locked_wheel_min_mps, 12.86f, 0.0f, 100.0f, "m/s", "25 kt: locked-wheel protection inactive below (737NG)"),
    real_param("spindown_slip", &BcuParams::spindown_slip, 0.8f, 0.3f, 1.0f, "1", "spin-down release: a backstop far beyond the NDI region (slip > lambda_c + h)"),
    real_param("spinup_slip", &BcuParams::spinup_slip, 0.2f, 0.0f, 0.8f, "1", "a spin-down release ends below this slip"),
    count_param("spindown_ticks", &BcuParams::spindown_ticks, 3.0f, 1.0f, 200.0f, "ticks of deep slip before the spin-down release"),
    real_param("lowspeed_spindown_slip", &BcuParams::lowspeed_spindown_slip, 0.4f, 0.25f, 1.0f, "1", "the spin-down release's slip below the antiskid cut-out, where the open loop has no slip law in front of it: at 10 m/s a wheel on ice goes from slip 0.4 to a lock in 0.15 s"),
    real_param("spinup_progress_rad_s", &BcuParams::spinup_progress_rad_s, 5.0f, 0.1f, 100.0f, "rad/s", "a released wheel that gained this much is spinning up"),
    real_param("spinup_recovery_s", &BcuParams::spinup_recovery_s, 0.5f, 0.05f, 10.0f, "s", "held off this long without spinning up: failed (R-05)"),
    real_param("starved_share", &BcuParams::starved_share, 0.05f, 0.0f, 1.0f, "1", "a command below this share of the demand holds the wheel off (R-05 monitor)"),
    // --- Wheel-speed monitor ---
    real_param("monitor_omega_rate_max_rad_s2", &BcuParams::monitor_omega_rate_max_rad_s2, 3000.0f, 170.0f, 1.0e5f, "rad/s^2", "fastest wheel deceleration: (T_max + Psi_max) / J ~ 2600, with margin. range: below 170 a healthy wheel's deceleration alarms"),
    real_param("monitor_omega_rise_max_rad_s2", &BcuParams::monitor_omega_rise_max_rad_s2, 1700.0f, 330.0f, 1.0e5f, "rad/s^2", "fastest spin-up, by grip alone: 0.6 x 200 kN x 0.55 m / 40 kg m^2 ~ 1650. range: below 330 a healthy wheel's spin-up alarms"),
    real_param("monitor_omega_min_rad_s", &BcuParams::monitor_omega_min_rad_s, 10.0f, 0.0f, 100.0f, "rad/s", "below (~5.5 m/s) the tooth estimate is too coarse to judge"),
    count_param("monitor_warmup_ticks", &BcuParams::monitor_warmup_ticks, 3.0f, 0.0f, 200.0f, "ticks after the first edge before the rate checks run"),
    count_param("monitor_settle_ticks", &BcuParams::monitor_settle_ticks, 30.0f, 0.0f, 200.0f, "ticks above the monitor speed before rate checks (touchdown spin-up is over)"),
    count_param("monitor_stuck_ticks", &BcuParams::monitor_stuck_ticks, 3.0f, 1.0f, 200.0f, "ticks of capture time moving with the count frozen: speed loss"),
    count_param("monitor_drop_ticks", &BcuParams::monitor_drop_ticks, 3.0f, 1.0f, 200.0f, "ticks an implausible drop is held: speed loss"),
    count_param("monitor_reject_run_max", &BcuParams::monitor_reject_run_max, 4.0f, 0.0f, 200.0f, "consecutive rejected samples before re-synchronising"),
    real_param("monitor_overspeed_ratio", &BcuParams::monitor_overspeed_ratio, 1.15f, 1.0f, 3.0f, "1", "a wheel cannot turn faster than the aircraft rolls (+ radius error)"),
    real_param("monitor_overspeed_margin_mps", &BcuParams::monitor_overspeed_margin_mps, 2.0f, 0.0f, 50.0f, "m/s", "... plus this"),
    real_param("monitor_spike_score_latch", &BcuParams::monitor_spike_score_latch, 1.0f, 1.0f, 100.0f, "1", "rejected upward samples ..."),
    real_param("monitor_spike_decay_1_s", &BcuParams::monitor_spike_decay_1_s, 1.0f, 0.0f, 100.0f, "1/s", "... within about 1 / this seconds latch the spike fault"),
    real_param("monitor_erratic_tau_s", &BcuParams::monitor_erratic_tau_s, 0.1f, 0.007f, 10.0f, "s", "filter of the |second difference| of the validated speed"),
    real_param("monitor_erratic_abs_rad_s", &BcuParams::monitor_erratic_abs_rad_s, 3.0f, 0.0f, 100.0f, "rad/s", "erratic threshold on that filtered value ..."),
    real_param("monitor_erratic_rel", &BcuParams::monitor_erratic_rel, 0.03f, 0.0f, 1.0f, "1", "... plus this share of the speed"),
    count_param("monitor_erratic_ticks", &BcuParams::monitor_erratic_ticks, 5.0f, 1.0f, 200.0f, "ticks above the threshold: erratic fault"),
    real_param("monitor_dip_min_rad_s", &BcuParams::monitor_dip_min_rad_s, 3.0f, 1.0f, 8.0f, "rad/s", "one-tick dip (a sample below both neighbours by this) scores as a missing tooth; the score and its latch are the spike rule's. A missing tooth dips 2 pi / (N tick) = 9.0 rad/s at speed, a healthy wheel < 0.2. range: 5 x the healthy dip, under the single tooth's"),
    real_param("monitor_dip_score_latch", &BcuParams::monitor_dip_score_latch, 1.0f, 1.0f, 100.0f, "1", "one-tick dips scored (decaying at monitor_spike_decay_1_s) that latch the erratic fault: the first (a dip: a reading that did not fall the tick before falls for one tick and comes back; no wheel does that)"),
    // --- Pressure-transducer and brake-chain monitor ---
    real_param("monitor_range_low_Pa", &BcuParams::monitor_range_low_Pa, -1.0e6f, -1.0e7f, 0.0f, "Pa", "transducer range window, low end"),
    real_param("monitor_range_high_ratio", &BcuParams::monitor_range_high_ratio, 1.2f, 1.0f, 3.0f, "1", "high end x p_max (a failed-high transducer reads full scale, 25 MPa)"),
    count_param("monitor_range_ticks", &BcuParams::monitor_range_ticks, 2.0f, 1.0f, 200.0f, "ticks out of range: transducer fault"),
    real_param("monitor_chain_tau_s", &BcuParams::monitor_chain_tau_s, 0.02f, 0.007f, 10.0f, "s", "filter of the pressure residual against the valve model"),
    real_param("monitor_chain_abs_Pa", &BcuParams::monitor_chain_abs_Pa, 1.0e6f, 1.0e5f, 2.0e7f, "Pa", "|p - p_model| threshold .... range: below 0.1 MPa a healthy chain's model error alarms (0: always)"),
    real_param("monitor_chain_rel", &BcuParams::monitor_chain_rel, 0.10f, 0.0f, 1.0f, "1", "... plus this share of the model pressure"),
    count_param("monitor_chain_ticks", &BcuParams::monitor_chain_ticks, 6.0f, 1.0f, 200.0f, "ticks of disagreement: brake-chain fault"),
    real_param("monitor_settled_band_Pa", &BcuParams::monitor_settled_band_Pa, 2.0e4f, 0.0f, 1.0e6f, "Pa", "the valve model is at rest when within this of the command (3 LSB): eq. 11's equilibrium is p = u, where the model's transient error is gone"),
    count_param("monitor_settled_ticks", &BcuParams::monitor_settled_ticks, 5.0f, 1.0f, 200.0f, "ticks at rest before the settled residual is judged"),
    real_param("monitor_settled_abs_Pa", &BcuParams::monitor_settled_abs_Pa, 2.0e5f, 5.0e4f, 2.0e7f, "Pa", "|p - p_model| threshold at rest (1 % of full scale, a transducer's accuracy band; healthy at rest < 0.03 MPa over the envelope campaign), for monitor_chain_ticks: brake-chain fault. range: 1.5 x the healthy residual at rest"),
    real_param("monitor_settled_rel", &BcuParams::monitor_settled_rel, 0.02f, 0.0f, 1.0f, "1", "... plus this share of the model pressure (supply sag before the supply-low rule: 0.08 MPa at 10 MPa)"),
    real_param("monitor_settled_frozen_Pa", &BcuParams::monitor_settled_frozen_Pa, 5.0e4f, 1.0e4f, 1.0e6f, "Pa", "at rest, a reading bit-identical for monitor_frozen_ticks above monitor_track_edge_Pa while the model moved this since it froze, away from 0 and p_max by monitor_track_edge_Pa (8 LSB: a live reading would have changed code): brake-chain fault. range: above 1.5 LSB of quantisation"),
    count_param("monitor_frozen_ticks", &BcuParams::monitor_frozen_ticks, 10.0f, 2.0f, 200.0f, "ticks a reading stays bit-identical ..."),
    real_param("monitor_frozen_model_move_Pa", &BcuParams::monitor_frozen_model_move_Pa, 0.5e6f, 1.0e4f, 2.0e7f, "Pa", "... while the model moved more than this (82 LSB): transducer fault. range: below 10 kPa a healthy transducer's noise alarms (0: always)"),
    real_param("monitor_track_tau_s", &BcuParams::monitor_track_tau_s, 0.3f, 0.007f, 10.0f, "s", "leaky sums of the tracking test (|model step|, |measured - model step|)"),
    real_param("monitor_track_step_min_Pa", &BcuParams::monitor_track_step_min_Pa, 8.0e3f, 0.0f, 1.0e6f, "Pa", "model steps counted by the tracking test (above transducer quantisation)"),
    real_param("monitor_track_edge_Pa", &BcuParams::monitor_track_edge_Pa, 0.3e6f, 0.0f, 1.0e7f, "Pa", "no tracking test this close to 0 or p_max"),
    real_param("monitor_track_move_enough_Pa", &BcuParams::monitor_track_move_enough_Pa, 0.3e6f, 0.0f, 1.0e7f, "Pa", "model movement accumulated before the ratio is judged"),
    real_param("monitor_track_ratio", &BcuParams::monitor_track_ratio, 0.75f, 0.22f, 10.0f, "1", "unmatched share of the model movement that fails (healthy chain < ~0.2). range: below 0.22 a healthy chain alarms (healthy < ~0.2)"),
    count_param("monitor_track_ticks", &BcuParams::monitor_track_ticks, 3.0f, 1.0f, 200.0f, "ticks untracked: brake-chain fault"),
    // --- Loss-of-braking monitor (supervisor/decel_monitor.hpp, FAULTS.md) ---
    real_param("decel_window_s", &BcuParams::decel_window_s, 1.0f, 0.05f, 10.0f, "s", "leaky window of the achieved and expected decelerations (several antiskid cycles)"),
    real_param("decel_judge_min_mps", &BcuParams::decel_judge_min_mps, 5.0f, 0.5f, 50.0f, "m/s", "below (~9 rad/s) the tooth estimate of dw/dt is too coarse to judge either rule"),
    real_param("decel_expected_min_mps2", &BcuParams::decel_expected_min_mps2, 1.5f, 0.1f, 10.0f, "m/s^2", "judged only while the brake torques should give at least this"),
    real_param("decel_ratio", &BcuParams::decel_ratio, 0.58f, 0.1f, 0.95f, "1", "loss of braking below this share of the expected deceleration (false-alert envelope, FAULTS.md) ..."),
    count_param("decel_low_ticks", &BcuParams::decel_low_ticks, 72.0f, 1.0f, 10000.0f, "... for this many judged ticks (0.5 s)"),
    real_param("decel_steady_slip", &BcuParams::decel_steady_slip, 0.3f, 0.01f, 0.9f, "1", "the window runs only while every wheel rolls below this slip with its brake applied ..."),
    count_param("decel_settle_ticks", &BcuParams::decel_settle_ticks, 43.0f, 0.0f, 10000.0f, "... and has done so for this many ticks (0.3 s): a skid or a probe re-anchors the reference"),
    real_param("decel_released_torque_Nm", &BcuParams::decel_released_torque_Nm, 1000.0f, 0.0f, 1.0e5f, "Nm", "a brake below this torque counts as released (under the skid grip on ice: 0.05 x 100 kN x 0.55 m)"),
    real_param("decel_high_ratio", &BcuParams::decel_high_ratio, 2.0f, 1.1f, 10.0f, "1", "brakes too strong: the wheels' deceleration (less the drag) above this multiple of what the brake pressures give with the nominal gain (healthy envelope: gain 1.3 x bus weight +10 % = 1.43) ..."),
    count_param("decel_high_ticks", &BcuParams::decel_high_ticks, 43.0f, 1.0f, 10000.0f, "... for this many judged ticks (0.3 s): latched, alerted, and the brake-torque model takes that multiple"),
    real_param("decel_high_expected_min_mps2", &BcuParams::decel_high_expected_min_mps2, 0.5f, 0.05f, 10.0f, "m/s^2", "brakes too strong: judged only while the nominal brake torques give at least this"),
    real_param("decel_high_scale", &BcuParams::decel_high_scale, 1.9f, 1.1f, 10.0f, "1", "brakes too strong, from the speed estimate's anchors: its learnt grip scale (brake gain x bus weight error over the model's) at or above this is the finding (healthy envelope 0.63-1.43)"),
    count_param("decel_high_settle_ticks", &BcuParams::decel_high_settle_ticks, 43.0f, 0.0f, 10000.0f, "brakes too strong: the wheels' window is frozen while a wheel is not under the PI law and for this many ticks after"),
    real_param("decel_high_min_mps", &BcuParams::decel_high_min_mps, 30.0f, 0.0f, 150.0f, "m/s", "brakes too strong: judged only above this reference speed (lower, a slip change of the wheels moves r omega by more than the aircraft's deceleration)"),
    real_param("decel_word_tau_s", &BcuParams::decel_word_tau_s, 0.5f, 0.05f, 10.0f, "s", "brakes too strong, with the inertial word: leaky window of the word's deceleration and the tyre forces' (one balance at every instant: no antiskid cycle need be spanned; the word's noise of 0.1 m/s^2 is 0.01 m/s^2 after it)"),
    real_param("decel_word_ratio", &BcuParams::decel_word_ratio, 1.6f, 1.1f, 10.0f, "1", "brakes too strong, with the inertial word: the aircraft's deceleration it measures, less the reversers' share and the drag of eq. 43, above this multiple of what the brake torques give (sum (T + J dw/dt) / r over the mass, nominal gain times the multiple found so far) for decel_high_ticks is the finding (healthy: gain 1.3 x bus weight +10 % = 1.43) ..."),
    real_param("decel_word_excess_min_mps2", &BcuParams::decel_word_excess_min_mps2, 0.2f, 0.0f, 5.0f, "m/s^2", "... and by at least this much (what eq. 43 leaves out: rolling resistance ~0.015 g, a 1 % runway slope 0.1 m/s^2, the word's bias 0.05 m/s^2; ice at a gain of 3 shows 0.3)"),
    real_param("decel_word_landing_excess_mps2", &BcuParams::decel_word_landing_excess_mps2, 1.0f, 0.0f, 5.0f, "m/s^2", "... after a touchdown by at least this much instead (the wing's induced drag before derotation and spoilers, which eq. 43 lacks: up to 0.7 m/s^2 in the landing campaign)"),
    real_param("decel_word_expected_min_mps2", &BcuParams::decel_word_expected_min_mps2, 0.1f, 0.01f, 10.0f, "m/s^2", "... judged while the brake torques give at least this (a gain of 3 on ice: 0.13; a ratio of smaller ones is noise)"),
    real_param("decel_high_gain_max", &BcuParams::decel_high_gain_max, 4.0f, 1.0f, 10.0f, "1", "largest brake-gain multiple the torque model takes from that rule"),
    real_param("silent_slip", &BcuParams::silent_slip, 0.8f, 0.1f, 1.0f, "1", "silent wheel: reads below (1 - this) of the reference with its brake released ..."),
    real_param("silent_time_s", &BcuParams::silent_time_s, 0.12f, 0.007f, 10.0f, "s", "... for this long: speed sensor open (grip spins an unbraked wheel up by > 5 rad/s in that time)"),
    real_param("silent_spin_up_rad_s", &BcuParams::silent_spin_up_rad_s, 2.0f, 0.1f, 100.0f, "rad/s", "a watched wheel that gained this much is spinning up: the silent window restarts"),
    real_param("silent_under_slip", &BcuParams::silent_under_slip, 0.05f, 0.02f, 0.5f, "1", "under-reading wheel: reads below (1 - this) of the fastest other valid wheel (a lower bound of the ground speed) with its brake released ..."),
    real_param("silent_under_time_s", &BcuParams::silent_under_time_s, 0.25f, 0.05f, 10.0f, "s", "... for this long without spinning up: its reading is low (missing teeth; a released wheel reaches the ground speed with a time constant J v / (r^2 F_z dmu/ds) of ~0.05 s, ice included)"),
    count_param("silent_under_restart_ticks", &BcuParams::silent_under_restart_ticks, 3.0f, 1.0f, 200.0f, "ticks in a row not watched, or spinning up, before that window restarts (a reading with missing teeth is right on the odd tick)"),
    // --- Hydraulic selector: normal / alternate paths (supervisor/hydraulic_selector.hpp, FAULTS.md) ---
    real_param("hyd_supply_low_Pa", &BcuParams::hyd_supply_low_Pa, 10.0e6f, 1.0e6f, 2.0e7f, "Pa", "a supply reading below this (half the 20 MPa supply) is low ..."),
    count_param("hyd_supply_low_ticks", &BcuParams::hyd_supply_low_ticks, 2.0f, 1.0f, 200.0f, "... for this many ticks: normal low -> changeover to alternate; alternate low -> accumulator only"),
    real_param("hyd_accu_low_Pa", &BcuParams::hyd_accu_low_Pa, 10.0e6f, 1.0e6f, 2.0e7f, "Pa", "accumulator below this (about 3 of 7 applications left, pV^1.2): ACCU LO"),
    real_param("hyd_accu_only_pressure_max_Pa", &BcuParams::hyd_accu_only_pressure_max_Pa, 6.9e6f, 1.0e6f, 2.0e7f, "Pa", "accumulator-only brake pressure limit: 1000 psi (A320)"),
    count_param("hyd_disagree_ticks", &BcuParams::hyd_disagree_ticks, 29.0f, 1.0f, 1000.0f, "normal supply still above the low threshold this long (0.2 s) after the shut-off command: selector disagrees"),
    count_param("hyd_changeover_blank_ticks", &BcuParams::hyd_changeover_blank_ticks, 20.0f, 0.0f, 200.0f, "pressure checks blanked after the changeover (0.14 s: selector 50 ms + automatic selector 50 ms + margin)"),
    // --- Power-up test and computing monitor ---
    count_param("bit_test_ticks", &BcuParams::bit_test_ticks, 10.0f, 1.0f, 200.0f, "ticks of the power-up test (valves held at zero)"),
    count_param("bit_bad_samples", &BcuParams::bit_bad_samples, 5.0f, 1.0f, 200.0f, "implausible rest pressures in the test that fail a transducer"),
    real_param("bit_rest_pressure_max_Pa", &BcuParams::bit_rest_pressure_max_Pa, 1.0e6f, 1.0e4f, 1.0e7f, "Pa", "at zero command a larger |pressure| is implausible"),
    count_param("tick_budget_cycles", &BcuParams::tick_budget_cycles, 1176000.0f, 1.0f, 1.6e7f, "7 ms at 168 MHz; a longer last tick is an overrun"),
    count_param("overrun_run_max", &BcuParams::overrun_run_max, 3.0f, 0.0f, 1000.0f, "more overruns in a row than this: reversion (R-12)"),
};
// clang-format on

inline constexpr uint32_t kParamCount = static_cast<uint32_t>(sizeof(kParamTable) / sizeof(kParamTable[0]));

// Every field is a 4-byte Real or count and the table names each field once: then the table covers BcuParams.
#if !defined(BCU_NUMERIC_FIXED)
static_assert(sizeof(Real) == sizeof(uint32_t), "one parameter is one 32-bit word");
static_assert(sizeof(BcuParams) == (sizeof(Real) * kParamCount), "a BcuParams field is missing from kParamTable");
#else
// The fixed-point Real is 8 bytes beside 4-byte counts: the float build's exact check stands for both.
static_assert(sizeof(BcuParams) <= (sizeof(Real) * kParamCount), "BcuParams has a field kParamTable lacks");
#endif

constexpr bool param_fields_distinct() {
    for (uint32_t i = 0U; i < kParamCount; ++i) {
        for (uint32_t j = i + 1U; j < kParamCount; ++j) {
            const ParamEntry& a = kParamTable[i];
            const ParamEntry& b = kParamTable[j];
            const bool same_real = (a.real != nullptr) && (a.real == b.real);
            const bool same_count = (a.count != nullptr) && (a.count == b.count);
            if (same_real || same_count) {
                return false;
            }
        }
    }
    return true;
}
static_assert(param_fields_distinct(), "two kParamTable entries name the same field");

constexpr BcuParams make_default_params() {
    BcuParams p{};
    for (const ParamEntry& e : kParamTable) {
        if (e.real != nullptr) {
            p.*(e.real) = e.default_value;
        } else {
            p.*(e.count) = static_cast<uint32_t>(e.default_value);
        }
    }
    return p;
}

// The flight parameter set, built at compile time from the table (flash on the target).
inline constexpr BcuParams kDefaultParams = make_default_params();

// The ranges of the table without its texts, built at compile time: what params_valid() reads on the target, so
// the names and sources stay out of the image (only the host tools use them).
struct ParamLimit {
    Real BcuParams::*real;
    uint32_t BcuParams::*count;
    Real min_value;
    Real max_value;
};
struct ParamLimits {
    ParamLimit entry[kParamCount];
};

constexpr ParamLimits make_param_limits() {
    ParamLimits l{};
    for (uint32_t i = 0U; i < kParamCount; ++i) {
        const ParamEntry& e = kParamTable[i];
        l.entry[i] = ParamLimit{e.real, e.count, e.min_value, e.max_value};
    }
    return l;
}

inline constexpr ParamLimits kParamLimits = make_param_limits();

// Host-tool access by name (bcu_tune, the campaign tool): nullptr when there is no such parameter.
const ParamEntry* param_find(const char* name);
// Sets the named parameter; false for an unknown name, or a count that is not a non-negative whole number.
// Ranges are checked by params_valid() afterwards.
bool param_set_by_name(BcuParams& p, const char* name, Real value);
// The value of entry e in p, as a Real.
Real param_value(const BcuParams& p, const ParamEntry& e);
// The index of the first entry of p outside its range (kParamCount when all are inside) ...
uint32_t param_index_out_of_range(const BcuParams& p);
// ... and that entry (nullptr when all are inside).
const ParamEntry* param_first_out_of_range(const BcuParams& p);

}  // namespace bcu

#endif  // BCU_CONFIG_PARAM_TABLE_HPP
