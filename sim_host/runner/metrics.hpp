// Run metrics: stopping distance, braking efficiency (eq. 47), lock time, per braked wheel and overall.
#ifndef SIM_RUNNER_METRICS_HPP
#define SIM_RUNNER_METRICS_HPP

#include <vector>

namespace sim {

struct WheelMetrics {
    double efficiency_pct = 0.0;   // eq. 47: 100 * int mu dt / int mu_max dt over the braking process, >= 0
    double max_lock_s = 0.0;       // longest continuous time at slip >= 0.9 above v_end
    double max_slip = 0.0;
    double ndi_share = 0.0;        // share of braking ticks with the NDI law active
    // Of the longest lock: time from the wheel's last friction step down (its mu_max falling below kStepShare of the
    // tick before: a strip boundary, not the speed dependence of one curve) to the lock's start; < 0: no step before.
    double lock_after_step_s = -1.0;
};

class MetricsAccumulator {
public:
    static constexpr double kLockSlip = 0.9;
    static constexpr double kStepShare = 0.8;
    explicit MetricsAccumulator(int wheels);
    // One braking sample of duration dt_s for wheel i.
    void add(int wheel, double dt_s, double mu, double mu_max, double slip, bool ndi_active);
    WheelMetrics wheel(int i) const;
    double overall_efficiency_pct() const;
    double overall_max_lock_s() const;
    double overall_lock_after_step_s() const;   // lock_after_step_s of the wheel with the longest lock

private:
    struct Acc {
        double mu_int = 0.0, mu_max_int = 0.0, lock_run = 0.0, lock_max = 0.0, max_slip = 0.0;
        double time = 0.0, ndi_time = 0.0;
        double prev_mu_max = -1.0, step_time = -1.0, run_after_step = -1.0, max_after_step = -1.0;
        bool spun_up = false;  // slip has been below kLockSlip once (a touchdown starts with the wheels at rest)
    };
    std::vector<Acc> acc_;
};

}  // namespace sim

#endif  // SIM_RUNNER_METRICS_HPP
