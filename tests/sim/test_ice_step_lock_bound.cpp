// How long a wheel must lock at a step from dry onto ice, whatever the firmware does (the target is no lock
// longer than 0.1 s). The bound is a run whose valve commands an oracle overrides: it reads the plant's truth and
// dumps a wheel's brake, for the rest of the run, from the first tick after that wheel's peak friction drops (or
// a given number of ticks later). No BCU sees the step sooner than the tick after it, and none vents faster than a
// zero command through the servo-valve (eq. 11). The sweep over step speed, mass and brake gain holds
//  - the bound itself: below kValveLimitedBelow_mps even the zero-latency oracle locks longer than 0.1 s;
//  - the firmware within kFirmwareMargin_s of an oracle that reacts one tick late (the tooth-count speed spans a
//    tick).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "plant/plant.hpp"
#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "sim/forwarding_plant.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

// A wheel's peak friction below this share of the previous tick's is a step down in friction (dry to ice: ~0.06).
constexpr double kStepDownShare = 0.5;
constexpr double kLockTarget_s = 0.1;   // no lock over 0.1 s
// Steps onto ice slower than this lock a wheel longer than kLockTarget_s even under the zero-latency oracle.
constexpr double kValveLimitedBelow_mps = 22.0;
// The firmware's step lock over that of the oracle a tick late: it equals it in 35 of the 36 cells. In the 36th
// (25 m/s, 45 t, gain 1.0) the wheels fall behind the aircraft at 170-185 m/s^2 in the step's tick, under
// ndi_dump_decel_mps2, and are dumped a tick later: 0.154 s against 0.140 s.
constexpr double kFirmwareMargin_s = 2.0 * 0.007;

class OracleDumpPlant : public sim_test::ForwardingPlant {
public:
    OracleDumpPlant(std::unique_ptr<sim::Plant> p, int delay_ticks)
        : ForwardingPlant(std::move(p)), delay_ticks_(delay_ticks) {
        const int n = inner().braked_wheels();
        since_step_.assign(static_cast<size_t>(n), -1);
        last_peak_.assign(static_cast<size_t>(n), 0.0);
        for (int i = 0; i < n; ++i) {
            last_peak_[static_cast<size_t>(i)] = inner().wheel(i).mu_peak;
        }
    }
    void set_valve_command(int w, double c) override {
        // since_step_ is -1 before the step, and delay_ticks_ >= 0.
        inner().set_valve_command(w, (since_step_[static_cast<size_t>(w)] >= delay_ticks_) ? 0.0 : c);
    }
    void advance(double dt) override {
        inner().advance(dt);
        for (int i = 0; i < inner().braked_wheels(); ++i) {
            const sim::WheelTruth t = inner().wheel(i);
            const size_t k = static_cast<size_t>(i);
            if (since_step_[k] >= 0) {
                ++since_step_[k];
            } else if (t.mu_peak < kStepDownShare * last_peak_[k]) {
                since_step_[k] = 0;
            }
            last_peak_[k] = t.mu_peak;
        }
    }

private:
    int delay_ticks_;
    std::vector<int> since_step_;   // ticks since this wheel's step down (-1: none yet)
    std::vector<double> last_peak_;
};

struct Cell {
    double step_speed_mps, mass_kg, gain_factor;
};

std::string scenario_text(const Cell& c, double ice_start_m) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "[scenario]\nname = ice_step_lock_bound\nmodel = aircraft\nseed = 7\n"
                  "[maneuver]\nv0_mps = 60\nv_end_mps = 10\nbrake_onset_s = 0.5\n"
                  "[aircraft]\nmass_kg = %.0f\n[brake]\ngain_factor = %.2f\n"
                  "[runway]\nsegment = 0 dry\n",
                  c.mass_kg, c.gain_factor);
    std::string s = buf;
    if (ice_start_m > 0.0) {
        char seg[64];
        std::snprintf(seg, sizeof seg, "segment = %.1f ice\n", ice_start_m);
        s += seg;
    }
    return s;
}

sim::Scenario parse(const std::string& text) { return sim_test::scenario_from_text("ice_step_lock_bound.ini", text); }

// Where the firmware's dry stop passes step_speed_mps, measured from brake onset.
double distance_at_speed(const Cell& c) {
    const sim::RunResult dry = sim::run_closed_loop(parse(scenario_text(c, 0.0)), sim::make_host_firmware_step(), true);
    EXPECT_TRUE(dry.ok) << dry.error;
    double x0 = -1.0;
    for (const sim::TraceRow& row : dry.trace) {
        if (x0 < 0.0 && row.time_s >= 0.5) {
            x0 = row.distance_m;
        }
        if (x0 >= 0.0 && row.v_true_mps <= c.step_speed_mps) {
            return row.distance_m - x0;
        }
    }
    return 0.0;
}

// The longest of the braked wheels' first locks (slip >= 0.9 above v_end, as the run metrics): the lock of the step.
// Later ones (the firmware re-applying on the ice near v_end) are not what the oracle bounds.
double first_lock_s(const sim::RunResult& r, double v_end_mps) {
    double longest_s = 0.0;
    for (int w = 0; w < r.wheels; ++w) {
        double run_s = 0.0;
        for (size_t k = 1; k < r.trace.size(); ++k) {
            const sim::TraceRow& row = r.trace[k];
            if (row.wheel[w].slip_true >= 0.9f && row.v_true_mps > v_end_mps) {
                run_s += row.time_s - r.trace[k - 1].time_s;
            } else if (run_s > 0.0) {
                break;
            }
        }
        longest_s = std::max(longest_s, run_s);
    }
    return longest_s;
}

double oracle_lock_s(const sim::Scenario& sc, int delay_ticks) {
    const sim::RunResult r = sim::run_closed_loop_on(std::make_unique<OracleDumpPlant>(sim::make_plant(sc.plant), delay_ticks),
                                                     sc, sim::make_host_firmware_step(), false);
    EXPECT_TRUE(r.ok) << r.error;
    return r.max_lock_s;   // the oracle never re-applies: its only lock is the step's
}

TEST(IceStepLockBound, BelowTwentyTwoMetresPerSecondTheValveLocksTheWheelAndTheFirmwareStaysNearTheBound) {
    int firmware_over_target = 0;
    int bound_over_target = 0;
    for (const double speed : {12.0, 16.0, 20.0, 25.0, 30.0, 40.0}) {
        for (const double mass : {45000.0, 79000.0}) {
            for (const double gain : {0.7, 1.0, 1.3}) {
                const Cell c{speed, mass, gain};
                const sim::Scenario sc = parse(scenario_text(c, distance_at_speed(c)));
                const sim::RunResult fw = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
                ASSERT_TRUE(fw.ok) << fw.error;
                const double step_lock_s = first_lock_s(fw, sc.v_end_mps);
                const double bound_s = oracle_lock_s(sc, 0);
                const double late_bound_s = oracle_lock_s(sc, 1);
                std::printf("step at %4.1f m/s, %5.0f kg, gain %.1f: lock %.3f s (run's longest %.3f s); oracle dump "
                            "%.3f s, a tick late %.3f s\n",
                            speed, mass, gain, step_lock_s, fw.max_lock_s, bound_s, late_bound_s);
                const std::string cell = "step at " + std::to_string(speed) + " m/s, " + std::to_string(mass) +
                                         " kg, gain " + std::to_string(gain);
                EXPECT_LE(step_lock_s, late_bound_s + kFirmwareMargin_s + 1e-9) << cell;
                if (speed < kValveLimitedBelow_mps) {
                    EXPECT_GT(bound_s, kLockTarget_s) << cell;
                }
                firmware_over_target += step_lock_s > kLockTarget_s ? 1 : 0;
                bound_over_target += bound_s > kLockTarget_s ? 1 : 0;
            }
        }
    }
    ::testing::Test::RecordProperty("cells", 36);
    ::testing::Test::RecordProperty("cells_firmware_lock_over_0_1s", firmware_over_target);
    ::testing::Test::RecordProperty("cells_oracle_lock_over_0_1s", bound_over_target);
}

}  // namespace
