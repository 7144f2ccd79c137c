#include "runner/landing_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "supervisor/supervisor_types.hpp"

namespace sim {

namespace {
constexpr uint8_t kModeGround = static_cast<uint8_t>(bcu::BrakeMode::kGround);
constexpr uint8_t kModeAir = static_cast<uint8_t>(bcu::BrakeMode::kAir);
constexpr uint8_t kModeTouchdown = static_cast<uint8_t>(bcu::BrakeMode::kTouchdown);
constexpr uint8_t kModeLowSpeed = static_cast<uint8_t>(bcu::BrakeMode::kLowSpeed);
constexpr uint8_t kAutobrakeActive = static_cast<uint8_t>(bcu::AutobrakeState::kActive);
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
}  // namespace

LandingRecorder::LandingRecorder(double tick_s, int wheels, double autobrake_target_mps2, double spinup_70kt_mps,
                                 double radius_m, bool split)
    : tick_s_(tick_s),
      wheels_(std::clamp(wheels, 0, kMaxBrakedWheels)),
      window_(std::max(1, static_cast<int>(std::lround(kDecelWindow_s / tick_s)))),
      spinup_70kt_mps_(spinup_70kt_mps),
      radius_m_(radius_m) {
    m_.landing = true;
    m_.autobrake_target_mps2 = autobrake_target_mps2;
    m_.split_friction = split;
}

double LandingRecorder::add(const LandingSample& s) {
    const size_t k = v_.size();
    v_.push_back(s.v_true_mps);
    time_.push_back(s.time_s);
    const double decel = k >= static_cast<size_t>(window_)
                             ? (v_[k - static_cast<size_t>(window_)] - s.v_true_mps) / (window_ * tick_s_)
                             : 0.0;
    decel_.push_back(decel);

    if (m_.main_contact_s < 0.0 && s.truth.main_contact) m_.main_contact_s = s.time_s;
    if (m_.nose_contact_s < 0.0 && s.truth.nose_contact) m_.nose_contact_s = s.time_s;
    if (m_.wow_s < 0.0 && s.wow) m_.wow_s = s.time_s;
    if (m_.wow_s >= 0.0 && s.wow && !wow_prev_ && m_.first_torque_s < 0.0 && s.time_s > m_.wow_s) {
        m_.wow_back_s = s.time_s;
    }
    wow_prev_ = s.wow;
    bool spun = m_.main_contact_s >= 0.0;
    double fastest = 0.0;
    for (int i = 0; i < wheels_; ++i) {
        spun = spun && s.slip_true[i] < kSpunUpSlip;
        fastest = std::max(fastest, s.omega_rad_s[i] * radius_m_);
        if (m_.first_torque_s < 0.0 && s.torque_Nm[i] > kTorqueSeen_Nm) m_.first_torque_s = s.time_s;
    }
    if (m_.spinup_s < 0.0 && spun) {
        m_.spinup_s = s.time_s;
        m_.touchdown_to_spinup_s = s.time_s - m_.main_contact_s;
    }
    if (m_.spun_up_70kt_s < 0.0 && fastest >= spinup_70kt_mps_) m_.spun_up_70kt_s = s.time_s;
    const bool on_ground = s.unit_mode == kModeGround || s.unit_mode == kModeTouchdown || s.unit_mode == kModeLowSpeed;
    if (m_.main_contact_s >= 0.0 && m_.ground_mode_s < 0.0 && on_ground) m_.ground_mode_s = s.time_s;
    if (m_.ground_mode_s >= 0.0 && s.unit_mode == kModeAir) m_.air_after_ground_s += tick_s_;
    m_.max_lateral_deviation_m = std::max(m_.max_lateral_deviation_m, std::fabs(s.truth.lateral_m));
    if (m_.runway_exit_s < 0.0 && std::fabs(s.truth.lateral_m) > kRunwayHalfWidth_m) m_.runway_exit_s = s.time_s;
    m_.max_heading_error_deg = std::max(m_.max_heading_error_deg, std::fabs(s.truth.heading_rad) * kRadToDeg);

    bool regulated = false;
    bool buildup = false;
    if (m_.autobrake_target_mps2 > 0.0) {
        const bool active = s.autobrake_state == kAutobrakeActive;
        if (m_.autobrake_onset_s < 0.0 && active) m_.autobrake_onset_s = s.time_s;
        const bool limited = active && (s.alerts & bcu::alert::kAutobrakeLimited) != 0U;
        if (limited) {
            if (!m_.antiskid_takeover) m_.antiskid_takeover_s = s.time_s;
            m_.antiskid_takeover = true;
            last_limited_s_ = s.time_s;
        }
        regulated = active && !limited && s.unit_mode == kModeGround && m_.autobrake_onset_s >= 0.0 &&
                    s.time_s >= m_.autobrake_onset_s + kSettle_s &&
                    (last_limited_s_ < 0.0 || s.time_s >= last_limited_s_ + kSettle_s);
        if (regulated) {
            m_.regulated_end_s = s.time_s;
            m_.regulated_s += tick_s_;
            bool unbraked = true;
            for (int i = 0; i < wheels_; ++i) {
                unbraked = unbraked && s.torque_Nm[i] <= kTorqueSeen_Nm;
            }
            m_.unbraked_over_s += (unbraked && decel > m_.autobrake_target_mps2) ? tick_s_ : 0.0;
        }
        // The build-up: from the onset, before any take-over, for kSettle_s.
        buildup = active && last_limited_s_ < 0.0 && m_.autobrake_onset_s >= 0.0 &&
                  s.time_s < m_.autobrake_onset_s + kSettle_s;
    }
    regulated_.push_back(regulated);
    jerk_held_.push_back(regulated || buildup);
    return decel;
}

LandingMetrics LandingRecorder::finish() const {
    LandingMetrics m = m_;
    if (m.autobrake_onset_s < 0.0) {
        return m;
    }
    const double end = m.regulated_end_s >= 0.0 ? m.regulated_end_s : time_.back();
    double sum = 0.0, sq = 0.0, worst = 0.0;
    int n = 0;
    const size_t w = static_cast<size_t>(window_);
    for (size_t k = w; k < time_.size(); ++k) {
        // Jerk windows lie wholly inside the build-up or the regulated ticks: before the onset the jerk is the
        // touchdown's, and while the antiskid limits it is the runway's, not the autobrake's.
        if (time_[k - w] >= m.autobrake_onset_s && time_[k] <= end && jerk_held_[k] && jerk_held_[k - w]) {
            const double jerk = (decel_[k] - decel_[k - w]) / (window_ * tick_s_);
            m.max_jerk_mps3 = std::max(m.max_jerk_mps3, std::fabs(jerk));
        }
        if (!regulated_[k]) continue;
        const double e = decel_[k] - m.autobrake_target_mps2;
        sum += decel_[k];
        sq += e * e;
        worst = std::max(worst, std::fabs(e));
        ++n;
    }
    if (n > 0) {
        m.decel_mean_mps2 = sum / n;
        m.decel_error_rms_mps2 = std::sqrt(sq / n);
        m.decel_error_max_pct = 100.0 * worst / m.autobrake_target_mps2;
    }
    return m;
}

}  // namespace sim
