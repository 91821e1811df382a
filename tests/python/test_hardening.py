"""Regression tests of issue 9 (hardening) and of the input policy (issue 10, section 2).

Each test names the defect it covers; each failed against the library before its fix:

1. crafted serialized states (count fields, floats, enums) are refused at deserialization,
   never abort the host at the next step; the state format is versioned;
2. a crafted internal step size is refused (it hung fmi2DoStep);
3. a huge communication step is refused quickly with the largest allowed step;
4. finite but absurd inputs are clamped to their declared range with one warning per
   excursion, NaN is refused, parameters out of range are refused, outputs stay finite;
5. the battery stops at its SOC window: no discharge, auxiliary load shed, warning, SOC in
   [0, 1];
6. the communication-point check stays meaningful at large times;
7. status queries that do not apply return fmi2Discard and change no state;
8. extreme numbers are printed compactly in messages.

Serialized layout (src/fmi/fmu_state.rs): magic (8) | format (u32) | identity length (u32) |
identity | payload length (u64) | payload (bincode, fixed-size little-endian integers) |
FNV-1a checksum of the payload (u64).
"""

from __future__ import annotations

import math
import struct
import time
from ctypes import byref, c_double, c_int, c_uint, create_string_buffer

import pytest

from fmpy.fmi2 import (
    fmi2DoStepStatus,
    fmi2Error,
    fmi2FMUstate,
    fmi2OK,
    fmi2PendingStatus,
    fmi2Warning,
)

from conftest import format_log, isolated, raw_call, status_name
from test_gearbox_support import gearbox_fmu, gearbox_md, gearbox_unzipdir, make_gearbox  # noqa: F401
from test_hybrid_support import hybrid_fmu, hybrid_md, hybrid_unzipdir, make_hybrid  # noqa: F401

fmi2Discard = 2

CLUTCH_VALUES = dict(inputInertia=1.0, outputInertia=2.0, inputSpeedStart=200.0, outputSpeedStart=0.0,
                     solenoidCurrent=0.6, inputTorque=50.0, loadTorque=30.0)
H = 1e-3

# --------------------------------------------------------------------------------------------
# Serialized states


def fnv1a(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


class Serialized:
    """A serialized FMU state split into its parts, re-assembled with a fresh checksum."""

    def __init__(self, data: bytes):
        assert data[:8] == b"PTFMUser", data[:8]
        self.format, id_len = struct.unpack_from("<II", data, 8)
        self.identity = data[16:16 + id_len]
        at = 16 + id_len
        (n,) = struct.unpack_from("<Q", data, at)
        self.payload = bytearray(data[at + 8:at + 8 + n])
        assert len(data) == at + 8 + n + 8

    def bytes(self) -> bytes:
        p = bytes(self.payload)
        return (b"PTFMUser" + struct.pack("<II", self.format, len(self.identity)) + self.identity
                + struct.pack("<Q", len(p)) + p + struct.pack("<Q", fnv1a(p)))


def serialized_state(inst) -> bytes:
    state = inst.fmu.getFMUstate()
    data = inst.fmu.serializeFMUstate(state)
    inst.fmu.freeFMUstate(state)
    return bytes(data)


def deserialize_status(inst, data: bytes):
    """(status, state or None) of fmi2DeSerializeFMUstate."""
    buffer = create_string_buffer(data, size=max(len(data), 1))
    out = fmi2FMUstate()
    st = raw_call(inst.fmu, "fmi2DeSerializeFMUstate", inst.component, buffer, len(data), byref(out))
    return st, (out if st <= fmi2Warning else None)


def try_state_then_step(inst, data: bytes) -> str:
    """Deserialize, set and step a (crafted) state; returns what happened. Any outcome but a
    crash or a hang is acceptable here; the callers check which."""
    st, state = deserialize_status(inst, data)
    if state is None:
        return f"refused ({status_name(st)})"
    st = raw_call(inst.fmu, "fmi2SetFMUstate", inst.component, state)
    inst.fmu.freeFMUstate(state)
    if st > fmi2Warning:
        return f"set refused ({status_name(st)})"
    t = c_double()
    raw_call(inst.fmu, "fmi2GetRealStatus", inst.component, 2, byref(t))  # fmi2LastSuccessfulTime
    st = raw_call(inst.fmu, "fmi2DoStep", inst.component, t.value, H, 1)
    return f"accepted, doStep {status_name(st)}"


def u64_positions(payload: bytes, predicate) -> list[int]:
    return [i for i in range(0, len(payload) - 7) if predicate(struct.unpack_from("<Q", payload, i)[0])]


@isolated(timeout=600)
def test_defect1_crafted_count_fields_never_abort_the_host(make_clutch):
    """Every 8 bytes of a real Clutch state that read as a small count, 0 to 64 (length prefixes,
    indices; also parts of other fields) set to 2^32, the checksum recomputed: none may crash
    the process at deserialization, fmi2SetFMUstate or the next doStep (before the fix, the
    next doStep died allocating 34 GB), and the real length prefixes are refused with a message."""
    src = make_clutch("source", values=CLUTCH_VALUES)
    src.simulate([H] * 50)
    base = Serialized(serialized_state(src))
    target = make_clutch("target", values=CLUTCH_VALUES)
    positions = u64_positions(base.payload, lambda x: x <= 64)
    assert len(positions) >= 10, "the Clutch state should hold length prefixes and indices"
    outcomes = {}
    for i in positions:
        crafted = Serialized(base.bytes())
        crafted.payload[i:i + 8] = struct.pack("<Q", 1 << 32)
        outcomes[i] = try_state_then_step(target, crafted.bytes())
    # the length prefix of the Real values: after state (u32), time, startTime (f64),
    # stopTime (None: one byte) and lastSuccessfulTime (f64)
    reals_len = 4 + 8 + 8 + 1 + 8
    assert struct.unpack_from("<Q", base.payload, reals_len)[0] == len(
        [v for v in target.md.modelVariables if v.type == "Real"])
    assert outcomes[reals_len].startswith("refused"), outcomes[reals_len]
    refused = [i for i, o in outcomes.items() if o.startswith("refused")]
    assert len(refused) >= len(positions) // 2, outcomes
    assert target.messages(status=fmi2Error), "refusals must log why"


@isolated(timeout=600)
def test_defect1_crafted_count_fields_of_a_gearbox_state(make_gearbox):
    """The same attack on a Gearbox state in a shift (the issue's other aborting model): no
    crash at deserialization, set or step, the length prefix of the Real values refused."""
    src = make_gearbox("source")
    src.set(gearDemand=2, inputSpeed=150.0, outputSpeed=40.0)
    src.simulate([H] * 200)
    base = Serialized(serialized_state(src))
    target = make_gearbox("target")
    positions = u64_positions(base.payload, lambda x: x <= 64)
    outcomes = {}
    for i in positions:
        crafted = Serialized(base.bytes())
        crafted.payload[i:i + 8] = struct.pack("<Q", 1 << 32)
        outcomes[i] = try_state_then_step(target, crafted.bytes())
    reals_len = 4 + 8 + 8 + 1 + 8
    crafted = Serialized(base.bytes())
    crafted.payload[reals_len:reals_len + 8] = struct.pack("<Q", 1 << 32)
    assert try_state_then_step(target, crafted.bytes()).startswith("refused")
    refused = [i for i, o in outcomes.items() if o.startswith("refused")]
    assert len(refused) >= len(positions) // 2, f"{len(refused)} of {len(positions)} refused"


@isolated(timeout=300)
def test_defect1_non_finite_floats_and_bad_enums_refused(make_clutch):
    src = make_clutch("source", values=CLUTCH_VALUES)
    src.simulate([H] * 50)
    base = Serialized(serialized_state(src))
    target = make_clutch("target", values=CLUTCH_VALUES)
    # the clutch's dissipated energy (a float of the model) set to NaN: find it by value
    dissipated = src.get("dissipatedEnergy")
    pattern = struct.pack("<d", dissipated)
    at = bytes(base.payload).rfind(pattern)
    assert at >= 0 and dissipated > 0
    for bad in (math.nan, math.inf, -1.0):
        crafted = Serialized(base.bytes())
        crafted.payload[at:at + 8] = struct.pack("<d", bad)
        since = len(target.log)
        st, _ = deserialize_status(target, crafted.bytes())
        assert st == fmi2Error, f"dissipated energy {bad} in a state must be refused, got {status_name(st)}"
        text = format_log(target.messages(status=fmi2Error, since=since))
        assert "dissipated" in text, text
    # the FMI state machine state (first 4 bytes: u32 enum variant) set to a variant that does not exist
    crafted = Serialized(base.bytes())
    crafted.payload[0:4] = struct.pack("<I", 250)
    st, _ = deserialize_status(target, crafted.bytes())
    assert st == fmi2Error, f"an unknown enum variant must be refused, got {status_name(st)}"


@isolated(timeout=300)
def test_defect1_state_format_is_versioned(make_clutch):
    src = make_clutch("source", values=CLUTCH_VALUES)
    src.step(H)
    base = Serialized(serialized_state(src))
    assert b" layout " in base.identity, base.identity
    target = make_clutch("target", values=CLUTCH_VALUES)
    old = Serialized(base.bytes())
    old.format = 1
    since = len(target.log)
    st, _ = deserialize_status(target, old.bytes())
    assert st == fmi2Error
    assert "format 1" in format_log(target.log[since:])
    other = Serialized(base.bytes())
    other.identity = base.identity[:-16] + b"0123456789abcdef"
    since = len(target.log)
    st, _ = deserialize_status(target, other.bytes())
    assert st == fmi2Error
    text = format_log(target.log[since:])
    assert "another state layout" in text, text
    # the unchanged state still works
    assert try_state_then_step(target, base.bytes()) == "accepted, doStep fmi2OK"


def model_max_step_offset(src, payload: bytes) -> int:
    """Offset of the Clutch model's max_step: the field just before `dissipated` (struct
    order params, clutch, net, state, max_step, dissipated, result)."""
    pattern = struct.pack("<d", src.get("dissipatedEnergy"))
    at = payload.rfind(pattern)
    assert at > 8 and src.get("dissipatedEnergy") > 0
    assert payload[at - 8:at] == struct.pack("<d", 1e-3)
    return at - 8


@pytest.mark.parametrize("max_step", [0.0, 5e-324, 1e-9])
@isolated(timeout=120)
def test_defect2_crafted_internal_step_refused(make_clutch, max_step):
    """The model's internal step size set to 0, a subnormal or 1e-9, alone and together with
    the maxInternalStep parameter value: refused at deserialization (it hung fmi2DoStep)."""
    src = make_clutch("source", values=CLUTCH_VALUES)
    src.simulate([H] * 20)
    base = Serialized(serialized_state(src))
    target = make_clutch("target", values=CLUTCH_VALUES)
    in_model = model_max_step_offset(src, bytes(base.payload))
    in_values = bytes(base.payload).find(struct.pack("<d", 1e-3))
    assert in_values < in_model
    for replace in ([in_model], [in_values, in_model]):
        crafted = Serialized(base.bytes())
        for i in replace:
            crafted.payload[i:i + 8] = struct.pack("<d", max_step)
        since = len(target.log)
        t0 = time.monotonic()
        outcome = try_state_then_step(target, crafted.bytes())
        assert outcome.startswith("refused"), f"maxInternalStep {max_step} in a state: {outcome}"
        assert time.monotonic() - t0 < 5
        assert target.messages(status=fmi2Error, since=since)


@pytest.mark.parametrize("step", [1e300, 1e6, 100.001])
@isolated(timeout=120)
def test_defect3_huge_step_refused_with_largest_allowed_step(make_clutch, step):
    """100,000 sub-steps per call at most: with maxInternalStep = 1 ms the largest step is 100 s."""
    inst = make_clutch("huge", values=CLUTCH_VALUES)
    since = len(inst.log)
    t0 = time.monotonic()
    st = inst.do_step_status(0.0, step)
    assert time.monotonic() - t0 < 5, "refusing a step must not take long"
    assert st == fmi2Error, f"doStep(0, {step}) returned {status_name(st)}"
    text = format_log(inst.messages(status=fmi2Error, since=since))
    assert "largest allowed step is 100 s" in text, text


@isolated(timeout=120)
def test_defect3_largest_allowed_step_runs(make_clutch):
    inst = make_clutch("largest", values=CLUTCH_VALUES)
    assert inst.do_step_status(0.0, 100.0) == fmi2OK


# --------------------------------------------------------------------------------------------
# Defect 4 and the input policy


def set_real_status(inst, name: str, value: float) -> int:
    vr = (c_uint * 1)(inst.vr[name])
    val = (c_double * 1)(value)
    return raw_call(inst.fmu, "fmi2SetReal", inst.component, vr, 1, val)


def test_defect4_absurd_input_clamped_with_one_warning_per_excursion(make_clutch):
    inst = make_clutch("absurd", values=CLUTCH_VALUES)
    since = len(inst.log)
    st = set_real_status(inst, "inputTorque", 5e307)
    assert st == fmi2Warning, f"a finite out-of-range input returns fmi2Warning, got {status_name(st)}"
    assert inst.get("inputTorque") == 5000.0, "the input is clamped to its declared maximum"
    warnings = inst.messages(status=fmi2Warning, since=since)
    assert len(warnings) == 1, format_log(inst.log[since:])
    text = warnings[0].message
    assert "inputTorque" in text and "5e307" in text and "[-5000, 5000] N.m" in text, text
    statuses = set()
    for _ in range(2000):
        set_real_status(inst, "inputTorque", 5e307)
        statuses.add(inst.do_step_status(inst.t, H))
        inst.t += H
        out = inst.outputs()
        bad = {k: v for k, v in out.items() if isinstance(v, float) and not math.isfinite(v)}
        assert not bad, f"non-finite outputs after an accepted step: {bad}"
    assert statuses == {fmi2Warning}, f"steps while clamped return fmi2Warning: {statuses}"
    assert len(inst.messages(status=fmi2Warning, since=since)) == 1, "logged once per excursion"
    # back in range, then out again: a second excursion, a second message
    assert set_real_status(inst, "inputTorque", 10.0) == fmi2OK
    assert inst.do_step_status(inst.t, H) == fmi2OK
    inst.t += H
    assert set_real_status(inst, "inputTorque", -1e6) == fmi2Warning
    assert inst.get("inputTorque") == -5000.0
    assert len(inst.messages(status=fmi2Warning, since=since)) == 2


def test_input_policy_clamped_value_takes_effect(make_clutch):
    """A run with inputTorque = 5e307 is the run with inputTorque = 5000 N.m, bit for bit."""
    runs = []
    for value in (5e307, 5000.0):
        inst = make_clutch(f"effect-{value}", values=CLUTCH_VALUES)
        set_real_status(inst, "inputTorque", value)
        runs.append(inst.simulate([H] * 300))
    for k in runs[0]:
        assert (runs[0][k] == runs[1][k]).all(), f"{k} differs between the clamped and the exact run"


def test_defect4_nan_and_inf_still_refused(make_clutch):
    for bad in (math.nan, math.inf, -math.inf):
        inst = make_clutch(f"nan-{bad}", values=CLUTCH_VALUES)
        since = len(inst.log)
        assert set_real_status(inst, "inputTorque", bad) == fmi2Error
        assert "not a finite number" in format_log(inst.messages(status=fmi2Error, since=since))
        assert inst.get("inputTorque") == 50.0, "a refused value changes nothing"


def test_defect4_parameters_out_of_range_still_refused(make_clutch):
    inst = make_clutch("param", init=False)
    since = len(inst.log)
    assert set_real_status(inst, "maxInternalStep", 1.0) == fmi2Error
    assert "outside its allowed range" in format_log(inst.messages(status=fmi2Error, since=since))


@pytest.mark.parametrize("name,value,clamped", [
    ("brakeTorqueRequest", -1e-12, 0.0),
    ("k0SolenoidCurrent", 2.0000001, 2.0),
])
def test_input_policy_rounding_of_a_foreign_controller(make_hybrid, name, value, clamped):
    """Issue 10 section 2: the two values a foreign controller sent; the run goes on."""
    inst = make_hybrid("rounding")
    since = len(inst.log)
    assert set_real_status(inst, name, value) == fmi2Warning
    assert inst.get(name) == clamped
    text = format_log(inst.messages(status=fmi2Warning, since=since))
    assert name in text and "clamped" in text, text
    for _ in range(200):
        st = inst.do_step_status(inst.t, 0.01)
        assert st == fmi2Warning, status_name(st)
        inst.t += 0.01
    assert set_real_status(inst, name, clamped) == fmi2OK
    assert inst.do_step_status(inst.t, 0.01) == fmi2OK, "in range again: plain fmi2OK"


# --------------------------------------------------------------------------------------------
# Defect 5: the battery at its SOC window


def test_defect5_battery_stops_at_its_lower_soc_limit(make_hybrid):
    """At standstill with default inputs the auxiliary load drains the battery. Starting just
    above socMin, the SOC must stop at socMin (not run below 0 as before), the battery deliver
    nothing, the MG be limited to generating, and a warning say so once."""
    soc_min = 0.2
    inst = make_hybrid("soc", values={"battery.socStart": soc_min + 0.002, "battery.socMin": soc_min})
    since = len(inst.log)
    socs, statuses = [], []
    for _ in range(300):
        statuses.append(inst.do_step_status(inst.t, 1.0))
        inst.t += 1.0
        socs.append(inst.get("soc"))
    assert all(s <= fmi2Warning for s in statuses), [status_name(s) for s in set(statuses)]
    assert min(socs) >= soc_min - 1e-9, f"SOC went below socMin: {min(socs)}"
    assert abs(socs[-1] - soc_min) < 1e-6, f"the auxiliary load should have drained to socMin: {socs[-1]}"
    assert abs(inst.get("batteryPower")) < 1e-6, f"battery power at socMin: {inst.get('batteryPower')}"
    assert inst.get("mgTorqueMax") <= 1e-9, "the MG may not motor at socMin"
    warnings = [r for r in inst.messages(status=fmi2Warning, since=since) if "lower limit" in r.message]
    assert len(warnings) == 1, format_log(inst.log[since:])
    assert "socMin" in warnings[0].message
    # the auxiliary energy stops growing: the load is shed
    aux = inst.get("energy.auxiliary")
    inst.do_step_status(inst.t, 10.0)
    assert inst.get("energy.auxiliary") == pytest.approx(aux, abs=1e-9)


def test_defect5_battery_stops_at_its_upper_soc_limit(make_hybrid):
    """Rolling at 20 m/s in 4th with the MG asked to generate hard: the SOC stops at socMax,
    the MG is limited to (at most) the auxiliary load, and a warning says so once."""
    soc_max = 0.85
    # drag.criticalSlipSpeed = 1e6: the linear open-clutch drag, under which the open K0 drags
    # the free ring along and the MG settles at 467 rad/s. With the default drag law the MG runs
    # at 664 rad/s, where its iron losses make the electrical power fall as it slows; the MG
    # range is computed at the step's start speed, so the battery then takes about 2 mW at
    # socMax (HybridVehicle documentation, known limits).
    inst = make_hybrid("soc-high", values={"battery.socStart": soc_max - 0.001, "battery.socMax": soc_max,
                                           "vehicle.speedStart": 20.0, "gearDemand": 4,
                                           "drag.criticalSlipSpeed": 1e6})
    since = len(inst.log)
    inst.set(mgTorqueRequest=-200.0)
    socs = []
    for _ in range(200):
        assert inst.do_step_status(inst.t, 0.05) <= fmi2Warning
        inst.t += 0.05
        socs.append(inst.get("soc"))
    assert max(socs) <= soc_max + 1e-9, f"SOC went above socMax: {max(socs)}"
    assert abs(socs[-1] - soc_max) < 1e-6, f"the MG should have charged to socMax: {socs[-1]}"
    assert inst.get("batteryPower") > -1e-6, f"no charging at socMax: batteryPower {inst.get('batteryPower')}"
    warnings = [r for r in inst.messages(status=fmi2Warning, since=since) if "upper limit" in r.message]
    assert len(warnings) == 1, format_log(inst.log[since:])


def test_defect5_soc_stays_in_zero_one_with_a_window_of_zero_one(make_hybrid):
    inst = make_hybrid("soc01", values={"battery.socStart": 0.001, "battery.socMin": 0.0})
    for _ in range(100):
        assert inst.do_step_status(inst.t, 1.0) <= fmi2Warning
        inst.t += 1.0
        assert 0.0 <= inst.get("soc") <= 1.0


# --------------------------------------------------------------------------------------------
# Defects 6, 7, 8


def test_defect6_time_check_is_relative_to_the_step(make_clutch):
    inst = make_clutch("late", init=False, values=CLUTCH_VALUES)
    inst.initialize(start_time=1e12, values=CLUTCH_VALUES)
    since = len(inst.log)
    assert inst.do_step_status(1e12 + 500.0, H) == fmi2Error, "a point 500 s off must be refused"
    assert "not the current time" in format_log(inst.messages(status=fmi2Error, since=since))
    inst.fmu.reset()
    inst.initialize(start_time=1e12, values=CLUTCH_VALUES)
    t = 1e12
    for _ in range(10):
        # the master's own sum of steps (rounded at 1e12) is accepted
        assert inst.do_step_status(t, H) == fmi2OK
        t += H


def test_defect6_small_rounding_accepted_but_a_fraction_of_a_step_refused(make_clutch):
    inst = make_clutch("early", values=CLUTCH_VALUES)
    assert inst.do_step_status(0.0, H) == fmi2OK
    assert inst.do_step_status(H + 1e-13, H) == fmi2OK
    assert inst.do_step_status(2 * H + 0.1 * H, H) == fmi2Error


def test_defect7_status_queries_that_do_not_apply_return_discard(make_clutch):
    inst = make_clutch("status", values=CLUTCH_VALUES)
    inst.step(H)
    value = c_int(-7)
    assert raw_call(inst.fmu, "fmi2GetStatus", inst.component, fmi2PendingStatus, byref(value)) == fmi2Discard
    assert raw_call(inst.fmu, "fmi2GetStatus", inst.component, fmi2DoStepStatus, byref(value)) == fmi2Discard
    assert value.value == -7, "a Discard leaves the output untouched"
    from ctypes import c_char_p
    text = c_char_p()
    assert raw_call(inst.fmu, "fmi2GetStringStatus", inst.component, fmi2PendingStatus, byref(text)) == fmi2Discard
    assert not inst.messages(status=fmi2Error), format_log(inst.log)
    assert inst.do_step_status(inst.t, H) == fmi2OK, "the instance is not in the error state"


def test_defect8_extreme_numbers_are_compact(make_clutch):
    inst = make_clutch("numbers", values=CLUTCH_VALUES)
    since = len(inst.log)
    assert inst.do_step_status(0.0, -5e-324) == fmi2Error
    text = inst.messages(status=fmi2Error, since=since)[-1].message
    assert "-5e-324" in text and len(text) < 120, text
    inst.fmu.reset()
    inst.initialize(values=CLUTCH_VALUES)
    since = len(inst.log)
    assert set_real_status(inst, "inputTorque", 1.7976931348623157e308) == fmi2Warning
    text = inst.messages(status=fmi2Warning, since=since)[-1].message
    assert "1.7976931348623157e308" in text and len(text) < 200, text
