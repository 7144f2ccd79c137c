// Split-friction yaw limit (supervisor/yaw_limit.hpp, LANDING.md): the high side is held to the low side plus the
// allowed difference, as a side total, and symmetric or odd installations are never touched.
#include <gtest/gtest.h>

#include <cmath>

#include "config/bcu_params.hpp"
#include "supervisor/yaw_limit.hpp"

namespace {

TEST(YawLimit, HighSideHeldToTheLowSidePlusTheAllowedDifference) {
    const float allowed = bcu::yaw_torque_difference_max_Nm(10000.0f, 0.0f);
    EXPECT_FLOAT_EQ(allowed, 10000.0f);
    EXPECT_FLOAT_EQ(bcu::yaw_torque_difference_max_Nm(10000.0f, 70.0f), 20000.0f);  // rudder authority ~ v^2
    const float cmd[4] = {20000.0f, 20000.0f, 3000.0f, 3000.0f};  // left dry, right ice
    float demand[4] = {60000.0f, 60000.0f, 60000.0f, 60000.0f};
    EXPECT_TRUE(bcu::limit_side_torque_difference(cmd, demand, 4U, allowed));
    EXPECT_FLOAT_EQ(demand[0], (6000.0f + allowed) / 2.0f);
    EXPECT_FLOAT_EQ(demand[1], (6000.0f + allowed) / 2.0f);
    EXPECT_FLOAT_EQ(demand[2], 60000.0f);  // the low side keeps its antiskid demand
    EXPECT_FLOAT_EQ(demand[3], 60000.0f);
    // Right high, two wheels.
    const float cmd2[4] = {1000.0f, 30000.0f, 0.0f, 0.0f};
    float demand2[4] = {50000.0f, 50000.0f, 0.0f, 0.0f};
    EXPECT_TRUE(bcu::limit_side_torque_difference(cmd2, demand2, 2U, allowed));
    EXPECT_FLOAT_EQ(demand2[0], 50000.0f);
    EXPECT_FLOAT_EQ(demand2[1], 1000.0f + allowed);
}

TEST(YawLimit, ASideTotalIsHeldNotEachWheelToAnEqualShare) {
    // A reference probe releases the outer pair (wheels 0 and 3): with jitter the sides differ by a little, and
    // the limit must not halve the inner wheels' torque. Each high-side wheel may take what its side partner
    // leaves of the allowance (low side + allowed difference), never less than an equal share of it.
    const float allowed = 11700.0f;
    const float cmd[4] = {0.0f, 46000.0f, 45000.0f, 0.0f};
    float demand[4] = {90000.0f, 90000.0f, 90000.0f, 90000.0f};
    static_cast<void>(bcu::limit_side_torque_difference(cmd, demand, 4U, allowed));
    EXPECT_FLOAT_EQ(demand[1], 45000.0f + allowed);  // not (45000 + allowed) / 2
    // The released wheel may come back to an equal share at once; the next tick sees its partner's torque.
    EXPECT_FLOAT_EQ(demand[0], (45000.0f + allowed) / 2.0f);
    EXPECT_FLOAT_EQ(demand[2], 90000.0f);  // the low side is never capped
    EXPECT_FLOAT_EQ(demand[3], 90000.0f);
}

TEST(YawLimit, SymmetricAndOddInstallationsAreNeverTouched) {
    const float cmd[4] = {25000.0f, 21000.0f, 21000.0f, 25000.0f};
    float demand[4] = {90000.0f, 90000.0f, 90000.0f, 90000.0f};
    EXPECT_FALSE(bcu::limit_side_torque_difference(cmd, demand, 4U, 1.0f));
    for (float d : demand) EXPECT_EQ(d, 90000.0f);
    const float asym[4] = {40000.0f, 0.0f, 0.0f, 0.0f};
    EXPECT_FALSE(bcu::limit_side_torque_difference(asym, demand, 3U, 1.0f));
    EXPECT_FALSE(bcu::limit_side_torque_difference(asym, demand, 1U, 1.0f));
}

}  // namespace
