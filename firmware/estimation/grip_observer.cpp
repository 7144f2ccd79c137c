#include "estimation/grip_observer.hpp"

#include "config/limits.hpp"

namespace bcu {

namespace {
// Estimates and commands far outside anything physical are clipped so the state can never overflow.
constexpr Real kOmegaLimit_rad_s = limits::kWheelSpeedMax_rad_s;
constexpr Real kPsiOverJLimit = limits::kGripOverInertiaMax_1_s2;
}  // namespace

void GripObserver::configure(const Real l1_1_s, const Real l2_over_j_1_s2, const Real inertia_kgm2,
                             const Real dt_s) {
    inertia_kgm2_ = clamp(inertia_kgm2, limits::kInertiaMin_kgm2, limits::kInertiaMax_kgm2);
    // Scaled states z = [omega_hat, Psi_hat / J]:  z' = F z + G [T/J, omega_m]  (eq. 41 with A - L C).
    const Mat2 f{-l1_1_s, 1.0f, -l2_over_j_1_s2, 0.0f};
    const Mat2 g{-1.0f, l1_1_s, 0.0f, l2_over_j_1_s2};
    zoh_discretise(f, g, dt_s, phi_, gamma_);
    reset(0.0f, 0.0f);
}

void GripObserver::reset(const Real omega_rad_s, const Real psi_Nm) {
    omega_hat_rad_s_ = clamp(omega_rad_s, -kOmegaLimit_rad_s, kOmegaLimit_rad_s);
    psi_over_j_ = clamp(psi_Nm / inertia_kgm2_, -kPsiOverJLimit, kPsiOverJLimit);
}

void GripObserver::update(const Real torque_Nm, const Real omega_meas_rad_s) {
    const Real u = clamp(torque_Nm / inertia_kgm2_, -kPsiOverJLimit, kPsiOverJLimit);
    const Real y = clamp(omega_meas_rad_s, -kOmegaLimit_rad_s, kOmegaLimit_rad_s);
    const Real w = omega_hat_rad_s_;
    const Real p = psi_over_j_;
    const Real w_next = phi_.a11 * w + phi_.a12 * p + gamma_.a11 * u + gamma_.a12 * y;
    const Real p_next = phi_.a21 * w + phi_.a22 * p + gamma_.a21 * u + gamma_.a22 * y;
    omega_hat_rad_s_ = clamp(w_next, -kOmegaLimit_rad_s, kOmegaLimit_rad_s);
    psi_over_j_ = clamp(p_next, -kPsiOverJLimit, kPsiOverJLimit);
}

}  // namespace bcu
