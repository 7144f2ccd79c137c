#include "link/synthetic_sensors.hpp"

#include <cmath>

namespace sim {
namespace {
constexpr double kTickS = 0.007;
constexpr double kRadius_m = 0.56;
constexpr double kToothRad = 2.0 * 3.14159265358979323846 / 64.0;
constexpr int kSubSteps = 70;  // 100 us edge-time resolution
}  // namespace

SyntheticSensors::SyntheticSensors() = default;

hal::SensorFrame SyntheticSensors::next() {
    hal::SensorFrame f{};
    const double t0 = kTickS * tick_;
    for (uint32_t w = 0U; w < hal::kWheelChannels; ++w) {
        for (int s = 0; s < kSubSteps; ++s) {
            const double t = t0 + kTickS * s / kSubSteps;
            const double v = std::fmax(0.0, 70.0 - 2.8 * std::fmax(0.0, t - 0.5));
            // Wheel slip grows with a per-wheel rate and lock-ups around 3.5 s on wheels 2, 3 (skid-like dips).
            double slip = 0.02 + 0.01 * w + 0.05 * std::sin(0.9 * t + w);
            if (w >= 2U && t > 3.5 && t < 4.2) {
                slip += 0.5 * std::sin((t - 3.5) * 4.48);
            }
            const double omega = v * (1.0 - std::fmin(0.95, std::fmax(0.0, slip))) / kRadius_m;
            angle_rad_[w] += omega * kTickS / kSubSteps;
            const auto count = static_cast<uint32_t>(angle_rad_[w] / kToothRad);
            if (count != edges_[w]) {
                edges_[w] = count;
                last_edge_us_[w] = static_cast<uint32_t>(std::llround(t * 1.0e6));
            }
        }
        f.wheel[w].edge_count = edges_[w];
        f.wheel[w].last_edge_time_us = last_edge_us_[w];
        const double p = (t0 < 0.5) ? 0.0 : std::fmin(1.2e7, (t0 - 0.5) * 6.0e6) * (1.0 + 0.05 * std::sin(7.0 * t0 + w));
        f.pressure_Pa[w] = static_cast<float>(p);
    }
    f.tick = tick_;
    f.timer_us = static_cast<uint32_t>(std::llround(t0 * 1.0e6));
    f.last_tick_cycles = 0U;
    f.pilot.pedal_left_01 = static_cast<float>(std::fmin(1.0, std::fmax(0.0, (t0 - 1.0) * 0.4)));
    f.pilot.pedal_right_01 = static_cast<float>(std::fmin(1.0, std::fmax(0.0, (t0 - 1.2) * 0.35)));
    f.pilot.autobrake = (t0 < 6.0) ? hal::AutobrakeSelector::kMed : hal::AutobrakeSelector::kOff;
    f.discretes.weight_on_wheels = t0 > 0.2;
    f.discretes.brake_enable = t0 > 0.5;
    f.discretes.program_pins_wheels = 4U;
    f.discretes.gross_weight_kg = (tick_ % 500U == 499U) ? 0.0f : 61000.0f;  // an invalid bus word now and then
    ++tick_;
    return f;
}

}  // namespace sim
