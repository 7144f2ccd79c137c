// A320-class aircraft plant: the airframe on its gears (airframe.hpp) and four braked main wheels (0, 1 left,
// 2, 3 right; braked_wheel.hpp), each with its own valve, brake, transducer, speedometer and faults, and the
// hydraulic system that supplies them (hydraulic_system.hpp: normal and alternate paths).
// Multirate (step_plan.hpp): per tick params::kAirframeSubsteps airframe RK4 steps, within each
// params::kWheelSubsteps / params::kAirframeSubsteps wheel sub-steps, with the
// airframe's axle speed, load and radius extrapolated linearly (rates from the previous airframe step), and the
// wheels' mean tyre forces fed back to the airframe (the impulse the wheels exerted over the step).
#ifndef SIM_PLANT_AIRCRAFT_MODEL_HPP
#define SIM_PLANT_AIRCRAFT_MODEL_HPP

#include <array>
#include <cstdint>

#include "plant/airframe.hpp"
#include "plant/braked_wheel.hpp"
#include "plant/hydraulic_system.hpp"
#include "plant/plant.hpp"
#include "plant/pilot_model.hpp"
#include "plant/runway.hpp"
#include "plant/touchdown_model.hpp"

namespace sim {

class AircraftModel final : public Plant {
public:
    explicit AircraftModel(const PlantConfig& config);

    int braked_wheels() const override { return kMaxBrakedWheels; }
    void set_valve_command(int wheel, double pressure_cmd_Pa) override;
    void advance(double dt_s) override;
    void mark_brake_onset() override { onset_m_ = airframe_.state()[Airframe::kPath]; }
    void set_peak_hold(bool on, double share_of_peak) override;
    void set_faults(int wheel, const WheelFaults& faults) override;

    double time_s() const override { return static_cast<double>(time_ns_) * 1e-9; }
    double speed_mps() const override { return airframe_.speed_mps(); }
    double distance_m() const override { return airframe_.state()[Airframe::kPath]; }
    double distance_since_onset_m() const override { return distance_m() - onset_m_; }
    WheelTruth wheel(int i) const override;
    ToothEdges tooth_edges(int i) const override;
    double pressure_transducer_Pa(int i) const override;
    double pitch_rad() const override { return airframe_.state()[Airframe::kTheta]; }  // nose-up positive
    bool weight_on_wheels() const override;
    LandingTruth landing_truth() const override;
    void set_alternate_valve_command(int wheel, double pressure_cmd_Pa) override;
    void set_normal_shutoff(bool shut) override { hydraulics_.set_shutoff(shut); }
    void set_hydraulic_faults(const HydraulicFaults& faults) override { hydraulics_.set_faults(faults); }
    HydraulicReadings hydraulic_readings() const override { return hydraulics_.readings(); }
    HydraulicTruth hydraulic_truth() const override { return hydraulics_.truth(); }
    const TouchdownModel& touchdown() const { return touchdown_; }

    const Airframe& airframe() const { return airframe_; }

private:
    static bool valid(int i) { return i >= 0 && i < kMaxBrakedWheels; }

    PlantConfig config_;
    Runway runway_;
    Airframe airframe_;
    TouchdownModel touchdown_;
    PilotModel pilot_;
    std::array<BrakedWheel, kMaxBrakedWheels> wheels_;
    HydraulicSystem hydraulics_;
    std::array<WheelContact, kMaxBrakedWheels> last_contact_{};  // at the previous airframe step start
    GroundForces forces_{};
    int64_t time_ns_ = 0;
    double onset_m_ = 0.0;
};

}  // namespace sim

#endif  // SIM_PLANT_AIRCRAFT_MODEL_HPP
