// The one-faulty-wheel matrix (sim_host/scenarios/faults/matrix/, tools/gen_fault_matrix.py): wheel 0
// gets each fault class 1.5 s after brake onset on every runway condition, with the pilot on the centreline.
// Against the fault-free run on the same runway:
//  - the three healthy wheels never lock longer than lock_limit_s;
//  - the faulty wheel does not either where its speed sensor still works (transducer and brake-gain faults);
//  - a crew alert rises after the fault;
//  - the stop is within kDistanceRatio of the fault-free one.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace {

constexpr double kLockLimit_s = 0.1;
constexpr double kDistanceRatio = 1.3;

struct MatrixCase {
    const char* runway;
    const char* fault;
    bool sensor_works;   // the faulty wheel's own speed is still read: it must not lock beyond faulty_lock_s
    bool alerts = true;  // false: a latent hydraulic fault (nothing to see while the normal path brakes)
    double faulty_lock_s = kLockLimit_s;   // a normal valve fault: locks until the changeover, <= 0.4 s
};

sim::Scenario load(const std::string& name) {
    sim::Scenario sc;
    std::string err;
    const std::string path = std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios/faults/matrix/" + name + ".ini";
    EXPECT_TRUE(sim::load_scenario(path, sc, err)) << err;
    return sc;
}

class FaultMatrix : public ::testing::TestWithParam<MatrixCase> {};

TEST_P(FaultMatrix, HealthyWheelsNeverLockAlertRisesStopWithinBound) {
    const MatrixCase& c = GetParam();
    const std::string prefix = std::string("matrix_") + c.runway + "_";
    const sim::RunResult base = sim::run_closed_loop(load(prefix + "none"), sim::make_host_firmware_step(), false);
    const sim::RunResult r = sim::run_closed_loop(load(prefix + c.fault), sim::make_host_firmware_step(), false);
    ASSERT_TRUE(base.reached_v_end) << base.error;
    ASSERT_TRUE(r.reached_v_end) << r.error;
    ASSERT_EQ(r.wheel.size(), 4U);
    const double ratio = r.stopping_distance_m / base.stopping_distance_m;
    std::printf("MATRIX %-10s %-16s e%% %6.2f  distance %7.1f m / %7.1f m = %.3f  lock w0 %.3f  healthy %.3f %.3f %.3f"
                "  alert %.2f s\n",
                c.runway, c.fault, r.efficiency_pct, r.stopping_distance_m, base.stopping_distance_m, ratio,
                r.wheel[0].max_lock_s, r.wheel[1].max_lock_s, r.wheel[2].max_lock_s, r.wheel[3].max_lock_s,
                r.alert_time_s >= 0.0 ? r.alert_time_s - r.fault_time_s : -1.0);
    for (int i = 1; i < 4; ++i) {
        EXPECT_LE(r.wheel[static_cast<size_t>(i)].max_lock_s, kLockLimit_s) << "healthy wheel " << i;
    }
    if (c.sensor_works) {
        EXPECT_LE(r.wheel[0].max_lock_s, c.faulty_lock_s) << "faulty wheel with a working speed sensor";
    }
    if (c.alerts) {
        EXPECT_GE(r.alert_time_s, r.fault_time_s) << "no crew alert after the fault";
    }
    EXPECT_LE(ratio, kDistanceRatio);
}

std::vector<MatrixCase> all_cases() {
    const char* runways[] = {"dry", "wet", "very_wet", "snow", "ice", "dry_to_ice", "ice_to_dry"};
    const MatrixCase faults[] = {{"", "sensor_open", false},
                                 {"", "sensor_noise", false},
                                 {"", "missing_teeth", false},
                                 {"", "transducer_stuck", true},
                                 {"", "transducer_low", true},
                                 {"", "valve_slow", true, true, 0.4},
                                 {"", "brake_gain", true},
                                 {"", "valve_stuck", true, true, 0.4},
                                 {"", "normal_supply_loss", true},
                                 {"", "alternate_supply_loss", true},
                                 {"", "accumulator_precharge_low", true, false},
                                 {"", "selector_stuck_normal", true, false},
                                 {"", "selector_stuck_alternate", true},
                                 {"", "alt_valve_stuck", true, false},
                                 {"", "alt_valve_slow", true, false}};
    std::vector<MatrixCase> cases;
    for (const char* rw : runways) {
        for (const MatrixCase& f : faults) {
            cases.push_back(MatrixCase{rw, f.fault, f.sensor_works, f.alerts, f.faulty_lock_s});
        }
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(AllRunwaysAllClasses, FaultMatrix, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<MatrixCase>& i) {
                             return std::string(i.param.runway) + "_" + i.param.fault;
                         });

}  // namespace
