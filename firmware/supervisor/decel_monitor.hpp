// Loss-of-braking monitor: the deceleration the aircraft achieves against what the brake pressures should give,
// from BCU signals only (validated wheel speeds, the pressure each brake gets times the nominal brake gain, the
// bus gross weight and the wheel-speed-derived reference speed). Two rules, each latched (FAULTS.md):
//  - deceleration low: over a leaky window (decel_window_s), the reference speed's deceleration stays below decel_ratio
//    of the deceleration the brake torques imply, sum of (T_i + J dw_i/dt) / r over the wheels (eq. 1 solved for
//    the tyre force) divided by the mass. A brake that gives less torque per pascal than the nominal gain (worn,
//    glazed or overheated carbon, a hydraulic fault after the transducer) shows here and nowhere else: the slip
//    loop simply commands more pressure and the wheels roll with little slip. The window is frozen while any
//    wheel skids, is released or is probed, and for a settling time after (a locked brake transmits less than its
//    torque, and the reference re-anchors then); a rise of the reference counts as no deceleration. Both can only
//    over-state what the brakes achieve.
//  - brakes too strong (more torque per pascal than the nominal gain: grabby carbon, a gain fault of every
//    brake): every torque-based estimate of the unit (grip moments, eq. 43's speed estimate, the PI's loop gain)
//    is then off by that multiple, and the speed estimate, driven by the nominal torques, falls slower than the
//    aircraft. Its evidence is the speed estimate's anchors: its learnt grip scale (the core reports it with
//    raise_high() past decel_high_scale) is the unit's brake gain over the model's. The monitor latches it
//    (high_gain(), alert BRAKES GRABBING) and the core's torque model takes it (core/brake_gain_adapt.cpp).
//    Anchors come with probes, so the monitor asks for one (high_suspect()) when the wheels, in a window of
//    their own (frozen unless every wheel is under the PI law, judged above decel_high_min_mps after one full
//    window), decelerate (less the drag of eq. 43) more than decel_high_ratio times the expected deceleration for
//    decel_high_ticks. That window alone is no finding: the wheels' slip changes (onset, friction steps, PI/NDI
//    cycles) carry it past the ratio in healthy runs (11 % of the envelope campaign when it latched). The core
//    takes the anchors' finding only while every wheel is trusted and after such a request.
//    With the inertial word the deceleration is measured, not inferred, and the finding needs no anchor: the
//    word's deceleration (less the reversers' share and eq. 43's drag) over the same tyre forces, each leaky over
//    decel_word_tau_s, above decel_word_ratio times the multiple found so far and by decel_word_excess_min_mps2
//    (after a touchdown decel_word_landing_excess_mps2: the wing's induced drag), for decel_high_ticks, latches
//    that ratio. Tyre force and aircraft deceleration are one balance at every
//    instant, so this window runs through skids and NDI cycles; it needs every wheel's torque and speed known.
//    Once latched, a ratio above the multiple by limits::kGainRefineShare raises it (the first latch, taken
//    while the controller is still backing off, under-states it).
//  - silent wheel: a wheel that reads stopped, far below the reference, while its brake has held no torque for
//    silent_time_s cannot be a locked wheel (with no brake torque the tyre's grip spins it up on every runway,
//    ice included): its speed sensor has gone open. At low speed the tooth estimate only decays towards zero,
//    too slowly for the wheel monitor's rate rule, so without this rule the sensor loss stays silent.
//  - under-reading wheel: the same for a wheel reading silent_under_slip below the fastest other valid wheel (no
//    wheel rolls faster than the ground, so that is no estimate's error) for silent_under_time_s: a released
//    wheel's grip brings it to the ground speed within ~0.05 s, so a steady shortfall is its sensor's (missing
//    teeth spread over the circumference, one in nearly every tick's edge interval: a steady under-read, no dip).
//    Latched in the same mask (the same reaction). Not on a single wheel: no other wheel to compare with.
#ifndef BCU_SUPERVISOR_DECEL_MONITOR_HPP
#define BCU_SUPERVISOR_DECEL_MONITOR_HPP

#include <cstdint>

#include "common/real.hpp"
#include "common/bcu_io.hpp"
#include "config/bcu_params.hpp"

namespace bcu {

struct DecelWheel {
    Real omega_rad_s;     // validated speed
    Real torque_Nm;       // applied brake torque as the BCU knows it: pressure x nominal brake gain
    bool speed_valid;     // no speed fault latched
    // The pressure is a checked reading (no transducer or chain fault): otherwise torque_Nm comes from the valve
    // model, which a stuck valve or a failed transducer makes wrong, and the wheel adds nothing to the expected
    // deceleration (which can only under-state it) and is never judged released.
    bool torque_known;
};

struct DecelInputs {
    bool judge;           // the unit brakes with antiskid or open loop on the ground (kGround, kLowSpeed)
    Real v_ref_mps;       // reference speed of this tick: never below the fastest valid wheel (ReferenceGuard)
    Real mass_kg;         // bus gross weight (or the default)
    Real drag_mps2;       // the drag deceleration the speed estimate assumes at this speed (k_d/m v^2, eq. 43)
    bool all_pi;          // every braked wheel is under the PI law (none in the NDI, probed or released)
    bool word_ok;         // the inertial word and the reversers' words are usable (inertial_monitor.hpp,
                          // reverser_monitor.hpp: without the thrust, reverse thrust passes for grabby brakes) ...
    Real word_decel_mps2; // ... and the deceleration it measures less the reversers' share (0 when not usable)
    bool landed;          // the unit came to the ground through a touchdown (a landing, not an RTO)
    uint8_t wheels;
    DecelWheel wheel[kMaxWheels];
};

class DecelMonitor {
public:
    DecelMonitor() = default;
    // Thresholds are the decel_* and silent_* parameters (tick, radius and inertia of the wheel hardware group),
    // read from the set each update is given: the set configure() was given.
    void configure(const BcuParams& p);
    void reset(const BcuParams& p);
    void update(const DecelInputs& in, const BcuParams& p);
    bool decel_low() const { return decel_low_; }
    // Bit i: wheel i's sensor reads stopped, or steadily low, with its brake released (latched).
    uint8_t silent_wheels() const { return silent_mask_; }
    // Filtered achieved and expected decelerations [m/s^2] (tests, tuning).
    Real achieved_mps2() const { return achieved_f_mps2_; }
    Real expected_mps2() const { return expected_f_mps2_; }
    bool frozen() const { return settle_ > 0U; }
    // Brakes too strong (latched), and the ratio of the wheels' deceleration to the expected one at the latch.
    bool decel_high() const { return high_gain_ > 0.0f; }
    Real high_gain() const { return high_gain_; }
    // The wheels have decelerated decel_high_ratio times faster than the model explains for decel_high_ticks:
    // one tick, each time the count fills (the speed estimate is asked for an anchor; no finding by itself).
    bool high_suspect() const { return suspect_; }
    Real wheel_achieved_mps2() const { return wheel_f_mps2_; }
    // The same finding from the speed estimate's anchors (its learnt grip scale, the core): latched with multiple.
    void raise_high(Real multiple, const BcuParams& p);

private:
    void update_decel(const DecelInputs& in, bool fresh, const BcuParams& p);
    void restart_windows(const BcuParams& p);
    void restart_word();
    void update_high(Real expected_mps2, Real wheel_decel_mps2, const DecelInputs& in, const BcuParams& p);
    void update_word(Real expected_mps2, bool all_known, const DecelInputs& in, const BcuParams& p);
    void update_silent(const DecelInputs& in, bool fresh, const BcuParams& p);
    // One released-wheel window (silent or under-reading): restarts after restart_ticks in a row not watched or
    // spinning up; true once it has run time_s.
    struct ReleasedWindow {
        Real s;
        Real min_rad_s;
        uint32_t off_ticks;
    };
    static bool step_window(ReleasedWindow& w, bool watch, Real omega_rad_s, uint32_t restart_ticks, Real time_s,
                            const BcuParams& p);

    bool have_prev_{false};
    Real v_prev_mps_{0.0f};
    Real omega_prev_rad_s_[kMaxWheels]{};
    Real achieved_f_mps2_{0.0f};
    Real expected_f_mps2_{0.0f};
    uint32_t low_ticks_{0U};
    Real wheel_f_mps2_{0.0f};     // filtered deceleration of the wheels' mean r omega (brakes too strong) ...
    Real high_exp_f_mps2_{0.0f};  // ... and the expected deceleration over the same ticks
    uint32_t high_window_{0U};    // ticks that window has run since brake onset
    uint32_t high_settle_{0U};
    uint32_t high_ticks_{0U};
    Real high_gain_{0.0f};        // 0 until the brakes-too-strong rule latches
    Real word_f_mps2_{0.0f};      // filtered deceleration of the inertial word (less reverse and drag) ...
    Real word_exp_f_mps2_{0.0f};  // ... and the expected deceleration over the same ticks
    uint32_t word_window_{0U};    // ticks that window has run
    uint32_t word_ticks_{0U};
    bool suspect_{false};
    uint32_t settle_{0U};
    bool decel_low_{false};
    ReleasedWindow silent_[kMaxWheels]{};
    ReleasedWindow under_[kMaxWheels]{};
    bool rolled_[kMaxWheels]{};   // the wheel has read its fastest other's speed in this ground phase (in.judge)
    uint8_t silent_mask_{0U};
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_DECEL_MONITOR_HPP
