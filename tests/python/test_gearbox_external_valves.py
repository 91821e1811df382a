"""externalValveControl: a TCU outside the FMU drives the five valves (spec section 3: the real
interface is the solenoid current).

Run A: the built-in pressure control shifts 1 -> 2 under load (engine 150 N m minus the
torque reduction it asks for, vehicle 150 kg m2, road load), 1 ms communication steps equal to
maxInternalStep (so each doStep is exactly one internal step and the current is constant over
it). Every X.solenoidCurrent output and the engine torque actually applied are recorded.

Run B: a second instance with externalValveControl = true replays them: the current used
during step k is the output at the end of step k, so output k is fed as X.solenoidCurrentCommand
before step k (and the start values are the currents of A at t = 0, so that the hydraulics
start from the same steady state); the engine gets the torque of A's step k (the reduction A
asked for is part of it: B's control is off and asks nothing).

The physics of B must then be that of A: the same arithmetic on the same numbers. Expected and
required: bit-identical speeds, torques, pressures, capacities, element states and energies
(tolerance 0, stated: anything else means the external path computes the valves or the gear
train differently from the built-in one). The shift-control outputs (shiftActive, shiftPhase,
lastShift*, shiftCount, torqueReductionRequest) are those of the built-in control and are
excluded: with external valves the FMU does not run a shift. So is `gear` while A shifts: it is
documented as "during a shift the old gear until the new one is locked", and B, which does not
know a shift is going on, reports 0 (no gear locked) over that span; outside A's shift the two
must agree exactly.
"""

from __future__ import annotations

import numpy as np
import pytest

from test_gearbox_support import (  # noqa: F401 (fixtures)
    ELEMENTS, H, gearbox_fmu, gearbox_md, gearbox_unzipdir, make_gearbox, start_drivetrain,
)

K_SHIFT = 500  # the 1 -> 2 demand is set before step 500 (t = 0.5 s, after the start settles)
T_END = 1.5
CONTROL_OUTPUTS = {"shiftActive", "shiftPhase", "shiftCount", "torqueReductionRequest", "Te_applied"}


def is_control_output(name: str) -> bool:
    """The shift monitor's figures (lastShift*) and the control's own outputs (among them its
    fill adaptation, which only the built-in control learns)."""
    return name in CONTROL_OUTPUTS or name.startswith("lastShift") or name.endswith(".fillAdaptation")


@pytest.fixture(scope="module")
def runs(gearbox_unzipdir, gearbox_md):
    from conftest import FmuInstance

    def make(name, logging_on=False, values=None, categories=None):
        inst = FmuInstance(gearbox_unzipdir, gearbox_md, name, logging_on=logging_on)
        inst.initialize(values=values)
        return inst

    a = start_drivetrain(make, 1, 150.0, name="builtin")
    assert a.inst.get("maxInternalStep") == H, "the replay needs one internal step per communication step"
    a.run(T_END, {K_SHIFT: {"gearDemand": 2}})
    ra = a.result()
    a.inst.free()
    currents = np.array([ra[f"{e}.solenoidCurrent"] for e in ELEMENTS])  # (5, n + 1)
    te = ra["Te_applied"]  # te[k + 1]: engine torque applied during step k
    start = {f"{e}.solenoidCurrentCommand": currents[i, 0] for i, e in enumerate(ELEMENTS)}
    b = start_drivetrain(make, 1, 150.0, name="external", values={"externalValveControl": True, **start},
                         use_reduction=False)
    b.engine_torque = lambda t: te[int(round(t / H)) + 1]
    n = len(ra["time"]) - 1
    for k in range(n):
        b.step({f"{e}.solenoidCurrentCommand": currents[i, k + 1] for i, e in enumerate(ELEMENTS)})
    rb = b.result()
    b.inst.free()
    return ra, rb


def test_builtin_run_shifts(runs):
    ra, _ = runs
    assert ra["shiftCount"][-1] == 1 and ra["gear"][-1] == 2, (
        f"set-up: run A must complete the 1 -> 2 shift: shiftCount {ra['shiftCount'][-1]}, gear {ra['gear'][-1]}"
    )
    c = np.array([ra[f"{e}.solenoidCurrent"] for e in ELEMENTS])
    assert len({tuple(np.round(col, 12)) for col in c.T}) > 100, "set-up: the currents must vary during the shift"


def test_external_run_reproduces_builtin_run(runs):
    ra, rb = runs
    assert rb["shiftCount"][-1] == 0 and not rb["shiftActive"].any(), (
        "with externalValveControl the built-in control must not run a shift"
    )
    compared, mismatches = [], []
    shifting = ra["shiftActive"]
    g_a, g_b = ra["gear"], rb["gear"]
    assert np.array_equal(g_a[~shifting], g_b[~shifting]), (
        f"gear output outside the built-in shift must agree: first difference at t = "
        f"{ra['time'][~shifting][np.argmax(g_a[~shifting] != g_b[~shifting])]:.3f} s"
    )
    bad = shifting & (g_b != g_a) & (g_b != 0)
    assert not bad.any(), f"during A's shift B's gear output must be A's or 0 (none locked): t = {ra['time'][bad][:5]}"
    for name in ra:
        if is_control_output(name) or name in ("time", "gear"):
            continue
        x = np.asarray(ra[name], dtype=float)
        y = np.asarray(rb[name], dtype=float)
        compared.append(name)
        if not np.array_equal(x, y):
            k = int(np.argmax(x != y))
            d = np.abs(x - y)
            mismatches.append(
                f"{name}: first difference at t = {ra['time'][k]:.3f} s ({x[k]!r} vs {y[k]!r}), max |diff| "
                f"{d.max():.3e}, relative {d.max() / max(np.abs(x).max(), 1e-300):.3e}"
            )
    for must in ["we", "wv", "inputTorque", "outputTorque", "internalInputSpeed", "energy.friction"] + [
            f"{e}.{q}" for e in ELEMENTS for q in ["state", "torque", "pressure", "solenoidCurrent"]]:
        assert must in compared, f"{must} was not compared"
    assert not mismatches, (
        "run B (external valves fed with run A's currents) must reproduce run A bit for bit (tolerance 0):\n"
        + "\n".join(mismatches[:20])
    )


def test_replay_one_step_late_differs(gearbox_unzipdir, gearbox_md, runs):
    """The comparison above can fail: the same currents fed one step late (output k - 1 before
    step k) must give a measurably different shift (output torque differs by > 1 N m)."""
    from conftest import FmuInstance

    ra, _ = runs

    def make(name, logging_on=False, values=None, categories=None):
        inst = FmuInstance(gearbox_unzipdir, gearbox_md, name, logging_on=logging_on)
        inst.initialize(values=values)
        return inst

    currents = np.array([ra[f"{e}.solenoidCurrent"] for e in ELEMENTS])
    te = ra["Te_applied"]
    start = {f"{e}.solenoidCurrentCommand": currents[i, 0] for i, e in enumerate(ELEMENTS)}
    c = start_drivetrain(make, 1, 150.0, name="late", values={"externalValveControl": True, **start},
                         use_reduction=False)
    c.engine_torque = lambda t: te[int(round(t / H)) + 1]
    for k in range(len(ra["time"]) - 1):
        c.step({f"{e}.solenoidCurrentCommand": currents[i, k] for i, e in enumerate(ELEMENTS)})
    rc = c.result()
    c.inst.free()
    d = np.abs(rc["outputTorque"] - ra["outputTorque"]).max()
    assert d > 1.0, f"a replay one step late must differ: max |outputTorque difference| only {d:.3e} N m"


def test_external_commands_are_used_during_the_step(gearbox_unzipdir, gearbox_md):
    """The timing the replay relies on, checked directly: a command set before a step is the
    current output after that step, and it acts during that step (not one step later)."""
    from conftest import FmuInstance

    inst = FmuInstance(gearbox_unzipdir, gearbox_md, "timing")
    try:
        inst.initialize(values={"externalValveControl": True, "gearDemand": 1,
                                "C2.solenoidCurrentCommand": 1.0, "B2.solenoidCurrentCommand": 1.0})
        assert inst.get("C3.solenoidCurrent") == 0.0 and inst.get("C3.pressure") == 0.0
        inst.set(**{"C3.solenoidCurrentCommand": 0.7})
        inst.step(H)
        assert inst.get("C3.solenoidCurrent") == 0.7, (
            f"the command set before the step must be the current reported after it: {inst.get('C3.solenoidCurrent')}"
        )
        assert inst.get("C3.pressure") > 0.0, "the new current must already act during the step it was set for"
    finally:
        inst.free()
