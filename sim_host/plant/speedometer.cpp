#include "plant/speedometer.hpp"

#include <cmath>

#include "plant/aircraft_params.hpp"

namespace sim {

namespace {
constexpr int kSpikeBurstEdges = 3;             // [est] one EMI burst = 3 spurious edges ...
constexpr double kSpikeBurstSpacing_ns = 10e3;  // ... 10 us apart

// floor(x) for 0 <= x < 2^53 by truncation: the same value as std::floor, without its emulation on CPUs where
// the baseline instruction set has no rounding instruction (x86-64 before SSE4.1).
double floor_nonneg(double x) { return static_cast<double>(static_cast<uint64_t>(x)); }
}  // namespace

Speedometer::Speedometer(uint32_t seed) : rng_(seed) {}

void Speedometer::set_fault(Mode mode, double level, double now_ns) {
    const bool spikes_start = mode == Mode::kSpikes && (mode_ != Mode::kSpikes || level != level_);
    mode_ = mode;
    level_ = level;
    if (spikes_start) {
        schedule_spike(now_ns);
    }
}

void Speedometer::schedule_spike(double from_ns) {
    if (level_ <= 0.0) {
        next_spike_ns_ = INFINITY;
        return;
    }
    // Poisson process of rate level [1/s]: exponential inter-arrival times.
    std::exponential_distribution<double> gap(level_);
    next_spike_ns_ = from_ns + gap(rng_) * 1e9;
}

bool Speedometer::tooth_missing(uint64_t edge_index) const {
    // Fixed damaged teeth: tooth j of the N on the wheel is missing when floor((j+1) f) > floor(j f), which spreads
    // The nearest whole number to f N of missing teeth, evenly around the wheel (a deterministic pattern tied to wheel angle).
    const double j = static_cast<double>(edge_index % static_cast<uint64_t>(params::kTeethPerRev));
    return std::floor((j + 1.0) * level_) > std::floor(j * level_);
}

void Speedometer::advance_edges(double dphase_teeth, double t0_ns, double h_ns) {
    const double p0 = phase_;
    double p1 = p0 + dphase_teeth;
    if (p1 >= 1.0 && mode_ != Mode::kOpen) {
        // Boundaries at phase 1, 2, ...: edge k at fraction (k - p0) / dphase of the sub-step.
        const double inv = h_ns / dphase_teeth;
        for (double k = 1.0; k <= p1; k += 1.0) {
            const double t_ns = t0_ns + (k - p0) * inv;
            const uint64_t index = true_edges_++;
            if (mode_ == Mode::kMissingTeeth && tooth_missing(index)) {
                continue;
            }
            if (mode_ == Mode::kStuck) {
                // Counter stuck: the capture register still latches the edge time, the count does not move.
                last_us_ = static_cast<uint32_t>(static_cast<uint64_t>(std::floor(t_ns * 1e-3)));
                continue;
            }
            latch(mode_ == Mode::kNoise ? t_ns + level_ * 1e9 * normal_(rng_) : t_ns);
        }
    } else if (p1 >= 1.0) {
        true_edges_ += static_cast<uint64_t>(p1);  // open circuit: the wheel turns, nothing arrives
    }
    phase_ = p1 - floor_nonneg(p1);   // p1 >= 0: the phase never decreases
    if (mode_ == Mode::kSpikes) {
        const double t1_ns = t0_ns + h_ns;
        while (next_spike_ns_ <= t1_ns) {
            for (int i = 0; i < kSpikeBurstEdges; ++i) {
                latch(next_spike_ns_ + i * kSpikeBurstSpacing_ns);
            }
            schedule_spike(next_spike_ns_);
        }
    }
}

}  // namespace sim
