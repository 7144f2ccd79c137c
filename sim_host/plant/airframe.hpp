// A320-class rigid airframe on its three gears: longitudinal, vertical and pitch dynamics in full, and the lateral,
// roll and yaw states kept consistent (a symmetric run keeps them exactly at zero). Body axes x forward, y right,
// z down; pitch theta nose-up positive, roll phi right-wing-down positive, yaw rate r nose-right positive. Small
// pitch/roll angles (on ground |theta|, |phi| < 3 deg); gyroscopic cross terms are neglected.
#ifndef SIM_PLANT_AIRFRAME_HPP
#define SIM_PLANT_AIRFRAME_HPP

#include <Eigen/Core>
#include <array>

#include "plant/landing_gear.hpp"

namespace sim {

// Tyre forces the braked wheels exert over one airframe step, and the friction available to each contact.
struct GroundForces {
    std::array<double, 4> fx_N;       // braked wheels' mean longitudinal force, positive = retarding
    std::array<double, 4> mu_peak;    // friction-circle limit of each braked wheel
    double nose_mu_peak;
};

// What one braked wheel sees of the airframe.
struct WheelContact {
    double v_axle_mps;     // axle longitudinal speed over ground
    double fz_N;           // normal load of this tyre
    double radius_m;       // effective rolling radius
    double x_m;            // body x of the contact point
};

class Airframe {
public:
    enum Index { kY, kPsi, kU, kV, kR, kH, kHdot, kTheta, kQ, kPhi, kP, kStrokeNose, kStrokeLeft, kStrokeRight,
                 kPath, kStates };
    using State = Eigen::Matrix<double, kStates, 1>;
    static constexpr int kNose = 0;
    static constexpr int kLeft = 1;
    static constexpr int kRight = 2;

    Airframe(double mass_kg, double thrust_N);

    // Static equilibrium on the gears (lift at v0 included), rolling at v0 with no wheel forces.
    void trim(double v0_mps);
    // One RK4 step of length H with the wheel forces held.
    void step(double h_s, const GroundForces& forces);

    WheelContact braked_contact(int wheel) const;
    GearForce gear(int g) const;
    const GearParams& gear_params(int g) const { return gears_[static_cast<size_t>(g)]; }
    const State& state() const { return x_; }
    double mass_kg() const { return mass_; }
    double speed_mps() const;

    static double braked_wheel_y_m(int wheel);
    static int gear_of_wheel(int wheel) { return wheel < 2 ? kLeft : kRight; }
    double rolling_radius_m(double tyre_deflection_m) const;

private:
    State derivative(const State& x, const GroundForces& f) const;
    double compression_m(const State& x, int g) const;

    double mass_;
    double thrust_;
    std::array<GearParams, 3> gears_;
    double radius_at_zero_deflection_m_;
    State x_;
};

}  // namespace sim

#endif  // SIM_PLANT_AIRFRAME_HPP
