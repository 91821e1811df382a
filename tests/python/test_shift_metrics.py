"""Shift-quality metrics of Gearbox and HybridVehicle (issue 11, section 2), from the outside.

The metrics are computed inside the FMUs from every internal step (1 ms by default), so they
must not depend on the master's communication step, and the ones with a closed form must meet
it here. (The filters' own known answers, a torque and an acceleration ramp of known jerk and a
sine of known vibration dose value, are the unit tests of src/components/shift_monitor.rs and
iso2631.rs: there the signal can be chosen freely.)

* Phases: an upshift under the default rig, with fill detection off, spends exactly the
  calibrated times in its fill (shift.fillPulseTime + shift.fillHoldTime), torque (shift.torquePhaseTime) and end
  (shift.endTime) phases, and the four phase times add up to lastShiftDuration.
* Dissipation: with both ports held at the speeds of 2nd gear (a dynamometer), the oncoming C3
  of a 2 -> 3 shift slips at the constant speed w_in / i0 (PGS1 carrier against the held large
  sun) for the whole shift, so its friction work is w_in / i0 * integral of |T_C3| dt.
* Communication step: the same shift stepped at 10 ms and at 100 ms gives the same metrics.
"""

from __future__ import annotations

import numpy as np
import pytest

from test_gearbox_support import (  # noqa: F401 (fixtures)
    ELEMENTS,
    closed_form_ratio,
    gearbox_fmu,
    gearbox_md,
    gearbox_unzipdir,
    make_gearbox,
    start_drivetrain,
)
from test_hybrid_support import (  # noqa: F401 (fixtures)
    HybridLoop,
    hybrid_fmu,
    hybrid_md,
    hybrid_unzipdir,
    make_hybrid,
)

I0 = 1.0 + 29.0 / 61.0  # PGS1 ratio with its sun held (default teeth)

COMMON = (
    ["lastShiftDuration", "lastShiftFillTime", "lastShiftTorquePhaseTime",
     "lastShiftInertiaPhaseTime", "lastShiftEndPhaseTime", "lastShiftTorqueHole",
     "lastShiftTorqueOvershoot", "lastShiftEnergy", "lastShiftFlare", "lastShiftTieUp"]
    + [f"lastShiftEnergy{e}" for e in ELEMENTS]
)


def _start(md, name: str) -> float:
    return float(next(v.start for v in md.modelVariables if v.name == name))


def test_upshift_phase_times_are_the_calibrated_ones(make_gearbox, gearbox_md):
    """Fill detection off (shift.fillDetectionPressure at its maximum, above any chamber
    pressure of the fill-hold current): the fill lasts the calibrated pulse + hold time; the
    torque phase's rate at its minimum: the phase lasts its longest, shift.torquePhaseTime."""
    dt = start_drivetrain(make_gearbox, 2, 150.0, values={"shift.fillDetectionPressure": 2e6,
                                                          "shift.torquePhaseRate": 1.0})
    dt.run(2.0, {100: {"gearDemand": 3}})
    last = dt.last
    assert last["shiftCount"] == 1 and last["gear"] == 3
    h = dt.h
    fill = _start(gearbox_md, "shift.fillPulseTime") + _start(gearbox_md, "shift.fillHoldTime")
    assert last["lastShiftFillTime"] == pytest.approx(fill, abs=0.5 * h)
    assert last["lastShiftTorquePhaseTime"] == pytest.approx(_start(gearbox_md, "shift.torquePhaseTime"), abs=0.5 * h)
    assert last["lastShiftEndPhaseTime"] == pytest.approx(_start(gearbox_md, "shift.endTime"), abs=0.5 * h)
    assert 0.0 < last["lastShiftInertiaPhaseTime"] < 1.5
    phases = sum(last[n] for n in ["lastShiftFillTime", "lastShiftTorquePhaseTime",
                                   "lastShiftInertiaPhaseTime", "lastShiftEndPhaseTime"])
    assert phases == pytest.approx(last["lastShiftDuration"], abs=1e-9)
    total = sum(last[f"lastShiftEnergy{e}"] for e in ELEMENTS)
    assert total == pytest.approx(last["lastShiftEnergy"], rel=1e-12)
    # An upshift under power: only the off-going B1 and the oncoming C3 slip under load.
    assert last["lastShiftEnergyC3"] > 0.0 and last["lastShiftEnergyB1"] >= 0.0
    assert last["lastShiftEnergyC3"] + last["lastShiftEnergyB1"] > 0.99 * total
    assert not last["lastShiftTieUp"]
    assert last["lastShiftOncomingLocks"] == 1
    # The output torque dips in the torque phase (the lower ratio) and returns: a hole, and
    # every figure finite and non-negative.
    for n in COMMON[:-1]:
        assert np.isfinite(last[n]) and last[n] >= 0.0, n


def test_constant_slip_dissipation(make_gearbox):
    """Both ports held in 2nd: C3 slips at w_in / i0 from its first grip to the end of the shift
    (a 1 ms end phase, so that the shift ends before C3's pressure can rise to lock it). Fill
    detection off: B1 then releases over the full fill time, after the capacity with which C3's
    fill pulse overshoots (about 120 N m 5-10 ms after the pulse) has decayed; with the default
    detection B1 falls to its no-load holding level during that overshoot and the slip moves by
    up to 3.9 % for about 10 ms, which is the control's doing, not the port compliances'."""
    w_in = 150.0
    w_out = w_in / closed_form_ratio(2)
    dt = start_drivetrain(make_gearbox, 2, w_in, input_speed_fixed=w_in, output_speed_fixed=w_out,
                          values={"shift.endTime": 0.001, "shift.fillDetectionPressure": 2e6})
    k0 = 100
    dt.run(2.5, {k0: {"gearDemand": 3}})
    res = dt.result()
    last = dt.last
    assert last["shiftCount"] == 1
    n = int(round(last["lastShiftDuration"] / dt.h))
    sel = slice(k0 + 1, k0 + 1 + n)  # the records at the ends of the shift's steps
    slip = np.abs(res["C3.slipSpeed"][sel])
    torque = np.abs(res["C3.torque"][sel])
    # The port compliances let the slip move by up to 3 % for about 40 ms while B1 lets go;
    # on average it is w_in / i0 to 0.1 %.
    deviation = slip / (w_in / I0) - 1.0
    assert np.max(np.abs(deviation)) < 0.03 and abs(np.mean(deviation)) < 1e-3, "C3 slip is not constant"
    closed_form = w_in / I0 * np.sum(torque) * dt.h
    sampled = np.sum(torque * slip) * dt.h
    assert closed_form > 1000.0
    assert last["lastShiftEnergyC3"] == pytest.approx(closed_form, rel=5e-3)
    assert last["lastShiftEnergyC3"] == pytest.approx(sampled, rel=2e-3)
    # The engaged C2 holds all through; B1 lets go while its sun is held by the fixed ports.
    assert last["lastShiftEnergyC2"] < 1e-3 * closed_form
    assert last["lastShiftEnergyB1"] < 1e-2 * closed_form
    assert last["lastShiftTieUp"] == bool(np.any(res["tieUp"][sel]))
    # C3 slips to the end: it never locked (the element's own state says the same).
    assert not np.any(res["C3.state"][sel] == 2)
    assert last["lastShiftOncomingLocks"] == 0


def _gearbox_metrics(make_gearbox, h: float, name: str) -> dict:
    w_in = 200.0
    w_out = w_in / closed_form_ratio(2)
    inst = make_gearbox(name, values={"gearDemand": 2, "inputSpeed": w_in, "outputSpeed": w_out})
    t = 0.0
    for k in range(int(round(3.0 / h))):
        if abs(t - 0.2) < 1e-9:
            inst.set_values({"gearDemand": 3})
        inst.fmu.doStep(t, h)
        t = round((k + 1) * h, 9)
    return {n: inst.get(n) for n in COMMON + ["shiftCount"]}


def test_gearbox_metrics_do_not_depend_on_the_communication_step(make_gearbox):
    a = _gearbox_metrics(make_gearbox, 0.01, "g10")
    b = _gearbox_metrics(make_gearbox, 0.1, "g100")
    assert a["shiftCount"] == b["shiftCount"] == 1
    assert a["lastShiftEnergy"] > 0.0
    for n in COMMON:
        assert a[n] == pytest.approx(b[n], rel=1e-12, abs=1e-12), n


HYBRID_START = {
    "vehicle.speedStart": 10.0,
    "gearDemand": 2,
    "k0SolenoidCurrent": 1.0,
    "mgTorqueRequest": 120.0,
}
HYBRID_METRICS = COMMON + ["lastShiftPeakJerk", "lastShiftVdv", "shiftCount"]


def _hybrid_metrics(make_hybrid, h: float, name: str) -> dict:
    inst = make_hybrid(name, values=HYBRID_START, logging_on=False)
    loop = HybridLoop(inst)
    loop.run(0.5, h)
    loop.step(h, {"gearDemand": 3})
    loop.run(2.5 - h, h)
    return {n: loop.last[n] for n in HYBRID_METRICS}


def test_hybrid_metrics_do_not_depend_on_the_communication_step(make_hybrid):
    a = _hybrid_metrics(make_hybrid, 0.01, "h10")
    b = _hybrid_metrics(make_hybrid, 0.1, "h100")
    assert a["shiftCount"] == b["shiftCount"] == 1
    # An electric 2 -> 3 upshift at 120 N m: a felt but bounded shift.
    assert 0.0 < a["lastShiftPeakJerk"] < 100.0
    assert 0.0 < a["lastShiftVdv"] < 10.0
    for n in HYBRID_METRICS:
        assert a[n] == pytest.approx(b[n], rel=1e-12, abs=1e-12), n
