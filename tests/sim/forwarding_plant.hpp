// A plant that forwards every call to a real one: tests derive from it and override the calls they corrupt or
// watch (a state turning non-finite, an oracle on the valve commands).
#ifndef BCU_TESTS_SIM_FORWARDING_PLANT_HPP
#define BCU_TESTS_SIM_FORWARDING_PLANT_HPP

#include <memory>
#include <utility>

#include "plant/plant.hpp"

namespace sim_test {

class ForwardingPlant : public sim::Plant {
public:
    explicit ForwardingPlant(std::unique_ptr<sim::Plant> p) : p_(std::move(p)) {}
    int braked_wheels() const override { return p_->braked_wheels(); }
    void set_valve_command(int w, double c) override { p_->set_valve_command(w, c); }
    void advance(double dt) override { p_->advance(dt); }
    void mark_brake_onset() override { p_->mark_brake_onset(); }
    void set_peak_hold(bool on, double share_of_peak) override { p_->set_peak_hold(on, share_of_peak); }
    void set_faults(int w, const sim::WheelFaults& f) override { p_->set_faults(w, f); }
    double time_s() const override { return p_->time_s(); }
    double speed_mps() const override { return p_->speed_mps(); }
    double distance_m() const override { return p_->distance_m(); }
    double distance_since_onset_m() const override { return p_->distance_since_onset_m(); }
    sim::WheelTruth wheel(int i) const override { return p_->wheel(i); }
    sim::ToothEdges tooth_edges(int i) const override { return p_->tooth_edges(i); }
    double pressure_transducer_Pa(int i) const override { return p_->pressure_transducer_Pa(i); }
    double pitch_rad() const override { return p_->pitch_rad(); }
    bool weight_on_wheels() const override { return p_->weight_on_wheels(); }
    sim::LandingTruth landing_truth() const override { return p_->landing_truth(); }

protected:
    sim::Plant& inner() { return *p_; }
    const sim::Plant& inner() const { return *p_; }

private:
    std::unique_ptr<sim::Plant> p_;
};

}  // namespace sim_test

#endif  // BCU_TESTS_SIM_FORWARDING_PLANT_HPP
