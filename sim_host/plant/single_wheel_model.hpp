// Single wheel (quarter-aircraft) model of section 2.1: eqs. 1-4 integrated in v and omega together (so the full
// eq. 5a dynamics, including the J / (m r^2) term, follows), F_z = m g, r = 0.55 m, optional drag k_d v^2.
#ifndef SIM_PLANT_SINGLE_WHEEL_MODEL_HPP
#define SIM_PLANT_SINGLE_WHEEL_MODEL_HPP

#include <cstdint>

#include "plant/braked_wheel.hpp"
#include "plant/plant.hpp"
#include "plant/runway.hpp"

namespace sim {

class SingleWheelModel final : public Plant {
public:
    // drag_Ns2pm2: k_d of the v^2 drag (params::kSingleWheelDrag_Ns2pm2 by default, 0 for the synthesis model).
    explicit SingleWheelModel(const PlantConfig& config, double drag_Ns2pm2);

    int braked_wheels() const override { return 1; }
    void set_valve_command(int wheel, double pressure_cmd_Pa) override;
    void advance(double dt_s) override;
    void mark_brake_onset() override { onset_m_ = distance_m_; }
    void set_peak_hold(bool on, double share_of_peak) override { wheel_.set_peak_hold(on, share_of_peak); }
    void set_faults(int wheel, const WheelFaults& faults) override;

    double time_s() const override { return static_cast<double>(time_ns_) * 1e-9; }
    double speed_mps() const override { return wheel_.v_mps(); }
    double distance_m() const override { return distance_m_; }
    double distance_since_onset_m() const override { return distance_m_ - onset_m_; }
    WheelTruth wheel(int i) const override;
    ToothEdges tooth_edges(int i) const override;
    double pressure_transducer_Pa(int i) const override;

private:
    PlantConfig config_;
    double drag_;
    Runway runway_;
    BrakedWheel wheel_;
    int64_t time_ns_ = 0;
    double distance_m_ = 0.0;
    double onset_m_ = 0.0;
    double accel_mps2_ = 0.0;  // last outer step's mean deceleration, predictor for the speed-factor ramp
};

}  // namespace sim

#endif  // SIM_PLANT_SINGLE_WHEEL_MODEL_HPP
