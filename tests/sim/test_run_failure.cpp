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
#include "sim/forwarding_plant.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

// A real plant whose wheel 2 speed turns NaN from the given tick on.
class PoisonedPlant : public sim_test::ForwardingPlant {
public:
    PoisonedPlant(std::unique_ptr<sim::Plant> p, int from_tick) : ForwardingPlant(std::move(p)), from_(from_tick) {}
    void advance(double dt) override {
        inner().advance(dt);
        ++ticks_;
    }
    sim::WheelTruth wheel(int i) const override {
        sim::WheelTruth w = inner().wheel(i);
        if (i == 2 && ticks_ >= from_) w.omega_rad_s = std::nan("");
        return w;
    }

private:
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
