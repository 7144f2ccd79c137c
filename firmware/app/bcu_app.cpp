#include "app/bcu_app.hpp"

#include "config/bcu_params.hpp"
#include "config/param_table.hpp"
#include "core/bcu_core.hpp"
#include "hal/bcu_hal.hpp"

namespace bcu {

namespace {
// All firmware state lives in these statically allocated objects (the input record is rewritten every tick).
BcuCore g_core{};
BcuOutput g_output{};
BcuInput g_input{};
uint32_t g_prev_cycles = 0U;

AutobrakeSelect to_autobrake(const hal::AutobrakeSelector s) {
    AutobrakeSelect a = AutobrakeSelect::kOff;
    switch (s) {
        case hal::AutobrakeSelector::kLo: a = AutobrakeSelect::kLo; break;
        case hal::AutobrakeSelector::kMed: a = AutobrakeSelect::kMed; break;
        case hal::AutobrakeSelector::kMax: a = AutobrakeSelect::kMax; break;
        case hal::AutobrakeSelector::kRto: a = AutobrakeSelect::kRto; break;
        case hal::AutobrakeSelector::kOff:
        default: a = AutobrakeSelect::kOff; break;
    }
    return a;
}

bool init_with(const BcuParams& p, const uint32_t tick_budget_cycles) {
    hal::init();
    reset_real_saturation_count();
    const bool ok = g_core.configure(p, tick_budget_cycles);
    g_output = BcuOutput{};
    g_prev_cycles = hal::cycle_counter();
    return ok;
}
}  // namespace

bool app_init(const BcuParams& p) { return init_with(p, p.tick_budget_cycles); }

void app_init() { static_cast<void>(app_init(kDefaultParams)); }

// The flight set is constant data (flash): configure() copies it in place, with the board's budget, so no
// parameter-set temporary lands on the stack.
bool app_init_board(const uint32_t tick_budget_cycles) { return init_with(kDefaultParams, tick_budget_cycles); }

void app_step() {
    const uint32_t cycles_now = hal::cycle_counter();
    // Every field is written below on every tick: the record lives in static storage (zeroed once at start-up)
    // rather than being zero-filled on the stack each tick.
    BcuInput& in = g_input;
    in.time_us = hal::timer_us();
    in.tick = hal::tick_count();
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        const hal::ToothCapture c = hal::wheel_capture(i);
        in.wheel[i].tooth_count = c.edge_count;
        in.wheel[i].last_edge_time_us = c.last_edge_time_us;
        in.wheel[i].pressure_Pa = real_from_hal(hal::brake_pressure_Pa(i));
    }
    const hal::PilotDemand pilot = hal::pilot_demand();
    // Left pedal meters the left gear (wheels 0, 1), right pedal the right gear (wheels 2, 3).
    in.pedal_01[0] = real_from_hal(pilot.pedal_left_01);
    in.pedal_01[1] = in.pedal_01[0];
    in.pedal_01[2] = real_from_hal(pilot.pedal_right_01);
    in.pedal_01[3] = in.pedal_01[2];
    in.autobrake = to_autobrake(pilot.autobrake);
    const hal::Discretes d = hal::discretes();
    in.weight_on_wheels = d.weight_on_wheels;
    in.brake_enable = d.brake_enable;
    in.gross_weight_kg = real_from_hal(d.gross_weight_kg);
    in.program_pins_wheels = d.program_pins_wheels;
    const hal::HydraulicSensors hs = hal::hydraulic_sensors();
    in.hydraulics.alternate_installed = hs.alternate_installed;
    in.hydraulics.normal_supply_Pa = real_from_hal(hs.normal_supply_Pa);
    in.hydraulics.alternate_supply_Pa = real_from_hal(hs.alternate_supply_Pa);
    in.hydraulics.accumulator_Pa = real_from_hal(hs.accumulator_Pa);
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        in.hydraulics.alt_pressure_Pa[i] = real_from_hal(hs.alt_pressure_Pa[i]);
    }
    const hal::InertialData ir = hal::inertial();
    in.inertial.installed = ir.installed;
    in.inertial.valid = ir.valid;
    in.inertial.along_accel_mps2 = real_from_hal(ir.along_accel_mps2);
    const hal::ReverserData rv = hal::reverser();
    in.reverser.installed = rv.installed;
    in.reverser.valid = rv.valid;
    in.reverser.deployed = rv.deployed;
    in.reverser.reverse_thrust_N = real_from_hal(rv.reverse_thrust_N);
    in.last_tick_cycles = cycles_now - g_prev_cycles;
    g_prev_cycles = cycles_now;

    g_core.tick(in, g_output);

    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        hal::set_valve_command(i, real_to_hal(g_output.valve_cmd_Pa[i]));
    }
    hal::set_crew_alert(g_output.alerts);
    hal::HydraulicCommands hc{};
    hc.normal_shutoff = g_output.hydraulics.normal_shutoff;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        hc.alt_valve_cmd_Pa[i] = real_to_hal(g_output.hydraulics.alt_valve_cmd_Pa[i]);
    }
    hal::set_hydraulic_commands(hc);
}

const BcuOutput& app_last_output() { return g_output; }

}  // namespace bcu
