#include "supervisor/brake_gain_monitor.hpp"

#include "config/limits.hpp"

#include "common/counter.hpp"

namespace bcu {

namespace {
constexpr Real kDeficitMax_mps = kSpeedPlausibleMax_mps;
}  // namespace

void BrakeGainMonitor::reset() {
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        ratio_[i] = 1.0f;
        high_ticks_[i] = 0U;
        prev_cmd_Nm_[i] = 0.0f;
        deficit_mps_[i] = 0.0f;
        avg_cmd_Nm_[i] = 0.0f;
        avg_pi_cmd_Nm_[i] = 0.0f;
        avg_high_ticks_[i] = 0U;
    }
    low_mask_ = 0U;
}

bool BrakeGainMonitor::other_side_straight(const uint8_t wheel, const BcuParams& p) const {
    // A yawing aircraft moves each side's outer and inner wheels at different ground speeds, which no brake
    // explains; the other side's pair shows it (on a straight run its two wheels read alike).
    const uint8_t a = (wheel < 2U) ? static_cast<uint8_t>(2U) : static_cast<uint8_t>(0U);
    const Real da = deficit_mps_[a];
    const Real db = deficit_mps_[a + 1U];
    const Real scale = max_of(max_of(da, db), p.brake_gain_min_deficit_mps);
    return abs_of(da - db) <= (p.brake_gain_pair_match * scale);
}

void BrakeGainMonitor::update(const BrakeGainInputs& in, const uint8_t wheels, const BcuParams& p) {
    const Real (&cmd_Nm)[kMaxWheels] = in.cmd_Nm;
    if (wheels != kMaxWheels) {
        return;   // a same-side partner exists only on a four-wheel gear (0-1 left, 2-3 right)
    }
    const Real gain = clamp(p.tick_s / p.brake_gain_tau_s, 0.0f, 1.0f);
    const Real rate_max_Nm = p.brake_gain_steady_rate_Nm_s * p.tick_s;
    const Real avg_gain = clamp(p.tick_s / p.brake_gain_avg_tau_s, 0.0f, 1.0f);
    const Real floor_mps = p.brake_gain_min_deficit_mps;
    // A command capped for another wheel's sake (a metered mirror, the alternate limit) is not at the friction
    // peak: it says nothing of the brake against its partner's. The yaw limit holds both wheels of a side.
    const uint8_t other_cap = static_cast<uint8_t>(in.capped_mask & static_cast<uint8_t>(~in.yaw_held_mask));
    bool settled[kMaxWheels]{};
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        // Tooth-edge noise on one wheel would bias a ratio of raw deficits: each is filtered before the ratio.
        deficit_mps_[i] += gain * (clamp(finite_or(in.deficit_mps[i], 0.0f), 0.0f, kDeficitMax_mps) - deficit_mps_[i]);
        // A command still ramping is a controller finding its level, not a brake holding one.
        const bool steady = bit_set(in.steady_mask, i);
        settled[i] = steady && (abs_of(cmd_Nm[i] - prev_cmd_Nm_[i]) <= rate_max_Nm);
        prev_cmd_Nm_[i] = cmd_Nm[i];
        avg_cmd_Nm_[i] += bit_set(in.controlled_mask, i) ? (avg_gain * (cmd_Nm[i] - avg_cmd_Nm_[i])) : 0.0f;
        avg_pi_cmd_Nm_[i] += steady ? (avg_gain * (cmd_Nm[i] - avg_pi_cmd_Nm_[i])) : 0.0f;
    }
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        const uint8_t partner = static_cast<uint8_t>(i ^ 1U);
        // Where the yaw limit holds the side, it holds the weak wheel's command near its partner's and the weak
        // brake shows in the deficit instead; but only where the wheel already asks more than its partner (two
        // brakes held at about equal commands near a flat friction peak, a split runway, differ in slip for no
        // fault of either), on firm grip, and with the aircraft running straight.
        const bool asks_more = cmd_Nm[i] >= (p.brake_gain_held_min_ratio * cmd_Nm[partner]);
        const bool by_deficit = bit_set(in.yaw_held_mask, i) && asks_more &&
                                (cmd_Nm[partner] >= p.brake_gain_firm_cmd_Nm) && other_side_straight(i, p);
        const bool uncapped = !bit_set(other_cap, i) && !bit_set(other_cap, partner);
        // The averages hold through probes and releases; so does their count.
        if (bit_set(in.controlled_mask, i) && bit_set(in.controlled_mask, partner) && uncapped &&
            (avg_cmd_Nm_[partner] >= p.brake_gain_min_cmd_Nm)) {
            const bool avg_high = (avg_cmd_Nm_[i] > (p.brake_gain_low_ratio * avg_cmd_Nm_[partner])) &&
                                  (avg_pi_cmd_Nm_[i] > (p.brake_gain_low_ratio * avg_pi_cmd_Nm_[partner]));
            avg_high_ticks_[i] = count_run(avg_high, avg_high_ticks_[i], kTickRunMax);
        }
        // A held wheel's command follows its cap (the allowance less its partner's command), not a controller
        // finding its level: it need not be settled, its filtered deficit is what is judged.
        const bool judged = (settled[i] || (by_deficit && bit_set(in.steady_mask, i))) && settled[partner] && uncapped &&
                            (cmd_Nm[partner] >= p.brake_gain_min_cmd_Nm) &&
                            (!by_deficit || (deficit_mps_[partner] >= floor_mps));
        if (judged) {
            const Real deficit_ratio = by_deficit ? (deficit_mps_[partner] / max_of(deficit_mps_[i], floor_mps)) : 1.0f;
            const Real ratio = clamp((cmd_Nm[i] / cmd_Nm[partner]) * deficit_ratio, 0.0f, limits::kRatioStepMax);
            ratio_[i] += gain * (ratio - ratio_[i]);
            high_ticks_[i] = count_run(ratio_[i] > p.brake_gain_low_ratio, high_ticks_[i], kTickRunMax);
        } else {
            // On firm grip the count holds across unsettled ticks (on snow the PI/NDI cycles rarely leave both
            // wheels settled for a whole run of ticks); on ice the finding needs an unbroken run of judged ticks.
            high_ticks_[i] = (cmd_Nm[partner] >= p.brake_gain_firm_cmd_Nm) ? high_ticks_[i] : static_cast<uint8_t>(0U);
        }
        if ((high_ticks_[i] >= p.brake_gain_low_ticks) || (avg_high_ticks_[i] >= p.brake_gain_avg_ticks)) {
            low_mask_ = static_cast<uint8_t>(low_mask_ | (1U << i));
        }
    }
}

}  // namespace bcu
