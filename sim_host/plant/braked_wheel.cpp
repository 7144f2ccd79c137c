#include "plant/braked_wheel.hpp"

#include <algorithm>
#include <cmath>

#include "plant/aircraft_params.hpp"
#include "plant/exp_fma.hpp"

namespace sim {

namespace wheel_step {
const double kRosGamma = 1.0 + 1.0 / std::sqrt(2.0);
}  // namespace wheel_step

using wheel_step::kInvJ;
using wheel_step::kRosGamma;
using wheel_step::kTeethPerRad;

BrakedWheel::BrakedWheel(uint32_t seed, double brake_gain_factor) : brake_(brake_gain_factor), speedometer_(seed) {}

void BrakedWheel::reset(double v_mps, double r_m, double fz_N, const Runway& runway, double x_m, bool spinning) {
    runway_ = &runway;
    v_ = v_mps;
    omega_ = spinning ? v_mps / r_m : 0.0;  // free rolling, eq. 4 with lambda = 0; or not yet spun up
    x_ = x_m;
    condition_ = runway.condition_at(x_m, side_);
    curve_ = &friction_curve(condition_);
    const FrictionPeak pk = curve_->peak(v_mps);
    truth_ = WheelTruth{omega_, spinning ? 0.0 : 1.0, 0.0, pk.mu, pk.slip, fz_N, r_m, 0.0, 0.0, 0.0};
}

void BrakedWheel::set_faults(const WheelFaults& faults, double now_ns) {
    valve_.set_fault(faults.valve, faults.valve_slow_factor);
    brake_.set_fault_gain_factor(faults.brake_gain_factor);
    transducer_.set_fault(faults.transducer);
    speedometer_.set_fault(faults.speedometer, faults.speedometer_level, now_ns);
}

void BrakedWheel::update_surface(double x_m) {
    next_change_m_ = runway_->next_change_after(x_m);
    const RunwayCondition c = runway_->condition_at(x_m, side_);
    if (c == condition_ && curve_ != nullptr) {
        return;
    }
    condition_ = c;
    curve_ = &friction_curve(c);
    // Speed factor linear over the outer step, from the start speed and the predicted end speed.
    const double s0 = curve_->speed_factor(in_.v0_mps);
    const double s1 = curve_->speed_factor(std::max(in_.v0_mps + in_.dv_mps2 * step_s_, 0.0));
    ds_ = (s1 - s0) / step_s_;
    s0_ = s0;
}

void BrakedWheel::begin_step(const WheelStepInputs& in, const Runway& runway, int n, double h_s, double t0_ns) {
    runway_ = &runway;
    in_ = in;
    h_ = h_s;
    n_ = n;
    t0_ns_ = t0_ns;
    step_s_ = h_s * n;
    valve_.set_step(h_s);
    if (in.mass_kg <= 0.0) {
        v_ = std::max(in.v0_mps, 0.0);
    }
    inv_mass_ = in.mass_kg > 0.0 ? 1.0 / in.mass_kg : 0.0;
    x_ = in.x0_m;
    curve_ = nullptr;  // force the speed-factor ramp to be rebuilt
    update_surface(x_);
    fx_sum_ = 0.0;
    end_.ready = false;
}

template <bool kFma>
inline BrakedWheel::Eval BrakedWheel::eval(double t, double omega, double v, double torque_Nm) const {
    const double r = in_.r0_m + in_.dr_mps * t;
    const double fz = std::max(in_.fz0_N + in_.dfz_Nps * t, 0.0);
    const double s = speed_factor_at(t);
    const bool coupled = in_.mass_kg > 0.0;
    Eval e{};
    if (peak_hold_) {
        // Minimum-distance reference: slip held at lambda_opt, F_x = F_z mu_max(v) (the wheel row is kinematic).
        e.slip = curve_->slip_opt();
        e.mu = peak_share_ * s * curve_->shape_peak();
        e.fx_N = fz * e.mu;
    } else if (!coupled && v < params::kCreepSpeed_mps) {
        // Creep (aircraft below 3 m/s): the wheel rolls with the axle and passes the brake torque to the ground,
        // F_x = T_b / r, unless T_b exceeds the sliding grip r F_z mu(1): then it is locked and slides.
        const double mu_lock = s * curve_->shape_locked();
        const bool locked = torque_Nm >= r * fz * mu_lock;
        e.slip = locked ? 1.0 : 0.0;
        e.fx_N = locked ? fz * mu_lock : torque_Nm / r;
        e.mu = fz > 0.0 ? e.fx_N / fz : 0.0;
    } else {
        const double inv_vm = 1.0 / std::max(v, params::kSlipSpeedFloor_mps);
        e.slip = (v - r * omega) * inv_vm;  // eq. 4, regularised
        MuSlope ms;
        if constexpr (kFma) {
            ms = curve_->eval_with(e.slip, s, [](double x) { return exp_fma(x); });
        } else {
            ms = curve_->eval(e.slip, s);
        }
        e.mu = ms.mu;
        e.fx_N = fz * ms.mu;  // eq. 3
        const double dslip_dw = -r * inv_vm;
        const double dslip_dv = v > params::kSlipSpeedFloor_mps ? r * omega * inv_vm * inv_vm : inv_vm;
        const double dfx = fz * ms.dmu_dslip;
        const bool held = omega <= 0.0 && r * e.fx_N <= torque_Nm;  // static brake friction holds a locked wheel
        if (!held) {
            e.f_w = (r * e.fx_N - torque_Nm) * kInvJ;  // eq. 2
            e.j_ww = r * dfx * dslip_dw * kInvJ;
            e.j_wv = r * dfx * dslip_dv * kInvJ;
        }
        if (coupled) {
            e.j_vw = -dfx * dslip_dw * inv_mass_;
            e.j_vv = -dfx * dslip_dv * inv_mass_;
        }
    }
    if (coupled) {
        e.f_v = (-e.fx_N - in_.drag_Ns2pm2 * v * v) * inv_mass_;  // eq. 1 plus drag
        e.j_vv -= 2.0 * in_.drag_Ns2pm2 * v * inv_mass_;
    } else {
        e.f_v = in_.dv_mps2;
    }
    return e;
}

void BrakedWheel::substep_peak_hold(int k) {
    const double t = h_ * k;
    const double t1 = t + h_;
    if (x_ >= next_change_m_) {
        update_surface(x_);
    }
    // As eval(): F_x = F_z mu_max(v); the axle speed is the prescribed ramp and the wheel follows at lambda_opt.
    const double fz = std::max(in_.fz0_N + in_.dfz_Nps * t, 0.0);
    const double fx = fz * (speed_factor_at(t) * (peak_share_ * curve_->shape_peak()));
    if (k == 0) {
        fx_first_ = fx;
    }
    fx_sum_ += fx;
    const double v1 = std::max(in_.v0_mps + in_.dv_mps2 * t1, 0.0);
    if (k == n_ - 1) {  // nothing reads the kinematic omega before the step's end
        omega_ = std::max(v1 * (1.0 - curve_->slip_opt()) / (in_.r0_m + in_.dr_mps * t1), 0.0);
    }
    x_ += 0.5 * h_ * (v_ + v1);
    v_ = v1;
}

void BrakedWheel::substep(int k) { substep_impl<false>(k); }

template <bool kFma>
inline void BrakedWheel::substep_impl(int k) {
    if (peak_hold_ && in_.mass_kg <= 0.0) {
        substep_peak_hold(k);
        return;
    }
    const double t = h_ * k;
    const double t1 = t + h_;
    if (x_ >= next_change_m_) {
        update_surface(x_);  // a mu step happens where this wheel's contact point crosses it
    }
    const double torque0 = brake_.torque_Nm(valve_.pressure_Pa() + p_alt_Pa_);
    valve_.step();
    const double torque1 = brake_.torque_Nm(valve_.pressure_Pa() + p_alt_Pa_);

    const Eval e0 = eval<kFma>(t, omega_, v_, torque0);
    if (k == 0) {
        fx_first_ = e0.fx_N;
    }
    fx_sum_ += e0.fx_N;

    // ROS2: (I - g h J) k1 = F(t, y); (I - g h J) k2 = F(t + h, y + h k1) - 2 k1; y+ = y + h (3/2 k1 + 1/2 k2).
    const double gh = kRosGamma * h_;
    const double a = 1.0 - gh * e0.j_ww;
    const double b = -gh * e0.j_wv;
    const double c = -gh * e0.j_vw;
    const double d = 1.0 - gh * e0.j_vv;
    const double inv_det = 1.0 / (a * d - b * c);
    const double k1w = (d * e0.f_w - b * e0.f_v) * inv_det;
    const double k1v = (a * e0.f_v - c * e0.f_w) * inv_det;
    const Eval e1 = eval<kFma>(t1, std::max(omega_ + h_ * k1w, 0.0), v_ + h_ * k1v, torque1);
    const double rw = e1.f_w - 2.0 * k1w;
    const double rv = e1.f_v - 2.0 * k1v;
    const double k2w = (d * rw - b * rv) * inv_det;
    const double k2v = (a * rv - c * rw) * inv_det;

    double v1 = in_.mass_kg > 0.0 ? v_ + h_ * (1.5 * k1v + 0.5 * k2v) : in_.v0_mps + in_.dv_mps2 * t1;
    v1 = std::max(v1, 0.0);  // ground friction cannot push the mass backwards
    double w1 = omega_ + h_ * (1.5 * k1w + 0.5 * k2w);
    if (peak_hold_ || (in_.mass_kg <= 0.0 && v_ < params::kCreepSpeed_mps)) {
        w1 = v1 * (1.0 - e0.slip) / (in_.r0_m + in_.dr_mps * t1);  // kinematic: peak hold or creep
    }
    w1 = std::max(w1, 0.0);  // a friction brake stops the wheel, it never drives it backwards

    speedometer_.advance(0.5 * h_ * (omega_ + w1) * kTeethPerRad, t0_ns_ + t * 1e9, h_ * 1e9);
    x_ += 0.5 * h_ * (v_ + v1);
    omega_ = w1;
    v_ = v1;
}

template <bool kFma>
inline void BrakedWheel::substeps_impl(BrakedWheel* wheels, int count, int n) {
    // Kinematic wheels (peak hold on an aircraft: Plant::set_peak_hold holds every wheel at once).
    if (count > 0 && wheels[0].peak_hold_ && wheels[0].in_.mass_kg <= 0.0) {
        for (int k = 0; k < n; ++k) {
            for (int i = 0; i < count; ++i) {
                wheels[i].substep_peak_hold(k);
            }
        }
        return;
    }
    for (int k = 0; k < n; ++k) {
        for (int i = 0; i < count; ++i) {  // interleaved: the wheels' independent work overlaps in the CPU
            wheels[i].substep_impl<kFma>(k);
        }
    }
}

void BrakedWheel::substeps(BrakedWheel* wheels, int count, int n) {
    if (cpu_has_avx2_fma() && x4_applies(wheels, count)) {
        substeps_x4(wheels, n);
    } else if (cpu_has_avx2_fma() && peak_hold_x4_applies(wheels, count)) {
        substeps_peak_hold_x4(wheels, n);
    } else if (cpu_has_fma()) {
        substeps_fma(wheels, count, n);
    } else {
        substeps_impl<false>(wheels, count, n);
    }
}

[[gnu::target("fma")]] void BrakedWheel::substeps_fma(BrakedWheel* wheels, int count, int n) {
    substeps_impl<true>(wheels, count, n);
}

void BrakedWheel::spin_free_twin() {
    for (int k = 0; k < n_; ++k) {
        const double t = h_ * k;
        const double v = std::max(in_.v0_mps + in_.dv_mps2 * t, 0.0);
        const double r = std::max(in_.r0_m + in_.dr_mps * t, 0.1);
        const double fz = std::max(in_.fz0_N + in_.dfz_Nps * t, 0.0);
        const double slip = (v - r * free_omega_) / std::max(v, params::kSlipSpeedFloor_mps);
        const double mu = curve_->eval(slip, speed_factor_at(t)).mu;
        free_omega_ = std::clamp(free_omega_ + h_ * r * fz * mu * kInvJ, 0.0, v / r);
    }
}

double BrakedWheel::end_step() {
    if (peak_hold_ && free_twin_) {
        spin_free_twin();
    }
    const double torque = brake_.torque_Nm(valve_.pressure_Pa() + p_alt_Pa_);
    EndEval e = end_;
    if (!e.ready) {
        const Eval s = eval<false>(step_s_, omega_, v_, torque);
        e = EndEval{true, s.fx_N, s.slip, s.mu};
    }
    end_.ready = false;
    const double mean_fx = (fx_sum_ + 0.5 * (e.fx_N - fx_first_)) / n_;  // trapezoid rule over the sub-steps
    const double r = in_.r0_m + in_.dr_mps * step_s_;
    truth_.omega_rad_s = omega_;
    truth_.slip = e.slip;
    truth_.mu = e.mu;
    truth_.mu_peak = speed_factor_at(step_s_) * curve_->shape_peak();
    truth_.slip_peak = curve_->slip_opt();   // lambda_opt does not depend on v
    truth_.normal_load_N = std::max(in_.fz0_N + in_.dfz_Nps * step_s_, 0.0);
    truth_.rolling_radius_m = r;
    truth_.grip_moment_Nm = r * e.fx_N;  // eq. 6
    truth_.pressure_Pa = valve_.pressure_Pa() + p_alt_Pa_;  // both piston sets, in torque terms
    truth_.torque_Nm = torque;
    return mean_fx;
}

}  // namespace sim
