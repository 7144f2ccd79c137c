// The four braked wheels of an aircraft step side by side in the four lanes of AVX2 registers. Each lane does
// the operations of BrakedWheel::substep_impl<true> and eval<true> for an axle-driven wheel (mass 0, no peak
// hold) in the same IEEE order, so that the bits are those of the scalar sub-steps: the branches become lane
// selects, std::max(a, b) becomes a < b ? b : a, and the friction exponential is exp_fma's operations lane by
// lane. What stays per wheel: the surface change (update_surface) and the speedometer's edges.
#include <immintrin.h>

#include <cmath>
#include <cstdint>

#include "plant/aircraft_params.hpp"
#include "plant/braked_wheel.hpp"
#include "plant/exp_fma.hpp"

namespace sim {

namespace {

using V4 = double __attribute__((vector_size(32)));
using M4 = long long __attribute__((vector_size(32)));           // lane masks (all ones = true)
using U4 = unsigned long long __attribute__((vector_size(32)));  // lane bits

constexpr int kLanes = 4;
using wheel_step::kInvJ;
using wheel_step::kRosGamma;
using wheel_step::kTeethPerRad;

[[gnu::target("avx2,fma"), gnu::always_inline]] inline V4 splat(double x) { return V4{x, x, x, x}; }
// std::max and std::min lane by lane, with their choice of operand on ties, signed zeros and NaN.
[[gnu::target("avx2,fma"), gnu::always_inline]] inline V4 vmax(V4 a, V4 b) { return a < b ? b : a; }
[[gnu::target("avx2,fma"), gnu::always_inline]] inline V4 vmin(V4 a, V4 b) { return b < a ? b : a; }
[[gnu::target("avx2,fma"), gnu::always_inline]] inline bool any(M4 m) {
    return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) != 0;  // the lanes' sign bits
}

[[gnu::target("avx2,fma"), gnu::always_inline]] inline V4 fma4(V4 a, V4 b, V4 c) {
    return reinterpret_cast<V4>(_mm256_fmadd_pd(reinterpret_cast<__m256d>(a), reinterpret_cast<__m256d>(b),
                                                reinterpret_cast<__m256d>(c)));
}

// exp_fma (exp_fma.hpp) in four lanes; lanes in `needed` outside its fast range go to std::exp.
[[gnu::target("avx2,fma"), gnu::always_inline]] inline V4 exp4(V4 x, M4 needed) {
    using namespace exp_fma_detail;
    const U4 ix = reinterpret_cast<U4>(x);
    const U4 abstop = (ix >> 52U) & 0x7ffU;
    const M4 slow = (abstop - kFastTopLow > kFastTopSpan) & needed;
    const V4 z = fma4(x, splat(kInvLn2N), splat(kShift));
    const U4 ki = reinterpret_cast<U4>(z);
    const V4 kd = z - splat(kShift);
    V4 r = fma4(kd, splat(kNegLn2HiN), x);
    r = fma4(kd, splat(kNegLn2LoN), r);
    const U4 idx = 2U * (ki & kIndexMask);
    const U4 top = ki << kTopShift;
    U4 tail_bits;
    U4 sbits;
    for (int i = 0; i < kLanes; ++i) {
        tail_bits[i] = kTable[idx[i]];
        sbits[i] = kTable[idx[i] + 1U] + top[i];
    }
    const V4 r_tail = r + reinterpret_cast<V4>(tail_bits);
    const V4 p23 = fma4(r, splat(kC3), splat(kC2));
    const V4 r2 = r * r;
    const V4 p45 = fma4(r, splat(kC5), splat(kC4));
    const V4 tmp = fma4(r2 * r2, p45, fma4(p23, r2, r_tail));
    const V4 scale = reinterpret_cast<V4>(sbits);
    V4 y = fma4(scale, tmp, scale);
    if (any(slow)) {
        for (int i = 0; i < kLanes; ++i) {
            if (slow[i] != 0) {
                y[i] = std::exp(x[i]);
            }
        }
    }
    return y;
}

// What eval() returns that the sub-step uses (f_v is the prescribed ramp, j_vw = j_vv = 0 on an axle).
struct Eval4 {
    V4 f_w;
    V4 j_ww;
    V4 j_wv;
    V4 fx_N;
    V4 slip;
    V4 mu;
};

// Per-lane constants of one outer step (rebuilt for a lane when its surface changes).
struct Lanes {
    V4 r0, dr, fz0, dfz, v0, dv;  // WheelStepInputs
    V4 s0, ds;                    // speed factor ramp
    V4 c1, c2, c3, shape1;        // friction curve, and its sliding value mu(1) / s
    V4 next_change;
    V4 gain;                           // brake gain [Nm/Pa]
    V4 phi00, phi01, phi10, phi11;     // valve transition matrix
    V4 cmd;                            // valve command
    V4 supply;                         // valve supply port pressure (its upper limit)
    V4 p_alt;                          // alternate piston set's pressure over the outer step
    M4 moving;                         // valve not stuck
};

}  // namespace

bool BrakedWheel::x4_applies(const BrakedWheel* wheels, int count) {
    if (count != kLanes) {
        return false;
    }
    for (int i = 0; i < kLanes; ++i) {
        if (wheels[i].peak_hold_ || wheels[i].in_.mass_kg > 0.0 || wheels[i].h_ != wheels[0].h_ ||
            wheels[i].t0_ns_ != wheels[0].t0_ns_) {
            return false;
        }
    }
    return true;
}

bool BrakedWheel::peak_hold_x4_applies(const BrakedWheel* wheels, int count) {
    if (count != kLanes) {
        return false;
    }
    for (int i = 0; i < kLanes; ++i) {
        if (!wheels[i].peak_hold_ || wheels[i].in_.mass_kg > 0.0 || wheels[i].h_ != wheels[0].h_ ||
            wheels[i].n_ != wheels[0].n_) {
            return false;
        }
    }
    return true;
}

[[gnu::target("avx2,fma")]] void BrakedWheel::substeps_peak_hold_x4(BrakedWheel* w, int n) {
    V4 fz0, dfz, s0, ds, peak, v0, dv, x, v, next_change, fx_sum, fx_first;
    const auto load_surface = [&](int i) {
        s0[i] = w[i].s0_;
        ds[i] = w[i].ds_;
        peak[i] = w[i].peak_share_ * w[i].curve_->shape_peak();
        next_change[i] = w[i].next_change_m_;
    };
    for (int i = 0; i < kLanes; ++i) {
        const BrakedWheel& b = w[i];
        fz0[i] = b.in_.fz0_N;
        dfz[i] = b.in_.dfz_Nps;
        v0[i] = b.in_.v0_mps;
        dv[i] = b.in_.dv_mps2;
        x[i] = b.x_;
        v[i] = b.v_;
        fx_sum[i] = b.fx_sum_;
        fx_first[i] = b.fx_first_;
        load_surface(i);
    }
    const double h = w[0].h_;
    V4 v1 = v;
    for (int k = 0; k < n; ++k) {
        const double t = h * k;
        const double t1 = t + h;
        const M4 crossed = x >= next_change;
        if (any(crossed)) {
            for (int i = 0; i < kLanes; ++i) {
                if (crossed[i] != 0) {
                    w[i].update_surface(x[i]);
                    load_surface(i);
                }
            }
        }
        // F_x = F_z mu_max(v) on the prescribed axle ramp (substep_peak_hold).
        const V4 fz = vmax(fz0 + dfz * t, splat(0.0));
        const V4 fx = fz * ((s0 + ds * t) * peak);
        if (k == 0) {
            fx_first = fx;
        }
        fx_sum += fx;
        v1 = vmax(v0 + dv * t1, splat(0.0));
        x += 0.5 * h * (v + v1);
        v = v1;
    }
    const double t_end = h * (n - 1) + h;  // t1 of the last sub-step, as substep_peak_hold computes it
    for (int i = 0; i < kLanes; ++i) {
        BrakedWheel& b = w[i];
        b.x_ = x[i];
        b.v_ = v[i];
        b.fx_sum_ = fx_sum[i];
        b.fx_first_ = fx_first[i];
        if (n > 0) {
            b.omega_ = std::max(v1[i] * (1.0 - b.curve_->slip_opt()) / (b.in_.r0_m + b.in_.dr_mps * t_end), 0.0);
        }
    }
}

namespace {

[[gnu::target("avx2,fma"), gnu::always_inline]] inline Eval4 eval4(const Lanes& c, double t, V4 omega, V4 v,
                                                                     V4 torque_Nm) {
    const V4 r = c.r0 + c.dr * t;
    const V4 fz = vmax(c.fz0 + c.dfz * t, splat(0.0));
    const V4 s = c.s0 + c.ds * t;
    const M4 creep = v < params::kCreepSpeed_mps;
    // Creep: rolls with the axle, F_x = T_b / r, or locked and sliding when T_b exceeds r F_z mu(1).
    const V4 mu_lock = s * c.shape1;
    const M4 locked = torque_Nm >= r * fz * mu_lock;
    const V4 slip_creep = locked ? splat(1.0) : splat(0.0);
    const V4 fx_creep = locked ? fz * mu_lock : torque_Nm / r;
    // Slip (eq. 4), friction (eq. 3) by FrictionCurve::eval_with, rotation (eq. 2) and its Jacobian.
    const V4 inv_vm = 1.0 / vmax(v, splat(params::kSlipSpeedFloor_mps));
    const V4 slip = (v - r * omega) * inv_vm;
    const V4 a = reinterpret_cast<V4>(reinterpret_cast<U4>(slip) & ~(U4{} + (1ULL << 63U)));  // fabs
    const V4 e = exp4(-c.c2 * a, ~creep);
    const V4 m = c.c1 * (1.0 - e) - c.c3 * a;
    const V4 d = c.c1 * c.c2 * e - c.c3;
    const V4 mu = s * (slip < 0.0 ? -m : m);
    const V4 dmu = s * d;
    const V4 fx = fz * mu;
    const V4 dslip_dw = -r * inv_vm;
    const V4 dslip_dv = v > params::kSlipSpeedFloor_mps ? r * omega * inv_vm * inv_vm : inv_vm;
    const V4 dfx = fz * dmu;
    const M4 rests = creep | ((omega <= 0.0) & (r * fx <= torque_Nm));  // creep, or held by static brake friction
    Eval4 out;
    out.f_w = rests ? splat(0.0) : (r * fx - torque_Nm) * kInvJ;
    out.j_ww = rests ? splat(0.0) : r * dfx * dslip_dw * kInvJ;
    out.j_wv = rests ? splat(0.0) : r * dfx * dslip_dv * kInvJ;
    out.fx_N = creep ? fx_creep : fx;
    out.slip = creep ? slip_creep : slip;
    out.mu = creep ? (fz > 0.0 ? fx_creep / fz : splat(0.0)) : mu;
    return out;
}

}  // namespace

// The lanes' state between sub-steps, and their load from and store back to the four wheels.
struct LaneState {
    V4 omega, v, x, p, dp, fx_sum, fx_first;
};

struct WheelLanes {
    static void load(const BrakedWheel* w, Lanes& c, LaneState& st);
    static void load_surface(const BrakedWheel& b, Lanes& c, int i);
    static void store(BrakedWheel* w, const Lanes& c, const LaneState& st);
};

[[gnu::target("avx2,fma")]] void WheelLanes::load(const BrakedWheel* w, Lanes& c, LaneState& st) {
    for (int i = 0; i < kLanes; ++i) {
        const BrakedWheel& b = w[i];
        c.r0[i] = b.in_.r0_m;
        c.dr[i] = b.in_.dr_mps;
        c.fz0[i] = b.in_.fz0_N;
        c.dfz[i] = b.in_.dfz_Nps;
        c.v0[i] = b.in_.v0_mps;
        c.dv[i] = b.in_.dv_mps2;
        load_surface(b, c, i);
        c.gain[i] = b.brake_.gain_Nm_per_Pa();
        c.phi00[i] = b.valve_.phi_[0][0];
        c.phi01[i] = b.valve_.phi_[0][1];
        c.phi10[i] = b.valve_.phi_[1][0];
        c.phi11[i] = b.valve_.phi_[1][1];
        c.cmd[i] = b.valve_.cmd_Pa_;
        c.supply[i] = b.valve_.supply_Pa_;
        c.p_alt[i] = b.p_alt_Pa_;
        c.moving[i] = b.valve_.mode_ == ServoValve::Mode::kStuck ? 0 : -1;
        st.omega[i] = b.omega_;
        st.v[i] = b.v_;
        st.x[i] = b.x_;
        st.p[i] = b.valve_.p_Pa_;
        st.dp[i] = b.valve_.dp_Pa_s_;
        st.fx_sum[i] = b.fx_sum_;
        st.fx_first[i] = b.fx_first_;
    }
}

void WheelLanes::load_surface(const BrakedWheel& b, Lanes& c, int i) {
    c.s0[i] = b.s0_;
    c.ds[i] = b.ds_;
    c.c1[i] = b.curve_->c1();
    c.c2[i] = b.curve_->c2();
    c.c3[i] = b.curve_->c3();
    c.shape1[i] = b.curve_->shape_locked();
    c.next_change[i] = b.next_change_m_;
}

[[gnu::target("avx2,fma")]] void WheelLanes::store(BrakedWheel* w, const Lanes& c, const LaneState& st) {
    // end_step's evaluation at the step's end, here in the lanes (BrakedWheel::end_step takes it).
    const Eval4 end = eval4(c, w[0].step_s_, st.omega, st.v, c.gain * (st.p + c.p_alt));
    for (int i = 0; i < kLanes; ++i) {
        BrakedWheel& b = w[i];
        b.end_ = BrakedWheel::EndEval{true, end.fx_N[i], end.slip[i], end.mu[i]};
        b.omega_ = st.omega[i];
        b.v_ = st.v[i];
        b.x_ = st.x[i];
        b.valve_.p_Pa_ = st.p[i];
        b.valve_.dp_Pa_s_ = st.dp[i];
        b.fx_sum_ = st.fx_sum[i];
        b.fx_first_ = st.fx_first[i];
    }
}

[[gnu::target("avx2,fma")]] void BrakedWheel::substeps_x4(BrakedWheel* w, int n) {
    Lanes c;
    LaneState st;
    WheelLanes::load(w, c, st);
    V4& omega = st.omega;
    V4& v = st.v;
    V4& x = st.x;
    V4& p = st.p;
    V4& dp = st.dp;
    V4& fx_sum = st.fx_sum;
    V4& fx_first = st.fx_first;
    const double h = w[0].h_;
    const double gh = kRosGamma * h;
    const double t0_ns = w[0].t0_ns_;
    const V4 c_ros = splat(-gh * 0.0);  // -g h j_vw, j_vw = 0 on an axle
    const V4 d_ros = splat(1.0 - gh * 0.0);
    for (int k = 0; k < n; ++k) {
        const double t = h * k;
        const double t1 = t + h;
        const M4 crossed = x >= c.next_change;
        if (any(crossed)) {
            for (int i = 0; i < kLanes; ++i) {
                if (crossed[i] != 0) {
                    w[i].update_surface(x[i]);  // a mu step where this wheel's contact point crosses it
                    WheelLanes::load_surface(w[i], c, i);
                }
            }
        }
        const V4 torque0 = c.gain * (p + c.p_alt);
        // ServoValve::step: x+ = Phi (x - x_eq) + x_eq, clamped to the hydraulic limits; a stuck spool holds.
        {
            const V4 dev = p - c.cmd;
            V4 pn = c.phi00 * dev + c.phi01 * dp + c.cmd;
            V4 vn = c.phi10 * dev + c.phi11 * dp;
            const M4 hi = pn >= c.supply;
            const M4 lo = ~hi & (pn <= params::kPressureMin_Pa);
            vn = hi ? vmin(vn, splat(0.0)) : (lo ? vmax(vn, splat(0.0)) : vn);
            pn = hi ? c.supply : (lo ? splat(params::kPressureMin_Pa) : pn);
            p = c.moving ? pn : vmin(p, c.supply);
            dp = c.moving ? vn : dp;
        }
        const V4 torque1 = c.gain * (p + c.p_alt);

        const Eval4 e0 = eval4(c, t, omega, v, torque0);
        if (k == 0) {
            fx_first = e0.fx_N;
        }
        fx_sum += e0.fx_N;
        // ROS2 as in substep_impl, with f_v = dv and j_vw = j_vv = 0.
        const V4 a = 1.0 - gh * e0.j_ww;
        const V4 b = -gh * e0.j_wv;
        const V4 inv_det = 1.0 / (a * d_ros - b * c_ros);
        const V4 k1w = (d_ros * e0.f_w - b * c.dv) * inv_det;
        const V4 k1v = (a * c.dv - c_ros * e0.f_w) * inv_det;
        const Eval4 e1 = eval4(c, t1, vmax(omega + h * k1w, splat(0.0)), v + h * k1v, torque1);
        const V4 rw = e1.f_w - 2.0 * k1w;
        const V4 rv = c.dv - 2.0 * k1v;
        const V4 k2w = (d_ros * rw - b * rv) * inv_det;

        const V4 v1 = vmax(c.v0 + c.dv * t1, splat(0.0));
        V4 w1 = omega + h * (1.5 * k1w + 0.5 * k2w);
        const M4 creep = v < params::kCreepSpeed_mps;
        if (any(creep)) {
            w1 = creep ? v1 * (1.0 - e0.slip) / (c.r0 + c.dr * t1) : w1;  // kinematic in creep
        }
        w1 = vmax(w1, splat(0.0));
        const V4 dphase = 0.5 * h * (omega + w1) * kTeethPerRad;
        const double edge_t0_ns = t0_ns + t * 1e9;
        for (int i = 0; i < kLanes; ++i) {
            w[i].speedometer_.advance(dphase[i], edge_t0_ns, h * 1e9);
        }
        x += 0.5 * h * (v + v1);
        omega = w1;
        v = v1;
    }
    WheelLanes::store(w, c, st);
}

}  // namespace sim
