#include "runner/metrics.hpp"

#include <algorithm>

namespace sim {

namespace {
// eq. 47 as a share of the friction the runway offered, never below 0: a wheel that was not braked used none of
// it (its tyre drags it forward against rolling resistance, a slightly negative mu integral, and that is 0 %).
double efficiency_of(double mu_int, double mu_max_int) {
    return (mu_max_int > 0.0) ? std::max(0.0, 100.0 * mu_int / mu_max_int) : 0.0;
}
}  // namespace

MetricsAccumulator::MetricsAccumulator(int wheels) : acc_(static_cast<size_t>(std::max(wheels, 0))) {}

void MetricsAccumulator::add(int wheel, double dt_s, double mu, double mu_max, double slip, bool ndi_active) {
    Acc& a = acc_.at(static_cast<size_t>(wheel));
    a.mu_int += mu * dt_s;
    a.mu_max_int += mu_max * dt_s;
    if ((a.prev_mu_max > 0.0) && (mu_max < kStepShare * a.prev_mu_max)) {
        a.step_time = a.time;
    }
    a.prev_mu_max = mu_max;
    a.time += dt_s;
    a.ndi_time += ndi_active ? dt_s : 0.0;
    a.max_slip = std::max(a.max_slip, slip);
    a.spun_up = a.spun_up || slip < kLockSlip;
    if (slip >= kLockSlip && a.spun_up) {  // a wheel at rest before touchdown has not locked: it has not spun up
        if (a.lock_run == 0.0) {
            a.run_after_step = (a.step_time >= 0.0) ? (a.time - dt_s) - a.step_time : -1.0;
        }
        a.lock_run += dt_s;
        if (a.lock_run > a.lock_max) {
            a.lock_max = a.lock_run;
            a.max_after_step = a.run_after_step;
        }
    } else {
        a.lock_run = 0.0;
    }
}

WheelMetrics MetricsAccumulator::wheel(int i) const {
    const Acc& a = acc_.at(static_cast<size_t>(i));
    WheelMetrics m;
    m.efficiency_pct = efficiency_of(a.mu_int, a.mu_max_int);
    m.max_lock_s = a.lock_max;
    m.max_slip = a.max_slip;
    m.ndi_share = (a.time > 0.0) ? a.ndi_time / a.time : 0.0;
    m.lock_after_step_s = a.max_after_step;
    return m;
}

double MetricsAccumulator::overall_efficiency_pct() const {
    double num = 0.0;
    double den = 0.0;
    for (const Acc& a : acc_) {
        num += a.mu_int;
        den += a.mu_max_int;
    }
    return efficiency_of(num, den);
}

double MetricsAccumulator::overall_max_lock_s() const {
    double m = 0.0;
    for (const Acc& a : acc_) {
        m = std::max(m, a.lock_max);
    }
    return m;
}

double MetricsAccumulator::overall_lock_after_step_s() const {
    double m = 0.0;
    double after = -1.0;
    for (const Acc& a : acc_) {
        if (a.lock_max > m) {
            m = a.lock_max;
            after = a.max_after_step;
        }
    }
    return after;
}

}  // namespace sim
