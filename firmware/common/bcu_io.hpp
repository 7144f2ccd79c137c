// Plain input and output records of one BCU tick (BcuParams::tick_s). Only signals a real BCU has appear here.
// They are the core's interface and live in common/, the layer below every firmware folder and the one the HAL may
// include (link/link_frame.hpp carries them to and from a PIL target).
#ifndef BCU_COMMON_BCU_IO_HPP
#define BCU_COMMON_BCU_IO_HPP

#include <cstdint>

#include "common/bcu_types.hpp"
#include "common/real.hpp"

namespace bcu {

struct WheelInput {
    uint32_t tooth_count;         // free-running count of tooth edges (wraps)
    uint32_t last_edge_time_us;   // capture-timer value at the latest edge (wraps)
    Real pressure_Pa;             // brake pressure transducer
};

// ---- Hydraulic brake system (supervisor/hydraulic_selector.hpp): the transducers and the program pin of the
// normal / alternate paths, and what the BCU drives there. Kept apart from the wheel and aircraft inputs.
struct HydraulicInput {
    bool alternate_installed;       // program pin: an alternate path is fitted
    Real normal_supply_Pa;          // normal brake supply, after the normal selector valve
    Real alternate_supply_Pa;       // alternate (yellow) system pressure
    Real accumulator_Pa;            // brake accumulator
    Real alt_pressure_Pa[kMaxWheels];  // each brake's alternate piston set
};

struct HydraulicOutput {
    bool normal_shutoff;            // normal selector valve commanded shut: braking on the alternate path
    Real alt_valve_cmd_Pa[kMaxWheels];  // alternate servo-valve commands, finite, within [0, p_max]
    uint8_t faults;                 // latched hydraulic fault bits (hyd_fault::*, supervisor_types.hpp)
};

// ---- Inertial reference (ADIRU along-track acceleration, supervisor/inertial_monitor.hpp). Optional: an
// installation without it (installed false) brakes on the wheel-only estimate of eqs. 43-46.
struct InertialInput {
    bool installed;               // program pin: an inertial bus is wired
    bool valid;                   // the word's own status (SSM normal, refreshed in time)
    Real along_accel_mps2;        // along-track acceleration, positive forward
};

// ---- Thrust reversers (supervisor/reverser_monitor.hpp). Optional, as the inertial input.
struct ReverserInput {
    bool installed;               // program pin: the engine bus is wired
    bool valid;                   // the thrust word's status
    bool deployed;                // reversers deployed
    Real reverse_thrust_N;        // both engines' computed reverse thrust
};

// What the monitored aircraft inputs tell of the aircraft's motion this tick, handed from the supervisor's monitors
// (supervisor/aircraft_inputs.hpp) to the speed estimate (estimation/aircraft_speed_estimator.hpp).
struct AircraftMotion {
    bool inertial_usable;         // the inertial word passed its monitor ...
    Real along_accel_mps2;        // ... and its value (0 when not usable)
    Real reverse_decel_mps2;      // the reversers' deceleration, reverse thrust over the weight (0 without them)
};

struct BcuInput {
    uint32_t time_us;             // capture-timer value sampled at the start of the tick
    uint32_t tick;                // tick counter
    WheelInput wheel[kMaxWheels];
    Real pedal_01[kMaxWheels];    // pilot pedal demand mapped to each wheel, 0..1
    AutobrakeSelect autobrake;    // autobrake selector
    bool weight_on_wheels;        // landing-gear discrete
    bool brake_enable;            // braking demanded by the scenario/crew (RTO trigger, pedals)
    Real gross_weight_kg;         // aircraft gross weight from the flight-management bus (0 = invalid)
    uint8_t program_pins_wheels;  // installation program pins: braked wheels wired (latched at power-up)
    uint32_t last_tick_cycles;    // cycle counter measured over the previous tick (overrun monitor)
    HydraulicInput hydraulics;
    InertialInput inertial;
    ReverserInput reverser;
};

struct WheelDiag {
    Real omega_meas_rad_s;        // speedometer estimate
    Real omega_hat_rad_s;         // ESO speed state
    Real psi_hat_Nm;              // ESO grip-moment estimate (eq. 41)
    Real slip_hat;                // eq. 45
    Real slip_setpoint;
    Real torque_cmd_Nm;
    ActiveLaw law;
    uint8_t mode;                 // WheelMode (supervisor/supervisor_types.hpp)
    uint8_t faults;               // latched wheel fault bits (fault::kSpeedLoss ...)
};

struct BcuOutput {
    Real valve_cmd_Pa[kMaxWheels];  // servo-valve pressure command, always finite, within [0, p_max]
    WheelDiag wheel[kMaxWheels];
    Real v_hat_mps;                 // aircraft-speed estimate (eq. 44)
    Real drag_over_mass_1_m;        // eq. 46 estimate k_d / m
    uint32_t alerts;                // crew-alert bit field
    uint32_t faults;                // latched fault bit field (supervisor/FAULTS.md)
    uint8_t mode;                   // BrakeMode (supervisor/supervisor_types.hpp)
    uint8_t autobrake_state;        // AutobrakeState
    Real v_ref_mps;                 // guarded reference speed used for the slip (supervisor)
    uint32_t overruns;              // tick overruns counted since power-up
    HydraulicOutput hydraulics;
    uint8_t inertial_state;         // InertialState (supervisor/inertial_monitor.hpp)
};

}  // namespace bcu

#endif  // BCU_COMMON_BCU_IO_HPP
