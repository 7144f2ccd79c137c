// One braked wheel and its chain: rotation (eq. 2) with the slip of eq. 4 and the friction of eq. 3, servo-valve
// (eq. 11), brake, pressure transducer, tooth-wheel speedometer (eq. 12) and the injected faults. Used by the single
// wheel model (which lets the wheel integrate the mass of eq. 1 with it) and by the aircraft model (which prescribes
// the axle speed, load and radius over one airframe step).
#ifndef SIM_PLANT_BRAKED_WHEEL_HPP
#define SIM_PLANT_BRAKED_WHEEL_HPP

#include <algorithm>
#include <cstdint>

#include "plant/aircraft_params.hpp"
#include "plant/brake.hpp"
#include "plant/friction.hpp"
#include "plant/plant.hpp"
#include "plant/pressure_transducer.hpp"
#include "plant/runway.hpp"
#include "plant/servo_valve.hpp"
#include "plant/speedometer.hpp"

namespace sim {

struct WheelLanes;

// Constants of the wheel's sub-step, shared by the scalar (braked_wheel.cpp) and four-lane (braked_wheel_x4.cpp) paths.
namespace wheel_step {
// ROS2 (Verwer et al. 1999), 2nd order, L-stable: the stiff tyre pole r gamma / (J v) of eq. 10 grows without
// bound as v -> 0, so the wheel integrator must stay stable for h * p >> 1 (RK4 fails for h * p > 2.8).
extern const double kRosGamma;
constexpr double kTeethPerRad = params::kTeethPerRev / (2.0 * params::kPi);
constexpr double kInvJ = 1.0 / params::kWheelInertia_kgm2;
}  // namespace wheel_step

// What the owner gives the wheel for one outer step of length H = n h: values at the step start and their rates.
struct WheelStepInputs {
    double v0_mps;   // axle longitudinal ground speed (the v of eq. 4)
    double dv_mps2;  // its rate: prescribed ramp when mass_kg == 0, predictor only otherwise
    double fz0_N;    // normal load F_z
    double dfz_Nps;
    double r0_m;  // rolling radius r
    double dr_mps;
    double x0_m;         // contact point along track, from the brake-onset reference point
    double mass_kg;      // > 0: v is integrated with the wheel, m dv/dt = -F_x - k_d v^2 (eq. 1)
    double drag_Ns2pm2;  // k_d, used only when mass_kg > 0
};

class BrakedWheel {
public:
    // brake_gain_factor: the nominal gain of this wheel's brake (PlantConfig::brake_gain_factor).
    BrakedWheel(uint32_t seed, double brake_gain_factor);

    // Free rolling at ground speed v (lambda = 0), or at rest (omega = 0, before touchdown) when spinning is false.
    void reset(double v_mps, double r_m, double fz_N, const Runway& runway, double x_m, bool spinning = true);
    // Which half of the runway this wheel rolls on (split friction); the left half by default.
    void set_side(RunwaySide side) { side_ = side; }
    void set_command(double p_cmd_Pa) { valve_.set_command(p_cmd_Pa); }
    // The normal servo valve's supply port (hydraulic_system.hpp: after the normal selector valve).
    void set_supply_Pa(double supply_Pa) { valve_.set_supply_Pa(supply_Pa); }
    // The alternate piston set's pressure over the next outer step (its servo valve is stepped by the hydraulic
    // system); both piston sets press the same stack: T_b = K_b (p_normal + p_alternate).
    void set_alternate_Pa(double p_Pa) { p_alt_Pa_ = p_Pa; }
    void set_faults(const WheelFaults& faults, double now_ns);
    void set_peak_hold(bool on, double share_of_peak) {
        if (on && !peak_hold_) {
            free_omega_ = omega_;
        }
        peak_hold_ = on;
        peak_share_ = std::clamp(share_of_peak, 0.0, 1.0);
    }

    // Outer step: begin, n sub-steps of length h (wheels of one aircraft are interleaved by the caller), end.
    void begin_step(const WheelStepInputs& in, const Runway& runway, int n, double h_s, double t0_ns);
    void substep(int k);
    // Sub-steps 0..n-1 of `count` wheels, interleaved (one call per outer step).
    static void substeps(BrakedWheel* wheels, int count, int n);
    double end_step();  // returns the mean longitudinal tyre force over the step [N] (positive = retarding)
    void sample_transducer() { transducer_.sample(valve_.pressure_Pa()); }

    double v_mps() const { return v_; }  // axle speed (the integrated v when mass_kg > 0)
    double omega_rad_s() const { return omega_; }
    const WheelTruth& truth() const { return truth_; }
    // The rim speed the aircraft's own systems read (the ground spoilers' wheel-speed vote). In peak hold the
    // kinematic wheel turns at lambda_opt from the first touch, which no real wheel does: there it is the speed of
    // the same wheel rolling free, spun up by its tyre's grip (eq. 2 with T_b = 0), so that the minimum-distance
    // reference deploys its spoilers when a real aircraft would.
    // Only an airborne start has systems that read it (an RTO's peak hold does not pay for the twin).
    void set_free_twin(bool on) { free_twin_ = on; }
    double systems_rim_mps() const {
        return (peak_hold_ ? free_omega_ : truth_.omega_rad_s) * truth_.rolling_radius_m;
    }
    ToothEdges tooth_edges() const { return speedometer_.edges(); }
    double transducer_Pa() const { return transducer_.reading_Pa(); }
    const ServoValve& valve() const { return valve_; }

private:
    struct Eval {
        double f_w;   // d omega / dt
        double f_v;   // dv / dt
        double j_ww;  // Jacobian entries
        double j_wv;
        double j_vw;
        double j_vv;
        double fx_N;
        double mu;
        double slip;
    };
    // Inlined into the sub-step (two calls per sub-step and wheel: the hottest code of a run). kFma: the friction
    // exponential by exp_fma (the same bits as std::exp), for the sub-steps compiled for FMA.
    template <bool kFma>
    [[gnu::always_inline]] inline Eval eval(double t, double omega, double v, double torque_Nm) const;
    template <bool kFma>
    [[gnu::always_inline]] inline void substep_impl(int k);
    template <bool kFma>
    [[gnu::always_inline]] inline static void substeps_impl(BrakedWheel* wheels, int count, int n);
    static void substeps_fma(BrakedWheel* wheels, int count, int n);
    // Four axle-driven wheels (aircraft, no peak hold) side by side in AVX2 lanes: the same operations as
    // substep_impl<true>, lane by lane (braked_wheel_x4.cpp).
    static bool x4_applies(const BrakedWheel* wheels, int count);
    static void substeps_x4(BrakedWheel* wheels, int n);
    friend struct WheelLanes;   // the lanes' load and store (braked_wheel_x4.cpp)
    // The same for four kinematic wheels (peak hold on an aircraft), as substep_peak_hold.
    static bool peak_hold_x4_applies(const BrakedWheel* wheels, int count);
    static void substeps_peak_hold_x4(BrakedWheel* wheels, int n);
    double speed_factor_at(double t) const { return s0_ + ds_ * t; }
    void update_surface(double x_m);
    // substep() of a kinematic wheel (peak hold on an aircraft axle): the same arithmetic without the parts
    // that cannot change the motion (valve, speedometer, the zero-Jacobian ROS2 stages).
    void substep_peak_hold(int k);
    // Peak hold: the free-rolling twin over the step's sub-steps (explicit; it is clamped at free rolling, where
    // the tyre pole r^2 F_z dmu/dslip / (J v) times h stays below ~0.05 above the 3 m/s creep speed).
    void spin_free_twin();

    const Runway* runway_ = nullptr;
    const FrictionCurve* curve_ = nullptr;
    RunwayCondition condition_ = RunwayCondition::kDry;
    ServoValve valve_;
    Brake brake_;
    PressureTransducer transducer_;
    Speedometer speedometer_;
    bool peak_hold_ = false;
    double peak_share_ = 1.0;  // grip held in peak hold, as a share of mu_max
    RunwaySide side_ = RunwaySide::kLeft;
    double p_alt_Pa_ = 0.0;  // alternate piston set (0 while braking on the normal path)

    double omega_ = 0.0;
    double free_omega_ = 0.0;  // peak hold: the free-rolling twin of systems_rim_mps()
    bool free_twin_ = false;
    double v_ = 0.0;
    double x_ = 0.0;              // contact position along track
    double next_change_m_ = 0.0;  // where the surface under this wheel next changes
    double inv_mass_ = 0.0;
    WheelStepInputs in_{};
    double h_ = 0.0;
    int n_ = 1;
    double t0_ns_ = 0.0;
    double step_s_ = 0.0;  // H
    double s0_ = 1.0;      // speed factor at the step start and its rate (linear over the step)
    double ds_ = 0.0;
    double fx_sum_ = 0.0;  // trapezoid sum of F_x over the sub-steps
    double fx_first_ = 0.0;
    // The evaluation at the step's end when the four-wheel sub-steps made it (end_step uses it once).
    struct EndEval {
        bool ready;
        double fx_N;
        double slip;
        double mu;
    };
    EndEval end_{false, 0.0, 0.0, 0.0};
    WheelTruth truth_{};
};

}  // namespace sim

#endif  // SIM_PLANT_BRAKED_WHEEL_HPP
