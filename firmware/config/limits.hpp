// The one home of the firmware's fixed bounds: the clamps a module puts on what it is configured with or computes,
// so that no input, however wrong, can make its state overflow, divide by zero or leave the physical range. They
// are not tuning values (those are the entries of the parameter table, config/param_table.hpp) and they are wider
// than the table's ranges, which params_valid() checks: a module configured from a valid set never meets them.
// Where a bound IS a table range, it is taken from the table (param_min / param_max below), so the two cannot
// drift apart. Every name carries its unit; the comment says why the bound is where it is.
// The float-literal gate (tools/gates/count_float_constants.sh) holds the firmware .cpp files to the allow-list
// 0, 1, 0.5, 2 and a handful of mathematical coefficients: every other constant is named here or in the table.
#ifndef BCU_CONFIG_LIMITS_HPP
#define BCU_CONFIG_LIMITS_HPP

#include "common/real.hpp"
#include "config/bcu_params.hpp"
#include "config/param_table.hpp"

namespace bcu {
namespace limits {

// The table's range of a Real field, at compile time (every bound below that uses them is a constexpr).
constexpr Real param_bound(const Real BcuParams::*const field, const bool upper) {
    Real v = 0.0f;
    for (const ParamEntry& e : kParamTable) {
        v = (e.real == field) ? (upper ? e.max_value : e.min_value) : v;
    }
    return v;
}
constexpr Real param_min(const Real BcuParams::*const field) { return param_bound(field, false); }
constexpr Real param_max(const Real BcuParams::*const field) { return param_bound(field, true); }

// ---- Time. A module's tick is held to [0.1 ms, 100 ms]: it divides by it and discretises with it (the table
// holds the tick to 6.8..7.8 ms).
constexpr Real kTickMin_s = 1.0e-4f;
constexpr Real kTickMax_s = 0.1f;
// A first-order filter's time constant is held above a tenth of a millisecond (it is divided by) ...
constexpr Real kTimeConstantMin_s = 1.0e-4f;
// ... and below 10 s (a slower filter never settles within a stop; the table's taus are at most 1.4 s).
constexpr Real kTimeConstantMax_s = 10.0f;
// The NDI transition's tau (eq. 37 ramp) may be longer: up to 100 s is still a finite Pade step.
constexpr Real kNdiTransitionTauMax_s = 100.0f;
// Elapsed-time counters saturate at ~2.8 h: far past every timeout they are compared with, and exact in float32
// for the 7 ms increments that matter (no counter wraps into a false timeout).
constexpr Real kTimerMax_s = 1.0e4f;
// Time since the NDI law engaged: its ramp term saturates the command long before this.
constexpr Real kNdiElapsedMax_s = 10.0f;
// The baseline law's creep clock: no creep phase of the incumbent law lasts longer.
constexpr Real kBaselineCreepClockMax_s = 30.0f;
// The reference probe's times (first probe, period): a stop lasts well under 100 s; the shortest period is
// 0.1 s, a little more than one release and spin-up.
constexpr Real kProbeTimeMax_s = 100.0f;
constexpr Real kProbePeriodMin_s = 0.1f;
// A settling time after a probe's end: the table's range of probe_settle_s.
constexpr Real kSettleMax_s = param_max(&BcuParams::probe_settle_s);
// The landing window of the speed estimate, and its anchor-window clock: a minute covers any landing roll.
constexpr Real kLandingWindowMax_s = 60.0f;

// ---- Geometry and mass. Rolling radius: 0.1 .. 2 m covers every aircraft tyre (the table: 0.5 .. 0.56 m).
constexpr Real kRadiusMin_m = 0.1f;
constexpr Real kRadiusMax_m = 2.0f;
// Wheel inertia: 0.1 .. 1e4 kg m^2 (the table: 1 .. 100), a divisor of the observer and the PI gains.
constexpr Real kInertiaMin_kgm2 = 0.1f;
constexpr Real kInertiaMax_kgm2 = 1.0e4f;
// Aircraft mass where it scales a torque or a drag: 100 kg .. 1000 t (the bus weight is range-checked upstream).
constexpr Real kMassMin_kg = 100.0f;
constexpr Real kMassMax_kg = 1.0e6f;
// Aircraft mass where it only guards a division (the monitors' expected deceleration): at least a tonne.
constexpr Real kMassDivisorMin_kg = 1000.0f;

// ---- Speeds. The speedometer's plausibility ceiling is configured within 1 .. 1e4 rad/s ...
constexpr Real kWheelSpeedCeilingMax_rad_s = 10000.0f;
// ... and a wheel speed entering an observer or a momentum balance is held to 1000 rad/s (550 m/s at r).
constexpr Real kWheelSpeedMax_rad_s = 1000.0f;
// The estimator's lowest speed for the slip (eq. 45): 0.1 .. 10 m/s.
constexpr Real kSpeedFloorMin_mps = 0.1f;
constexpr Real kSpeedFloorMax_mps = 10.0f;

// ---- Torques, pressures and gains. One brake's torque: 1 MNm is ten times the largest carbon brake's.
constexpr Real kTorqueMax_Nm = 1.0e6f;
// A grip moment's bound in the momentum balance (1e7 Nm: no wheel transmits that).
constexpr Real kGripLimitMax_Nm = 1.0e7f;
// |Psi| / J bound of the grip observer: ~10x the peak grip moment for the table's J.
constexpr Real kGripOverInertiaMax_1_s2 = 1.0e4f;
// The PI law's gains (eqs. 23, 24): Gamma_0 up to 1e9 Nm, its slope Gamma_1 up to 1e10 Nm per unit slip (the
// table's are ~1e5): finite products with any slip.
constexpr Real kSlipGainMax_Nm = 1.0e9f;
constexpr Real kSlipGainSlopeMax_Nm = 1.0e10f;
// The PI law's integral rate alpha (eq. 27): 0.1 .. 1000 1/s (the table's is tens), a finite integrator step.
constexpr Real kPiAlphaMin_1_s = 0.1f;
constexpr Real kPiAlphaMax_1_s = 1000.0f;
// The grip scale on the PI gain (eq. 24): at most 4 times the fit curve's peak grip.
constexpr Real kGripScaleMax = 4.0f;
// The NDI law (eqs. 33-39): its gain Gamma [Nm/m] and the dump's deceleration bound.
constexpr Real kNdiGammaMax_Nm_per_m = 1.0e6f;
constexpr Real kNdiDumpDecelMax_mps2 = 1.0e4f;
// The NDI's dump slip: the table's range of ndi_dump_slip.
constexpr Real kNdiDumpSlipMin = param_min(&BcuParams::ndi_dump_slip);
// dt / tau of the NDI's Pade step (eq. 37 transition): beyond 4 the (2,2) approximant turns negative.
constexpr Real kPadeStepMax = 4.0f;
// The brake-chain monitor's valve model (eq. 11): its natural frequency and damping, wide of the table's ranges.
constexpr Real kServoOmegaMax_rad_s = 500.0f;
constexpr Real kServoZetaMin = 0.05f;
constexpr Real kServoZetaMax = 5.0f;
// ... its modelled pressure rate and its filtered residual: no valve moves 1e10 Pa/s or errs by 1e8 Pa.
constexpr Real kPressureRateMax_Pa_s = 1.0e10f;
constexpr Real kPressureResidualMax_Pa = 1.0e8f;

// ---- Decelerations. What the decel monitor filters (achieved, expected, the wheels'): +-100 m/s^2, ten g.
constexpr Real kDecelFilteredMax_mps2 = 100.0f;
// Drag deceleration the monitor subtracts: 10 m/s^2 is far above any airframe's drag at braking speeds.
constexpr Real kDragDecelMax_mps2 = 10.0f;
// The reference guard's deceleration cap: the table's range of ref_decel_max_mps2 (1 .. 20 m/s^2).
constexpr Real kRefDecelMin_mps2 = param_min(&BcuParams::ref_decel_max_mps2);
constexpr Real kRefDecelMax_mps2 = param_max(&BcuParams::ref_decel_max_mps2);
// Eq. 46 result bound: k_d/m of an A320 is ~1e-4 1/m; 2e-3 would be 10 m/s^2 of drag at 70 m/s.
constexpr Real kDragOverMassMax_1_m = 2.0e-3f;
// Sum of grip moments bound: 4 wheels x 400 kNm.
constexpr Real kGripSumMax_Nm = 1.6e6f;
// Largest deceleration friction and drag can produce: mu = 1.2 on every wheel plus ~0.5 g of drag and margin.
constexpr Real kAircraftDecelMax_mps2 = 1.7f * kGravity_mps2;

// ---- Ratios and shares of the estimators and monitors.
// The slip setpoint's bounds: its floor is the table's floor of setpoint_min; the setpoint's shares and ratios
// (back-off, ceiling, resume target, onset back-off) keep at least a tenth; the hysteresis band is the table's
// range of hysteresis_slip; the step-up ratio the table's range of setpoint_step_up_ratio.
constexpr Real kSetpointFloorMin = param_min(&BcuParams::setpoint_min);
constexpr Real kSetpointShareMin = 0.1f;
constexpr Real kHysteresisMax = param_max(&BcuParams::hysteresis_slip);
constexpr Real kStepUpRatioMax = param_max(&BcuParams::setpoint_step_up_ratio);
// One anchor's grip-scale step, and the brake-gain monitor's partner ratio: a factor of ten either way at most.
constexpr Real kRatioStepMin = 0.1f;
constexpr Real kRatioStepMax = 10.0f;
// Brakes too strong with the inertial word: once a multiple is latched, a measured ratio this share above it
// raises it (the tyre-force balance is a measurement; 10 % is above the healthy spread of the bus weight).
constexpr Real kGainRefineShare = 0.1f;
// The anchors' radius share (load transfer): 5 % of r is more than any tyre's deflection.
constexpr Real kRadiusShareMax = 0.05f;

// ---- Counts. A count parameter must be a whole number a float32 holds exactly: below 2^24.
constexpr Real kExactCountMax = 16777216.0f;

}  // namespace limits
}  // namespace bcu

#endif  // BCU_CONFIG_LIMITS_HPP
