#include "plant/pressure_transducer.hpp"

#include <algorithm>
#include <cmath>

#include "plant/aircraft_params.hpp"

namespace sim {

double PressureTransducer::quantise(double pressure_Pa) {
    constexpr double kMaxCode = static_cast<double>((1 << params::kTransducerBits) - 1);
    constexpr double kLsb_Pa = params::kTransducerFullScale_Pa / kMaxCode;
    const double code = std::clamp(std::nearbyint(pressure_Pa / kLsb_Pa), 0.0, kMaxCode);
    return code * kLsb_Pa;
}

double PressureTransducer::sample(double true_pressure_Pa) {
    switch (mode_) {
        case Mode::kFailedLow:
            reading_Pa_ = 0.0;
            break;
        case Mode::kFailedHigh:
            reading_Pa_ = params::kTransducerFullScale_Pa;
            break;
        case Mode::kStuck:
            break;  // frozen at the last reading
        case Mode::kOk:
        default:
            reading_Pa_ = quantise(true_pressure_Pa);
            break;
    }
    return reading_Pa_;
}

}  // namespace sim
