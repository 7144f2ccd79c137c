// Shared by the processor-in-the-loop tests: the skip when QEMU or the image is missing, the link options, and the
// bit-for-bit comparison against the host build of the same firmware on the synthetic sensor sequence.
#ifndef TESTS_PIL_PIL_TEST_COMMON_HPP
#define TESTS_PIL_PIL_TEST_COMMON_HPP

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "link/firmware_link.hpp"
#include "link/pil_link_internal.hpp"
#include "link/synthetic_sensors.hpp"

namespace pil_test {

inline bool on_path(const std::string& exe) {
    if (exe.find('/') != std::string::npos) {
        return access(exe.c_str(), X_OK) == 0;
    }
    const char* path = std::getenv("PATH");
    std::string p = (path != nullptr) ? path : "";
    size_t start = 0U;
    while (start <= p.size()) {
        const size_t end = p.find(':', start);
        const std::string dir = p.substr(start, (end == std::string::npos) ? std::string::npos : end - start);
        if (!dir.empty() && access((dir + "/" + exe).c_str(), X_OK) == 0) {
            return true;
        }
        if (end == std::string::npos) {
            break;
        }
        start = end + 1U;
    }
    return false;
}

#define REQUIRE_PIL(opts)                                                                   \
    do {                                                                                    \
        if (!on_path((opts).qemu_path)) {                                                   \
            GTEST_SKIP() << "qemu-system-arm not found";                                    \
        }                                                                                   \
        if (access((opts).image_path.c_str(), R_OK) != 0) {                                 \
            GTEST_SKIP() << "PIL image not built: " << (opts).image_path;                   \
        }                                                                                   \
    } while (false)

inline sim::PilOptions pil_options() {
    sim::PilOptions o = sim::default_pil_options();
    o.timeout_ms = 5000;
    return o;
}

// Bit-for-bit comparison of every BcuOutput field; reports the first difference.
inline ::testing::AssertionResult same_bits(const bcu::BcuOutput& a, const bcu::BcuOutput& b, const size_t tick) {
    auto f = [](const float x) {
        uint32_t u = 0U;
        std::memcpy(&u, &x, sizeof(u));
        return u;
    };
    auto diff = [&](const char* what, const float x, const float y) {
        char text[160];
        std::snprintf(text, sizeof(text), "tick %zu: %s host %.9g (0x%08x) pil %.9g (0x%08x)", tick, what,
                      static_cast<double>(x), f(x), static_cast<double>(y), f(y));
        return ::testing::AssertionFailure() << text;
    };
    for (uint32_t i = 0U; i < bcu::kMaxWheels; ++i) {
        if (f(a.valve_cmd_Pa[i]) != f(b.valve_cmd_Pa[i])) return diff("valve_cmd_Pa", a.valve_cmd_Pa[i], b.valve_cmd_Pa[i]);
        const bcu::WheelDiag& x = a.wheel[i];
        const bcu::WheelDiag& y = b.wheel[i];
        if (f(x.omega_meas_rad_s) != f(y.omega_meas_rad_s)) return diff("omega_meas", x.omega_meas_rad_s, y.omega_meas_rad_s);
        if (f(x.omega_hat_rad_s) != f(y.omega_hat_rad_s)) return diff("omega_hat", x.omega_hat_rad_s, y.omega_hat_rad_s);
        if (f(x.psi_hat_Nm) != f(y.psi_hat_Nm)) return diff("psi_hat", x.psi_hat_Nm, y.psi_hat_Nm);
        if (f(x.slip_hat) != f(y.slip_hat)) return diff("slip_hat", x.slip_hat, y.slip_hat);
        if (f(x.slip_setpoint) != f(y.slip_setpoint)) return diff("slip_setpoint", x.slip_setpoint, y.slip_setpoint);
        if (f(x.torque_cmd_Nm) != f(y.torque_cmd_Nm)) return diff("torque_cmd", x.torque_cmd_Nm, y.torque_cmd_Nm);
        if (x.law != y.law) return ::testing::AssertionFailure() << "tick " << tick << ": law of wheel " << i;
    }
    if (f(a.v_hat_mps) != f(b.v_hat_mps)) return diff("v_hat_mps", a.v_hat_mps, b.v_hat_mps);
    if (f(a.drag_over_mass_1_m) != f(b.drag_over_mass_1_m)) return diff("drag_over_mass", a.drag_over_mass_1_m, b.drag_over_mass_1_m);
    if (a.alerts != b.alerts) return ::testing::AssertionFailure() << "tick " << tick << ": alerts";
    if (a.faults != b.faults) return ::testing::AssertionFailure() << "tick " << tick << ": faults";
    return ::testing::AssertionSuccess();
}

// Runs n ticks of the synthetic sequence on the host build and returns every output.
inline std::vector<bcu::BcuOutput> host_run(const size_t n) {
    std::unique_ptr<sim::FirmwareLink> host = sim::make_host_link();
    sim::SyntheticSensors sensors;
    std::vector<bcu::BcuOutput> outs(n);
    for (size_t i = 0U; i < n; ++i) {
        EXPECT_TRUE(host->exchange(sensors.next(), outs[i]));
    }
    return outs;
}

inline void expect_bit_identical(sim::FirmwareLink& pil, const size_t n) {
    const std::vector<bcu::BcuOutput> ref = host_run(n);
    sim::SyntheticSensors sensors;
    size_t mismatches = 0U;
    for (size_t i = 0U; i < n; ++i) {
        bcu::BcuOutput out{};
        ASSERT_TRUE(pil.exchange(sensors.next(), out)) << pil.error();
        const ::testing::AssertionResult r = same_bits(ref[i], out, i);
        if (!r && mismatches < 5U) {
            ADD_FAILURE() << r.message();
        }
        mismatches += r ? 0U : 1U;
    }
    EXPECT_EQ(mismatches, 0U);
}

}  // namespace pil_test

#endif  // TESTS_PIL_PIL_TEST_COMMON_HPP
