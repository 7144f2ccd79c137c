// The landing systems of a run that starts airborne (PlantConfig::landing.airborne): touchdown events from the gear
// state, ground spoilers, the pilot's derotation (pitch-attitude schedule held by the elevator) and the reverse
// thrust schedule. Every time and rate is a constant in aircraft_params.hpp (landing section):
// - main-gear contact: the first main tyre deflection; both mains "on ground" when both struts are compressed
//   beyond kWowStroke_m (the same rule as the weight-on-wheels sensor);
// - spoilers: from kSpoilerDelay_s after both mains are on ground, or after main contact once the main wheels of
//   both sides have spun up beyond kSpoilerWheelSpeed_mps (A320 logic: a light touchdown does not compress the
//   struts while the wing still carries the weight), linear to full in kSpoilerDeploy_s (lift dump:
//   the wing lift blends into the ground-roll lift; parasite drag rises from kCleanDragShare to the full k_d);
// - derotation: the attitude held is the touchdown pitch until kDerotationDelay_s after main contact, then falls at
//   kDerotationRate_rad_s; the elevator is released over kElevatorFade_s once the nose gear touches;
// - reverse thrust: the configured reverse (0 = off) spools up over kReverseSpool_s from LandingConfig::reverse_delay_s
//   (default kReverseDelay_s) after main contact, and back to idle at the same rate below kReverseStow_mps.
#ifndef SIM_PLANT_TOUCHDOWN_MODEL_HPP
#define SIM_PLANT_TOUCHDOWN_MODEL_HPP

#include "plant/airframe.hpp"
#include "plant/plant.hpp"

namespace sim {

class TouchdownModel {
public:
    TouchdownModel(const LandingConfig& config, double forward_thrust_N);

    // Events seen at time t (airframe state after the last step, slowest main wheel r omega of each side);
    // returns the inputs of the next step of h_s.
    LandingInputs update(double t_s, double h_s, const Airframe& airframe, double wheels_left_mps,
                         double wheels_right_mps);

    double main_contact_s() const { return main_contact_s_; }  // -1 until it happens
    double both_mains_s() const { return both_mains_s_; }
    double nose_contact_s() const { return nose_contact_s_; }
    double spoilers_01() const { return spoilers_01_; }
    double thrust_N() const { return thrust_N_; }

    static bool strut_on_ground(const Airframe& airframe, int gear);

private:
    LandingConfig c_;
    double idle_N_;
    double theta_td_rad_ = 0.0;
    double wing_lift_Ns2pm2_ = 0.0;
    double main_contact_s_ = -1.0;
    double both_mains_s_ = -1.0;
    double nose_contact_s_ = -1.0;
    double spoiler_trigger_s_ = -1.0;
    double spoilers_01_ = 0.0;
    double reverse_01_ = 0.0;
    double thrust_N_ = 0.0;
    bool started_ = false;
};

}  // namespace sim

#endif  // SIM_PLANT_TOUCHDOWN_MODEL_HPP
