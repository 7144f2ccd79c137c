// Brake pressure transducer: 12-bit quantisation over 0..25 MPa, with the failed-low, failed-high and stuck faults.
#ifndef SIM_PLANT_PRESSURE_TRANSDUCER_HPP
#define SIM_PLANT_PRESSURE_TRANSDUCER_HPP

namespace sim {

class PressureTransducer {
public:
    enum class Mode { kOk, kFailedLow, kFailedHigh, kStuck };

    void set_fault(Mode mode) { mode_ = mode; }
    // Sample the true pressure (once per tick); returns and holds the reading.
    double sample(double true_pressure_Pa);
    double reading_Pa() const { return reading_Pa_; }

    static double quantise(double pressure_Pa);

private:
    Mode mode_ = Mode::kOk;
    double reading_Pa_ = 0.0;
};

}  // namespace sim

#endif  // SIM_PLANT_PRESSURE_TRANSDUCER_HPP
