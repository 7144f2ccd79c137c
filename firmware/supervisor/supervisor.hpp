// The BCU supervisor: monitors, modes, demand, protections and crew alerts. The core calls it stage by stage,
// handing each call the record of the stage before (supervisor/tick_records.hpp):
//   sense: check_wheel() (input monitors) -> modes: update_modes() (mode machine, autobrake, demand) -> ModeRecord
//   -> estimate: reference() (the guard on the core's v_hat) -> monitor: monitor_brakes() (decel and brake-gain
//   monitors, chain-test pulse) -> plan: plan_wheels() (protections, per-wheel mode and demand) -> control
//   -> command: valve_command() (servo model of the brake-chain monitor) -> report().
#ifndef BCU_SUPERVISOR_SUPERVISOR_HPP
#define BCU_SUPERVISOR_SUPERVISOR_HPP

#include <cstdint>

#include "common/bcu_io.hpp"
#include "common/mat2.hpp"
#include "common/real.hpp"
#include "config/bcu_params.hpp"
#include "supervisor/aircraft_inputs.hpp"
#include "supervisor/autobrake.hpp"
#include "supervisor/brake_gain_monitor.hpp"
#include "supervisor/chain_test_pulse.hpp"
#include "supervisor/decel_monitor.hpp"
#include "supervisor/mode_machine.hpp"
#include "supervisor/power_up_test.hpp"
#include "supervisor/protections.hpp"
#include "supervisor/supervisor_types.hpp"
#include "supervisor/tick_records.hpp"
#include "supervisor/wheel_monitor.hpp"

namespace bcu {

// The supervisor keeps no copy of the parameter set: the core passes its (validated) set to every call that
// reads it; configure() sets up the parts, which keep their own small records.
class Supervisor {
public:
    Supervisor() = default;
    // observer_phi: the grip observer's discretisation, checked by the power-up test.
    void configure(const BcuParams& p, bool params_ok, Real torque_max_Nm, const Mat2& observer_phi);

    // Sense: input monitors of wheel i.
    WheelCheck check_wheel(uint8_t wheel, const WheelSample& s, const BcuParams& p);
    // Modes and demand: crew and bus inputs validated (pedals, gross weight), overrun and power-up test, modes and
    // demand, on the speeds the input monitors validated.
    ModeRecord update_modes(const BcuInput& in, const WheelSpeeds& sensed, uint8_t wheels, const BcuParams& p);
    // Estimate: the reference speed for the slip, the guard on the speed estimate v_est_mps (collective skid).
    Real reference(Real v_est_mps, const WheelState wheel[kMaxWheels], const BcuParams& p);
    // Monitor: the inertial word judged against the estimate, the decel monitor (both rules) and the brake-gain
    // monitor on this tick's reference, the chain-test pulse's phase.
    BrakeMonitorRecord monitor_brakes(const SpeedRecord& speed, Real v_ref_mps, const WheelState wheel[kMaxWheels],
                                      const BcuParams& p);
    // Plan: protections, per-wheel mode and demand (the slips of the reference record), the yaw limit.
    void plan_wheels(const ReferenceRecord& ref, const WheelState wheel[kMaxWheels], WheelPlan plan[kMaxWheels],
                     const BcuParams& p);
    // Command: the valve command of wheel i from the controlled one (the chain-test dip applied), which also
    // drives the monitor's servo model for the next tick's brake-chain check.
    Real valve_command(uint8_t wheel, Real cmd_Pa, bool antiskid, const BcuParams& p);
    // A non-finite internal state was found and reset by the core.
    void report_non_finite() { unit_faults_ |= fault::kNonFinite; }
    void report(BcuOutput& out) const;

    // The speed estimate's anchors found the brakes `multiple` times stronger than the model
    // (core/brake_gain_adapt.cpp). Returns the brake-gain multiple the core's torque model is then to take.
    Real report_brake_gain_high(const Real multiple, const BcuParams& p) {
        decel_.raise_high(multiple, p);
        return brake_gain_ratio();
    }
    // The brakes now answer through the alternate path: every wheel's pressure checks re-arm
    // (hydraulic_selector.hpp); the brake-pressure limit of the active source.
    void change_path(const BcuParams& p);
    void set_source_limit_Nm(const Real torque_Nm) { source_limit_Nm_ = torque_Nm; }

private:
    Real brake_gain_ratio() const { return decel_.decel_high() ? decel_.high_gain() : 1.0f; }
    // No fault at all on this wheel: its grip moment can be trusted.
    bool wheel_antiskid_ok(uint8_t wheel) const;
    // Its speed reading is valid and its valve answers: slip control can run on it.
    bool wheel_slip_ok(uint8_t wheel) const;
    uint32_t wheel_faults(uint8_t wheel) const;
    bool partner_controlled(uint8_t wheel, BrakeMode unit_mode, const BcuParams& p) const;
    void plan_wheel(uint8_t i, BrakeMode unit_mode, const WheelState wheel[kMaxWheels], Real v_ref, Real slip,
                    const BcuParams& p, WheelPlan& out);
    void update_overrun(uint32_t last_tick_cycles, const BcuParams& p);
    void run_power_up_test(const BcuInput& in);
    void update_fastest_valid(const WheelSpeeds& sensed, const BcuParams& p);
    Real pedal_demand(const BcuInput& in, const BcuParams& p, Real (&pedal)[kMaxWheels]);
    void update_demand(const BcuInput& in, BrakeMode unit_mode, const BcuParams& p);
    void limit_yaw(const WheelState wheel[kMaxWheels], Real v_ref_mps, WheelPlan plan[kMaxWheels], const BcuParams& p);
    // Wheel i's entry of the decel monitor's inputs.
    DecelWheel decel_wheel(uint8_t i, const WheelState wheel[kMaxWheels], const BcuParams& p) const;
    void update_decel_monitor(Real v_ref_mps, bool all_pi, const WheelState wheel[kMaxWheels], const BcuParams& p);

    Real torque_max_Nm_{0.0f};   // set by configure()
    Real torque_alt_Nm_{0.0f};
    Real source_limit_Nm_{0.0f};    // the hydraulic source's pressure limit in torque (set every tick)
    uint8_t wheels_{0U};
    ModeMachine modes_{};
    BrakeGainMonitor gain_{};
    Autobrake autobrake_{};
    PowerUpTest bit_{};
    ReferenceGuard guard_{};
    ChainTestPulse chain_test_{};
    WheelMonitor monitor_[kMaxWheels]{};
    WheelProtection protect_[kMaxWheels]{};
    Real demand_Nm_[kMaxWheels]{};
    Real fastest_valid_mps_{0.0f};
    Real drag_over_mass_1_m_{0.0f};
    Real mass_kg_{0.0f};
    bool braking_{false};
    uint32_t unit_faults_{0U};
    uint32_t status_faults_{0U};    // not latched: weight / input validity this tick
    uint32_t overrun_run_{0U};
    uint32_t overruns_total_{0U};
    bool release_active_{false};
    uint8_t yaw_held_mask_{0U};       // wheels whose demand the yaw limit capped (last tick)
    Real cap_Nm_[kMaxWheels]{};       // each wheel's demand where something capped it below the crew's (last tick)
    bool autobrake_limited_{false};   // a wheel under antiskid held below its autobrake demand (last tick)
    uint32_t limited_ticks_{0U};
    DecelMonitor decel_{};
    AircraftInputs aircraft_{};
    AircraftMotion motion_{};
    Real pressure_Pa_[kMaxWheels]{};   // pressure the brakes get (checked reading, or the valve model)
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_SUPERVISOR_HPP
