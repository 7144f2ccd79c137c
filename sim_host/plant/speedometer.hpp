// Tooth-wheel speedometer (N = 100 teeth, eq. 12): the wheel angle is tracked in tooth pitches; each crossed tooth
// boundary gives an edge whose time is interpolated linearly inside the sub-step and latched in whole microseconds
// (floor, uint32, wraps). Fault modes: open, stuck, noise, spikes, missing teeth (WheelFaults).
#ifndef SIM_PLANT_SPEEDOMETER_HPP
#define SIM_PLANT_SPEEDOMETER_HPP

#include <cstdint>
#include <random>

#include "plant/plant.hpp"

namespace sim {

class Speedometer {
public:
    using Mode = WheelFaults::Speedometer;

    explicit Speedometer(uint32_t seed);

    void set_fault(Mode mode, double level, double now_ns);
    // The wheel turned from phase p0 by dphase tooth pitches (>= 0) during the sub-step [t0_ns, t0_ns + h_ns].
    void advance(double dphase_teeth, double t0_ns, double h_ns) {
        const double p1 = phase_ + dphase_teeth;
        if (p1 < 1.0 && mode_ != Mode::kSpikes) {
            phase_ = p1;  // no boundary crossed in this sub-step (the common case)
            return;
        }
        if (p1 < 2.0 && mode_ == Mode::kOk) {
            // One boundary, fault free (the common case at high wheel speed): advance_edges' arithmetic, first edge.
            ++true_edges_;
            latch(t0_ns + (1.0 - phase_) * (h_ns / dphase_teeth));
            phase_ = p1 - 1.0;
            return;
        }
        advance_edges(dphase_teeth, t0_ns, h_ns);
    }

    ToothEdges edges() const { return ToothEdges{count_, last_us_}; }
    double phase_teeth() const { return phase_; }        // fraction of a pitch past the last boundary
    uint64_t true_edges() const { return true_edges_; }  // boundaries crossed, fault free

private:
    void advance_edges(double dphase_teeth, double t0_ns, double h_ns);
    void latch(double t_ns) {
        if (t_ns < last_latched_ns_) {
            t_ns = last_latched_ns_;  // a capture timer cannot latch an earlier time than the previous edge
        }
        last_latched_ns_ = t_ns;
        ++count_;
        last_us_ = static_cast<uint32_t>(static_cast<uint64_t>(t_ns * 1e-3));  // t_ns >= 0: truncation is floor
    }
    bool tooth_missing(uint64_t edge_index) const;
    void schedule_spike(double from_ns);

    Mode mode_ = Mode::kOk;
    double level_ = 0.0;
    double phase_ = 0.0;
    uint64_t true_edges_ = 0;
    uint32_t count_ = 0;
    uint32_t last_us_ = 0;
    double last_latched_ns_ = 0.0;
    double next_spike_ns_ = 0.0;
    std::mt19937 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace sim

#endif  // SIM_PLANT_SPEEDOMETER_HPP
