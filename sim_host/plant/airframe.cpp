#include "plant/airframe.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "plant/aircraft_params.hpp"

namespace sim {

namespace {
using namespace params;

constexpr double kWheelbase_m = kNoseGearX_m - kMainGearX_m;
constexpr double kTrimLower_m = 0.01;   // trim: step down towards tyre contact when no gear carries load

// Gear sized at the design mass: static loads from the moment balance about the CG (10.4 % on the nose).
GearParams make_gear(double x, double y, int tyres, double tyre_k, double strut_k, double strut_c, double s_st,
                     double s_max, double static_load_N) {
    const AirSpring spring = AirSpring::from_static_point(static_load_N, s_st, strut_k);
    const double tyre_deflection = static_load_N / (tyres * tyre_k);
    return GearParams{x, y, tyres, tyre_k, strut_c, s_max, spring, kCgHeight_m + s_st + tyre_deflection};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double clamp_abs(double value, double limit) {
    return std::clamp(value, -limit, limit);
}

// Lateral tyre force F_y = -C alpha F_z inside the friction circle left by F_x; a steered wheel's slip angle is
// reduced by its steering angle.
double lateral_force(double vy, double vx, double fz, double fx, double mu_peak, double steer_rad = 0.0) {
    if (vy == 0.0 && steer_rad == 0.0) {
        return 0.0;  // keeps symmetric runs exactly symmetric and avoids the sqrt
    }
    const double alpha = vy / std::max(std::fabs(vx), kLateralSpeedFloor_mps) - steer_rad;
    const double cap = mu_peak * fz;
    const double room = std::sqrt(std::max(cap * cap - fx * fx, 0.0));
    return clamp_abs(-kCorneringPerLoad_per_rad * alpha * fz, room);
}
}  // namespace

Airframe::Airframe(double mass_kg, double thrust_N) : mass_(mass_kg), thrust_(thrust_N), x_(State::Zero()) {
    const double w_design = kDesignMass_kg * kGravity_mps2;
    const double nose_load = w_design * (-kMainGearX_m) / kWheelbase_m;
    const double main_load = 0.5 * (w_design - nose_load);
    gears_[kNose] = make_gear(kNoseGearX_m, 0.0, kNoseTyres, kNoseTyreStiffness_Npm, kNoseStrutStiffness_Npm,
                              kNoseStrutDamping_Nspm, kNoseStaticStroke_m, kNoseMaxStroke_m, nose_load);
    gears_[kLeft] =
        make_gear(kMainGearX_m, -kMainGearY_m, kMainTyresPerGear, kMainTyreStiffness_Npm, kMainStrutStiffness_Npm,
                  kMainStrutDamping_Nspm, kMainStaticStroke_m, kMainMaxStroke_m, main_load);
    gears_[kRight] = gears_[kLeft];
    gears_[kRight].y_m = kMainGearY_m;
    // Effective rolling radius 0.55 m at the design static deflection, dropping by 1/3 of any extra deflection.
    radius_at_zero_deflection_m_ = kRollingRadius_m + kRadiusPerDeflection * main_load / (2.0 * kMainTyreStiffness_Npm);
}

double Airframe::rolling_radius_m(double tyre_deflection_m) const {
    return radius_at_zero_deflection_m_ - kRadiusPerDeflection * std::max(tyre_deflection_m, 0.0);
}

double Airframe::braked_wheel_y_m(int wheel) {
    static constexpr double kY[4] = {-(kMainGearY_m + kMainAxleHalfSpacing_m), -(kMainGearY_m - kMainAxleHalfSpacing_m),
                                     kMainGearY_m - kMainAxleHalfSpacing_m, kMainGearY_m + kMainAxleHalfSpacing_m};
    return kY[wheel];
}

double Airframe::compression_m(const State& x, int g) const {
    const GearParams& p = gears_[static_cast<size_t>(g)];
    return p.ref_height_m - (x[kH] + p.x_m * x[kTheta] - p.y_m * x[kPhi]);
}

double Airframe::speed_mps() const {
    return std::sqrt(x_[kU] * x_[kU] + x_[kV] * x_[kV]);
}

GearForce Airframe::gear(int g) const {
    return gear_force(gears_[static_cast<size_t>(g)], compression_m(x_, g), x_[kStrokeNose + g]);
}

void Airframe::trim(double v0_mps) {
    x_ = State::Zero();
    x_[kU] = v0_mps;
    const double load = mass_ * kGravity_mps2 - kLift_Ns2pm2 * v0_mps * v0_mps;
    // Newton on (h, theta): vertical force balance and pitch moment about the CG (no wheel forces).
    auto residual = [&](double h, double theta, double out[2]) {
        State s = x_;
        s[kH] = h;
        s[kTheta] = theta;
        double fz = 0.0;
        double m = 0.0;
        for (int g = 0; g < 3; ++g) {
            const GearParams& p = gears_[static_cast<size_t>(g)];
            const double c = compression_m(s, g);
            const double n = p.tyres * p.tyre_k_Npm * std::max(c - static_stroke_m(p, c), 0.0);
            fz += n;
            m += p.x_m * n;
        }
        out[0] = fz - load;
        out[1] = m;
    };
    double h = kCgHeight_m;
    double theta = 0.0;
    // Residual size with the moment scaled by the wheelbase (both in newtons).
    auto norm2 = [&](const double r[2]) { return r[0] * r[0] + (r[1] / kWheelbase_m) * (r[1] / kWheelbase_m); };
    for (int it = 0; it < 100; ++it) {
        double r[2], rh[2], rt[2];
        residual(h, theta, r);
        const double dh = 1e-6;
        const double dt = 1e-7;
        residual(h + dh, theta, rh);
        residual(h, theta + dt, rt);
        const double a = (rh[0] - r[0]) / dh, b = (rt[0] - r[0]) / dt;
        const double c = (rh[1] - r[1]) / dh, d = (rt[1] - r[1]) / dt;
        const double det = a * d - b * c;
        if (!(std::fabs(det) > 1e-9) || !std::isfinite(det)) {
            // A gear is out of contact at this guess (no tyre force depends on h or theta): lower the airframe
            // until the tyres carry load, then iterate.
            h -= kTrimLower_m;
            continue;
        }
        const double step_h = (d * r[0] - b * r[1]) / det;
        const double step_t = (a * r[1] - c * r[0]) / det;
        // Backtracking: a light aircraft sits above the design height, and the full Newton step from there lifts
        // the nose gear out of contact (where the Jacobian is singular); halve the step until the residual falls.
        double scale = 1.0;
        for (int k = 0; k < 30; ++k) {
            double rn[2];
            residual(h - scale * step_h, theta - scale * step_t, rn);
            if (norm2(rn) < norm2(r)) {
                break;
            }
            scale *= 0.5;
        }
        h -= scale * step_h;
        theta -= scale * step_t;
        if (std::fabs(step_h) < 1e-12 && std::fabs(step_t) < 1e-13) {
            break;
        }
    }
    x_[kH] = h;
    x_[kTheta] = theta;
    for (int g = 0; g < 3; ++g) {
        x_[kStrokeNose + g] = static_stroke_m(gears_[static_cast<size_t>(g)], compression_m(x_, g));
    }
}

double Airframe::weight_lift_Ns2pm2(double v0_mps) const {
    return mass_ * kGravity_mps2 / std::max(v0_mps * v0_mps, 1.0);
}

void Airframe::start_airborne(double v0_mps, double sink_mps, double theta_rad, double clearance_m) {
    x_ = State::Zero();
    x_[kU] = v0_mps;
    x_[kTheta] = theta_rad;
    x_[kHdot] = -sink_mps;
    // Main-gear compression = ref_height - (h + x_main theta) = -clearance: the mains are the first to touch.
    const GearParams& m = gears_[kLeft];
    x_[kH] = m.ref_height_m - m.x_m * theta_rad + clearance_m;
    landing_ = true;
    landing_in_ = LandingInputs{weight_lift_Ns2pm2(v0_mps), theta_rad, 0.0, thrust_, theta_rad, 1.0, 0.0, 0.0};
}

Airframe::Aero Airframe::aero(const State& x) const {
    const double u = x[kU];
    Aero a{kDrag_Ns2pm2 * u * std::fabs(u), kLift_Ns2pm2 * u * u, thrust_, 0.0,
           kRudderYaw_Nm_per_rad_mps2 * u * u * landing_in_.rudder_rad};
    if (x[kV] != 0.0) {
        // Fin weathervane: sideslip beta = v / u yaws the nose into the wind (v > 0, moving right: nose right).
        a.yaw_Nm += kFinYaw_Nm_per_rad_mps2 * u * x[kV];
    }
    if (!landing_) {
        return a;  // ground roll with the spoilers out (the Table 1 calibration)
    }
    const LandingInputs& in = landing_in_;
    const double s = std::clamp(in.spoilers_01, 0.0, 1.0);
    const double lift_share = (x[kTheta] - kZeroLiftPitch_rad) / (in.theta_ref_rad - kZeroLiftPitch_rad);
    const double wing = (1.0 - s) * in.wing_lift_Ns2pm2 * u * u * std::max(lift_share, 0.0);
    // Induced drag of the wing lift that is left, D_i = L^2 / (q pi b^2 e); parasite drag rises with the spoilers.
    const double q = 0.5 * kAirDensity_kgpm3 * std::max(u * u, 1.0);
    const double induced = wing * wing / (q * kPi * kWingSpan_m * kWingSpan_m * kOswald);
    a.drag_N = a.drag_N * (kCleanDragShare + (1.0 - kCleanDragShare) * s) + induced;
    a.lift_N = wing + s * a.lift_N;
    a.thrust_N = in.thrust_N;
    // Pilot and elevator hold the pitch attitude schedule (second order, kElevatorOmega_rad_s, kElevatorDamping).
    const double w = kElevatorOmega_rad_s;
    a.pitch_Nm = std::clamp(in.elevator_01, 0.0, 1.0) * kIyy_kgm2 *
                 (-w * w * (x[kTheta] - in.theta_cmd_rad) - 2.0 * kElevatorDamping * w * x[kQ]);
    return a;
}

WheelContact Airframe::braked_contact(int wheel) const {
    const int g = gear_of_wheel(wheel);
    const GearParams& p = gears_[static_cast<size_t>(g)];
    const double deflection = compression_m(x_, g) - x_[kStrokeNose + g];
    const double r = rolling_radius_m(deflection);
    // Axle velocity = CG velocity + omega x (x_g, y_w, h - r): pitch rate moves the axle fore and aft.
    const double v_axle = x_[kU] + x_[kQ] * (x_[kH] - r) - x_[kR] * braked_wheel_y_m(wheel);
    return WheelContact{v_axle, p.tyre_k_Npm * std::max(deflection, 0.0), r, p.x_m};
}

Airframe::State Airframe::derivative(const State& x, const GroundForces& f) const {
    GearForce gf[3];
    gf[kNose] = gear_force(gears_[kNose], compression_m(x, kNose), x[kStrokeNose]);
    gf[kLeft] = gear_force(gears_[kLeft], compression_m(x, kLeft), x[kStrokeLeft]);
    // A level, symmetric roll gives both main gears the same bits of compression and stroke, and their parameters
    // differ only in y_m, which gear_force does not read: the same force.
    const double right_compression_m = compression_m(x, kRight);
    gf[kRight] = same_bits(right_compression_m, compression_m(x, kLeft)) && same_bits(x[kStrokeRight], x[kStrokeLeft])
                     ? gf[kLeft]
                     : gear_force(gears_[kRight], right_compression_m, x[kStrokeRight]);
    const double h = x[kH];
    const double u = x[kU];
    const Aero aero_f = aero(x);
    // Nose gear: unbraked, rolling resistance only, steered by the pilot model.
    const double nose_fx = kNoseRollingResistance * gf[kNose].normal_N;
    const double steer = landing_in_.nose_steer_rad;
    double fy = lateral_force(x[kV] + x[kR] * kNoseGearX_m - x[kP] * h, u, gf[kNose].normal_N, nose_fx, f.nose_mu_peak,
                              steer);
    double yaw = kNoseGearX_m * fy;
    for (int i = 0; i < 4; ++i) {
        const int g = gear_of_wheel(i);
        const double fz = gears_[static_cast<size_t>(g)].tyre_k_Npm * std::max(gf[g].tyre_deflection_m, 0.0);
        const double fyi = lateral_force(x[kV] + x[kR] * kMainGearX_m - x[kP] * h, u, fz, f.fx_N[i], f.mu_peak[i]);
        fy += fyi;
        yaw += kMainGearX_m * fyi;
    }
    const double fx_brakes = (f.fx_N[0] + f.fx_N[3]) + (f.fx_N[1] + f.fx_N[2]);  // mirrored pairs: exact symmetry
    const double thrust = aero_f.thrust_N;
    double f_long = -(fx_brakes + nose_fx);
    if (u <= 0.0 && f_long + thrust < 0.0) {
        f_long = -thrust;  // stopped: static friction holds the aircraft (it cannot be pushed backwards)
    }
    // Yaw from differential braking, summed as mirrored pairs so that equal forces cancel exactly.
    const double y_outer = braked_wheel_y_m(3);
    const double y_inner = braked_wheel_y_m(2);
    yaw += y_outer * (f.fx_N[3] - f.fx_N[0]) + y_inner * (f.fx_N[2] - f.fx_N[1]);
    const double normal_sum = gf[kNose].normal_N + (gf[kLeft].normal_N + gf[kRight].normal_N);
    const double drag = aero_f.drag_N;
    const double lift = aero_f.lift_N;
    if (aero_f.yaw_Nm != 0.0) {
        yaw += aero_f.yaw_Nm;
    }

    State d;
    d[kY] = x[kV] + u * x[kPsi];  // runway frame, small heading angle
    d[kPsi] = x[kR];
    d[kU] = (f_long - drag + thrust) / mass_ + x[kR] * x[kV];
    d[kV] = fy / mass_ - x[kR] * u;
    d[kR] = yaw / kIzz_kgm2;
    d[kH] = x[kHdot];
    d[kHdot] = (normal_sum + lift) / mass_ - kGravity_mps2;
    d[kTheta] = x[kQ];
    // Pitch: ground forces act h below the CG (braking pitches nose-down), normal forces at the gear stations.
    d[kQ] =
        (h * f_long + kNoseGearX_m * gf[kNose].normal_N + kMainGearX_m * (gf[kLeft].normal_N + gf[kRight].normal_N) +
         aero_f.pitch_Nm) /
        kIyy_kgm2;
    d[kPhi] = x[kP];
    d[kP] = (-kMainGearY_m * (gf[kRight].normal_N - gf[kLeft].normal_N) - h * fy) / kIxx_kgm2;
    d[kStrokeNose] = gf[kNose].stroke_rate_mps;
    d[kStrokeLeft] = gf[kLeft].stroke_rate_mps;
    d[kStrokeRight] = gf[kRight].stroke_rate_mps;
    d[kPath] = std::sqrt(u * u + x[kV] * x[kV]);
    return d;
}

void Airframe::step(double h_s, const GroundForces& forces) {
    const State k1 = derivative(x_, forces);
    const State k2 = derivative(x_ + 0.5 * h_s * k1, forces);
    const State k3 = derivative(x_ + 0.5 * h_s * k2, forces);
    const State k4 = derivative(x_ + h_s * k3, forces);
    x_ += (h_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    x_[kU] = std::max(x_[kU], 0.0);  // ground friction stops the aircraft; it cannot push it backwards
    for (int g = 0; g < 3; ++g) {
        x_[kStrokeNose + g] = std::max(x_[kStrokeNose + g], 0.0);
    }
}

}  // namespace sim
