#!/usr/bin/env python3
"""Writes sim_host/scenarios/faults/matrix/: the one-faulty-wheel matrix (every fault class on
every runway condition).

Wheel 0 (or the whole hydraulic system) gets each fault class 1.5 s after brake onset (2.0 s after the start) on dry, wet, very wet, snow, ice,
dry->ice and ice->dry, on the A320-class aircraft (64.5 t, 70 -> 10 m/s, pilot on the centreline as in an RTO),
beside the fault-free run on the same runway. tests/faults/test_fault_matrix.cpp holds the criteria.
Usage: tools/gen_fault_matrix.py [OUT_DIR]
"""
import os
import sys

RUNWAYS = {
    "dry": [(0, "dry")], "wet": [(0, "wet")], "very_wet": [(0, "very_wet")], "snow": [(0, "snow")],
    "ice": [(0, "ice")], "dry_to_ice": [(0, "dry"), (300, "ice")], "ice_to_dry": [(0, "ice"), (300, "dry")],
}
# Wheel 0, or 'all' for the hydraulic system's unit-wide classes (supplies, accumulator, selector).
FAULTS = {
    "none": None, "sensor_open": "0 sensor_open", "sensor_noise": "0 sensor_noise 2e-4",
    "missing_teeth": "0 missing_teeth 0.05", "transducer_stuck": "0 transducer_stuck",
    "transducer_low": "0 transducer_low", "valve_slow": "0 valve_slow 5", "brake_gain": "0 brake_gain 0.5",
    "valve_stuck": "0 valve_stuck", "normal_supply_loss": "all normal_supply_loss",
    "alternate_supply_loss": "all alternate_supply_loss",
    "accumulator_precharge_low": "all accumulator_precharge_low 0.5",
    "selector_stuck_normal": "all selector_stuck_normal", "selector_stuck_alternate": "all selector_stuck_alternate",
    "alt_valve_stuck": "0 alt_valve_stuck", "alt_valve_slow": "0 alt_valve_slow 5",
}


def scenario(runway, fault):
    name = f"matrix_{runway}_{fault}"
    lines = [f"; Issue 11 fault matrix (tools/gen_fault_matrix.py): {runway}, wheel 0 {fault}.",
             "[scenario]", f"name = {name}",
             f"description = aircraft RTO 70 -> 10 m/s, {runway}, wheel 0 {fault} 1.5 s after brake onset",
             "model = aircraft", "[maneuver]", "v0_mps = 70", "v_end_mps = 10", "brake_onset_s = 0.5",
             "[aircraft]", "mass_kg = 64500", "[runway]"]
    lines += [f"segment = {start} {cond}" for start, cond in RUNWAYS[runway]]
    lines += ["[crew]", "pilot = centreline"]
    if FAULTS[fault] is not None:
        lines += ["[faults]", f"inject = 2.0s {FAULTS[fault]}"]
    return name, "\n".join(lines) + "\n"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "sim_host",
                                                             "scenarios", "faults", "matrix")
    os.makedirs(out, exist_ok=True)
    for runway in RUNWAYS:
        for fault in FAULTS:
            name, text = scenario(runway, fault)
            with open(os.path.join(out, name + ".ini"), "w", encoding="ascii") as f:
                f.write(text)


if __name__ == "__main__":
    main()
