// Brake-gain monitor: a wheel whose brake gives far less torque per unit pressure than the brake of its
// same-side partner (a hot or worn carbon stack, a partly failed piston group). Both wheels of a bogie side roll
// on the same strip with the same load, so on the rising side of the friction curve their grip moments stand in
// the ratio of their speed deficits (v_ref - r omega, slip times speed), and in steady braking each brake gives its
// grip moment. A wheel's command per unit of deficit, over its partner's, is then the inverse of its brake-gain
// ratio: a low brake gain shows as that index above brake_gain_low_ratio. The command ratio alone is not enough:
// where the yaw limit holds the weak wheel's command near its partner's, the weak brake shows as a smaller slip at
// the same command instead. Slip control still works on that wheel, but its grip moment, computed with the
// nominal gain, is wrong by the same factor and must not feed the speed estimate.
// Judged only while both wheels are under the PI law, neither probed nor released, their commands settled (moving
// less than brake_gain_steady_rate_Nm_s), the partner's command is at least brake_gain_min_cmd_Nm and its deficit
// at least brake_gain_min_deficit_mps; the index is filtered over brake_gain_tau_s and must hold for
// brake_gain_low_ticks. Where PI/NDI cycles never leave a command settled (a weak brake on snow or ice cycles far
// more than its partner), the ratio of the two wheels' commands averaged over their PI and NDI ticks stands in, for
// brake_gain_avg_ticks: over whole cycles a command averages the torque the wheel's grip takes, which a healthy
// cycling wheel shares with its steady partner and a weak brake asks twice of (averaged over PI ticks only, the
// re-application ramps of a healthy cycling wheel on ice read 1.6 x its partner's). The average over PI ticks must
// agree: over whole cycles, a friction step that one wheel of a side follows faster than the other reads high for
// a second as well. The finding is latched (fault::kBrakeGainLow, alert BRAKE PRESS).
#ifndef BCU_SUPERVISOR_BRAKE_GAIN_MONITOR_HPP
#define BCU_SUPERVISOR_BRAKE_GAIN_MONITOR_HPP

#include <cstdint>

#include "common/bcu_types.hpp"
#include "common/real.hpp"
#include "config/bcu_params.hpp"

namespace bcu {

struct BrakeGainInputs {
    const Real (&cmd_Nm)[kMaxWheels];        // each wheel's torque command (last tick)
    const Real (&deficit_mps)[kMaxWheels];   // v_ref - r omega of each wheel
    uint8_t steady_mask;                     // wheels under the PI law, not probed or released
    uint8_t controlled_mask;                 // wheels under slip control, PI or NDI, not probed or released
    uint8_t yaw_held_mask;                   // wheels whose demand the yaw limit capped (last tick)
    uint8_t capped_mask;                     // wheels whose command reached a cap (mirror, yaw, alternate)
};

class BrakeGainMonitor {
public:
    BrakeGainMonitor() = default;
    void reset();
    // One tick (BrakeGainInputs).
    void update(const BrakeGainInputs& in, uint8_t wheels, const BcuParams& p);
    // Bit i: wheel i's brake gain was found low (latched).
    uint8_t low_mask() const { return low_mask_; }

private:
    bool other_side_straight(uint8_t wheel, const BcuParams& p) const;
    Real ratio_[kMaxWheels]{1.0f, 1.0f, 1.0f, 1.0f};   // filtered command-per-deficit ratio to the same-side partner
    uint8_t high_ticks_[kMaxWheels]{};
    Real prev_cmd_Nm_[kMaxWheels]{};
    Real deficit_mps_[kMaxWheels]{};   // filtered v_ref - r omega
    Real avg_cmd_Nm_[kMaxWheels]{};    // command averaged over the ticks under slip control (brake_gain_avg_tau_s)
    Real avg_pi_cmd_Nm_[kMaxWheels]{}; // the same over the ticks under the PI law only
    uint8_t avg_high_ticks_[kMaxWheels]{};
    uint8_t low_mask_{0U};
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_BRAKE_GAIN_MONITOR_HPP
