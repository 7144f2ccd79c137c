#include "estimation/reference_probe.hpp"

#include "config/limits.hpp"

namespace bcu {

namespace {
constexpr uint8_t kFreeTicksToEnd = 2U;
constexpr Real kTimerMax_s = limits::kTimerMax_s;

// Wheels probed together: a mirror pair on a four-wheel gear (0 left outer, 1 left inner, 2 right inner, 3 right
// outer: pairs 0-3 and 1-2), else one wheel.
uint8_t group_mask(const uint8_t group, const uint8_t n_wheels) {
    uint8_t mask = 0U;
    if (n_wheels == kMaxWheels) {
        mask = (group == 0U) ? static_cast<uint8_t>(0x09U) : static_cast<uint8_t>(0x06U);
    } else {
        mask = static_cast<uint8_t>(1U << group);
    }
    return mask;
}
}  // namespace

void ReferenceProbe::configure(const ReferenceProbeConfig& c, const Real dt_s) {
    c_.first_s = clamp(c.first_s, 0.0f, limits::kProbeTimeMax_s);
    c_.period_s = clamp(c.period_s, limits::kProbePeriodMin_s, limits::kProbeTimeMax_s);
    c_.period_min_s = clamp(c.period_min_s, limits::kProbePeriodMin_s, c_.period_s);
    c_.max_s = clamp(c.max_s, 0.0f, 1.0f);
    c_.min_speed_mps = clamp(c.min_speed_mps, 0.0f, kSpeedPlausibleMax_mps);
    dt_s_ = clamp(dt_s, limits::kTickMin_s, limits::kTickMax_s);
    start(1U);
}

void ReferenceProbe::start(const uint8_t n_wheels) {
    n_wheels_ = ((n_wheels >= 1U) && (n_wheels <= kMaxWheels)) ? n_wheels : static_cast<uint8_t>(1U);
    timer_s_ = 0.0f;
    next_s_ = c_.first_s;
    last_end_s_ = c_.first_s - c_.period_min_s;   // none before first_s, whatever the estimate asks
    active_s_ = 0.0f;
    next_group_ = 0U;
    free_ticks_ = 0U;
    active_mask_ = 0U;
    ended_mask_ = 0U;
}

uint8_t ReferenceProbe::update(const Real v_hat_mps, const bool (&eligible)[kMaxWheels],
                               const bool (&free_rolling)[kMaxWheels], const bool wanted) {
    timer_s_ = min_of(timer_s_ + dt_s_, kTimerMax_s);
    ended_mask_ = 0U;
    const uint8_t groups = (n_wheels_ == kMaxWheels) ? static_cast<uint8_t>(2U) : n_wheels_;
    if (active_mask_ != 0U) {
        active_s_ += dt_s_;
        bool any_free = false;
        for (uint8_t i = 0U; i < n_wheels_; ++i) {
            any_free = any_free || (bit_set(active_mask_, i) && free_rolling[i]);
        }
        free_ticks_ = any_free ? static_cast<uint8_t>(free_ticks_ + 1U) : static_cast<uint8_t>(0U);
        if ((free_ticks_ >= kFreeTicksToEnd) || (active_s_ >= c_.max_s) || (v_hat_mps < c_.min_speed_mps)) {
            ended_mask_ = active_mask_;
            active_mask_ = 0U;
            next_s_ = timer_s_ + c_.period_s;
            last_end_s_ = timer_s_;
        }
    } else if ((n_wheels_ >= 2U) && (v_hat_mps >= c_.min_speed_mps) &&
               ((timer_s_ >= next_s_) || (wanted && (timer_s_ >= (last_end_s_ + c_.period_min_s))))) {
        // A group with a wheel off antiskid (metered after a fault) is skipped, not waited for: the reference
        // must keep its anchor precisely when a wheel is out of the momentum balance.
        for (uint8_t g = 0U; (g < groups) && (active_mask_ == 0U); ++g) {
            const uint8_t group = static_cast<uint8_t>((next_group_ + g) % groups);
            const uint8_t mask = group_mask(group, n_wheels_);
            bool all_eligible = true;
            for (uint8_t i = 0U; i < n_wheels_; ++i) {
                all_eligible = all_eligible && (!bit_set(mask, i) || eligible[i]);
            }
            if (all_eligible) {
                active_mask_ = mask;
                next_group_ = static_cast<uint8_t>((group + 1U) % groups);
                active_s_ = 0.0f;
                free_ticks_ = 0U;
            }
        }
    } else {
        // waiting for the next probe
    }
    return active_mask_;
}

}  // namespace bcu
