// The records one tick hands forward, stage to stage (core/DESIGN.md has the diagram). Each stage returns one
// record and the next stage takes it; no stage asks an earlier one for a value through a getter. They are plain
// values on the stack of BcuCore::tick(), built once per tick and never kept past it.
//   sense    (BcuCore::sense_wheels, Supervisor::check_wheel)  -> WheelSpeeds
//   modes    (Supervisor::update_modes)                        -> ModeRecord
//   estimate (BcuCore::estimate, Supervisor::reference)        -> SpeedRecord, then ReferenceRecord
//   monitor  (Supervisor::monitor_brakes)                      -> BrakeMonitorRecord
//   plan     (Supervisor::plan_wheels, BcuCore::adapt_brake_gain, BcuCore::apply_probe) -> WheelPlan[]
//   control  (BcuCore::control)                                -> torque commands
//   command  (BcuCore::command, Supervisor::valve_command, Supervisor::report) -> BcuOutput
#ifndef BCU_SUPERVISOR_TICK_RECORDS_HPP
#define BCU_SUPERVISOR_TICK_RECORDS_HPP

#include <cstdint>

#include "common/bcu_io.hpp"
#include "common/bcu_types.hpp"
#include "common/real.hpp"
#include "supervisor/supervisor_types.hpp"

namespace bcu {

// Sense: each wheel's speed as the input monitors validated it (0 for a wheel not served). The core's wheel
// channel is its one store; the supervisor takes it from this record and keeps no copy.
struct WheelSpeeds {
    Real omega_rad_s[kMaxWheels];
};

// Modes and demand: the crew and bus inputs validated once, the unit's modes, and what the estimate needs of them.
struct ModeRecord {
    bool brake_request;          // a wheel's demand is above demand_min_Nm: the brakes are applied this tick
    bool landed;                 // the mode machine saw a touchdown (the landing window of the speed estimate)
    bool autobrake_regulating;   // a deceleration-regulated autobrake level (LO, MED) is active
    uint8_t trusted_mask;        // bit i: no fault on wheel i, its brake gain not found low: its grip moment counts
    Real mass_kg;                // validated gross weight of this tick (the default when the bus weight is invalid)
    Real fastest_valid_mps;      // r omega of the fastest wheel whose speed reading is valid
    AircraftMotion motion;       // what the monitored aircraft inputs tell of the motion
};

// Estimate, the aircraft speed (eqs. 43-46) and what the monitors judge with it.
struct SpeedRecord {
    Real v_hat_mps;
    Real inertial_innovation_mps2;   // the inertial word against the estimate (inertial_monitor.hpp)
    Real drag_over_mass_1_m;         // k_d / m of eq. 46 (the decel monitor's brakes-too-strong rule)
};

// Estimate, the reference speed for the slip (the guard on v_hat) and each wheel's slip against it, computed once
// per tick: slip[i] = clamp(1 - r omega_i / max(v_ref, speed_est_min_mps), 0, 1). The protections take it as it
// is; below speed_est_min_mps the slip of eq. 45 is undefined and the slip controller reads 0 (slip_defined).
struct ReferenceRecord {
    Real v_ref_mps;
    bool slip_defined;
    Real slip[kMaxWheels];
};

// Monitor: the brake monitors' findings on this tick's reference, which the plan stage acts on.
struct BrakeMonitorRecord {
    bool gain_suspect;   // the brakes-too-strong window asks the speed estimate for an anchor
    Real gain_ratio;     // brake-gain multiple found by the brakes-too-strong rule (1 until it latches)
};

// What the plan stage reads of each wheel: this tick's validated speed and last tick's control.
struct WheelState {
    Real omega_rad_s;       // validated speed
    Real torque_cmd_Nm;     // command of the previous tick
    bool steady;            // under the PI law, neither probed nor released (brake-gain monitor)
    bool controlled;        // under slip control (PI or NDI), neither probed nor released (the monitor's averages)
};

// Plan: each wheel's mode and demand.
struct WheelPlan {
    WheelMode mode;
    Real demand_Nm;   // torque demanded of this wheel (the slip controller only ever reduces it)
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_TICK_RECORDS_HPP
