// One landing gear leg: oleo-pneumatic shock absorber (polytropic air spring + linear damping) in series with the
// tyre(s) (linear vertical springs that cannot pull). The node between strut and tyre is massless, so the strut
// stroke s is a first-order state: c ds/dt = F_tyre(delta) - F_air(s), with delta = compression - s.
#ifndef SIM_PLANT_LANDING_GEAR_HPP
#define SIM_PLANT_LANDING_GEAR_HPP

namespace sim {

// F_air(s) = F_pre (L / (L - s))^n with n = params::kPolytropicExponent (1.25).
struct AirSpring {
    double preload_N;   // F_pre, fully extended force
    double length_m;    // L: equivalent gas column length (gas volume / piston area)

    // Sized so that at static load F_st the stroke is s_st and the local stiffness n F / (L - s) equals k_st.
    static AirSpring from_static_point(double static_load_N, double static_stroke_m, double static_stiffness_Npm);
    double force_N(double stroke_m) const;
    double stiffness_Npm(double stroke_m) const;
    double stroke_for_force_m(double force_N) const;  // inverse of force_N (0 below the preload)
};

struct GearParams {
    double x_m;             // body x of the gear (forward of CG)
    double y_m;             // body y (right of CG)
    int tyres;              // tyres sharing the strut
    double tyre_k_Npm;      // per tyre
    double damping_Nspm;    // strut c
    double max_stroke_m;    // bottoming
    AirSpring spring;
    double ref_height_m;    // CG height at which the gear touches with zero stroke and zero tyre deflection (theta =
                            // phi = 0): compression = ref_height - (h + x theta - y phi)
};

struct GearForce {
    double tyre_deflection_m;  // per tyre
    double normal_N;           // total vertical ground force of the gear
    double stroke_rate_mps;    // ds/dt
};

// Gear force and stroke rate for a total compression (stroke + tyre deflection) and the current stroke.
GearForce gear_force(const GearParams& g, double compression_m, double stroke_m);

// Static stroke for a total compression (strut force = tyre force, ds/dt = 0).
double static_stroke_m(const GearParams& g, double compression_m);

}  // namespace sim

#endif  // SIM_PLANT_LANDING_GEAR_HPP
