"""The same scenarios through the FMI 2.0 and the FMI 3.0 FMU of each model, in fmpy, give
bit-identical results: every output at every communication point. Both FMUs run the same
model code through the shared instance layer; what could differ is the C layer (types,
argument order, the start time folded into fmi3EnterInitializationMode, Boolean widths), and
a difference in any output bit fails.

Also: a master that asks for the internal steps (intermediate update) gets the same results
at the communication points as one that does not."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from conftest import PROJECT_ROOT
from fmi3_support import Instance, bits

H = 0.01


def record(inst: Instance, names: list[str]) -> list:
    return inst.get_many(names)


def clutch_run(version: int, intermediate=None) -> np.ndarray:
    """A clutch engagement: the solenoid current ramps up under a constant input torque and
    load, the clutch slips, then locks."""
    inst = Instance("Clutch", version, intermediate_update=intermediate)
    inst.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    names = inst.outputs()
    rows = [record(inst, names)]
    for k in range(200):
        t = k * H
        inst.set(solenoidCurrent=min(1.2, 2.0 * t))
        inst.step(H)
        rows.append(record(inst, names))
    inst.free()
    return bits(rows)


def gearbox_run(version: int) -> np.ndarray:
    """A shift sequence 1-2-3-2 with the engine and vehicle integrated here (explicit Euler at
    the communication step): engine inertia 0.25 kg m2 at 150 N m minus the torque reduction,
    vehicle 150 kg m2 reflected to the output with road load 0.02 w^2."""
    inst = Instance("Gearbox", version)
    w_in, w_out = 150.0, 150.0 / 4.7
    inst.initialize(values={"inputSpeed": w_in, "outputSpeed": w_out, "gearDemand": 1})
    names = inst.outputs()
    rows = []
    for k in range(600):
        t = k * H
        gear = 1 if t < 1.0 else 2 if t < 3.0 else 3 if t < 4.5 else 2
        inst.set(inputSpeed=w_in, outputSpeed=w_out, gearDemand=gear)
        inst.step(H)
        t_in, t_out, reduction = inst.get_many(["inputTorque", "outputTorque", "torqueReductionRequest"])
        w_in += H * (150.0 - reduction - t_in) / 0.25
        w_out += H * (t_out - 0.02 * w_out * w_out) / 150.0
        rows.append(record(inst, names))
    inst.free()
    return bits(rows)


def hybrid_run(version: int) -> np.ndarray:
    """A scripted drive of the HybridVehicle: electric launch, engine start, K0 closing, an
    upshift, then braking."""
    inst = Instance("HybridVehicle", version)
    inst.initialize()
    names = inst.outputs()
    rows = []
    for k in range(800):
        t = k * H
        inst.set(
            mgTorqueRequest=120.0 if t < 6.0 else -60.0,
            iceOn=2.0 <= t < 6.0,
            iceTorqueRequest=80.0 if 3.0 <= t < 6.0 else 0.0,
            k0SolenoidCurrent=1.0 if 2.5 <= t < 6.0 else 0.0,
            gearDemand=1 if t < 4.0 else 2,
            brakeTorqueRequest=800.0 if t >= 6.5 else 0.0,
        )
        inst.step(H)
        rows.append(record(inst, names))
    inst.free()
    return bits(rows)


@pytest.mark.parametrize("scenario", [clutch_run, gearbox_run, hybrid_run], ids=["Clutch", "Gearbox", "HybridVehicle"])
def test_fmi2_and_fmi3_give_the_same_bits(scenario):
    a, b = scenario(2), scenario(3)
    assert a.shape == b.shape
    diff = np.argwhere(a != b)
    assert diff.size == 0, f"first difference at row/column {diff[0]}"


def test_intermediate_update_does_not_change_the_results():
    """The internal steps delivered one by one end where the whole step ends, bit for bit."""
    seen = []

    def callback(env, t, set_requested, get_allowed, finished, can_return_early, early_requested, early_time):
        seen.append(t)

    assert np.array_equal(clutch_run(3), clutch_run(3, intermediate=callback))
    assert len(seen) == 200 * 10  # maxInternalStep 1 ms in each 10 ms step


WLTC_SECONDS = 1800.0


def closed_loop(version: int) -> np.ndarray:
    """DriveCycle (WLTC class 3b) → HybridController → HybridVehicle, connected by name as
    the SSP connects them, over the whole cycle (1800 s at 10 ms)."""
    cycle = Instance("DriveCycle", version, "cycle")
    ctrl = Instance("HybridController", version, "controller")
    veh = Instance("HybridVehicle", version, "vehicle")
    cycle.initialize(values={"cycle": 1})
    ctrl.initialize()
    veh.initialize()
    ctrl_in = [n for n, v in ctrl.vars.items() if v.causality == "input" and n != "targetSpeed"]
    veh_in = [n for n, v in veh.vars.items() if v.causality == "input" and n in ctrl.vars
              and ctrl.vars[n].causality == "output"]
    recorded = ["vehicleSpeed", "gear", "soc", "fuelMass", "iceSpeed", "energy.balanceError"]
    rows = []
    steps = int(round(WLTC_SECONDS / H))
    for _ in range(steps):
        ctrl.set(targetSpeed=cycle.get("targetSpeed"))
        ctrl.set(**dict(zip(ctrl_in, veh.get_many(ctrl_in))))
        veh.set(roadGrade=cycle.get("roadGrade"))
        veh.set(**dict(zip(veh_in, ctrl.get_many(veh_in))))
        for inst in (cycle, ctrl, veh):
            inst.step(H)
        rows.append(veh.get_many(recorded))
    for inst in (cycle, ctrl, veh):
        inst.free()
    return bits(rows)


def test_closed_loop_wltc_through_fmi3_matches_fmi2():
    a, b = closed_loop(2), closed_loop(3)
    assert np.array_equal(a, b)
    speed = a[:, 0].view(np.float64)
    # The loop drives: the vehicle follows the cycle's first trips.
    with open(PROJECT_ROOT / "data" / "cycles" / "wltc-class3b.csv") as f:
        rows = [r for r in csv.reader(f) if r and r[0][0].isdigit()]
    peak_kmh = max(float(r[1]) for r in rows if float(r[0]) <= WLTC_SECONDS)
    assert abs(speed.max() * 3.6 - peak_kmh) < 3.0
