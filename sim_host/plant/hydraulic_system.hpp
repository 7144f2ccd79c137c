// The hydraulic brake system around the four braked wheels (A320 layout, [bs 2]):
//   green (normal) supply -> normal selector valve (BSCU-commanded shut-off) -> per-wheel normal servo valves
//   (eq. 11, stepped inside BrakedWheel) -> first piston set of each brake;
//   yellow (alternate) supply, backed through a check valve by a gas-charged accumulator -> automatic selector
//   (opens hydraulically when the normal brake supply is low) -> per-wheel alternate servo valves (eq. 11, stepped
//   here) -> second piston set of each brake.
// Transducers where the BSCU reads them: normal brake supply (after the selector), alternate (yellow) supply (before
// the accumulator's check valve), accumulator, and each brake's alternate pressure (the normal one is the wheel's own).
// Every value and its source: aircraft_params.hpp (hydraulic section) and README.md.
#ifndef SIM_PLANT_HYDRAULIC_SYSTEM_HPP
#define SIM_PLANT_HYDRAULIC_SYSTEM_HPP

#include <array>

#include "plant/plant.hpp"
#include "plant/servo_valve.hpp"

namespace sim {

class HydraulicSystem {
public:
    HydraulicSystem();

    void set_faults(const HydraulicFaults& faults);
    void set_alt_valve_fault(int wheel, ServoValve::Mode mode, double slow_factor);
    void set_shutoff(bool shut) { shut_cmd_ = shut; }
    void set_alt_command(int wheel, double p_cmd_Pa);

    // Start of a tick of dt: supplies, selectors and the accumulator move; the normal servo valves' supply port
    // pressure for the tick is then normal_valve_supply_Pa().
    void begin_tick(double dt_s);
    double normal_valve_supply_Pa() const { return selector_ * green_Pa_; }
    // One outer step: each alternate servo valve takes n sub-steps of h; mean_Pa gets each wheel's mean alternate
    // pressure over the step (what the brake feels, held over the wheel's sub-steps). The fluid the valves draw
    // comes out of the accumulator when yellow cannot supply it.
    void step_alternate(int n, double h_s, std::array<double, kMaxBrakedWheels>& mean_Pa);
    void sample_transducers();

    HydraulicReadings readings() const { return readings_; }
    HydraulicTruth truth() const;
    double alt_pressure_Pa(int wheel) const;

    // Accumulator fluid-side pressure for a stored fluid volume (p V^n = const on the gas; 0 when empty).
    double accumulator_pressure_Pa(double fluid_m3) const;
    static double gas_volume_m3();  // V0, sized for kAccuFullApplications (aircraft_params.hpp)

private:
    double alternate_source_Pa() const;  // yellow, or the accumulator through its check valve
    void recharge();
    void set_fluid(double fluid_m3);

    HydraulicFaults faults_{};
    bool shut_cmd_ = false;
    double selector_ = 1.0;       // normal selector position, 1 open
    double auto_selector_ = 0.0;  // automatic selector, 1 alternate connected
    double green_Pa_;
    double yellow_Pa_;
    double precharge_Pa_;
    double fluid_m3_;
    double v0_m3_;           // gas volume (gas_volume_m3(), once)
    double p_acc_Pa_ = 0.0;  // accumulator pressure of fluid_m3_
    std::array<ServoValve, kMaxBrakedWheels> alt_{};
    HydraulicReadings readings_{};
};

}  // namespace sim

#endif  // SIM_PLANT_HYDRAULIC_SYSTEM_HPP
