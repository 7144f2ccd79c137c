// Landing metrics of a closed-loop run (touchdown, autobrake, split friction), from plant truth and the BCU's
// diagnostic output, tick by tick. Definitions (the design note firmware/supervisor/LANDING.md uses the same):
// - deceleration: true ground-speed drop over a kDecelWindow_s window, (v(t - w) - v(t)) / w; jerk: the change of
//   that deceleration over the next window, divided by it;
// - autobrake onset: the first tick the BCU reports the autobrake active (LO, MED); the antiskid takes over while
//   the BCU raises its status alert kAutobrakeLimited (a wheel under antiskid is commanded below its autobrake
//   demand: the runway cannot give the target). Regulated: ticks at least kSettle_s after the onset and after the
//   last antiskid take-over, while the autobrake is active, the unit is in the ground mode (not below the low-speed
//   cut-out) and the antiskid does not limit. Mean, rms and max error are over the regulated ticks; the jerk over
//   the build-up (kSettle_s from the onset, before any take-over) and the regulated ticks;
// - unbraked_over_s: regulated time with no wheel braked (every applied torque below kTorqueSeen_Nm) while the
//   aircraft still decelerates above the target (reverse thrust and drag alone exceed it: no brake can lower it);
// - spin-up: every braked wheel's true slip below kSpunUpSlip after main-gear contact;
// - first brake torque: the first tick any applied brake torque exceeds kTorqueSeen_Nm.
#ifndef SIM_RUNNER_LANDING_METRICS_HPP
#define SIM_RUNNER_LANDING_METRICS_HPP

#include <cstdint>
#include <vector>

#include "plant/plant.hpp"

namespace sim {

struct LandingMetrics {
    bool landing = false;                 // a landing run: summary and trace carry the landing fields
    double main_contact_s = -1.0;
    double nose_contact_s = -1.0;
    double wow_s = -1.0;                  // first tick the weight-on-wheels discrete was set
    double wow_back_s = -1.0;             // last tick before the first brake torque that it was set again after
                                          // it had dropped (a bounce's re-contact); -1: it did not drop
    double spinup_s = -1.0;
    double touchdown_to_spinup_s = -1.0;
    double first_torque_s = -1.0;
    double spun_up_70kt_s = -1.0;         // fastest wheel r omega at or above the firmware's 70 kt threshold
    double autobrake_target_mps2 = 0.0;   // 0: no deceleration-regulated autobrake (off, MAX, RTO)
    double autobrake_onset_s = -1.0;
    double regulated_end_s = -1.0;        // last regulated tick
    double regulated_s = 0.0;             // time regulated
    double decel_mean_mps2 = 0.0;         // over the regulated phase
    double decel_error_rms_mps2 = 0.0;
    double decel_error_max_pct = 0.0;     // largest |decel - target| / target in the regulated phase
    double max_jerk_mps3 = 0.0;           // build-up and regulated ticks
    bool antiskid_takeover = false;       // the runway could not give the selected deceleration
    double antiskid_takeover_s = -1.0;
    double unbraked_over_s = 0.0;         // regulated, every brake off, and still above the target
    double max_lateral_deviation_m = 0.0;
    double max_heading_error_deg = 0.0;
    bool split_friction = false;
    double runway_exit_s = -1.0;          // first time the CG is more than kRunwayHalfWidth_m off the centreline
    // Weight on wheels as the BCU decided it: the first tick out of the air mode (touchdown, ground or low speed)
    // after main-gear contact, and the time spent back in the air mode after that while the aircraft rolls.
    double ground_mode_s = -1.0;
    double air_after_ground_s = 0.0;
};

struct LandingSample {
    double time_s;
    double v_true_mps;
    LandingTruth truth;
    bool wow;
    uint8_t unit_mode;        // bcu::BrakeMode
    uint8_t autobrake_state;  // bcu::AutobrakeState
    uint32_t alerts;          // BcuOutput::alerts
    double slip_true[kMaxBrakedWheels];
    double slip_hat[kMaxBrakedWheels];
    double setpoint[kMaxBrakedWheels];
    double torque_Nm[kMaxBrakedWheels];
    double omega_rad_s[kMaxBrakedWheels];
};

class LandingRecorder {
public:
    static constexpr double kDecelWindow_s = 0.25;
    static constexpr double kSettle_s = 2.0;
    static constexpr double kSpunUpSlip = 0.1;
    static constexpr double kTorqueSeen_Nm = 100.0;
    static constexpr double kRunwayHalfWidth_m = 22.5;  // a 45 m runway

    LandingRecorder(double tick_s, int wheels, double autobrake_target_mps2, double spinup_70kt_mps,
                    double radius_m, bool split);
    // One tick; returns the smoothed true deceleration (for the trace).
    double add(const LandingSample& s);
    LandingMetrics finish() const;
    bool braking() const { return m_.first_torque_s >= 0.0; }
    bool spun_up() const { return m_.spinup_s >= 0.0; }

private:
    double tick_s_;
    int wheels_;
    int window_;
    double spinup_70kt_mps_;
    double radius_m_;
    LandingMetrics m_;
    std::vector<double> v_;      // ground speed per tick
    std::vector<double> decel_;  // smoothed deceleration per tick
    std::vector<double> time_;
    std::vector<bool> regulated_;
    std::vector<bool> jerk_held_;  // build-up or regulated tick
    double last_limited_s_ = -1.0;
    bool wow_prev_ = false;
};

}  // namespace sim

#endif  // SIM_RUNNER_LANDING_METRICS_HPP
