// Processor-in-the-loop against host-in-the-loop on a whole scenario: the Cortex-M4F image in QEMU must command
// bit-identical valve pressures, tick by tick, to the host build of the same firmware (the same answers on the target as on the host).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <string>

#include "link/firmware_link.hpp"
#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

namespace {

TEST(PilScenario, DryRtoCommandTraceIsBitIdenticalToTheHostRun) {
    sim::PilOptions opt = sim::default_pil_options();
    if (std::system("command -v qemu-system-arm >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "qemu-system-arm not found";
    }
    if (access(opt.image_path.c_str(), R_OK) != 0) {
        GTEST_SKIP() << "PIL image not built: " << opt.image_path;
    }
    sim::Scenario sc;
    std::string err;
    ASSERT_TRUE(sim::load_scenario(std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios/rto_dry.ini", sc, err)) << err;
    opt.insn_report = true;
    auto pil = sim::make_pil_link(opt);
    auto host = sim::make_host_link();
    const sim::RunResult a = sim::run_closed_loop(sc, sim::link_firmware_step(*pil), true);
    const sim::RunResult b = sim::run_closed_loop(sc, sim::link_firmware_step(*host), true);
    ASSERT_TRUE(a.ok) << a.error;
    ASSERT_TRUE(a.reached_v_end);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (size_t k = 0; k < a.trace.size(); ++k) {
        for (int i = 0; i < a.wheels; ++i) {
            const float ua = a.trace[k].wheel[i].torque_cmd_Nm;
            const float ub = b.trace[k].wheel[i].torque_cmd_Nm;
            ASSERT_EQ(std::memcmp(&ua, &ub, sizeof ua), 0) << "tick " << k << " wheel " << i;
            ASSERT_EQ(a.trace[k].wheel[i].slip_hat, b.trace[k].wheel[i].slip_hat) << "tick " << k;
        }
        ASSERT_EQ(a.trace[k].v_hat_mps, b.trace[k].v_hat_mps) << "tick " << k;
    }
    EXPECT_EQ(a.stopping_distance_m, b.stopping_distance_m);
    sim::TickTiming timing;
    ASSERT_TRUE(sim::pil_tick_timing(*pil, timing));
    EXPECT_GT(timing.tick_insns_max, 0U);
    RecordProperty("tick_insns_max", static_cast<int>(timing.tick_insns_max));
}

}  // namespace
