// Every physical parameter of the plant simulator, in one place, each with its unit, value and reason.
// Sources: [paper] aircraft_braking_control_laws.md, [ds] data_sheet.md (section number given), [est] our estimate,
// [cal] calibrated here so that the peak-hold stopping distances match the paper's Table 1 (see friction).
#ifndef SIM_PLANT_AIRCRAFT_PARAMS_HPP
#define SIM_PLANT_AIRCRAFT_PARAMS_HPP

namespace sim {
namespace params {

constexpr double kGravity_mps2 = 9.80665;  // standard gravity
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- integration (step_plan.hpp, braked_wheel.cpp)
constexpr double kTick_s = 0.007;        // [paper] BCU sample time Ts (eq. 12 context)
constexpr int kWheelSubsteps = 14;       // wheel sub-step h = 7 ms / 14 = 0.5 ms, L-stable ROS2 (braked_wheel.cpp).
                                         // Fastest pole to resolve, r gamma / (J v) in the controlled region
                                         // (lambda >= 0.02, dry, 10 m/s): ~1.6e3 1/s -> h p ~ 0.8. The free-rolling
                                         // pole near lambda = 0 (5e3 1/s at 10 m/s, unbounded as v -> 0) is damped
                                         // correctly by L-stability. Error vs a 1 us RK4: < 4e-3 rad/s down to 2 m/s
                                         // (0.25 ms: 1.1e-3 rad/s at twice the cost; test_single_wheel.cpp)
constexpr int kAirframeSubsteps = 2;     // airframe RK4 step 3.5 ms; fastest airframe pole ~ 30 1/s (h*p ~ 0.1)
constexpr double kCreepSpeed_mps = 3.0;  // aircraft axle speed below which the wheel rolls kinematically and
                                         // passes T_b / r (capped by sliding grip): the slip force's stiffness
                                         // 4 F_z mu'(0) / (m v) ~ 500 / v 1/s would make the explicit 3.5 ms
                                         // airframe coupling unstable below ~2 m/s; 3 m/s << 10 m/s antiskid range
constexpr double kSlipSpeedFloor_mps = 0.1;  // eq. 4 denominator regularisation: lambda = (v - r w) / max(v, 0.1)

// ---------------------------------------------------------------- wheel, tyre and brake (one braked wheel)
constexpr double kWheelInertia_kgm2 = 40.0;    // [ds 2] J = 25-45 kg m^2 per main wheel (wheel + tyre + brake)
constexpr double kRollingRadius_m = 0.55;      // [ds 1] r of the paper's gamma fit; effective radius at static load
constexpr double kBrakeGain_NmPerPa = 4.5e-3;  // K_b: 90 kNm at 20 MPa. [ds 2] estimates 50-70 kNm, "must exceed
                                                 // the dry peak grip"; with the calibrated dry mu(v) (0.93 at 10 m/s)
                                                 // the peak grip reaches ~82 kNm (single wheel, 160 kN): a brake that
                                                 // cannot reach the peak would cap e% by capacity, not by control
constexpr double kTeethPerRev = 100.0;         // [paper] N = 100 (eq. 12)

// ---------------------------------------------------------------- servo-valve (eq. 11) and pressure limits
constexpr double kValveOmega0_rad_s = 30.0;         // [paper] eq. 11 natural frequency
constexpr double kValveDamping = 0.6;               // [paper] eq. 11 damping ratio
constexpr double kPressureMin_Pa = 0.0;             // return pressure; a brake cannot pull
constexpr double kPressureMax_Pa = 20.0e6;          // [ds 2] ~2900 psi normal circuit: 20 MPa
constexpr double kTransducerFullScale_Pa = 25.0e6;  // 12-bit transducer range 0..25 MPa (headroom over 20 MPa)
constexpr int kTransducerBits = 12;                 // 4096 codes, LSB = 25 MPa / 4095 = 6.1 kPa

// ---------------------------------------------------------------- hydraulic brake system (hydraulic_system.hpp)
// [bs N]: brake_system_anchors.md section N. The two supplies are taken at the servo valves' own 20 MPa limit
// (so a full normal supply behaves exactly as the one-path valve above).
constexpr double kNormalSupply_Pa = kPressureMax_Pa;     // [bs 2] green ~3000 psi; [ds 2] 20 MPa at the valves
constexpr double kAlternateSupply_Pa = kPressureMax_Pa;  // [bs 2] yellow, same nominal pressure as green
constexpr double kSupplyLossTau_s = 0.10;          // [est] a lost pump / burst line: supply pressure e^(-t/0.1 s)
constexpr double kSelectorTravel_s = 0.05;         // [bs 4] selector valves switch in 30-80 ms: full travel 50 ms
constexpr double kAutoSelectorOpen_Pa = 7.0e6;     // [est] automatic selector opens the alternate supply when the
constexpr double kAutoSelectorClose_Pa = 10.0e6;   // normal brake supply falls below 7 MPa, closes above 10 MPa
constexpr double kAccuPolytropic = 1.2;            // [bs 4] p V^n = const, n = 1..1.4: n 1.2 (applications take
                                                   // seconds, the gas exchanges some heat with the shell)
constexpr double kAccuPrecharge_Pa = 6.9e6;        // [est] 1000 psi gas precharge: the last fluid leaves at the
                                                   // accumulator-only brake limit
constexpr double kAccuOnlyLimit_Pa = 6.9e6;        // [bs 2] accumulator only: brake pressure limited to 1000 psi
constexpr double kBrakeCompliance_m3_per_Pa = 2.5e-12;  // [est] 2.5 cm^3 per MPa into one brake's piston set
                                                        // (17 cm^3 for a 6.9 MPa application of one brake)
constexpr double kAccuFullApplications = 7.0;      // [bs 2] about 7 full applications (4 brakes at 6.9 MPa each)
// [bs 4] sized for 7 applications: the fluid stored between precharge and the full supply,
// V0 (1 - (p0 / p_s)^(1/n)), equals 7 x 4 brakes x C x 6.9 MPa (483 cm^3) -> gas volume V0 = 0.821 l.
constexpr double kAccuApplication_m3 = 4.0 * kBrakeCompliance_m3_per_Pa * kAccuOnlyLimit_Pa;

// ---------------------------------------------------------------- single wheel (quarter-aircraft) model
constexpr double kSingleWheelDrag_Ns2pm2 = 1.75;  // k_d: a quarter of the aircraft's ~7 N s^2/m^2 [ds 2]
constexpr double kSingleWheelMass_kg = 16310.0;   // default m of eq. 1 when PlantConfig::mass_kg is 0: F_z = 160 kN,
                                                  // the load of the paper's gamma fit (eq. 24)

// ---------------------------------------------------------------- friction (Burckhardt, see friction.cpp)
constexpr double kFrictionRefSpeed_mps = 70.0;    // speed at which the dry curve is the nominal (gamma-fit) curve: the
                                                  // paper's brake-onset speed v1 = 70 m/s
constexpr double kFrictionSpeedFloor_mps = 10.0;  // speed dependence frozen below 10 m/s (antiskid cut-out range)
// Dry: c1, c2, c3 from [ds 1]; gives lambda_opt ~ 0.10, mu_max ~ 0.41, gamma0 ~ 1.11e6, gamma1 ~ 1.49e7 Nm at
// r = 0.55 m, Fz = 160 kN (eq. 24). Speed dependence exp(c4 (v_ref - v)) (Burckhardt's e^(-c4 v), [ds 3]).
constexpr double kDryC1 = 0.42;
constexpr double kDryC2 = 62.0;
constexpr double kDryC3 = 0.05;
constexpr double kDryC4_s_per_m = 0.0135;  // [cal] 535 m peak-hold dry stop 70->10 m/s;
                                           // mu_max 0.41 @ 70 m/s, 0.62 @ 40, 0.93 @ 10
// Car curves [ds 3] scaled to an aircraft tyre at ~200 psi: the adhesion term's slip axis by the dry peak-slip
// ratio 0.10 / 0.17 (car dry asphalt 1.2801/23.99/0.52 peaks at lambda = 0.17); the sliding term is kept.
constexpr double kCarToAircraftSlipScale = 0.10 / 0.17;
// Wet shape: car wet asphalt 0.857 / 33.82 / 0.347 [ds 3], slip-scaled, normalised to peak 1 and multiplied by the
// CS 25.109(c)(1) mu_max(V) polynomial (200 psi) [ds 3]: lambda_opt 0.086, mu(1) = 0.62 mu_max ("moderate slope
// above the peak", paper section 5.1); mu_max 0.18 at 70 m/s, 0.32 at 40 m/s, 0.57 at 10 m/s.
constexpr double kWetC1 = 0.857;
constexpr double kWetC2 = 33.82;
constexpr double kWetC3 = 0.347;
constexpr double kVeryWetFactor = 0.66;  // [cal] very wet = 0.66 x certification wet mu_max: the 1000 m dry(220 m)
                                         // ->very-wet stop; ~ 40 % longer stops than wet, as [ds 3] SAFO 15009
// Snow: car snow 0.1946 / 94.13 / 0.0646 [ds 3] slip-scaled, peak scaled to 0.15 (airplane braking coefficient
// "medium", compacted snow [est]); no speed dependence (no hydrodynamic film). lambda_opt 0.039.
constexpr double kSnowC1 = 0.1946;
constexpr double kSnowC2 = 94.13;
constexpr double kSnowC3 = 0.0646;
constexpr double kSnowPeakMu = 0.15;
// Ice: car ice 0.05 / 306.4 / 0 [ds 3] slip-scaled; c3 = 0.01 [est] added so that a locked wheel loses grip and
// the curve has a peak (lambda_opt ~ 0.015, mu_max ~ 0.050, airplane braking coefficient "poor").
constexpr double kIceC1 = 0.05;
constexpr double kIceC2 = 306.4;
constexpr double kIceC3 = 0.01;

// ---------------------------------------------------------------- A320-class airframe
constexpr double kDesignMass_kg = 64500.0;  // [ds 2] max landing mass class; gear springs are sized at this mass
constexpr double kIxx_kgm2 = 0.96e6;        // [ds 2] roll inertia (JSBSim A320)
constexpr double kIyy_kgm2 = 2.5e6;         // [ds 2] pitch inertia (JSBSim A320)
constexpr double kIzz_kgm2 = 1.9e6;         // [ds 2] yaw inertia (JSBSim A320)
constexpr double kCgHeight_m = 3.2;         // [ds 2] CG height 3.0-3.4 m at static load, design mass
constexpr double kDrag_Ns2pm2 = 7.0;        // [ds 2] ground-roll k_d 6-8 N s^2/m^2: 34 kN at 70 m/s
constexpr double kLift_Ns2pm2 = 5.0;        // [est] spoilers out: C_L ~ 0.07 on S = 122.6 m^2 -> 24.5 kN at 70 m/s
constexpr double kNoseRollingResistance = 0.015;  // [est] unbraked radial aircraft tyre rolling resistance
// Thrust: PlantConfig::thrust_N as given (0 by default, through the CG). The Table 1 calibration uses 0; a realistic
// idle on the ground roll is ~ 2 x 2 kN [est], which lengthens the dry peak-hold stop by ~1.5 %.

// Gear geometry (body axes: x forward of CG, y to the right).
constexpr double kNoseGearX_m = 11.2;            // [ds 2] nose gear ahead of CG (JSBSim A320)
constexpr double kMainGearX_m = -1.3;            // [ds 2] mains aft of CG -> 1.3 / 12.5 = 10.4 % static nose load
constexpr double kMainGearY_m = 7.59 / 2.0;      // [ds 2] main track 7.59 m
constexpr double kMainAxleHalfSpacing_m = 0.46;  // [est] twin wheels ~0.92 m apart on each main axle

// Tyres (linear vertical springs, no tension).
constexpr double kMainTyreStiffness_Npm = 2.0e6;  // [ds 2] 1.5-2.5 MN/m per main tyre (46x17R20)
constexpr double kNoseTyreStiffness_Npm = 1.2e6;  // [est] per nose tyre (30x8.8R15, smaller than the main tyre)
constexpr int kMainTyresPerGear = 2;
constexpr int kNoseTyres = 2;                       // lumped as one unbraked wheel
constexpr double kRadiusPerDeflection = 1.0 / 3.0;  // [est] radial tyre: effective radius drops ~1/3 of deflection

// Shock absorbers: polytropic air spring F = F_pre (L / (L - s))^n sized so that at the design mass the static stroke
// is s_st and the local stiffness n F / (L - s) equals the data-sheet linear stiffness; linear damping.
constexpr double kPolytropicExponent = 1.25;        // [est] dynamic polytropic range 1.1-1.4; 1.25 = x * sqrt(sqrt(x))
constexpr double kMainStrutStiffness_Npm = 0.94e6;  // [ds 2] JSBSim A320 main strut k (per gear)
constexpr double kMainStrutDamping_Nspm = 0.24e6;   // [ds 2] JSBSim A320 main strut c
constexpr double kMainStaticStroke_m = 0.25;        // [est] about half of a ~0.47 m main stroke
constexpr double kMainMaxStroke_m = 0.47;           // [est] bottoming stroke
constexpr double kNoseStrutStiffness_Npm = 0.49e6;  // [ds 2] JSBSim A320 nose strut k
constexpr double kNoseStrutDamping_Nspm = 0.15e6;   // [ds 2] JSBSim A320 nose strut c
constexpr double kNoseStaticStroke_m = 0.20;        // [est] about half of a ~0.4 m nose stroke
constexpr double kNoseMaxStroke_m = 0.40;           // [est]

// Lateral tyre force: F_y = -C * alpha * F_z, limited with F_x by the friction circle.
constexpr double kCorneringPerLoad_per_rad = 6.0;  // [est] cornering stiffness ~6 F_z per rad for aircraft tyres
constexpr double kLateralSpeedFloor_mps = 1.0;     // slip-angle regularisation alpha = v_y / max(|v_x|, 1)

// ---------------------------------------------------------------- landing (touchdown_model.cpp, pilot_model.cpp)
constexpr double kAirDensity_kgpm3 = 1.225;       // ISA sea level
constexpr double kWingSpan_m = 34.1;              // [ds 2 class] A320 span
constexpr double kOswald = 0.8;                   // [est] span efficiency, flaps full, in ground effect
constexpr double kZeroLiftPitch_rad = -12.0 * kPi / 180.0;  // [est] flaps full: C_L0 ~ 1.2 at C_L_alpha ~ 5.7/rad
constexpr double kCleanDragShare = 0.7;           // [est] share of the ground-roll k_d without ground spoilers
constexpr double kTouchdownLead_s = 0.3;          // the run starts this long (at the sink rate) before main contact
constexpr double kWowStroke_m = 0.02;             // [est] proximity sensor target: main strut stroke for "on ground"
constexpr double kSpoilerDelay_s = 0.2;           // [est] ground spoilers start after both mains are on ground
constexpr double kSpoilerWheelSpeed_mps = 37.0;   // 72 kt: A320 ground-spoiler wheel-speed condition
constexpr double kSpoilerDeploy_s = 1.0;          // [est] ... and are fully out this long after (A320: 1-2 s)
constexpr double kDerotationDelay_s = 1.0;        // [est] pilot starts lowering the nose after main contact
constexpr double kDerotationRate_rad_s = 2.0 * kPi / 180.0;  // [est] 2 deg/s nose-down attitude schedule
constexpr double kElevatorOmega_rad_s = 3.0;      // [est] pitch-attitude hold bandwidth of pilot + elevator
constexpr double kElevatorDamping = 0.8;
constexpr double kElevatorFade_s = 1.0;           // elevator released this long after nose-gear contact
constexpr double kReverseDelay_s = 1.5;           // [est] reverse selected at touchdown, deployed and spooling
constexpr double kReverseSpool_s = 2.0;           // [est] idle to the selected reverse thrust
constexpr double kReverseStow_mps = 36.0;         // 70 kt: reverse back to idle (A320 SOP)
constexpr double kRudderYaw_Nm_per_rad_mps2 = 230.0;  // [est] N = k u^2 delta_r: C_n_dr 0.09/rad x 0.5 rho S b
constexpr double kRudderMax_rad = 25.0 * kPi / 180.0;
constexpr double kFinYaw_Nm_per_rad_mps2 = 256.0;  // [est] weathervane N = k u^2 beta: C_n_beta 0.1/rad x 0.5 rho S b
constexpr double kNoseSteerMax_rad = 6.0 * kPi / 180.0;  // A320 pedal steering authority (the tiller is not used)

}  // namespace params
}  // namespace sim

#endif  // SIM_PLANT_AIRCRAFT_PARAMS_HPP
