// What the lockstep runner records of each tick: the trace row (plant truth beside the firmware's output), the
// landing sample, and the BCU's response to injected faults (when a fault bit latched and an alert was raised).
#ifndef SIM_RUNNER_RUN_RECORD_HPP
#define SIM_RUNNER_RUN_RECORD_HPP

#include <cstdint>

#include "common/bcu_io.hpp"
#include "plant/plant.hpp"
#include "runner/landing_metrics.hpp"
#include "runner/lockstep_runner.hpp"

namespace sim {

LandingSample landing_sample(const Plant& plant, const bcu::BcuOutput& out, bool wow, int n);
// The landing columns of a trace row; decel_mps2 = the recorder's smoothed true deceleration.
TraceLanding trace_landing(const LandingSample& s, double decel_mps2);
// One trace row of n braked wheels (distance 0 before brake onset).
TraceRow trace_row(const Plant& plant, const bcu::BcuOutput& out, int n, bool braking, const TraceLanding& landing);

// Records into RunResult when the BCU first latched a new fault bit and first raised a new failure alert after the
// first injected fault, and every tick's alerts and the final output.
class FaultResponse {
public:
    // The first fault was applied now: what the BCU showed before it is the reference.
    void faults_applied(const bcu::BcuOutput& before, double t_s, RunResult& r);
    void add(const bcu::BcuOutput& out, double t_s, RunResult& r) const;

private:
    uint32_t faults_before_ = 0;
    uint32_t alerts_before_ = 0;
};

}  // namespace sim

#endif  // SIM_RUNNER_RUN_RECORD_HPP
