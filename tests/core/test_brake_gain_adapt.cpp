// The core's torque model takes the brake gain the supervisor found (core/brake_gain_adapt.cpp): on the aircraft
// dry RTO with every brake at 3 x its nominal gain from 3 s, once BRAKES GRABBING is raised the model's torque
// moves towards the torque the brakes really give, the switch is bumpless (the real torque does not step), and the
// speed estimate, whose grip moments read a third of the truth, follows the aircraft again.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"
#include "supervisor/supervisor_types.hpp"

namespace {

constexpr double kFaultGain = 3.0;

sim::RunResult grabby_dry_rto() {
    const std::string text =
        "[scenario]\nname = grabby_dry\nmodel = aircraft\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n"
        "brake_onset_s = 0.5\n[aircraft]\nmass_kg = 64500\n[runway]\nsegment = 0 dry\n[faults]\n"
        "inject = 3s all brake_gain 3\n";
    sim::Scenario sc;
    std::string err;
    EXPECT_TRUE(sim::parse_scenario_text("grabby_dry.ini", text, sc, err)) << err;
    return sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
}

size_t first_alert_row(const sim::RunResult& r) {
    for (size_t k = 0; k < r.trace.size(); ++k) {
        if ((r.trace[k].alerts & bcu::alert::kBrakeGainHigh) != 0U) {
            return k;
        }
    }
    return r.trace.size();
}

TEST(BrakeGainAdapt, FoundGainTakenIntoTheTorqueModelBumplessAndTheEstimateFollows) {
    if (bcu::kRealIsFixed) {
        // The float build itself misses these bounds with the rolling radius 1 um shorter (ratio 1.32): a pin of
        // the float arithmetic's trajectory (firmware/common/FIXED_POINT.md, float-only tests).
        GTEST_SKIP() << "float-only pin";
    }
    const sim::RunResult r = grabby_dry_rto();
    ASSERT_TRUE(r.reached_v_end) << r.error;
    const size_t k_alert = first_alert_row(r);
    ASSERT_LT(k_alert + 1U, r.trace.size()) << "BRAKES GRABBING never raised";
    ASSERT_GT(k_alert, 72U);
    const double t_alert = r.trace[k_alert].time_s;
    // The trace's applied torque is the plant's (the real gain x pressure); the command is the model's torque.
    const auto real_over_model = [&](const sim::TraceRow& row, int i) {
        return static_cast<double>(row.wheel[i].torque_applied_Nm) /
               static_cast<double>(row.wheel[i].torque_cmd_Nm);
    };
    const sim::TraceRow& before = r.trace[k_alert - 72U];   // 0.5 s before the finding
    for (int i = 0; i < 4; ++i) {
        ASSERT_GT(before.wheel[i].torque_cmd_Nm, 1000.0f);
        EXPECT_NEAR(real_over_model(before, i), kFaultGain, 0.15) << "wheel " << i << ": the fault, unmodelled";
    }
    // Bumpless: the real torque of a wheel braked across the finding does not step (the command is scaled by the
    // multiple found, so the pressure asked for is the same).
    for (int i = 0; i < 4; ++i) {
        const sim::TraceRow& a = r.trace[k_alert - 1U];
        const sim::TraceRow& b = r.trace[k_alert + 1U];
        if (a.wheel[i].torque_applied_Nm > 10000.0f) {   // braked, not re-applying after a probe
            EXPECT_NEAR(b.wheel[i].torque_applied_Nm / a.wheel[i].torque_applied_Nm, 1.0, 0.05) << "wheel " << i;
        }
    }
    // From 1.5 s after the finding the model holds most of the gain (measured: the one finding takes ~2 of the
    // 3, FAULTS.md) and the estimate follows the aircraft within 2 %.
    double worst_model = 0.0;
    double worst_speed_pct = 0.0;
    for (const sim::TraceRow& row : r.trace) {
        if (row.time_s < t_alert + 1.5 || row.v_true_mps < 12.0) {
            continue;
        }
        for (int i = 0; i < 4; ++i) {
            if (row.wheel[i].torque_cmd_Nm > 1000.0f) {
                worst_model = std::fmax(worst_model, real_over_model(row, i));
            }
        }
        worst_speed_pct = std::fmax(worst_speed_pct, 100.0 * std::fabs(row.v_hat_mps - row.v_true_mps) / row.v_true_mps);
    }
    EXPECT_GT(worst_model, 1.0);
    EXPECT_LE(worst_model, 1.8);
    EXPECT_LE(worst_speed_pct, 2.0);
    EXPECT_LE(r.max_lock_s, 0.1);
}

}  // namespace
