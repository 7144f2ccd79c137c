#include "supervisor/wheel_monitor.hpp"

#include "supervisor/supervisor_types.hpp"

namespace bcu {

namespace {
// Largest physically possible wheel acceleration: (T_max + Psi_max) / J = (60 + 45) kNm / 40 kg m^2 ~ 2600
// rad/s^2; 3000 rad/s^2 with margin. A tick-to-tick change beyond it is not a wheel, it is the sensor.
constexpr Real kOmegaRateMax_rad_s2 = 3000.0f;
// Spin-up is driven by the grip moment alone: Psi_max / J <= 0.6 x 200 kN x 0.55 m / 40 kg m^2 ~ 1650 rad/s^2.
constexpr Real kOmegaRiseMax_rad_s2 = 1700.0f;
constexpr Real kOmegaMonitorMin_rad_s = 10.0f;  // below ~5.5 m/s the tooth estimate is too coarse to judge
constexpr uint8_t kWarmupTicks = 3U;            // ticks after the first edge before the rate checks run
constexpr uint8_t kSettleTicks = 30U;           // 0.21 s above the monitor speed (touchdown spin-up is over)
constexpr uint8_t kStuckTicks = 3U;             // capture time moving, count frozen: 21 ms
constexpr uint8_t kDropTicks = 3U;              // implausible drop held: 21 ms
constexpr uint8_t kRejectRunMax = 4U;           // consecutive rejected samples before re-synchronising
constexpr Real kOverspeedRatio = 1.15f;         // a wheel cannot turn faster than the aircraft rolls (+ radius)
constexpr Real kOverspeedMargin_mps = 2.0f;
constexpr Real kSpikeScoreLatch = 2.0f;         // 2 rejected samples ...
constexpr Real kSpikeDecay_1_s = 1.0f;          // ... within about one second
constexpr Real kErraticTau_s = 0.1f;
constexpr Real kErraticAbs_rad_s = 3.0f;        // threshold on the filtered |second difference|
constexpr Real kErraticRel = 0.03f;             // ... plus 3 % of the speed
constexpr uint8_t kErraticTicks = 5U;
constexpr Real kRangeLow_Pa = -1.0e6f;          // transducer range window
constexpr Real kRangeHighRatio = 1.2f;          // x p_max (a failed-high transducer reads full scale, 25 MPa)
constexpr uint8_t kRangeTicks = 2U;             // 14 ms
constexpr Real kChainTau_s = 0.02f;             // residual filter
constexpr Real kChainAbs_Pa = 1.0e6f;           // |p - p_model| threshold ...
constexpr Real kChainRel = 0.10f;               // ... plus 10 % of the model pressure
constexpr uint8_t kFrozenTicks = 10U;           // reading bit-identical for 70 ms ...
constexpr Real kFrozenModelMove_Pa = 0.5e6f;    // ... while the model moved by more than 0.5 MPa (82 LSB)
constexpr uint8_t kChainTicks = 6U;             // 42 ms of disagreement
// Brake-chain tracking test: while the modelled pressure moves (> 40 kPa per tick, ~7 transducer LSB, away from
// the 0 / p_max limits), the measured pressure must move with it. Leaky sums (tau 0.3 s) of |model step| and of
// |measured step - model step|: a slow or stuck valve, or a frozen transducer, leaves most of the model's movement
// unmatched (ratio -> 1; a healthy chain with the same eq. 11 model stays below ~0.2, transducer quantisation).
constexpr Real kTrackTau_s = 0.3f;
constexpr Real kTrackStepMin_Pa = 8.0e3f;
constexpr Real kTrackEdge_Pa = 0.3e6f;
constexpr Real kTrackMoveEnough_Pa = 0.3e6f;      // accumulated model movement before the ratio is judged
constexpr Real kTrackRatio = 0.75f;
constexpr uint8_t kTrackTicks = 3U;
}  // namespace

void WheelMonitor::configure(const WheelMonitorConfig& c) {
    c_ = c;
    c_.tick_s = clamp(c.tick_s, 1.0e-4f, 0.1f);
    // Eq. 11 as x' = F x + G u with x = (p, p'), exact zero-order-hold discretisation.
    const Real w0 = clamp(c.servo_omega0_rad_s, 1.0f, 500.0f);
    const Real z = clamp(c.servo_zeta, 0.05f, 5.0f);
    const Mat2 f{0.0f, 1.0f, -(w0 * w0), -(2.0f * z * w0)};
    const Mat2 g{0.0f, 0.0f, w0 * w0, 0.0f};
    zoh_discretise(f, g, c_.tick_s, servo_phi_, servo_gamma_);
    reset();
}

void WheelMonitor::reset() {
    faults_ = 0U;
    prev_count_ = 0U;
    prev_edge_us_ = 0U;
    warmup_ = 0U;
    settle_ticks_ = 0U;
    stuck_ticks_ = 0U;
    drop_ticks_ = 0U;
    reject_run_ = 0U;
    omega_valid_ = 0.0f;
    omega_1_ = 0.0f;
    omega_2_ = 0.0f;
    erratic_f_ = 0.0f;
    erratic_ticks_ = 0U;
    spike_score_ = 0.0f;
    range_ticks_ = 0U;
    p_model_Pa_ = 0.0f;
    dp_model_Pa_s_ = 0.0f;
    cmd_Pa_ = 0.0f;
    residual_f_Pa_ = 0.0f;
    chain_ticks_ = 0U;
    p_last_good_Pa_ = 0.0f;
    frozen_ticks_ = 0U;
    p_model_at_freeze_Pa_ = 0.0f;
    prev_model_Pa_ = 0.0f;
    track_move_Pa_ = 0.0f;
    track_err_Pa_ = 0.0f;
    track_ticks_ = 0U;
}

void WheelMonitor::check_speed(const WheelSample& s, WheelCheck& out) {
    const Real raw = clamp(finite_or(s.omega_raw_rad_s, 0.0f), 0.0f, c_.speed_max_rad_s);
    const bool count_moved = s.edge_count != prev_count_;
    const bool time_moved = s.last_edge_time_us != prev_edge_us_;
    prev_count_ = s.edge_count;
    prev_edge_us_ = s.last_edge_time_us;
    out.sample_rejected = false;
    if (!s.has_reference || (warmup_ < kWarmupTicks)) {
        warmup_ = s.has_reference ? static_cast<uint8_t>(warmup_ + 1U) : 0U;
        omega_valid_ = raw;
        omega_1_ = raw;
        omega_2_ = raw;
        out.omega_rad_s = raw;
        return;
    }

    // Stuck counter: the capture register latches new edge times while the count does not move.
    stuck_ticks_ = (time_moved && !count_moved) ? static_cast<uint8_t>(stuck_ticks_ + 1U) : 0U;
    if (stuck_ticks_ >= kStuckTicks) {
        faults_ |= fault::kSpeedLoss;
    }

    const Real step_max = kOmegaRateMax_rad_s2 * c_.tick_s;
    const Real v_ref_rad_s = clamp(finite_or(s.v_ref_mps, 0.0f), 0.0f, 150.0f) / clamp(s.radius_m, 0.1f, 2.0f);
    // Rate and erratic checks run once the wheel has turned steadily above the monitor speed for 0.21 s, so a
    // touchdown spin-up (and the tooth estimator's lag through it) is not taken for a sensor fault.
    settle_ticks_ = (omega_valid_ >= kOmegaMonitorMin_rad_s)
                        ? static_cast<uint8_t>(min_of(static_cast<Real>(settle_ticks_ + 1U), 200.0f))
                        : 0U;
    const bool watch = settle_ticks_ >= kSettleTicks;
    // Implausible drop (open circuit, connector): the reading falls faster than any wheel can and stays down.
    const bool drop = watch && ((omega_valid_ - raw) > step_max);
    // Implausible rise or over-speed (spurious edges): the sample is rejected, the previous one held.
    const bool rise = watch && ((raw - omega_valid_) > (kOmegaRiseMax_rad_s2 * c_.tick_s));
    const bool over = watch && (v_ref_rad_s > kOmegaMonitorMin_rad_s) &&
                      (raw > ((kOverspeedRatio * v_ref_rad_s) + (kOverspeedMargin_mps / s.radius_m)));
    drop_ticks_ = drop ? static_cast<uint8_t>(drop_ticks_ + 1U) : 0U;
    if (drop_ticks_ >= kDropTicks) {
        faults_ |= fault::kSpeedLoss;
    }
    spike_score_ = max_of(spike_score_ - (kSpikeDecay_1_s * c_.tick_s), 0.0f);
    const bool reject = (drop || rise || over) && (reject_run_ < kRejectRunMax);
    if (reject) {
        reject_run_ = static_cast<uint8_t>(reject_run_ + 1U);
        if (rise || over) {
            spike_score_ += 1.0f;
        }
        out.sample_rejected = true;
    } else {
        reject_run_ = 0U;
        omega_valid_ = raw;
    }
    if (spike_score_ >= kSpikeScoreLatch) {
        faults_ |= fault::kSpeedSpikes;
    }

    // Erratic signal (edge jitter, missing teeth): filtered |second difference| of the validated speed.
    const Real d2 = abs_of((omega_valid_ - (2.0f * omega_1_)) + omega_2_);
    omega_2_ = omega_1_;
    omega_1_ = omega_valid_;
    erratic_f_ += (c_.tick_s / kErraticTau_s) * (min_of(d2, c_.speed_max_rad_s) - erratic_f_);
    const bool erratic = watch && (erratic_f_ > (kErraticAbs_rad_s + (kErraticRel * omega_valid_)));
    erratic_ticks_ = erratic ? static_cast<uint8_t>(min_of(static_cast<Real>(erratic_ticks_ + 1U), 200.0f)) : 0U;
    if (erratic_ticks_ >= kErraticTicks) {
        faults_ |= fault::kSpeedErratic;
    }
    out.omega_rad_s = omega_valid_;
}

Real WheelMonitor::check_pressure(const Real p_raw_Pa) {
    // Servo model one tick ahead from the command written last tick (eq. 11, ZOH).
    const Real p0 = p_model_Pa_;
    const Real d0 = dp_model_Pa_s_;
    p_model_Pa_ = (servo_phi_.a11 * p0) + (servo_phi_.a12 * d0) + (servo_gamma_.a11 * cmd_Pa_);
    dp_model_Pa_s_ = (servo_phi_.a21 * p0) + (servo_phi_.a22 * d0) + (servo_gamma_.a21 * cmd_Pa_);
    p_model_Pa_ = clamp(finite_or(p_model_Pa_, 0.0f), 0.0f, c_.pressure_max_Pa);
    dp_model_Pa_s_ = clamp(finite_or(dp_model_Pa_s_, 0.0f), -1.0e10f, 1.0e10f);

    const bool in_range = is_finite(p_raw_Pa) && (p_raw_Pa >= kRangeLow_Pa) &&
                          (p_raw_Pa <= (kRangeHighRatio * c_.pressure_max_Pa));
    range_ticks_ = in_range ? 0U : static_cast<uint8_t>(min_of(static_cast<Real>(range_ticks_ + 1U), 200.0f));
    if (range_ticks_ >= kRangeTicks) {
        faults_ |= fault::kTransducer;
    }
    const Real p = in_range ? clamp(p_raw_Pa, 0.0f, c_.pressure_max_Pa) : p_last_good_Pa_;
    // Frozen transducer: a live 12-bit reading of a modulated pressure does not stay bit-identical.
    if (in_range && (p == p_last_good_Pa_) && (frozen_ticks_ > 0U)) {
        frozen_ticks_ = static_cast<uint8_t>(min_of(static_cast<Real>(frozen_ticks_ + 1U), 200.0f));
    } else {
        frozen_ticks_ = 1U;
        p_model_at_freeze_Pa_ = p_model_Pa_;
    }
    if ((frozen_ticks_ >= kFrozenTicks) && (abs_of(p_model_Pa_ - p_model_at_freeze_Pa_) > kFrozenModelMove_Pa) &&
        (abs_of(p_model_Pa_ - p) > kFrozenModelMove_Pa)) {
        faults_ |= fault::kTransducer;
    }
    // Brake-chain tracking test (see kTrack*).
    const Real dm = p_model_Pa_ - prev_model_Pa_;
    const Real dmeas = p - p_last_good_Pa_;
    const bool interior = (p_model_Pa_ > kTrackEdge_Pa) && (p_model_Pa_ < (c_.pressure_max_Pa - kTrackEdge_Pa)) &&
                          (prev_model_Pa_ > kTrackEdge_Pa) && (prev_model_Pa_ < (c_.pressure_max_Pa - kTrackEdge_Pa));
    const Real decay = 1.0f - clamp(c_.tick_s / kTrackTau_s, 0.0f, 1.0f);
    track_move_Pa_ *= decay;
    track_err_Pa_ *= decay;
    if (in_range && interior && (abs_of(dm) > kTrackStepMin_Pa)) {
        track_move_Pa_ += abs_of(dm);
        track_err_Pa_ += abs_of(dmeas - dm);
    }
    const bool untracked = (track_move_Pa_ > kTrackMoveEnough_Pa) && (track_err_Pa_ > (kTrackRatio * track_move_Pa_));
    track_ticks_ = untracked ? static_cast<uint8_t>(min_of(static_cast<Real>(track_ticks_ + 1U), 200.0f)) : 0U;
    if (track_ticks_ >= kTrackTicks) {
        faults_ |= fault::kBrakeChain;
    }
    prev_model_Pa_ = p_model_Pa_;
    p_last_good_Pa_ = p;

    // Brake chain: measured pressure against the model of what the command should have produced.
    const Real residual = p - p_model_Pa_;
    residual_f_Pa_ += (c_.tick_s / kChainTau_s) * (residual - residual_f_Pa_);
    residual_f_Pa_ = clamp(residual_f_Pa_, -1.0e8f, 1.0e8f);
    const bool disagree = abs_of(residual_f_Pa_) > (kChainAbs_Pa + (kChainRel * p_model_Pa_));
    chain_ticks_ = disagree ? static_cast<uint8_t>(min_of(static_cast<Real>(chain_ticks_ + 1U), 200.0f)) : 0U;
    if (chain_ticks_ >= kChainTicks) {
        faults_ |= fault::kBrakeChain;
    }
    // Once the transducer or the chain is distrusted the observer is driven by the model (finding 3).
    const bool distrusted = (faults_ & (fault::kTransducer | fault::kBrakeChain)) != 0U;
    return distrusted ? p_model_Pa_ : p;
}

WheelCheck WheelMonitor::check(const WheelSample& s) {
    WheelCheck out{0.0f, 0.0f, false};
    check_speed(s, out);
    out.pressure_Pa = check_pressure(s.pressure_raw_Pa);
    return out;
}

void WheelMonitor::command_written(const Real valve_cmd_Pa) {
    cmd_Pa_ = clamp(valve_cmd_Pa, 0.0f, c_.pressure_max_Pa);
}

}  // namespace bcu
