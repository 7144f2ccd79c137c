// The wheel and law constants shared by the slip-law tests (PI, NDI, switch): a paper-sized wheel (J 40 kg m^2,
// r 0.55 m), the eq. 24 fit (gamma0, gamma1), the paper's alpha and a 60 kNm torque limit at the 7 ms tick.
#ifndef TESTS_CONTROL_SLIP_LAW_RIG_HPP
#define TESTS_CONTROL_SLIP_LAW_RIG_HPP

#include "control/slip_pi.hpp"

namespace slip_law_rig {

constexpr float kJ = 40.0f;
constexpr float kR = 0.55f;
constexpr float kAlpha = 14.0f;
constexpr float kGamma0 = 1.11e6f;
constexpr float kGamma1 = 1.48e7f;
constexpr float kTmax = 60000.0f;
constexpr float kDt = 0.007f;

inline bcu::SlipPi make_pi() {
    bcu::SlipPi pi;
    pi.configure(kAlpha, kGamma0, kGamma1, kJ, kR, kTmax, kDt);
    return pi;
}

}  // namespace slip_law_rig

#endif  // TESTS_CONTROL_SLIP_LAW_RIG_HPP
