"""Tunable calibration parameters (issue 10, section 3): changed between steps on a running
instance, as a calibration tool changes an ECU's calibration.

* Gearbox `shift.fillPulseTime`: the fill pulse of the oncoming element is measured from the
  outputs (`<element>.solenoidCurrent` at `shift.fillPulseCurrent`, sampled every 1 ms step).
  A value tuned between two shifts is used by the second shift and not by the first; a value
  tuned during a shift waits for the next one (a shift runs with one calibration).
* The FMU state carries tuned values: a state saved after tuning, restored after a further
  change, brings back the tuned value and the model's use of it.
* Refusals: a tunable set outside its declared range, or against a rule between parameters
  (fillHoldCurrent <= holdCurrent), returns fmi2Error with a message and the old value stays;
  a fixed parameter set in step mode returns fmi2Error and says it is fixed.
* HybridController: a tuned driver gain takes effect at the next step, by the closed form of
  the driver (wheel torque = (feed-forward + kp e + ki integral) * r, driver.rs).
* HybridVehicle: its `gearbox.shift.*` are tunable too, with the same range check.
"""

from __future__ import annotations

from ctypes import c_double, c_int, c_uint

import numpy as np
import pytest

from conftest import format_log, raw_call, status_name
from fmpy.fmi2 import fmi2Error, fmi2OK
from test_controller_support import (  # noqa: F401 (fixtures)
    controller_fmu, controller_md, controller_unzipdir, make_controller,
)
from test_gearbox_support import (  # noqa: F401 (fixtures)
    H, gearbox_fmu, gearbox_md, gearbox_unzipdir, make_gearbox, start_drivetrain,
)
from test_hybrid_support import hybrid_fmu, hybrid_md, hybrid_unzipdir, make_hybrid  # noqa: F401

#: Engine speed at the start in first gear [rad/s] (about 1430 rpm), as in test_gearbox_shifts.
W_START = 150.0
#: Shift 1 -> 2 (oncoming B1) demanded at this step (t = 1 s), shift 2 -> 3 (oncoming C3) at
#: SECOND (t = 3 s), as in the sequence of test_gearbox_shifts (each shift takes < 1 s).
FIRST, SECOND = 1000, 3000
#: Between the two shifts (t = 2 s).
BETWEEN = 2000
DEFAULT_PULSE = 0.033  # shift.fillPulseTime start value [s]
TUNED_PULSE = 0.080


def set_status(inst, name: str, value) -> int:
    """fmi2Set<Type> of one variable by name; returns the status (no exception)."""
    v = inst.vars[name]
    vr = (c_uint * 1)(inst.vr[name])
    if v.type == "Real":
        return raw_call(inst.fmu, "fmi2SetReal", inst.component, vr, 1, (c_double * 1)(value))
    return raw_call(inst.fmu, f"fmi2Set{v.type}", inst.component, vr, 1, (c_int * 1)(int(value)))


def pulse_length(res: dict, element: str, k0: int, k1: int, pulse_current: float = 1.0,
                 hold_current: float = 0.17) -> float:
    """Length of the fill pulse of `element` in the first shift after step k0 (before k1):
    within the fill phase (shiftPhase 1), the time its applied current sits at the pulse
    current (shift.fillPulseCurrent) before it drops to the fill-hold current
    (shift.fillHoldCurrent), counted in 1 ms communication steps."""
    phase = res["shiftPhase"][k0:k1]
    fill = np.nonzero(phase == 1)[0]
    assert len(fill), f"no fill phase between steps {k0} and {k1}"
    a = int(fill[0])
    b = a + (int(np.argmin(phase[a:] == 1)) if not (phase[a:] == 1).all() else len(phase) - a)
    current = res[f"{element}.solenoidCurrent"][k0 + a:k0 + b]
    at_pulse = np.isclose(current, pulse_current, rtol=0, atol=1e-12)
    n = int(np.argmin(at_pulse)) if not at_pulse.all() else len(at_pulse)
    assert n > 0, f"{element}: the fill phase does not start with the pulse current"
    assert not at_pulse[n:].any(), f"{element}: the pulse current comes back in the fill phase"
    assert np.allclose(current[n:], hold_current, rtol=0, atol=1e-12), (
        f"{element}: after the pulse the fill phase holds {np.unique(current[n:])} A, not {hold_current} A")
    return n * H


def two_shifts(make_gearbox, tune_at: int | None, value: float, name: str = "tunable"):
    """Runs 1 -> 2 at step FIRST and 2 -> 3 at step SECOND with the engine driving (150 N m),
    setting shift.fillPulseTime = `value` before step `tune_at`. Returns the recording."""
    dt = start_drivetrain(make_gearbox, 1, W_START, name=name)
    schedule = {FIRST: {"gearDemand": 2}, SECOND: {"gearDemand": 3}}
    if tune_at is not None:
        schedule.setdefault(tune_at, {})["shift.fillPulseTime"] = value
    dt.run(4.0, schedule)
    return dt, dt.result()


def test_fill_pulse_time_tuned_between_shifts_applies_to_the_second_only(make_gearbox):
    dt, res = two_shifts(make_gearbox, tune_at=BETWEEN, value=TUNED_PULSE)
    assert res["shiftActive"][FIRST + 1], "the first shift starts"
    k_first_end = FIRST + 1 + int(np.argmin(res["shiftActive"][FIRST + 1:]))
    assert k_first_end < BETWEEN, "the first shift must be over before the value is tuned"
    assert not res["shiftActive"][BETWEEN:SECOND + 1].any(), "tuned while no shift runs"
    first = pulse_length(res, "B1", FIRST, SECOND, 1.0)
    second = pulse_length(res, "C3", SECOND, len(res["time"]), 1.0)
    print(f"fill pulse: first shift {first * 1e3:.0f} ms, second shift {second * 1e3:.0f} ms "
          f"(shift.fillPulseTime {DEFAULT_PULSE * 1e3:.0f} -> {TUNED_PULSE * 1e3:.0f} ms)")
    # One communication step (1 ms) of resolution: the pulse ends in the first step at or past it.
    assert first == pytest.approx(DEFAULT_PULSE, abs=H + 1e-9)
    assert second == pytest.approx(TUNED_PULSE, abs=H + 1e-9)
    assert dt.inst.get("shift.fillPulseTime") == TUNED_PULSE
    # Both shifts completed and the gearbox ends in 3rd.
    assert res["gear"][-1] == 3 and res["shiftCount"][-1] == 2


def test_untuned_run_has_the_default_pulse_in_both_shifts(make_gearbox):
    """The reference for the test above: without tuning, both pulses are the default one (so
    the second shift's longer pulse there comes from the tuned value, not from the gear)."""
    _, res = two_shifts(make_gearbox, tune_at=None, value=0.0, name="untuned")
    assert pulse_length(res, "B1", FIRST, SECOND, 1.0) == pytest.approx(DEFAULT_PULSE, abs=H + 1e-9)
    assert pulse_length(res, "C3", SECOND, len(res["time"]), 1.0) == pytest.approx(DEFAULT_PULSE, abs=H + 1e-9)


def test_value_tuned_during_a_shift_waits_for_the_next_shift(make_gearbox):
    """Tuned 10 ms into the first shift's fill pulse: that shift keeps its default (33 ms) pulse."""
    dt, res = two_shifts(make_gearbox, tune_at=FIRST + 10, value=TUNED_PULSE, name="mid-shift")
    assert res["shiftPhase"][FIRST + 10] == 1, "tuned in the fill phase"
    assert pulse_length(res, "B1", FIRST, SECOND, 1.0) == pytest.approx(DEFAULT_PULSE, abs=H + 1e-9)
    assert pulse_length(res, "C3", SECOND, len(res["time"]), 1.0) == pytest.approx(TUNED_PULSE, abs=H + 1e-9)


def test_fmu_state_carries_the_tuned_value(make_gearbox):
    """Save the state after tuning to 80 ms, tune again to 20 ms, restore: the value reads
    80 ms again and the next shift has an 80 ms pulse. The serialized state does the same in a
    second instance."""
    dt = start_drivetrain(make_gearbox, 2, W_START, name="state")
    dt.run(0.2)
    dt.inst.set(**{"shift.fillPulseTime": TUNED_PULSE})
    fmu = dt.inst.fmu
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    saved = (dt.k, dt.we, dt.wv, dict(dt.last))
    dt.inst.set(**{"shift.fillPulseTime": 0.020})
    dt.run(0.1)
    fmu.setFMUstate(state)
    fmu.freeFMUstate(state)
    dt.k, dt.we, dt.wv, dt.last = saved[0], saved[1], saved[2], dict(saved[3])
    assert dt.inst.get("shift.fillPulseTime") == TUNED_PULSE
    k0 = dt.k
    dt.run(1.0, {k0: {"gearDemand": 3}})
    res = dt.result()
    n = len(res["time"]) - int(round(1.0 / H)) - 1
    assert pulse_length({k: v[n:] for k, v in res.items()}, "C3", 0, int(round(1.0 / H)), 1.0) == \
        pytest.approx(TUNED_PULSE, abs=H + 1e-9)

    other = start_drivetrain(make_gearbox, 2, W_START, name="deserialized")
    restored = other.fmu.deSerializeFMUstate(blob)
    other.fmu.setFMUstate(restored)
    other.fmu.freeFMUstate(restored)
    assert other.inst.get("shift.fillPulseTime") == TUNED_PULSE


@pytest.mark.parametrize("name, value", [("shift.fillPulseTime", 1.5), ("shift.fillPulseTime", -0.01),
                                         ("shift.torquePhaseTime", 0.0)])
def test_tunable_out_of_range_is_refused_and_the_old_value_stays(make_gearbox, name, value):
    dt = start_drivetrain(make_gearbox, 1, W_START, name="range", logging_on=True)
    dt.run(0.01)
    old = dt.inst.get(name)
    since = len(dt.inst.log)
    st = set_status(dt.inst, name, value)
    assert st == fmi2Error, f"{name} = {value}: {status_name(st)}"
    text = "\n".join(r.message for r in dt.inst.messages(status=fmi2Error, since=since))
    assert name in text and "range" in text, format_log(dt.inst.log[since:])
    assert dt.inst.get(name) == old


def test_tuned_value_against_another_parameter_is_refused_and_undone(make_gearbox):
    """Each value in range, but fillHoldCurrent above holdCurrent: the model refuses it, and
    the FMI layer puts the old value back."""
    dt = start_drivetrain(make_gearbox, 1, W_START, name="cross", logging_on=True)
    dt.run(0.01)
    old = dt.inst.get("shift.fillHoldCurrent")
    since = len(dt.inst.log)
    st = set_status(dt.inst, "shift.fillHoldCurrent", 1.5)
    assert st == fmi2Error, status_name(st)
    text = "\n".join(r.message for r in dt.inst.messages(status=fmi2Error, since=since))
    assert "shift.fillHoldCurrent" in text and "shift.holdCurrent" in text and "previous value" in text, text
    assert dt.inst.get("shift.fillHoldCurrent") == old


@pytest.mark.parametrize("name, value", [("pgs1.sunTeeth", 30), ("inputShaftInertia", 0.1),
                                         ("C1.frictionSurfaces", 6), ("externalValveControl", 1)])
def test_fixed_parameter_in_step_mode_is_refused(make_gearbox, name, value):
    dt = start_drivetrain(make_gearbox, 1, W_START, name="fixed", logging_on=True)
    dt.run(0.01)
    assert dt.inst.vars[name].variability == "fixed"
    old = dt.inst.get(name)
    since = len(dt.inst.log)
    st = set_status(dt.inst, name, value)
    assert st == fmi2Error, status_name(st)
    text = "\n".join(r.message for r in dt.inst.messages(status=fmi2Error, since=since))
    assert name in text and "fixed parameter" in text and "tunable" in text, text
    assert dt.inst.get(name) == old


def test_tunable_before_initialization_is_an_ordinary_start_value(make_gearbox):
    """Set before fmi2ExitInitializationMode, a tunable parameter is used from the first shift."""
    dt = start_drivetrain(make_gearbox, 1, W_START, name="start-value",
                          values={"shift.fillPulseTime": TUNED_PULSE})
    dt.run(2.0, {FIRST: {"gearDemand": 2}})
    assert pulse_length(dt.result(), "B1", FIRST, 2000, 1.0) == pytest.approx(TUNED_PULSE, abs=H + 1e-9)


# --------------------------------------------------------------------------------------------
# The declarations


def test_declared_tunables(gearbox_md, hybrid_md, controller_md):
    """shift.* are tunable in Gearbox and HybridVehicle; the physical constants (teeth,
    inertias, plate geometry) stay fixed; the controller's calibration is tunable."""
    def tunable(md):
        return {v.name for v in md.modelVariables if v.variability == "tunable"}

    gb = tunable(gearbox_md)
    assert gb == {v.name for v in gearbox_md.modelVariables if v.name.startswith("shift.")}
    assert tunable(hybrid_md) == {v.name for v in hybrid_md.modelVariables
                                  if v.name.startswith("gearbox.shift.")} | {"battery.auxiliaryPower"}
    for md in (gearbox_md, hybrid_md):
        for v in md.modelVariables:
            physical = any(k in v.name for k in ("Teeth", "Inertia", "effectiveRadius", "pistonArea",
                                                 "frictionSurfaces"))
            if v.causality == "parameter" and physical:
                assert v.variability == "fixed", v.name
    ctl = tunable(controller_md)
    for name in ["driver.proportionalGain", "driver.integralGain", "tcu.upshiftSpeedLow",
                 "tcu.downshiftSpeedHigh", "tcu.loadHysteresis", "hcu.stopSpeed", "hcu.regenSpeedMin",
                 "hcu.electricSocThreshold"]:
        assert name in ctl, name
    for name in ["tcu.ratio[1]", "driver.massEstimate", "driver.wheelRadius", "hcu.batteryEnergy"]:
        assert name not in ctl, name
    for md in (gearbox_md, hybrid_md, controller_md):
        for v in md.modelVariables:
            if v.variability == "tunable":
                assert v.causality == "parameter" and "tunable: a new value takes effect" in v.description, v.name


# --------------------------------------------------------------------------------------------
# HybridController and HybridVehicle


def test_controller_gain_tuned_takes_effect_at_the_next_step(make_controller):
    """Two controllers in lockstep on the same inputs (cruising 10 m/s behind a 12 m/s target);
    one gets driver.proportionalGain 4000 -> 6000 N s/m before step 50. Their outputs agree
    before; from step 50 on the wheel torque demands differ by dkp * e * r (driver.rs)."""
    a = make_controller("a")
    b = make_controller("b")
    inputs = dict(targetSpeed=12.0, vehicleSpeed=10.0, iceSpeed=150.0, mgSpeed=150.0, gear=3,
                  k0Locked=True, iceRunning=True, soc=0.6)
    r = b.p["driver.wheelRadius"]
    for k in range(60):
        if k == 50:
            b.inst.set(**{"driver.proportionalGain": 6000.0})
        oa, ob = a.step(**inputs), b.step(**inputs)
        ta, tb = oa["driver.wheelTorqueDemand"], ob["driver.wheelTorqueDemand"]
        if k < 50:
            assert ta == tb, (k, ta, tb)
        else:
            e = oa["driver.speedError"]
            assert e == pytest.approx(2.0)
            assert tb - ta == pytest.approx(2000.0 * e * r, rel=1e-9), k


def test_controller_schedule_without_hysteresis_is_refused(make_controller):
    ctl = make_controller("hysteresis")
    ctl.step(targetSpeed=0.0)
    old = ctl.inst.get("tcu.downshiftSpeedLow")
    since = len(ctl.inst.log)
    st = set_status(ctl.inst, "tcu.downshiftSpeedLow", ctl.p["tcu.upshiftSpeedLow"] + 10.0)
    assert st == fmi2Error, status_name(st)
    text = "\n".join(r.message for r in ctl.inst.messages(status=fmi2Error, since=since))
    assert "downshift" in text and "hysteresis" in text, text
    assert ctl.inst.get("tcu.downshiftSpeedLow") == old


def test_vehicle_shift_calibration_is_tunable_in_step_mode(make_hybrid):
    inst = make_hybrid("vehicle-tune")
    inst.step(0.01)
    st = set_status(inst, "gearbox.shift.fillPulseTime", 0.05)
    assert st == fmi2OK, format_log(inst.log)
    assert inst.get("gearbox.shift.fillPulseTime") == 0.05
    inst.step(0.01)
    st = set_status(inst, "gearbox.shift.fillPulseTime", 3.0)
    assert st == fmi2Error
    assert inst.get("gearbox.shift.fillPulseTime") == 0.05


def test_vehicle_auxiliary_load_is_tunable_and_key_off_stops_it(make_hybrid):
    """battery.auxiliaryPower tuned in step mode: the auxiliary energy grows at the new rate
    from the next step (exactly P·t at standstill, the battery able to supply it), and 0 W
    (a key-off soak) stops it. A value out of range is refused and the old one stays."""
    inst = make_hybrid("vehicle-aux")
    inst.step(0.5)
    e0 = inst.get("energy.auxiliary")
    assert e0 == pytest.approx(400.0 * 0.5, rel=1e-9)
    assert set_status(inst, "battery.auxiliaryPower", 1500.0) == fmi2OK, format_log(inst.log)
    inst.step(1.0)
    e1 = inst.get("energy.auxiliary")
    assert e1 - e0 == pytest.approx(1500.0 * 1.0, rel=1e-9)
    assert set_status(inst, "battery.auxiliaryPower", 0.0) == fmi2OK, format_log(inst.log)
    inst.step(2.0)
    assert inst.get("energy.auxiliary") == e1
    assert set_status(inst, "battery.auxiliaryPower", -5.0) == fmi2Error
    assert inst.get("battery.auxiliaryPower") == 0.0
