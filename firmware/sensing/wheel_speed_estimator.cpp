#include "sensing/wheel_speed_estimator.hpp"

#include "config/limits.hpp"

namespace bcu {

void WheelSpeedEstimator::configure(const uint32_t teeth_per_rev, const Real speed_max_rad_s,
                                    const uint32_t interval_max_us) {
    const uint32_t n = (teeth_per_rev < 1U) ? 1U : teeth_per_rev;
    rad_per_tooth_ = kTwoPi / static_cast<Real>(n);
    speed_max_rad_s_ = clamp(speed_max_rad_s, 1.0f, limits::kWheelSpeedCeilingMax_rad_s);
    interval_max_us_ = (interval_max_us < 1U) ? 1U : interval_max_us;
    reset();
}

void WheelSpeedEstimator::reset() {
    ref_count_ = 0U;
    ref_time_us_ = 0U;
    speed_rad_s_ = 0.0f;
    has_reference_ = false;
}

Real WheelSpeedEstimator::update(const uint32_t edge_count, const uint32_t last_edge_time_us,
                                 const uint32_t now_us) {
    // Unsigned differences are wrap-safe for counters and timer.
    const uint32_t d_count = edge_count - ref_count_;

    if (!has_reference_) {
        // First edge seen: it becomes the reference; no interval yet.
        if (d_count != 0U) {
            has_reference_ = true;
            ref_count_ = edge_count;
            ref_time_us_ = last_edge_time_us;
        }
        speed_rad_s_ = 0.0f;
        return speed_rad_s_;
    }

    if (d_count != 0U) {
        const uint32_t d_time_us = last_edge_time_us - ref_time_us_;
        ref_count_ = edge_count;
        ref_time_us_ = last_edge_time_us;
        if ((d_time_us == 0U) || (d_time_us > interval_max_us_)) {
            // Interval not measurable (simultaneous edges, or after a long stop): no speed claim from it.
            speed_rad_s_ = (d_time_us == 0U) ? speed_max_rad_s_ : 0.0f;
        } else {
            const Real dt_s = static_cast<Real>(d_time_us) * kSecondsPerUs;
            const Real angle_rad = static_cast<Real>(d_count) * rad_per_tooth_;
            speed_rad_s_ = angle_rad / dt_s;
        }
    } else {
        // No edge this tick: the next edge is at least one tooth away from the last one.
        const uint32_t since_us = now_us - ref_time_us_;
        if (since_us > interval_max_us_) {
            speed_rad_s_ = 0.0f;
        } else if (since_us > 0U) {
            const Real bound_rad_s = rad_per_tooth_ / (static_cast<Real>(since_us) * kSecondsPerUs);
            speed_rad_s_ = min_of(speed_rad_s_, bound_rad_s);
        } else {
            // since_us == 0: the last edge is now; the previous estimate stands.
        }
    }
    speed_rad_s_ = clamp(speed_rad_s_, 0.0f, speed_max_rad_s_);
    return speed_rad_s_;
}

}  // namespace bcu
