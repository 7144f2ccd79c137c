#include "plant/touchdown_model.hpp"

#include <algorithm>

#include "plant/aircraft_params.hpp"

namespace sim {

using namespace params;

TouchdownModel::TouchdownModel(const LandingConfig& config, double forward_thrust_N)
    : c_(config), idle_N_(forward_thrust_N), thrust_N_(forward_thrust_N) {}

bool TouchdownModel::strut_on_ground(const Airframe& airframe, int gear) {
    return airframe.state()[Airframe::kStrokeNose + gear] > kWowStroke_m;
}

LandingInputs TouchdownModel::update(double t_s, double h_s, const Airframe& airframe, double wheels_left_mps,
                                     double wheels_right_mps) {
    const Airframe::State& x = airframe.state();
    if (!started_) {
        started_ = true;
        theta_td_rad_ = airframe.landing_inputs().theta_ref_rad;
        wing_lift_Ns2pm2_ = airframe.landing_inputs().wing_lift_Ns2pm2;
    }
    if (main_contact_s_ < 0.0 && (airframe.gear(Airframe::kLeft).normal_N > 0.0 ||
                                  airframe.gear(Airframe::kRight).normal_N > 0.0)) {
        main_contact_s_ = t_s;
    }
    if (both_mains_s_ < 0.0 && strut_on_ground(airframe, Airframe::kLeft) &&
        strut_on_ground(airframe, Airframe::kRight)) {
        both_mains_s_ = t_s;
    }
    if (nose_contact_s_ < 0.0 && airframe.gear(Airframe::kNose).normal_N > 0.0) {
        nose_contact_s_ = t_s;
    }
    const bool wheels_spun = main_contact_s_ >= 0.0 && std::min(wheels_left_mps, wheels_right_mps) > kSpoilerWheelSpeed_mps;
    if (spoiler_trigger_s_ < 0.0 && (both_mains_s_ >= 0.0 || wheels_spun)) {
        spoiler_trigger_s_ = t_s;
    }
    if (c_.ground_spoilers && spoiler_trigger_s_ >= 0.0 && t_s >= spoiler_trigger_s_ + kSpoilerDelay_s) {
        spoilers_01_ = std::min(spoilers_01_ + h_s / kSpoilerDeploy_s, 1.0);
    }
    const bool reverse_on = main_contact_s_ >= 0.0 && t_s >= main_contact_s_ + c_.reverse_delay_s &&
                            x[Airframe::kU] > kReverseStow_mps;
    reverse_01_ = std::clamp(reverse_01_ + (reverse_on ? h_s : -h_s) / kReverseSpool_s, 0.0, 1.0);
    thrust_N_ = idle_N_ - reverse_01_ * c_.reverse_thrust_N;

    double theta_cmd = theta_td_rad_;
    if (main_contact_s_ >= 0.0) {
        theta_cmd -= kDerotationRate_rad_s * std::max(t_s - (main_contact_s_ + kDerotationDelay_s), 0.0);
    }
    const double elevator = nose_contact_s_ < 0.0 ? 1.0 : std::max(1.0 - (t_s - nose_contact_s_) / kElevatorFade_s, 0.0);
    const LandingInputs& prev = airframe.landing_inputs();
    return LandingInputs{wing_lift_Ns2pm2_, theta_td_rad_, spoilers_01_, thrust_N_, theta_cmd, elevator,
                         prev.nose_steer_rad, prev.rudder_rad};
}

}  // namespace sim
