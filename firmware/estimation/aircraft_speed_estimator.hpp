// Aircraft-speed estimate without any ground-speed input (eqs. 43-44), drag constant from the free-rolling
// deceleration (eq. 46), and the wheel slip estimate (eq. 45).
#ifndef BCU_ESTIMATION_AIRCRAFT_SPEED_ESTIMATOR_HPP
#define BCU_ESTIMATION_AIRCRAFT_SPEED_ESTIMATOR_HPP

#include <cstdint>

#include "common/real.hpp"

namespace bcu {

class AircraftSpeedEstimator {
public:
    static constexpr uint8_t kWindowMax = 32U;

    AircraftSpeedEstimator() = default;
    void configure(Real tick_s, Real rolling_radius_m, Real kd_window_s, Real speed_min_mps);
    void reset();

    // Before braking the slip is null: v_hat follows the fastest wheel and the eq. 46 window fills.
    void update_free_rolling(Real fastest_wheel_speed_mps);
    // First braking tick: v0 = max r omega_m (eq. 44 initial value) and k_d / m frozen (eq. 46).
    void start_braking(Real sum_omega_rad_s);
    // Braking tick: eq. 44 integrated over one tick. The grip-moment integral is taken in its exact form
    //   int Psi_i dt = int T_i dt + J (omega_i(t) - omega_i(t0))          (from J omega' = Psi - T_b, eq. 2)
    // with the applied torque T_i (measured pressure x nominal gain) and the measured wheel speeds: the same
    // quantity the ESO estimates, without the observer's ~2 zeta / omega_n = 50 ms lag, which eq. 43 would
    // otherwise integrate into a lasting speed offset after every torque transient.
    // sum_torque_Nm: sum of the braked wheels' applied torques; sum_omega_rad_s: sum of their measured speeds.
    void update_braking(Real sum_torque_Nm, Real sum_omega_rad_s, Real inertia_kgm2, Real mass_kg,
                        Real fastest_wheel_speed_mps);

    Real speed_mps() const { return v_hat_mps_; }
    Real drag_over_mass_1_m() const { return kd_over_m_1_m_; }
    bool braking() const { return braking_; }

private:
    Real window_decel_mps2() const;

    Real tick_s_{0.007f};
    Real radius_m_{0.55f};
    Real speed_min_mps_{1.0f};
    uint8_t window_len_{10U};
    uint8_t window_fill_{0U};
    uint8_t window_head_{0U};
    Real window_mps_[kWindowMax]{};
    Real v_hat_mps_{0.0f};
    Real kd_over_m_1_m_{0.0f};
    Real prev_sum_omega_rad_s_{0.0f};
    bool braking_{false};
};

// Eq. 45: lambda_hat = 1 - r omega_m / v_hat, bounded to [0, 1] with v_hat floored.
Real slip_estimate(Real wheel_speed_mps, Real v_hat_mps, Real speed_min_mps);

}  // namespace bcu

#endif  // BCU_ESTIMATION_AIRCRAFT_SPEED_ESTIMATOR_HPP
