"""Static checks of the packaged HybridController FMU (beyond test_fmu_validate.py): the
interface contract with the HybridVehicle FMU (doc.html): every controller output that is not a diagnostic (names starting
with `hcu.` or `driver.`) is a HybridVehicle input of the same name, type and unit, and every
controller input except targetSpeed is a HybridVehicle output of the same name, type and unit."""

from __future__ import annotations


from test_controller_support import controller_fmu, controller_md  # noqa: F401 (fixtures)
from test_hybrid_support import hybrid_fmu, hybrid_md  # noqa: F401 (fixtures)

DIAGNOSTIC_PREFIXES = ("hcu.", "driver.")


def by_name(md) -> dict:
    return {v.name: v for v in md.modelVariables}


def test_outputs_drive_vehicle_inputs(controller_md, hybrid_md):
    ctl, veh = by_name(controller_md), by_name(hybrid_md)
    outputs = [v for v in ctl.values() if v.causality == "output"]
    drives = [v for v in outputs if not v.name.startswith(DIAGNOSTIC_PREFIXES)]
    assert drives, "the controller has no output that drives the vehicle"
    problems = []
    for v in drives:
        w = veh.get(v.name)
        if w is None:
            problems.append(f"{v.name}: no HybridVehicle variable of that name")
        elif w.causality != "input":
            problems.append(f"{v.name}: HybridVehicle.{v.name} has causality {w.causality}, not input")
        elif (w.type, w.unit) != (v.type, v.unit):
            problems.append(f"{v.name}: controller {v.type} [{v.unit}], HybridVehicle input {w.type} [{w.unit}]")
        elif v.variability != w.variability:
            problems.append(f"{v.name}: controller variability {v.variability}, HybridVehicle {w.variability}")
    assert not problems, "controller outputs that do not match a HybridVehicle input:\n" + "\n".join(problems)
    # The diagnostics must not collide with a vehicle input (they would be connected by name).
    clash = [v.name for v in outputs if v.name.startswith(DIAGNOSTIC_PREFIXES) and v.name in veh]
    assert not clash, f"diagnostic outputs named like HybridVehicle variables: {clash}"


def test_inputs_read_vehicle_outputs(controller_md, hybrid_md):
    ctl, veh = by_name(controller_md), by_name(hybrid_md)
    inputs = [v for v in ctl.values() if v.causality == "input"]
    assert "targetSpeed" in {v.name for v in inputs}, "no targetSpeed input"
    problems = []
    for v in inputs:
        if v.name == "targetSpeed":
            if v.name in veh:
                problems.append("targetSpeed must not be a HybridVehicle variable (it comes from the cycle)")
            continue
        w = veh.get(v.name)
        if w is None:
            problems.append(f"{v.name}: no HybridVehicle variable of that name")
        elif w.causality != "output":
            problems.append(f"{v.name}: HybridVehicle.{v.name} has causality {w.causality}, not output")
        elif (w.type, w.unit) != (v.type, v.unit):
            problems.append(f"{v.name}: controller {v.type} [{v.unit}], HybridVehicle output {w.type} [{w.unit}]")
        elif v.variability != w.variability:
            problems.append(f"{v.name}: controller variability {v.variability}, HybridVehicle {w.variability}")
    assert not problems, "controller inputs that do not match a HybridVehicle output:\n" + "\n".join(problems)


def test_planetary_ratio_matches_vehicle(hybrid_md):
    """The controller hard-wires z = 67/28 (mod.rs); the vehicle's default input planetary set
    must have that ratio, or the launch torque split is wrong for the default plant."""
    veh = by_name(hybrid_md)
    ring, sun = float(veh["inputPgs.ringTeeth"].start), float(veh["inputPgs.sunTeeth"].start)
    assert ring / sun == 67.0 / 28.0, f"HybridVehicle inputPgs {ring:g}/{sun:g} = {ring / sun:.6f}, controller 67/28"


def test_vehicle_constants_match_driver_feed_forward(controller_md, hybrid_md):
    """doc.html: the vehicle constants of the driver's feed-forward mirror the default vehicle
    (wheel radius and final drive exactly; the others are what the parameter names say)."""
    ctl, veh = by_name(controller_md), by_name(hybrid_md)
    pairs = {
        "driver.wheelRadius": "vehicle.wheelRadius",
        "driver.finalDriveRatio": "finalDrive.ratio",
        "driver.dragArea": "vehicle.dragArea",
        "driver.rollingResistance": "vehicle.rollingResistance",
        "driver.airDensity": "vehicle.airDensity",
    }
    bad = []
    for c, v in pairs.items():
        a, b = float(ctl[c].start), float(veh[v].start)
        if a != b:
            bad.append(f"{c} = {a:g}, HybridVehicle {v} = {b:g}")
    assert not bad, "controller constants differ from the default vehicle:\n" + "\n".join(bad)


def test_tcu_ratios_match_vehicle_gears(controller_md, hybrid_md):
    """tcu.ratio[g] (used to turn wheel torque into gearbox input torque and for the schedule)
    are the closed-form gear ratios of the default vehicle's tooth counts (spec section 4),
    rounded: 1e-3 relative (a wrong tooth count or gear changes a ratio by far more)."""
    from test_gearbox_support import closed_form_ratio

    ctl, veh = by_name(controller_md), by_name(hybrid_md)
    teeth = dict(
        pgs1_sun=float(veh["gearbox.pgs1.sunTeeth"].start),
        pgs1_ring=float(veh["gearbox.pgs1.ringTeeth"].start),
        small_sun=float(veh["gearbox.ravigneaux.smallSunTeeth"].start),
        large_sun=float(veh["gearbox.ravigneaux.largeSunTeeth"].start),
        ring=float(veh["gearbox.ravigneaux.ringTeeth"].start),
    )
    bad = []
    for g in range(1, 7):
        mine, ref = float(ctl[f"tcu.ratio[{g}]"].start), closed_form_ratio(g, **teeth)
        if abs(mine / ref - 1) > 1e-3:
            bad.append(f"tcu.ratio[{g}] = {mine:g}, vehicle gear {g}: {ref:.5f} ({(mine / ref - 1) * 100:+.3f} %)")
    assert not bad, "\n".join(bad)
