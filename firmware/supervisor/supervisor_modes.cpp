// The supervisor's modes-and-demand stage (supervisor.hpp): the tick-overrun monitor, the power-up test, the
// crew and bus inputs validated once (pedals, gross weight), the unit's modes, the autobrake and each wheel's
// demand, handed on as one ModeRecord (tick_records.hpp).
#include "supervisor/supervisor.hpp"

namespace bcu {

namespace {
Real pedal_checked(const Real x, const Real tolerance, bool& invalid) {
    const bool ok = is_finite(x) && (x >= -tolerance) && (x <= (1.0f + tolerance));
    invalid = invalid || !ok;
    return ok ? clamp(x, 0.0f, 1.0f) : 0.0f;
}

bool brakes_allowed(const BrakeMode m) {
    return (m == BrakeMode::kGround) || (m == BrakeMode::kLowSpeed) || (m == BrakeMode::kDegraded);
}
}  // namespace

void Supervisor::update_overrun(const uint32_t last_tick_cycles, const BcuParams& p) {
    const bool over = last_tick_cycles > p.tick_budget_cycles;
    if (over) {
        overruns_total_ = (overruns_total_ < 0xFFFFFFFFU) ? (overruns_total_ + 1U) : overruns_total_;
        overrun_run_ = (overrun_run_ < 0xFFFFU) ? (overrun_run_ + 1U) : overrun_run_;
    } else {
        overrun_run_ = 0U;
    }
    if (overrun_run_ > p.overrun_run_max) {
        unit_faults_ |= fault::kOverrun;
    }
}

void Supervisor::run_power_up_test(const BcuInput& in) {
    // Power-up test: the valves are held at zero while it runs (mode kPowerUpTest).
    if (!bit_.done()) {
        Real pressures[kMaxWheels]{};
        for (uint8_t i = 0U; i < kMaxWheels; ++i) {
            pressures[i] = in.wheel[i].pressure_Pa;
        }
        bit_.update(pressures, wheels_);
        if (bit_.done()) {
            unit_faults_ |= bit_.unit_failed() ? fault::kBitFailed : 0U;
            for (uint8_t i = 0U; i < wheels_; ++i) {
                if ((bit_.transducer_failed() & (1U << i)) != 0U) {
                    monitor_[i].latch(fault::kTransducer);
                }
            }
        }
    }
}

void Supervisor::update_fastest_valid(const WheelSpeeds& sensed, const BcuParams& p) {
    // No wheel speed left to build a reference from: the whole unit reverts.
    uint8_t valid = 0U;
    Real fastest_rad_s = 0.0f;
    for (uint8_t i = 0U; i < wheels_; ++i) {
        if (monitor_[i].speed_valid()) {
            ++valid;
            fastest_rad_s = max_of(fastest_rad_s, sensed.omega_rad_s[i]);
        }
    }
    if ((wheels_ > 0U) && (valid == 0U)) {
        unit_faults_ |= fault::kNoReference;
    }
    fastest_valid_mps_ = fastest_rad_s * p.rolling_radius_m;
}

Real Supervisor::pedal_demand(const BcuInput& in, const BcuParams& p, Real (&pedal)[kMaxWheels]) {
    bool input_invalid = false;
    Real pedal_max = 0.0f;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        pedal[i] = pedal_checked(in.pedal_01[i], p.pedal_tolerance_01, input_invalid);
        pedal_max = max_of(pedal_max, (i < wheels_) ? pedal[i] : 0.0f);
    }
    status_faults_ |= input_invalid ? fault::kInputInvalid : 0U;
    return pedal_max;
}

void Supervisor::update_demand(const BcuInput& in, const BrakeMode unit_mode, const BcuParams& p) {
    Real pedal[kMaxWheels]{};
    const Real pedal_max = pedal_demand(in, p, pedal);
    const bool weight_ok = is_finite(in.gross_weight_kg) && (in.gross_weight_kg >= p.gross_weight_min_kg) &&
                           (in.gross_weight_kg <= p.gross_weight_max_kg);
    status_faults_ |= weight_ok ? 0U : fault::kWeightInvalid;
    mass_kg_ = weight_ok ? in.gross_weight_kg : p.gross_weight_default_kg;

    const Real ab_Nm = autobrake_.update(AutobrakeInputs{in.autobrake, unit_mode, modes_.time_in_mode_s(), pedal_max,
                                                         in.brake_enable, guard_.speed_mps(), mass_kg_,
                                                         p.rolling_radius_m, wheels_, torque_max_Nm_,
                                                         autobrake_limited_, motion_});
    const bool allowed = brakes_allowed(unit_mode) && (in.weight_on_wheels || (unit_mode != BrakeMode::kDegraded));
    braking_ = false;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        const Real pilot_Nm = in.brake_enable ? torque_max_Nm_ : (pedal[i] * torque_max_Nm_);
        const Real d = min_of(max_of(pilot_Nm, ab_Nm), source_limit_Nm_);
        demand_Nm_[i] = (allowed && (i < wheels_)) ? d : 0.0f;
        braking_ = braking_ || (demand_Nm_[i] > p.demand_min_Nm);
    }
}

ModeRecord Supervisor::update_modes(const BcuInput& in, const WheelSpeeds& sensed, const uint8_t wheels,
                                    const BcuParams& p) {
    wheels_ = (wheels > kMaxWheels) ? kMaxWheels : wheels;
    status_faults_ = 0U;
    update_overrun(in.last_tick_cycles, p);
    run_power_up_test(in);
    update_fastest_valid(sensed, p);
    aircraft_.update(in, fastest_valid_mps_ > p.antiskid_cutout_mps, p);
    motion_ = AircraftMotion{aircraft_.inertial.usable(), aircraft_.inertial.along_accel_mps2(),
                             aircraft_.reverser.reverse_thrust_N() / max_of(mass_kg_, 1.0f)};
    const BrakeMode unit_mode = modes_.update(ModeInputs{bit_.done(), unit_faults_ != 0U, in.weight_on_wheels,
                                                         fastest_valid_mps_, guard_.speed_mps(), motion_});
    update_demand(in, unit_mode, p);
    uint8_t trusted = 0U;
    for (uint8_t i = 0U; i < wheels_; ++i) {
        trusted = wheel_antiskid_ok(i) ? static_cast<uint8_t>(trusted | (1U << i)) : trusted;
    }
    return ModeRecord{braking_, modes_.landed(), autobrake_.regulating(), trusted, mass_kg_, fastest_valid_mps_,
                      motion_};
}

}  // namespace bcu
