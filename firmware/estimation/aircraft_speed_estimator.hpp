// Aircraft-speed estimate without any ground-speed input (eqs. 43-44), drag constant from the free-rolling
// deceleration (eq. 46), and the wheel slip estimate (eq. 45).
#ifndef BCU_ESTIMATION_AIRCRAFT_SPEED_ESTIMATOR_HPP
#define BCU_ESTIMATION_AIRCRAFT_SPEED_ESTIMATOR_HPP

#include <cstdint>

#include "common/bcu_io.hpp"
#include "common/real.hpp"
#include "config/param_table.hpp"

namespace bcu {

// How the anchors correct v_hat and teach the grip scale (entries of the parameter table). The scale is weighed
// like a scalar Kalman update: its spread starts at the prior of the envelope (brake gain and bus weight errors),
// each anchor measures it with the anchor's own noise over the predicted speed drop, and it drifts between
// anchors (brake heating).
struct SpeedAnchorConfig {
    Real free_wheel_slip;       // slip a free-rolling wheel still has (rolling resistance)
    Real free_wheel_gain;       // per-tick gain of the correction towards a free-rolling wheel
    Real anchor_min_drop_mps;   // smallest predicted speed drop worth judging the scale on
    Real anchor_settled_mps;    // an anchor closer than this restarts the comparison window
    Real ratio_min;             // bounds of one anchor's measured scale ratio
    Real ratio_max;
    Real scale_min;             // range of the grip scale
    Real scale_max;
    Real scale_prior_sigma;     // spread of the scale before any anchor
    Real scale_sigma_min;       // floor of that spread
    Real anchor_noise_mps;      // error of one anchor (rolling-radius and residual-slip effects)
    Real scale_drift_sigma;     // growth of the spread per square-root second
    Real radius_share_per_N;    // a free-rolling main wheel's r omega reads low by this share per newton of m a
    Real gate_sigmas;           // a low anchor further below v_hat than this many of its likely errors is refused
    Real bias_sigma_mps2;       // landing: prior spread of the residual deceleration (0: no residual term)
    Real bias_drift_mps2;       // landing: its growth per square-root second
    Real bias_max_mps2;         // landing: its bound
    Real bias_window_s;         // landing: shortest window judged on the residual
    Real inertial_tau_s;        // inertial: time constant of the residual b learnt against the word (landing)
    Real inertial_window_s;     // inertial: shortest window an anchor's correction is spread over (the innovation)
    Real inertial_bias_gain;    // inertial: share of each innovation taken into the word's bias estimate
    Real inertial_bias_max_mps2;  // inertial: bound of the bias estimate
    Real inertial_drift_sigma_mps2;  // inertial: likely error rate of the integrated word (probe schedule)
    Real inertial_gate_sigmas;  // inertial: the anchor gate (gate_sigmas) while the word is used
    Real linear_tau_s;          // time constant of the pull towards a wheel below its peak (linear_tyre_anchor.hpp)
    Real radius_share_per_kg;   // fall of the loaded rolling radius per kg above radius_reference_mass_kg
    Real radius_reference_mass_kg;
};

constexpr SpeedAnchorConfig speed_anchor_config(const BcuParams& p) {
    return SpeedAnchorConfig{p.free_wheel_slip,     p.free_wheel_gain,   p.anchor_min_drop_mps, p.anchor_settled_mps,
                             p.scale_ratio_min,     p.scale_ratio_max,   p.grip_scale_est_min,  p.grip_scale_est_max,
                             p.scale_prior_sigma,   p.scale_sigma_min,   p.anchor_noise_mps,    p.scale_drift_sigma,
                             p.anchor_radius_share_per_N, p.anchor_gate_sigmas, p.landing_bias_sigma_mps2,
                             p.landing_bias_drift_mps2, p.landing_bias_max_mps2, p.landing_bias_window_s,
                             p.inertial_residual_tau_s, p.inertial_window_s, p.inertial_bias_gain, p.inertial_bias_max_mps2,
                             p.inertial_drift_sigma_mps2, p.inertial_gate_sigmas, p.linear_anchor_tau_s,
                             p.radius_share_per_kg, p.radius_reference_mass_kg};
}

class AircraftSpeedEstimator {
public:
    static constexpr uint8_t kWindowMax = 32U;

    AircraftSpeedEstimator() = default;
    void configure(Real tick_s, Real rolling_radius_m, Real kd_window_s, Real speed_min_mps,
                   const SpeedAnchorConfig& anchors = speed_anchor_config(kDefaultParams));
    void reset();

    // Before braking the slip is null: v_hat follows the fastest wheel and the eq. 46 window fills.
    void update_free_rolling(Real fastest_wheel_speed_mps);
    // First braking tick: v0 = max r omega_m (eq. 44 initial value) and k_d / m frozen (eq. 46).
    // landing_window_s > 0: the stop begins on a landing, where the eq. 46 window may hold the spin-up or a bounce
    // (the wheels at a constant speed in the air): k_d / m is then at least drag_prior_1_m, and for this long the
    // fastest-wheel bound's lifts that are the end of the spin-up are a level, not a model error (nothing is
    // learnt from them: the stop's first anchor is the spin-up's end).
    void start_braking(Real landing_window_s = 0.0f, Real drag_prior_1_m = 0.0f);
    // Braking tick: eq. 43 integrated over one tick (eq. 44). sum_psi_Nm: the braked wheels' grip moments over
    // the tick (estimation/grip_momentum.hpp). The deceleration is bounded by what friction can give (mu <= 1.2
    // plus drag), so no corrupt grip value can collapse the estimate.
    //
    // Beyond the paper: eq. 43 needs K_b, r and m, and any error in them (carbon brake gain, loaded rolling
    // radius, bus weight) integrates into v_hat; a v_hat that runs high makes the slip loop release the brakes
    // (lambda_hat > lambda_c with the wheel rolling free): a silent loss of braking. Two measurements bound it:
    //  - no wheel rolls faster than the aircraft: v_hat >= fastest r omega (lower bound);
    //  - a wheel that transmits almost no grip moment has almost no slip (the friction curve passes through 0):
    //    its r omega is the aircraft speed (free_wheel_speed_mps, < 0 when no wheel is free).
    // Each anchor also adapts a scale c on the grip term, v_dot = -(k_d/m) v^2 - c sum(Psi)/(r m), from the speed
    // drop predicted since the previous anchor, so the model error is learnt rather than corrected again and again
    // (on a landing a residual deceleration instead: landing_stop_ below).
    void update_braking(Real sum_psi_Nm, Real mass_kg, Real fastest_wheel_speed_mps, Real free_wheel_speed_mps);
    // Beyond the paper, where the aircraft has one: the inertial reference's along-track acceleration, monitored
    // (supervisor/inertial_monitor.hpp), given before update_braking each tick. While usable it replaces eq. 43's
    // model in the integration (lift, spoilers, reverse thrust and brake-gain errors are all in the measurement);
    // the anchors still bound v_hat, and what they correct is the word's innovation. Meanwhile the landing
    // residual b is learnt against the word, so that a fallback to eq. 43 starts from the right deceleration; the
    // fallback itself is a change of model, handled as a change of the trusted wheels (an anchor is wanted).
    // The reversers' deceleration (thrust over weight, 0 without the input) is eq. 43's known share of the landing
    // residual: b learns only what is left (spoiler drag, rolling resistance, the thrust word's error).
    void set_aircraft_motion(const AircraftMotion& m);
    // What the last judged anchor found the integrated word off by [m/s^2] (its correction over its window).
    Real inertial_innovation_mps2() const { return innovation_mps2_; }
    // The speed a braked wheel below its friction peak gives (estimation/linear_tyre_anchor.hpp), -1 for none,
    // given before update_braking each tick. Without a free-rolling anchor v_hat is pulled towards it at
    // linear_tau_s, then held at or above the fastest wheel as before.
    void set_linear_anchor(Real speed_mps) { linear_anchor_mps_ = speed_mps; }


    Real speed_mps() const { return v_hat_mps_; }
    // v_hat is in units of the nominal radius, the wheels' own (the slip of eq. 45 compares like with like); the
    // aircraft's ground speed is that times the loaded radius over the nominal one at this bus weight.
    Real ground_speed_mps(Real mass_kg) const;
    // Loaded over nominal rolling radius at this bus weight (1 at radius_reference_mass_kg).
    Real radius_ratio(Real mass_kg) const;
    Real drag_over_mass_1_m() const { return kd_over_m_1_m_; }
    Real residual_decel_mps2() const { return bias_mps2_; }   // landing: b (0 in an RTO)
    // The learnt scale c of the grip term (brake-gain and bus-weight errors together).
    Real grip_scale() const { return grip_scale_; }
    // The speed error that the grip-scale uncertainty may have built up since the last anchor exceeds
    // error_budget_mps: a reference probe is worth its cost now.
    bool anchor_wanted(Real error_budget_mps) const;
    // A wheel left or joined the trusted set: a fault found after its latency, with its corrupt grip already
    // integrated, so the grip sum of the window since the last anchor is not to be judged (the window restarts,
    // nothing learnt). The fault may also have moved v_hat already (a noisy speed reading lifts it through the
    // fastest-wheel bound, a corrupt grip moment drags it), and nothing in the scale's spread says so: an anchor
    // is wanted until a free-rolling wheel has given one.
    void trusted_wheels_changed();
    // The hydraulic path is changing over (the normal pistons venting, the alternate ones filling): each wheel's
    // torque is neither path's reading, so the grip sum of the window is not eq. 43's and is not judged (the window
    // restarts, nothing learnt). The model itself is not in doubt after the transfer: no anchor is asked for.
    void torque_model_in_transfer() { discard_window(); }
    // The brake-torque model's gain was multiplied by ratio (core/brake_gain_model.hpp): the grip moments of the
    // same pressures are that much larger from now on.
    void brake_gain_rescaled(Real ratio);
    // Another monitor suspects the model (the wheels decelerate faster than it explains): an anchor is wanted,
    // the window since the last one is kept (its anchor will measure the scale).
    void request_anchor() { anchor_requested_ = true; }

private:
    Real window_decel_mps2() const;

    SpeedAnchorConfig a_{speed_anchor_config(kDefaultParams)};
    Real tick_s_{kDefaultParams.tick_s};
    Real radius_m_{kDefaultParams.rolling_radius_m};
    Real speed_min_mps_{1.0f};
    uint8_t window_len_{10U};
    uint8_t window_fill_{0U};
    uint8_t window_head_{0U};
    Real window_mps_[kWindowMax]{};
    Real v_hat_mps_{0.0f};
    Real kd_over_m_1_m_{0.0f};
    Real grip_scale_{1.0f};
    Real anchor_drop_mps_{0.0f};   // grip-term speed drop predicted since the last anchor
    Real window_corr_mps_{0.0f};   // what the fastest-wheel bound has moved v_hat by in that window
    Real scale_var_{0.0f};         // variance of grip_scale_ (set by reset())
    bool anchor_requested_{false}; // trusted_wheels_changed() since the last free-rolling anchor of this stop
    bool gate_armed_{false};       // an anchor of this stop has been taken since the trusted wheels last changed
    bool refused_{false};          // the free-rolling contact now (or just ended) was refused by the gate
    Real last_error_mps_{0.0f};    // the error the last taken anchor corrected on its first tick
    bool episode_{false};          // an anchor episode is running (anchored on consecutive ticks)
    bool spinup_level_{false};     // after a touchdown, until the braked wheels' slip shows below the prediction
    uint32_t landing_ticks_{0U};   // ticks left of the landing window (0: none, or not a landing)
    // Landing: v_dot = -(k_d/m) v^2 - c sum(Psi)/(r m) - b. The residual deceleration b is what eq. 43 does not
    // hold after a touchdown (reverse thrust above all, the spoilers' drag, lift-dependent rolling resistance); it
    // is additive, not a share of the grip, and changes within the stop (reverse deploy and stow), so it is learnt
    // as a scalar Kalman state from the anchors (the deceleration the model lacked over the window since the last
    // anchor), its spread growing between them; the grip scale keeps its prior on a landing.
    bool landing_stop_{false};
    Real bias_mps2_{0.0f};
    Real bias_var_{0.0f};
    Real window_time_s_{0.0f};     // time since the last anchor (landing)
    Real episode_time_s_{0.0f};    // that time when the episode began (read while episode_)
    void learn_bias(Real correction_mps, Real window_s);
    void grow_bias_spread();
    void level_spin_up(Real predicted_mps, Real fastest_mps, bool free_anchor, Real max_drop_mps);
    Real episode_drop_mps_{0.0f};  // grip-term drop predicted before the episode began (read while episode_)
    bool inertial_ok_{false};      // the inertial word is used this tick
    bool word_levelled_{false};    // an anchor of this stop has set the level the word is integrated from
    Real accel_mps2_{0.0f};        // its along-track acceleration
    Real reverse_mps2_{0.0f};      // the reversers' deceleration
    Real inertial_bias_mps2_{0.0f};   // its bias estimate
    // The likely error of that estimate: inertial_drift_sigma_mps2 before any anchor has judged the word, shrunk by
    // each judgement to the share of the finding left untaken, down to what one judgement resolves (the anchor
    // noise over its window). The probe schedule and the anchor gate read it.
    Real word_sigma_mps2_{0.0f};
    Real innovation_mps2_{0.0f};
    Real linear_anchor_mps_{-1.0f};   // the wheels below their peak (set_linear_anchor)
    // One tick with the word: the drop it measures, and the residual b learnt against it (landing).
    Real inertial_drop_mps(Real grip_drop_mps, Real drag_drop_mps, Real mass_kg);
    Real pulled_to_linear_anchor(Real v_mps) const;
    void judge_word(Real correction_mps, Real window_s);
    Real episode_corr_mps_{0.0f};  // what the episode's anchors have moved v_hat by so far (read while episode_)
    void learn_scale(Real drop_mps, Real correction_mps);
    // The window since the last anchor restarts (a new stop, or the trusted wheels changed).
    void discard_window();
    // After the anchors of a tick: corr_mps is what they moved v_hat by.
    // free_anchor: a free-rolling wheel anchored this tick (else at most the fastest-wheel lower bound did).
    // error_mps (v_hat - anchor) is more than gate_sigmas of what the estimate can have drifted by.
    bool beyond_likely_error(Real error_mps, Real sigmas) const;
    // The free-rolling anchor error_mps below v_hat is refused by the gate (anchor_gate_sigmas, inertial_gate_sigmas).
    bool anchor_implausible(Real error_mps) const;
    void track_anchor_episode(bool free_anchor, Real anchor_error_mps, Real corr_mps);
};

// Eq. 45: lambda_hat = 1 - r omega_m / v_hat, bounded to [0, 1]; 0 below speed_min_mps (undefined there).
Real slip_estimate(Real wheel_speed_mps, Real v_hat_mps, Real speed_min_mps);

}  // namespace bcu

#endif  // BCU_ESTIMATION_AIRCRAFT_SPEED_ESTIMATOR_HPP
