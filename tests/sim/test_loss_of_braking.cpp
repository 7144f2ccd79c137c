// Loss of braking is never silent (supervisor/decel_monitor.hpp, FAULTS.md): the deceleration monitor alerts on a
// brake-gain collapse of every wheel and the silent-wheel rule on a speed sensor opening at low speed, and neither
// raises a false alert over the shipped scenarios and the campaign envelope (brake gain 0.7..1.3, 45..79 t, bus
// weight +/-10 %, every runway), generated here in-process. Latencies are printed for FAULTS.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "supervisor/supervisor_types.hpp"

namespace {

constexpr uint32_t kStatusAlerts = bcu::alert::kReleaseActive | bcu::alert::kAutobrakeLimited;

sim::Scenario from_text(const std::string& text) {
    sim::Scenario sc;
    std::string err;
    EXPECT_TRUE(sim::parse_scenario_text("generated.ini", text, sc, err)) << err;
    return sc;
}

std::string aircraft_rto(double mass_kg, double gain, double bus_kg, const std::string& runway, double v_end,
                         const std::string& faults = "", const std::string& model = "aircraft") {
    std::ostringstream s;
    s << "[scenario]\nname = generated\nmodel = " << model << "\n[maneuver]\nv0_mps = 70\nv_end_mps = " << v_end
      << "\n[aircraft]\nmass_kg = " << mass_kg << "\nbus_weight_kg = " << bus_kg << "\n[runway]\nsegment = 0 "
      << runway << "\n[brake]\ngain_factor = " << gain << "\n";
    if (!faults.empty()) s << "[faults]\n" << faults;
    return s.str();
}

double first_alert_s(const sim::RunResult& r, uint32_t bit) {
    for (const sim::TraceRow& row : r.trace) {
        if ((row.alerts & bit) != 0U) return row.time_s;
    }
    return -1.0;
}

TEST(LossOfBraking, BrakeGainCollapseOnEveryWheelIsAlerted) {
    for (const double gain : {0.3, 0.5}) {
        for (const double bus : {0.9, 1.0}) {
            std::ostringstream f;
            f << "inject = 3.0s all brake_gain " << gain << "\n";
            const sim::Scenario sc = from_text(aircraft_rto(64500, 1.0, 64500 * bus, "dry", 10, f.str()));
            const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
            ASSERT_TRUE(r.reached_v_end);
            const double t = first_alert_s(r, bcu::alert::kDecelLow);
            std::printf("DECEL brake_gain %.1f bus x%.1f dry: alert %.3f s after the fault, %.1f m\n", gain, bus,
                        t - 3.0, r.stopping_distance_m);
            ASSERT_GE(t, 3.0) << "gain " << gain << " bus x" << bus << ": loss of braking not alerted";
            EXPECT_NE(r.final_faults & bcu::fault::kDecelLow, 0U);
            // Stated latency (FAULTS.md): within 2.5 s at 0.3, before the aircraft is slower than 20 m/s at 0.5.
            if (gain < 0.4) EXPECT_LE(t - 3.0, 2.5);
            for (const sim::TraceRow& row : r.trace) {
                if (row.time_s >= t) {
                    EXPECT_GE(row.v_true_mps, 20.0);
                    break;
                }
            }
        }
    }
}

// Runs to 2 m/s (the slowest v_end a scenario takes), not to standstill: below speed_est_min_mps (1 m/s) the slip
// divisor is floored, so a wheel released there by the spin-down protection reads slip > spinup_slip while it
// rolls free and is never re-applied (single wheel on snow creeps at 0.73 m/s to max_time); that is the
// protection's, not this monitor's, behaviour.
constexpr double kStandstill_mps = 2.0;

TEST(LossOfBraking, SensorOpeningAt12mpsIsAlertedBeforeStandstill) {
    for (const std::string model : {"aircraft", "single_wheel"}) {
        for (const std::string runway : {"dry", "wet", "snow"}) {
            const double mass = (model == "aircraft") ? 64500 : 16310;
            const sim::Scenario clean = from_text(aircraft_rto(mass, 1.0, mass, runway, kStandstill_mps, "", model));
            const sim::RunResult base = sim::run_closed_loop(clean, sim::make_host_firmware_step(), true);
            ASSERT_TRUE(base.reached_v_end);
            double t_open = -1.0;
            for (const sim::TraceRow& row : base.trace) {
                if (row.v_true_mps < 12.0) {
                    t_open = row.time_s;
                    break;
                }
            }
            ASSERT_GT(t_open, 0.0);
            std::ostringstream f;
            f << "inject = " << t_open << "s 0 sensor_open\n";
            const sim::RunResult r = sim::run_closed_loop(
                from_text(aircraft_rto(mass, 1.0, mass, runway, kStandstill_mps, f.str(), model)), sim::make_host_firmware_step(),
                true);
            ASSERT_TRUE(r.reached_v_end);
            const double t = first_alert_s(r, bcu::alert::kSensor);
            double v_alert = -1.0;
            for (const sim::TraceRow& row : r.trace) {
                if (row.time_s >= t) {
                    v_alert = row.v_true_mps;
                    break;
                }
            }
            std::printf("SILENT %s %s: sensor open at 12 m/s alerted after %.3f s at %.2f m/s\n", model.c_str(),
                        runway.c_str(), t - t_open, v_alert);
            ASSERT_GE(t, t_open) << model << " " << runway << ": sensor loss at 12 m/s never annunciated";
            EXPECT_LE(t - t_open, 0.3);
            EXPECT_GT(v_alert, 1.0);   // before standstill
            EXPECT_EQ(base.alerts_seen & ~kStatusAlerts, 0U);
        }
    }
}

bool all_wheel_brake_gain(const sim::Scenario& sc) {
    for (const sim::FaultEvent& f : sc.faults) {
        if (f.kind == sim::FaultEvent::Kind::kBrakeGain && (f.wheel < 0 || sc.plant.model ==
                                                            sim::PlantConfig::Model::kSingleWheel)) {
            return true;
        }
    }
    return false;
}

TEST(LossOfBraking, NoFalseAlertOnAnyShippedScenario) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(BCU_SOURCE_DIR) +
                                                                        "/sim_host/scenarios")) {
        if (e.is_regular_file() && e.path().extension() == ".ini") files.push_back(e.path().string());
    }
    ASSERT_GE(files.size(), 50U);
    int fault_free = 0;
    for (const std::string& path : files) {
        sim::Scenario sc;
        std::string err;
        ASSERT_TRUE(sim::load_scenario(path, sc, err)) << err;
        const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
        ASSERT_TRUE(r.ok) << path << ": " << r.error;
        if (sc.faults.empty()) {
            ++fault_free;
            uint32_t alerts = r.alerts_seen;
            if (r.landing.runway_exit_s >= 0.0) {
                // The hands-off split-friction landing leaves the runway on purpose (what the yaw limit cannot
                // buy without a pilot) and then spins in the grass: only its time on the runway is judged.
                const sim::RunResult t = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
                alerts = 0U;
                for (const sim::TraceRow& row : t.trace) {
                    alerts |= (row.time_s < r.landing.runway_exit_s) ? row.alerts : 0U;
                }
            }
            EXPECT_EQ(alerts & ~kStatusAlerts, 0U) << path;   // no alert of any kind
        } else if (!all_wheel_brake_gain(sc)) {
            EXPECT_EQ(r.alerts_seen & bcu::alert::kDecelLow, 0U) << path;   // other faults: not a loss of braking
        }
    }
    EXPECT_GE(fault_free, 30);
}

class Envelope : public ::testing::TestWithParam<const char*> {};

TEST_P(Envelope, NoFalseAlertOverGainMassAndBusWeight) {
    int runs = 0;
    for (const double gain : {0.7, 1.0, 1.3}) {
        for (const double mass : {45000.0, 64500.0, 79000.0}) {
            for (const double bus : {0.9, 1.0, 1.1}) {
                const sim::Scenario sc = from_text(aircraft_rto(mass, gain, mass * bus, GetParam(), 10));
                const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
                ASSERT_TRUE(r.reached_v_end);
                EXPECT_EQ(r.alerts_seen & ~kStatusAlerts, 0U)
                    << GetParam() << " gain " << gain << " mass " << mass << " bus x" << bus << " alerts 0x" << std::hex
                    << r.alerts_seen;
                ++runs;
            }
        }
    }
    std::printf("ENVELOPE %s: %d runs, no false alert\n", GetParam(), runs);
}

INSTANTIATE_TEST_SUITE_P(Runways, Envelope, ::testing::Values("dry", "wet", "very_wet", "snow", "ice"));

}  // namespace
