#include "supervisor/supervisor.hpp"

#include "supervisor/yaw_limit.hpp"

namespace bcu {

namespace {
uint32_t min_u32(const uint32_t a, const uint32_t b) { return (a < b) ? a : b; }

// The "cap" of a wheel whose demand nothing capped: above any command the torque limit allows.
constexpr Real kNoCapTorqueFactor = 2.0f;
}  // namespace

void Supervisor::configure(const BcuParams& p, const bool params_ok, const Real torque_max_Nm,
                           const Mat2& observer_phi) {
    torque_max_Nm_ = torque_max_Nm;
    torque_alt_Nm_ = clamp(p.alternate_pressure_max_Pa, 0.0f, p.pressure_max_Pa) * p.brake_gain_Nm_per_Pa;
    source_limit_Nm_ = torque_max_Nm;
    wheels_ = 0U;
    modes_.configure(ModeConfig{p.tick_s, p.spinup_detect_mps, p.touchdown_spinup_mps, p.touchdown_delay_s,
                                p.touchdown_ground_s, p.liftoff_delay_s, p.antiskid_cutout_mps, p.cutout_hyst_mps,
                                p.touchdown_spinup_alone_s, p.liftoff_min_mps, p.spinup_settle_s, p.contact_tau_s,
                                p.contact_tol_mps, p.contact_decel_min_mps2, p.touchdown_seen_mps});
    autobrake_.configure(AutobrakeConfig{p.tick_s, p.autobrake_lo_mps2, p.autobrake_med_mps2, p.autobrake_lo_delay_s,
                                         p.autobrake_med_delay_s, p.autobrake_disarm_pedal_01, p.autobrake_jerk_mps3,
                                         p.autobrake_decel_kp, p.autobrake_decel_ki_1_s, p.autobrake_decel_filter_s});
    bit_.configure(PowerUpTestConfig{p.bit_test_ticks, p.bit_bad_samples, p.bit_rest_pressure_max_Pa});
    bit_.reset(params_ok, observer_phi);
    gain_.reset();
    aircraft_.reset();
    chain_test_.reset();
    mass_kg_ = p.gross_weight_default_kg;
    guard_.configure(ReferenceGuardConfig{p.tick_s, p.ref_decel_max_mps2, p.ref_hold_decel_mps2, p.ref_hold_decel_min_mps2,
                                          p.ref_trusted_tau_s});
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        monitor_[i].configure(p);
        protect_[i].reset();
        demand_Nm_[i] = 0.0f;
        cap_Nm_[i] = kNoCapTorqueFactor * torque_max_Nm_;
        pressure_Pa_[i] = 0.0f;
    }
    decel_.configure(p);
    fastest_valid_mps_ = 0.0f;
    yaw_held_mask_ = 0U;
    braking_ = false;
    unit_faults_ = 0U;
    status_faults_ = 0U;
    overrun_run_ = 0U;
    overruns_total_ = 0U;
    release_active_ = false;
    autobrake_limited_ = false;
    limited_ticks_ = 0U;
}

WheelCheck Supervisor::check_wheel(const uint8_t wheel, const WheelSample& s, const BcuParams& p) {
    if (wheel >= kMaxWheels) {
        return WheelCheck{0.0f, 0.0f, false};
    }
    const WheelCheck c = monitor_[wheel].check(s, guard_.speed_mps(), p);
    pressure_Pa_[wheel] = c.pressure_Pa;
    return c;
}

uint32_t Supervisor::wheel_faults(const uint8_t wheel) const {
    if (wheel >= kMaxWheels) {
        return 0U;
    }
    const uint32_t spin = protect_[wheel].no_spin_up() ? fault::kNoSpinUp : 0U;
    return monitor_[wheel].faults() | spin;
}

bool Supervisor::wheel_antiskid_ok(const uint8_t wheel) const {
    // A wheel whose brake gain was found low keeps slip control, but its grip moment (nominal gain) is not trusted.
    return (wheel_faults(wheel) == 0U) && !bit_set(gain_.low_mask(), wheel);
}

void Supervisor::change_path(const BcuParams& p) {
    for (WheelMonitor& m : monitor_) {
        m.change_path(p.hyd_changeover_blank_ticks);
    }
}

bool Supervisor::partner_controlled(const uint8_t wheel, const BrakeMode unit_mode, const BcuParams& p) const {
    // paired_control 1: a wheel with only a speed fault takes its partner's share without the alternate limit.
    const uint32_t f = wheel_faults(wheel);
    const bool speed_only = ((f & (WheelMonitor::kSpeedFaults | fault::kNoSpinUp)) != 0U) &&
                            ((f & (fault::kTransducer | fault::kBrakeChain)) == 0U);
    return (p.paired_control != 0U) && speed_only && (wheels_ == kMaxWheels) && (unit_mode == BrakeMode::kGround) &&
           wheel_slip_ok(static_cast<uint8_t>(wheel ^ 1U));
}

bool Supervisor::wheel_slip_ok(const uint8_t wheel) const {
    // A brake-chain disagreement with the transducer itself found faulty is explained by the transducer: the valve
    // answers and the monitor's valve model stands in for the pressure. Without it the valve is suspect.
    const uint32_t f = wheel_faults(wheel);
    const bool valve_suspect = ((f & fault::kBrakeChain) != 0U) && ((f & fault::kTransducer) == 0U);
    return ((f & (WheelMonitor::kSpeedFaults | fault::kNoSpinUp)) == 0U) && !valve_suspect;
}

Real Supervisor::reference(const Real v_est_mps, const WheelState wheel[kMaxWheels], const BcuParams& p) {
    // Collective skid: every valid braked wheel deep in slip against the estimator's own speed (not the guarded
    // reference, which the hold itself would keep high: no feedback from the guard into its trigger).
    const Real v_prev = max_of(finite_or(v_est_mps, 0.0f), p.speed_est_min_mps);
    uint8_t valid = 0U;
    uint8_t deep = 0U;
    for (uint8_t i = 0U; i < wheels_; ++i) {
        if (monitor_[i].speed_valid()) {
            ++valid;
            const Real slip = 1.0f - ((wheel[i].omega_rad_s * p.rolling_radius_m) / v_prev);
            deep = (slip > p.collective_skid_slip) ? static_cast<uint8_t>(deep + 1U) : deep;
        }
    }
    const bool collective = (modes_.mode() == BrakeMode::kGround) && (valid > 0U) && (deep == valid);
    return guard_.update(v_est_mps, fastest_valid_mps_, collective, braking_);
}

BrakeMonitorRecord Supervisor::monitor_brakes(const SpeedRecord& speed, const Real v_ref, const WheelState wheel[kMaxWheels],
                                              const BcuParams& p) {
    aircraft_.inertial.judge(speed.inertial_innovation_mps2, p);
    drag_over_mass_1_m_ = clamp(finite_or(speed.drag_over_mass_1_m, 0.0f), 0.0f, 1.0f);
    const Real r = p.rolling_radius_m;
    Real cmd_Nm[kMaxWheels]{};
    Real deficit_mps[kMaxWheels]{};
    uint8_t steady = 0U;
    uint8_t controlled = 0U;
    uint8_t at_cap = 0U;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        cmd_Nm[i] = wheel[i].torque_cmd_Nm;
        deficit_mps[i] = clamp(v_ref - (wheel[i].omega_rad_s * r), 0.0f, v_ref);
        // Only a healthy chain is judged: a transducer or valve fault changes the command for its own reasons.
        const bool healthy = (i < wheels_) && (wheel_faults(i) == 0U);
        steady = (healthy && wheel[i].steady) ? static_cast<uint8_t>(steady | (1U << i)) : steady;
        controlled = (healthy && wheel[i].controlled) ? static_cast<uint8_t>(controlled | (1U << i)) : controlled;
        // A cap binds where the wheel's command reached it: the slip controller no longer sets that command.
        at_cap = (cmd_Nm[i] >= (p.brake_gain_cap_share * cap_Nm_[i])) ? static_cast<uint8_t>(at_cap | (1U << i))
                                                                       : at_cap;
    }
    // Every wheel under the PI law with a healthy chain: the brakes-too-strong window may run.
    update_decel_monitor(v_ref, steady == static_cast<uint8_t>((1U << wheels_) - 1U), wheel, p);
    gain_.update(BrakeGainInputs{cmd_Nm, deficit_mps, steady, controlled, yaw_held_mask_, at_cap}, wheels_, p);
    chain_test_.update(braking_, v_ref, p);
    return BrakeMonitorRecord{decel_.high_suspect(), brake_gain_ratio()};
}

void Supervisor::plan_wheels(const ReferenceRecord& ref, const WheelState wheel[kMaxWheels], WheelPlan plan[kMaxWheels],
                             const BcuParams& p) {
    const BrakeMode unit_mode = modes_.mode();
    const Real v_ref = ref.v_ref_mps;
    release_active_ = false;
    bool limited = false;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        plan_wheel(i, unit_mode, wheel, v_ref, ref.slip[i], p, plan[i]);
        limited = limited || ((plan[i].mode == WheelMode::kAntiskid) &&
                              (wheel[i].torque_cmd_Nm < (p.autobrake_limited_share * demand_Nm_[i])));
    }
    limited_ticks_ = (limited && autobrake_.regulating()) ? min_u32(limited_ticks_ + 1U, 0xFFFFU) : 0U;
    autobrake_limited_ = limited_ticks_ >= p.autobrake_limited_ticks;
    limit_yaw(wheel, v_ref, plan, p);
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        cap_Nm_[i] = (plan[i].demand_Nm < demand_Nm_[i]) ? plan[i].demand_Nm : (kNoCapTorqueFactor * torque_max_Nm_);
    }
}

DecelWheel Supervisor::decel_wheel(const uint8_t i, const WheelState wheel[kMaxWheels], const BcuParams& p) const {
    const bool known = (monitor_[i].faults() & (fault::kTransducer | fault::kBrakeChain)) == 0U;
    return DecelWheel{wheel[i].omega_rad_s, pressure_Pa_[i] * p.brake_gain_Nm_per_Pa, monitor_[i].speed_valid(), known};
}

void Supervisor::update_decel_monitor(const Real v_ref_mps, const bool all_pi, const WheelState wheel[kMaxWheels],
                                      const BcuParams& p) {
    const BrakeMode m = modes_.mode();
    const Real drag_mps2 = drag_over_mass_1_m_ * v_ref_mps * v_ref_mps;
    // The word's deceleration less the reversers' share: what the tyres and eq. 43's drag must explain.
    const bool word_ok = motion_.inertial_usable && aircraft_.reverser.usable();
    const Real word_decel_mps2 = word_ok ? (-motion_.along_accel_mps2 - motion_.reverse_decel_mps2) : 0.0f;
    // Each wheel's entry built in place (no zero fill of the whole record first: it is on the tick's worst path).
    static_assert(kMaxWheels == 4U, "one entry per wheel below");
    const DecelInputs d{braking_ && ((m == BrakeMode::kGround) || (m == BrakeMode::kLowSpeed)), v_ref_mps, mass_kg_,
                        drag_mps2, all_pi, word_ok, word_decel_mps2, modes_.landed(), wheels_,
                        {decel_wheel(0U, wheel, p), decel_wheel(1U, wheel, p), decel_wheel(2U, wheel, p),
                         decel_wheel(3U, wheel, p)}};
    decel_.update(d, p);
    // A wheel that reads stopped with its brake released has lost its speed sensor (decel_monitor.hpp).
    for (uint8_t i = 0U; i < wheels_; ++i) {
        if (bit_set(decel_.silent_wheels(), i)) {
            monitor_[i].latch(fault::kSpeedLoss);
        }
    }
}

void Supervisor::limit_yaw(const WheelState wheel[kMaxWheels], const Real v_ref_mps, WheelPlan plan[kMaxWheels],
                           const BcuParams& p) {
    // Split friction: hold the side torque difference to what the pilot can hold (yaw_limit.hpp), metered wheels
    // included: a wheel without its speed follows its same-side partner (paired control), so holding its mirror to
    // it no longer holds the sides together (a speed fault on the dry side of a split runway yawed the aircraft 51-77
    // deg with the pilot on the centreline).
    yaw_held_mask_ = 0U;
    Real cmd[kMaxWheels]{};
    Real demand[kMaxWheels]{};
    bool eligible = (modes_.mode() == BrakeMode::kGround) || (modes_.mode() == BrakeMode::kLowSpeed);
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        cmd[i] = wheel[i].torque_cmd_Nm;
        demand[i] = plan[i].demand_Nm;
    }
    if (!eligible) {
        return;
    }
    static_cast<void>(limit_side_torque_difference(cmd, demand, wheels_,
                                                   yaw_torque_difference_max_Nm(p.yaw_diff_max_Nm, v_ref_mps)));
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        yaw_held_mask_ = (demand[i] < plan[i].demand_Nm) ? static_cast<uint8_t>(yaw_held_mask_ | (1U << i))
                                                          : yaw_held_mask_;
        plan[i].demand_Nm = demand[i];
    }
}

void Supervisor::plan_wheel(const uint8_t i, const BrakeMode unit_mode, const WheelState wheel[kMaxWheels],
                            const Real v_ref, const Real slip, const BcuParams& p, WheelPlan& out) {
    out.demand_Nm = demand_Nm_[i];
    if ((i >= wheels_) || (demand_Nm_[i] <= p.demand_min_Nm)) {
        out.mode = WheelMode::kOff;
        out.demand_Nm = 0.0f;
        static_cast<void>(protect_[i].update(ProtectionInputs{0.0f, -1.0f, 0.0f, v_ref, false, false, false}, p));
        return;
    }
    // Slip control needs only this wheel's speed and its valve: a transducer fault leaves it running (the observer
    // then takes the torque from the monitor's valve model), a speed fault or a suspect valve does not. The
    // protections stay armed below the cut-out: the open loop there is safe only as long as a wheel that spins
    // down (the estimate may still read a little low at the cut-out) is released.
    const bool slip_ok = wheel_slip_ok(i);
    const bool antiskid = ((unit_mode == BrakeMode::kGround) || (unit_mode == BrakeMode::kLowSpeed)) && slip_ok;
    const uint8_t partner = static_cast<uint8_t>(i ^ 1U);
    const bool partner_ok = (partner < wheels_) && monitor_[partner].speed_valid();
    const bool starved = wheel[i].torque_cmd_Nm < (p.starved_share * demand_Nm_[i]);
    const bool open_loop = unit_mode == BrakeMode::kLowSpeed;
    const bool release = protect_[i].update(ProtectionInputs{wheel[i].omega_rad_s,
        partner_ok ? wheel[partner].omega_rad_s : -1.0f, slip, v_ref, antiskid, starved, open_loop}, p);
    // Lateral symmetry: wheels are numbered left outer .. right outer, so the mirror of wheel i is
    // wheels - 1 - i. When the mirror wheel is metered, this wheel keeps antiskid but its demand is held to the
    // alternate limit and to the mirror's own command, so one failed wheel cannot yaw the aircraft.
    const uint8_t mirror = static_cast<uint8_t>((wheels_ - 1U) - i);
    const bool mirror_metered = (mirror != i) && !wheel_slip_ok(mirror);
    if (!slip_ok || (unit_mode == BrakeMode::kDegraded)) {
        out.mode = WheelMode::kMetered;
        out.demand_Nm = partner_controlled(i, unit_mode, p) ? demand_Nm_[i] : min_of(demand_Nm_[i], torque_alt_Nm_);
        // Paired-wheel control: a wheel without a speed reading takes paired_share of the command of its
        // same-side partner (same runway strip, same load), which antiskid keeps off the lock. Metered alone on a
        // wet runway it would lock and, its lateral grip gone, yaw the aircraft; at the partner's full torque, at
        // the friction peak, it would sit on the unstable side and creep into a lock.
        // Not via a partner held to a metered mirror (two diagonal wheels metered would wait on each other at 0).
        const uint8_t partner_mirror = static_cast<uint8_t>((wheels_ - 1U) - partner);
        if ((wheels_ == kMaxWheels) && (unit_mode == BrakeMode::kGround) && wheel_slip_ok(partner) &&
            wheel_slip_ok(partner_mirror)) {
            out.demand_Nm = min_of(out.demand_Nm, p.paired_share * wheel[partner].torque_cmd_Nm);
        }
    } else if (mirror_metered && (unit_mode == BrakeMode::kGround)) {
        out.mode = release ? WheelMode::kReleased : WheelMode::kAntiskid;
        const Real limit_Nm = partner_controlled(mirror, unit_mode, p) ? demand_Nm_[i] : torque_alt_Nm_;
        out.demand_Nm = min_of(min_of(demand_Nm_[i], limit_Nm), wheel[mirror].torque_cmd_Nm);
        release_active_ = release_active_ || release;
    } else if (unit_mode == BrakeMode::kLowSpeed) {
        out.mode = release ? WheelMode::kReleased : WheelMode::kOpenLoop;
        release_active_ = release_active_ || release;
    } else if (release) {
        out.mode = WheelMode::kReleased;
        release_active_ = true;
    } else {
        out.mode = WheelMode::kAntiskid;
    }
}

Real Supervisor::valve_command(const uint8_t wheel, const Real cmd_Pa, const bool antiskid, const BcuParams& p) {
    const Real valve_cmd_Pa = chain_test_.apply(cmd_Pa, antiskid, p);
    if (wheel < kMaxWheels) {
        monitor_[wheel].command_written(valve_cmd_Pa, p);
    }
    return valve_cmd_Pa;
}

void Supervisor::report(BcuOutput& out) const {
    uint32_t faults = unit_faults_ | status_faults_;
    uint32_t alerts = 0U;
    for (uint8_t i = 0U; (i < wheels_) && (i < kMaxWheels); ++i) {   // bound stated for the optimiser's checks
        const uint32_t wf = wheel_faults(i) | monitor_[i].report_only_faults();
        faults |= fault::wheel_bits(wf, i);
        alerts |= wheel_slip_ok(i) ? 0U : (alert::kAntiskidWheel0 << i);
        alerts |= ((wf & (WheelMonitor::kSpeedFaults | fault::kNoSpinUp)) != 0U) ? alert::kSensor : 0U;
        alerts |= ((wf & (fault::kTransducer | fault::kBrakeChain)) != 0U) ? alert::kBrakeChain : 0U;
    }
    alerts |= (modes_.mode() == BrakeMode::kDegraded) ? alert::kAntiskidSystem : 0U;
    alerts |= ((unit_faults_ & fault::kNoReference) != 0U) ? alert::kSensor : 0U;
    alerts |= ((unit_faults_ & fault::kBitFailed) != 0U) ? alert::kBitFail : 0U;
    alerts |= ((unit_faults_ & fault::kOverrun) != 0U) ? alert::kOverrun : 0U;
    faults |= decel_.decel_low() ? fault::kDecelLow : 0U;
    alerts |= decel_.decel_low() ? alert::kDecelLow : 0U;
    alerts |= decel_.decel_high() ? alert::kBrakeGainHigh : 0U;
    alerts |= (autobrake_.state() == AutobrakeState::kDisarmed) ? alert::kAutobrakeOff : 0U;
    alerts |= ((faults & (fault::kNonFinite | fault::kWeightInvalid | fault::kInputInvalid)) != 0U) ? alert::kAdvisory
                                                                                                  : 0U;
    alerts |= release_active_ ? alert::kReleaseActive : 0U;
    alerts |= autobrake_limited_ ? alert::kAutobrakeLimited : 0U;
    alerts |= aircraft_.alerts();
    faults |= (gain_.low_mask() != 0U) ? fault::kBrakeGainLow : 0U;
    alerts |= (gain_.low_mask() != 0U) ? alert::kBrakeChain : 0U;
    out.alerts = alerts;
    out.faults = faults;
    out.mode = static_cast<uint8_t>(modes_.mode());
    out.autobrake_state = static_cast<uint8_t>(autobrake_.state());
    out.v_ref_mps = guard_.speed_mps();
    out.overruns = overruns_total_;
    out.inertial_state = aircraft_.state();
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        out.wheel[i].faults = (i < wheels_) ? static_cast<uint8_t>(wheel_faults(i) | monitor_[i].report_only_faults()) : 0U;
    }
}

}  // namespace bcu
