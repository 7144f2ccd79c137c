// The BCU core: one tick (BcuParams::tick_s) for up to kMaxWheels braked wheels, from a plain input record to a
// plain output record. A tick is one pass (tick()), each stage handing the next one record
// (supervisor/tick_records.hpp): sense (speedometers, input monitors, grip moments) -> modes and demand
// (supervisor: inputs validated once) -> estimate (free-rolling wheels, aircraft speed, reference speed, slip) ->
// monitor (decel and brake-gain monitors, chain-test pulse) -> plan (protections, per-wheel mode and demand,
// brake-gain step, reference probe) -> control (setpoint, PI / NDI) -> command (valve commands and the output
// record, written in one place). It never sees the HAL; the application layer (app/) does the I/O.
#ifndef BCU_CORE_BCU_CORE_HPP
#define BCU_CORE_BCU_CORE_HPP

#include <cstdint>

#include "config/bcu_params.hpp"
#include "control/baseline_antiskid.hpp"
#include "control/baseline_reference.hpp"
#include "control/law_switch.hpp"
#include "common/bcu_io.hpp"
#include "estimation/aircraft_speed_estimator.hpp"
#include "estimation/grip_momentum.hpp"
#include "estimation/linear_tyre_anchor.hpp"
#include "estimation/grip_observer.hpp"
#include "estimation/reference_probe.hpp"
#include "sensing/wheel_speed_estimator.hpp"
#include "supervisor/hydraulic_selector.hpp"
#include "supervisor/slip_setpoint.hpp"
#include "supervisor/supervisor.hpp"

namespace bcu {

struct WheelChannel {
    WheelSpeedEstimator speedometer;
    GripObserver observer;
    GripMomentum momentum;
    LawSwitch control;
    BaselineAntiskid baseline;          // the incumbent law, when p.law_select selects it ...
    BaselineReference baseline_ref;     // ... and its velocity reference
    SlipSetpoint setpoint;
    bool observer_started;    // the ESO has been initialised on a speed reading
    Real grip_peak_Nm;        // largest grip moment recently transmitted (decaying), from the fit peak at onset
    Real grip_seen_Nm;        // the same, from zero at onset: what this wheel has shown itself
    bool probing;             // released by the reference probe this tick
    bool demand_met;          // last tick's command was its whole regulated autobrake demand (the slip loop not limiting)
    Real probe_resume_Nm;     // torque to resume from when the probe ends
    Real resume_lead_Nm;      // valve lead added to the command on the next slip-control tick (a probe's end)
    Real torque_cmd_Nm;
    Real torque_applied_Nm;   // measured pressure x the torque model's brake gain (BcuCore::torque_per_pa_)
    Real slip_hat;            // eq. 45 of the last control stage (ReferenceRecord: computed once a tick)
    Real lambda_c;
    Real omega_rad_s;         // validated by the supervisor's input monitor: its one store (WheelSpeeds hands it on)
    ActiveLaw law;
    WheelMode mode;

    // Every per-run value (the parts keep their own state, reset by their configure()): a power-up leaves nothing
    // of the stop before. A campaign worker runs many stops in one process, and a grip_seen_Nm left from the
    // last one changed the next landing's free-rolling test before its brakes came on.
    void reset_run() {
        observer_started = false;
        grip_peak_Nm = 0.0f;
        grip_seen_Nm = 0.0f;
        probing = false;
        demand_met = false;
        probe_resume_Nm = 0.0f;
        resume_lead_Nm = 0.0f;
        torque_cmd_Nm = 0.0f;
        torque_applied_Nm = 0.0f;
        slip_hat = 0.0f;
        lambda_c = 0.0f;
        omega_rad_s = 0.0f;
        law = ActiveLaw::kOff;
        mode = WheelMode::kOff;
    }
};

// The tuning values used here are entries of the parameter table (config/param_table.hpp), read from p_:
// - the momentum balance of a wheel is trusted below skid_slip, its trusted value filtered over grip_trust_tau_s;
// - a wheel counts as free rolling when its grip moment and brake torque are both below free_grip_share of the
//   largest grip it has recently transmitted (on every curve the slip is then well below the peak), and that
//   largest grip decays with grip_peak_tau_s (the friction level changes along the runway);
// - a probed wheel resumes at probe_resume_share of the torque it had (the servo-valve lag would otherwise carry
//   the slip past the peak on re-application).
//
class BcuCore {
public:
    BcuCore() = default;
    // Returns false (and runs with default_params()) when p fails params_valid().
    bool configure(const BcuParams& p) { return configure(p, p.tick_budget_cycles); }
    // The same with the tick-overrun budget of the board in place of p's (a board knows its own clock).
    bool configure(const BcuParams& p, uint32_t tick_budget_cycles);
    void tick(const BcuInput& in, BcuOutput& out);
    const BcuParams& params() const { return p_; }

private:
    // Speedometers, input monitors, ESO and momentum balance of every wheel (grip moments into psi_wheel_Nm_).
    WheelSpeeds sense_wheels(const BcuInput& in);
    void start_braking(const ModeRecord& modes);
    Real free_wheel_speed_mps() const;
    Real grip_sum_Nm() const;         // of psi_wheel_Nm_ over the wheels of trusted_now_
    bool probe_wanted(Real v_ref_mps) const;
    bool wheel_free(uint8_t i) const;
    void apply_probe(Real v_ref_mps, bool autobrake_regulating, WheelPlan (&plan)[kMaxWheels]);
    void estimate_speed(const ModeRecord& modes, Real sum_psi_Nm);
    // band_share: the share of the setpoint's hysteresis band at this speed (control()).
    void control_wheel(uint8_t i, const WheelPlan& plan, Real v_ref_mps, Real band_share);
    void control_baseline(WheelChannel& w, const WheelPlan& plan, bool engaging);
    void update_baseline_references(Real mass_kg);
    // The stages of a tick after sense_wheels() and the supervisor's modes (see tick()).
    SpeedRecord estimate(const ModeRecord& modes);
    WheelState wheel_state(uint8_t i) const;
    ReferenceRecord reference(Real v_hat_mps, const WheelState (&state)[kMaxWheels]);
    Real slip_of(uint8_t i, Real v_div_mps) const;
    LinearTyreWheel linear_wheel(uint8_t i, uint8_t gear_wheels) const;
    void plan(const ModeRecord& modes, const ReferenceRecord& ref, const BrakeMonitorRecord& monitors,
              const WheelState (&state)[kMaxWheels], WheelPlan (&plan)[kMaxWheels]);
    void control(const WheelPlan (&plan)[kMaxWheels], const ReferenceRecord& ref);
    // The one writer of BcuOutput: valve commands (through the supervisor's chain-test pulse and valve model),
    // the diagnostics, then the supervisor's report.
    void command(BcuOutput& out);
    // Once the supervisor's brakes-too-strong rule has latched a brake-gain multiple: the torque model takes it
    // (core/brake_gain_adapt.cpp).
    void adapt_brake_gain(const BrakeMonitorRecord& monitors);

    BcuParams p_{};
    WheelChannel wheel_[kMaxWheels]{};
    AircraftSpeedEstimator speed_{};
    ReferenceProbe probe_{};
    Supervisor supervisor_{};
    HydraulicSelector hydraulics_{};
    uint8_t n_wheels_{0U};
    bool braking_{false};
    Real torque_max_Nm_{0.0f};
    // The torque model's brake gain [Nm/Pa]: converts every measured pressure into a brake torque and every
    // torque command into a pressure, so the grip moments, the speed estimate (eq. 43) and the slip loop's gain
    // (eqs. 23, 27: torque per unit slip, which reaches the wheel through this gain) all see the brake the unit has.
    Real torque_per_pa_{0.0f};
    Real gain_ratio_{1.0f};   // torque_per_pa_ over the nominal gain
    WheelPlan plan_[kMaxWheels]{};     // this tick's plan (rewritten whole by the plan stage every tick)
    uint32_t path_settle_ticks_{0U};   // ticks of the hydraulic transfer left after a changeover
    Real held_grip_Nm_{0.0f};          // eq. 43's grip sum, held through that transfer
    bool gain_suspected_{false};   // the wheels' window asked for an anchor since the last brake-gain step
    Real grip_peak_decay_{1.0f};   // set by configure()
    Real spinup_max_Nm_{0.0f};     // J a / r of free_spinup_max_mps2: set by configure()
    bool free_rolling_[kMaxWheels]{};
    Real ground_speed_mps_{0.0f};   // v_hat taken out of the nominal-radius units (the reported speed)
    uint8_t trusted_mask_{0U};     // wheels whose grip moment fed the speed estimate last tick
    // This tick's trusted wheels, from the modes record: the wheel faults and the brake-gain monitor change only in
    // the sense and monitor stages, so free rolling, the grip sum and the estimate agree.
    uint8_t trusted_now_{0U};
    Real psi_wheel_Nm_[kMaxWheels]{};   // each wheel's momentum-balance grip moment this tick
};

}  // namespace bcu

#endif  // BCU_CORE_BCU_CORE_HPP
