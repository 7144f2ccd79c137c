// A run that goes non-finite stops at once (exit 1 in bcu_sim) with the first non-finite plant state and its tick
// named, and summary.json stays JSON whatever the figures are (null for a non-finite number, plus "error").
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "plant/plant.hpp"
#include "runner/lockstep_runner.hpp"
#include "runner/run_outputs.hpp"
#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

// A real plant whose wheel 2 speed turns NaN from the given tick on.
class PoisonedPlant : public sim::Plant {
public:
    PoisonedPlant(std::unique_ptr<sim::Plant> p, int from_tick) : p_(std::move(p)), from_(from_tick) {}
    int braked_wheels() const override { return p_->braked_wheels(); }
    void set_valve_command(int w, double c) override { p_->set_valve_command(w, c); }
    void advance(double dt) override {
        p_->advance(dt);
        ++ticks_;
    }
    void mark_brake_onset() override { p_->mark_brake_onset(); }
    void set_peak_hold(bool on, double share_of_peak) override { p_->set_peak_hold(on, share_of_peak); }
    void set_faults(int w, const sim::WheelFaults& f) override { p_->set_faults(w, f); }
    double time_s() const override { return p_->time_s(); }
    double speed_mps() const override { return p_->speed_mps(); }
    double distance_m() const override { return p_->distance_m(); }
    double distance_since_onset_m() const override { return p_->distance_since_onset_m(); }
    sim::WheelTruth wheel(int i) const override {
        sim::WheelTruth w = p_->wheel(i);
        if (i == 2 && ticks_ >= from_) w.omega_rad_s = std::nan("");
        return w;
    }
    sim::ToothEdges tooth_edges(int i) const override { return p_->tooth_edges(i); }
    double pressure_transducer_Pa(int i) const override { return p_->pressure_transducer_Pa(i); }

private:
    std::unique_ptr<sim::Plant> p_;
    int from_;
    int ticks_ = 0;
};

sim::Scenario dry_aircraft() { return sim_test::shipped_scenario("rto_dry.ini"); }

TEST(RunFailure, NonFinitePlantStateStopsTheRunAtOnceAndIsNamed) {
    const sim::Scenario sc = dry_aircraft();
    auto plant = std::make_unique<PoisonedPlant>(sim::make_plant(sc.plant), 300);
    const sim::RunResult r = sim::run_closed_loop_on(std::move(plant), sc, sim::make_host_firmware_step(), true);
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.reached_v_end);
    EXPECT_EQ(r.ticks, 300U);   // not one tick more
    EXPECT_EQ(r.error.rfind("plant state not finite at tick 300 (t = 2.1 s): wheel 2 omega_rad_s = ", 0), 0U)
        << r.error;
    EXPECT_EQ(r.trace.size(), 300U);
}

TEST(RunFailure, NonFiniteFromTheFirstTickIsCaughtBeforeAnyStep) {
    const sim::Scenario sc = dry_aircraft();
    auto plant = std::make_unique<PoisonedPlant>(sim::make_plant(sc.plant), 0);
    const sim::RunResult r = sim::run_closed_loop_on(std::move(plant), sc, sim::make_host_firmware_step(), false);
    EXPECT_EQ(r.ticks, 0U);
    EXPECT_EQ(r.error.rfind("plant state not finite at tick 0", 0), 0U) << r.error;
}

TEST(RunFailure, SummaryJsonHasNullForNonFiniteFiguresAndTheError) {
    const sim::Scenario sc = dry_aircraft();
    sim::RunResult r;
    r.error = "plant state not finite at tick 0: \"quoted\"";
    r.stopping_distance_m = std::nan("");
    r.efficiency_pct = INFINITY;
    r.min_distance_m = 500.0;
    const std::string j = sim::summary_json(sc, r, {{"tick_insns_max", -INFINITY}});
    EXPECT_EQ(j.find("nan"), std::string::npos) << j;
    EXPECT_EQ(j.find("inf"), std::string::npos) << j;
    EXPECT_NE(j.find("\"stopping_distance_m\": null,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"distance_ratio\": null,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"efficiency_pct\": null,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"tick_insns_max\": null,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"error\": \"plant state not finite at tick 0: \\\"quoted\\\"\","), std::string::npos) << j;
    sim::RunResult ok;
    EXPECT_NE(sim::summary_json(sc, ok, {}).find("\"error\": null,"), std::string::npos);
}

}  // namespace
