// The supervisor's modes-and-demand stage (supervisor/supervisor_modes.cpp): Supervisor::update_modes on its own,
// against what its ModeRecord must carry (tick_records.hpp): the inputs validated once, the fastest valid wheel
// from the sensed speeds, the trusted wheels, and no brake request while the power-up test holds the valves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "config/param_table.hpp"
#include "estimation/grip_observer.hpp"
#include "supervisor/supervisor.hpp"

namespace {

const bcu::BcuParams& P() { return bcu::kDefaultParams; }

struct ModesRig {
    bcu::Supervisor sup;
    bcu::BcuInput in{};
    bcu::WheelSpeeds sensed{{100.0f, 120.0f, 110.0f, 90.0f}};
    ModesRig() {
        bcu::GripObserver obs;
        obs.configure(P().eso_l1_1_s, P().eso_l2_over_j_1_s2, P().wheel_inertia_kgm2, P().tick_s);
        sup.configure(P(), true, P().brake_gain_Nm_per_Pa * P().pressure_max_Pa, obs.phi());
        in.weight_on_wheels = true;
        in.gross_weight_kg = 64500.0f;
        in.program_pins_wheels = 4U;
    }
    bcu::ModeRecord step(const uint8_t wheels = 4U) { return sup.update_modes(in, sensed, wheels, P()); }
    uint32_t faults() {
        bcu::BcuOutput out{};
        sup.report(out);
        return out.faults;
    }
};

TEST(SupervisorModes, FastestValidWheelIsTheSensedFastestTimesTheRadius) {
    ModesRig rig;
    const bcu::ModeRecord m = rig.step();
    EXPECT_EQ(m.fastest_valid_mps, 120.0f * P().rolling_radius_m);
    // Three wheels served: the fourth's reading does not count, whatever it is.
    rig.sensed.omega_rad_s[1] = 10.0f;
    rig.sensed.omega_rad_s[3] = 500.0f;
    EXPECT_EQ(rig.step(3U).fastest_valid_mps, 110.0f * P().rolling_radius_m);
}

TEST(SupervisorModes, TrustedMaskHasOneBitPerServedFaultFreeWheel) {
    ModesRig rig;
    EXPECT_EQ(rig.step().trusted_mask, 0x0FU);
    EXPECT_EQ(rig.step(2U).trusted_mask, 0x03U);
    EXPECT_EQ(rig.step(9U).trusted_mask, 0x0FU) << "more wheels than channels: held to kMaxWheels";
}

TEST(SupervisorModes, GrossWeightValidatedOnceWithTheDefaultWhenInvalid) {
    ModesRig rig;
    EXPECT_EQ(rig.step().mass_kg, 64500.0f);
    EXPECT_EQ(rig.faults() & bcu::fault::kWeightInvalid, 0U);
    for (const float bad : {std::nanf(""), 0.0f, P().gross_weight_max_kg * 2.0f}) {
        rig.in.gross_weight_kg = bad;
        EXPECT_EQ(rig.step().mass_kg, P().gross_weight_default_kg) << bad;
        EXPECT_NE(rig.faults() & bcu::fault::kWeightInvalid, 0U) << bad;
    }
}

TEST(SupervisorModes, PedalOutOfRangeIsAnInvalidInputAndNoDemand) {
    ModesRig rig;
    rig.in.pedal_01[0] = 1.0f + 2.0f * P().pedal_tolerance_01;
    static_cast<void>(rig.step());
    EXPECT_NE(rig.faults() & bcu::fault::kInputInvalid, 0U);
    rig.in.pedal_01[0] = 0.5f;
    static_cast<void>(rig.step());
    EXPECT_EQ(rig.faults() & bcu::fault::kInputInvalid, 0U) << "not latched: this tick's inputs only";
}

TEST(SupervisorModes, NoBrakeRequestWhileThePowerUpTestRunsThenTheRequestFollows) {
    ModesRig rig;
    rig.in.brake_enable = true;
    // The test ends on its last tick, whose modes already follow it (as BcuCore's R-03 test counts).
    for (uint32_t k = 0U; (k + 1U) < P().bit_test_ticks; ++k) {
        const bcu::ModeRecord m = rig.step();
        EXPECT_FALSE(m.brake_request) << "tick " << k;
        EXPECT_FALSE(m.landed);
    }
    bool requested = false;
    for (int k = 0; (k < 1000) && !requested; ++k) {
        requested = rig.step().brake_request;
    }
    EXPECT_TRUE(requested) << "on the ground, rolling, brakes enabled: a request within 7 s";
    EXPECT_FALSE(rig.step().autobrake_regulating) << "autobrake off";
}

}  // namespace
