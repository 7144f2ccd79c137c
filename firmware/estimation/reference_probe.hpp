// Reference-speed probe. Without a ground-speed input the slip estimate (eq. 45) rests on v_hat, and v_hat on the
// brake gain, rolling radius and mass through eq. 43: a carbon-brake gain 10 % above nominal makes v_hat run high
// and the slip loop release the brakes while the wheels roll nearly free (e% ~80 %); 10 % below makes it run low
// and all wheels can slide together. A wheel whose brake is briefly released spins up to the aircraft speed within
// a few tens of milliseconds (J omega' = Psi is large), and the speed estimator then anchors on it and learns its
// grip scale (estimation/DESIGN.md).
// From brake onset + first_s and then every period_s, one mirror pair of braked wheels (the two outer wheels,
// then the two inner ones, so the release does not yaw the aircraft) has its demand withdrawn until one of them reads
// free-rolling for two ticks or max_s has passed; they then resume from the torque they had. With two or three
// wheels, one wheel at a time; a lone braked wheel is not probed (its release would remove all braking, and the
// single-wheel synthesis model is a design model, not an installation). Only wheels under antiskid (PI law) are
// probed, and only above min_speed_mps.
#ifndef BCU_ESTIMATION_REFERENCE_PROBE_HPP
#define BCU_ESTIMATION_REFERENCE_PROBE_HPP

#include <cstdint>

#include "common/real.hpp"
#include "common/bcu_types.hpp"
#include "config/param_table.hpp"

namespace bcu {

struct ReferenceProbeConfig {
    Real first_s;
    Real period_s;
    Real period_min_s;
    Real max_s;
    Real min_speed_mps;
};

class ReferenceProbe {
public:
    ReferenceProbe() = default;
    void configure(const ReferenceProbeConfig& c, Real dt_s);
    void start(uint8_t n_wheels);
    // One tick. eligible[i]: wheel i is under the PI law; free_rolling[i]: wheel i reads free-rolling.
    // Returns the bit mask of the wheels to hold released this tick (0: none).
    // wanted: the speed estimate asks for an anchor (it comes no sooner than period_min_s after the last one).
    uint8_t update(Real v_hat_mps, const bool (&eligible)[kMaxWheels], const bool (&free_rolling)[kMaxWheels],
                   bool wanted);
    // Bit mask of the wheels whose probe ended this tick (they resume braking).
    uint8_t ended_mask() const { return ended_mask_; }

private:
    ReferenceProbeConfig c_{kDefaultParams.probe_first_s, kDefaultParams.probe_period_s, kDefaultParams.probe_period_min_s,
                            kDefaultParams.probe_max_s, kDefaultParams.probe_min_speed_mps};
    Real dt_s_{kDefaultParams.tick_s};
    Real timer_s_{0.0f};
    Real next_s_{1.0f};
    Real last_end_s_{0.0f};
    Real active_s_{0.0f};
    uint8_t n_wheels_{1U};
    uint8_t next_group_{0U};
    uint8_t free_ticks_{0U};
    uint8_t active_mask_{0U};
    uint8_t ended_mask_{0U};
};

}  // namespace bcu

#endif  // BCU_ESTIMATION_REFERENCE_PROBE_HPP
