"""FMU state: get/set and serialize/deserialize must restore the simulation bit for bit;
damaged serialized states and states of another model are rejected."""

from __future__ import annotations

from ctypes import byref, c_size_t, create_string_buffer

import numpy as np
import pytest

from fmpy import read_model_description
from fmpy.fmi2 import fmi2Error, fmi2FMUstate, fmi2OK

from conftest import FmuInstance, fmu_path, format_log, isolated, raw_call, status_name

VALUES = dict(inputInertia=1.0, outputInertia=2.0, inputSpeedStart=200.0, outputSpeedStart=0.0,
              solenoidCurrent=0.0, inputTorque=50.0, loadTorque=30.0)
H = 1e-3
N_BEFORE = 150  # the state is taken here: valve lag and fill in progress, clutch slipping
N_AFTER = 900   # recorded from the state on: pressure build-up, lock-up, re-slip


def inputs(t):
    """Inputs as a function of time only, so that a rerun from the state sees the same."""
    return {"solenoidCurrent": 0.6, "loadTorque": 30.0 if t < 0.8 - 1e-9 else 1500.0}


def start(make_clutch, name):
    inst = make_clutch(name, values=VALUES)
    inst.simulate([H] * N_BEFORE, inputs=inputs)
    return inst


def record(inst, n=N_AFTER):
    return inst.simulate([H] * n, inputs=inputs)


def assert_identical(a, b, what):
    for k in a:
        same = np.array_equal(a[k], b[k])
        if not same:
            i = int(np.argmax(a[k] != b[k]))
            pytest.fail(f"{what}: {k} differs (exact float comparison) first at sample {i}, t = {a['time'][i]}: "
                        f"{a[k][i]!r} vs {b[k][i]!r}", pytrace=False)


def test_scenario_exercises_the_state(make_clutch):
    """The recorded window covers slip, lock-up and break-away: a state that restored only
    part of the model would show."""
    inst = start(make_clutch, "scenario")
    res = record(inst)
    assert not res["locked"][0] and res["locked"].any() and not res["locked"][-1], (
        f"scenario should slip, lock and slip again: locked at start {res['locked'][0]}, ever {res['locked'].any()}, "
        f"at end {res['locked'][-1]}"
    )
    assert res["torqueCapacity"][-1] > res["torqueCapacity"][0], "the capacity should still be building up at the state"


def test_get_set_state_is_bit_identical(make_clutch):
    inst = start(make_clutch, "get-set")
    t0 = inst.t
    state = inst.fmu.getFMUstate()
    first = record(inst)
    inst.fmu.setFMUstate(state)
    inst.t = t0
    second = record(inst)
    assert_identical(first, second, "outputs after fmi2SetFMUstate vs the first pass")
    # the same state can be set again, after other steps
    inst.fmu.setFMUstate(state)
    inst.t = t0
    assert_identical(first, record(inst), "second restore of the same state")
    inst.fmu.freeFMUstate(state)


def test_set_state_restores_time(make_clutch):
    inst = start(make_clutch, "time")
    t0 = inst.t
    state = inst.fmu.getFMUstate()
    record(inst, 100)
    inst.fmu.setFMUstate(state)
    st = inst.do_step_status(t0, H)
    assert st == fmi2OK, f"after fmi2SetFMUstate the FMU is back at t = {t0}: doStep from there returned {status_name(st)}"
    inst.fmu.freeFMUstate(state)


def test_get_state_updates_existing_state(make_clutch):
    """fmi2GetFMUstate with a non-NULL state overwrites it (FMI 2.0 allows re-use)."""
    inst = start(make_clutch, "reuse")
    state = inst.fmu.getFMUstate()
    record(inst, 50)
    t1 = inst.t
    assert raw_call(inst.fmu, "fmi2GetFMUstate", inst.component, byref(state)) == fmi2OK
    first = record(inst, 200)
    inst.fmu.setFMUstate(state)
    inst.t = t1
    assert_identical(first, record(inst, 200), "re-used state")
    inst.fmu.freeFMUstate(state)


def serialize(inst, state) -> bytes:
    data = inst.fmu.serializeFMUstate(state)
    size = c_size_t()
    inst.fmu.fmi2SerializedFMUstateSize(inst.component, state, byref(size))
    assert len(data) == size.value > 0
    return data


@pytest.mark.parametrize("second_values", ["same", "defaults"])
def test_serialized_state_into_fresh_instance(make_clutch, second_values):
    """Deserialize into a second, freshly instantiated and initialised instance. With
    'defaults' the second instance was initialised with the FMU's default parameters: the FMU
    state holds all values, parameters included, so the result must still be identical."""
    a = start(make_clutch, "A")
    t0 = a.t
    state = a.fmu.getFMUstate()
    data = serialize(a, state)
    expected = record(a)
    b = make_clutch("B", values=VALUES if second_values == "same" else None)
    b_state = b.fmu.deSerializeFMUstate(data)
    b.fmu.setFMUstate(b_state)
    b.t = t0
    assert_identical(expected, record(b), f"deserialized state in a fresh instance ({second_values} parameters)")
    # serialization is deterministic
    assert serialize(a, state) == data, "serializing the same state twice gives different bytes"
    b.fmu.freeFMUstate(b_state)
    a.fmu.freeFMUstate(state)


def corrupt_cases(data: bytes) -> dict[str, bytes]:
    n = len(data)
    mid = n // 2
    rng = np.random.default_rng(3)
    return {
        "truncated_half": data[:mid],
        "truncated_by_one_byte": data[:-1],
        "one_byte_appended": data + b"\x00",
        "empty": b"",
        "first_byte_flipped": bytes([data[0] ^ 0xFF]) + data[1:],
        "middle_byte_flipped": data[:mid] + bytes([data[mid] ^ 0x01]) + data[mid + 1:],
        "last_byte_flipped": data[:-1] + bytes([data[-1] ^ 0x80]),
        "random_bytes_same_length": rng.integers(0, 256, n, dtype=np.uint8).tobytes(),
    }


CORRUPTIONS = list(corrupt_cases(b"0123456789abcdef"))


@pytest.mark.parametrize("case", CORRUPTIONS)
@isolated()
def test_corrupted_serialized_state_rejected(make_clutch, case):
    a = start(make_clutch, "source")
    state = a.fmu.getFMUstate()
    data = corrupt_cases(serialize(a, state))[case]
    b = make_clutch("target", values=VALUES)
    since = len(b.log)
    buffer = create_string_buffer(data, size=max(len(data), 1))
    out = fmi2FMUstate()
    st = raw_call(b.fmu, "fmi2DeSerializeFMUstate", b.component, buffer, len(data), byref(out))
    assert st == fmi2Error, (
        f"a damaged serialized state ({case}, {len(data)} bytes) must be rejected with fmi2Error, got {status_name(st)}"
    )
    assert b.messages(status=fmi2Error, since=since), (
        f"rejecting a damaged state ({case}) must log why; log:\n{format_log(b.log[since:])}"
    )


def other_model_state(tmp_path_factory, source_model):
    path = fmu_path(source_model)
    if not path.is_file():
        pytest.skip(f"{path} does not exist yet (the {source_model} FMU is not built): "
                    f"the cross-model state check needs it")
    import fmpy

    md = read_model_description(str(path))
    unzip = tmp_path_factory.mktemp(f"{source_model}_unzipped")
    fmpy.extract(str(path), unzipdir=str(unzip))
    src = FmuInstance(unzip, md, source_model)
    src.initialize()
    src.step(1e-3)
    state = src.fmu.getFMUstate()
    data = src.fmu.serializeFMUstate(state)
    return src, data


@isolated()
def test_gearbox_state_into_clutch_rejected(make_clutch, tmp_path_factory):
    src, data = other_model_state(tmp_path_factory, "Gearbox")
    b = make_clutch("clutch", values=VALUES)
    since = len(b.log)
    buffer = create_string_buffer(data, size=len(data))
    out = fmi2FMUstate()
    st = raw_call(b.fmu, "fmi2DeSerializeFMUstate", b.component, buffer, len(data), byref(out))
    assert st == fmi2Error, f"a Gearbox state deserialized into a Clutch must be rejected: got {status_name(st)}"
    assert b.messages(status=fmi2Error, since=since), f"must log why:\n{format_log(b.log[since:])}"


@isolated()
def test_clutch_state_into_gearbox_rejected(make_clutch, tmp_path_factory):
    path = fmu_path("Gearbox")
    if not path.is_file():
        pytest.skip(f"{path} does not exist yet (the Gearbox FMU is not built): the cross-model state check needs it")
    import fmpy

    a = start(make_clutch, "clutch")
    data = serialize(a, a.fmu.getFMUstate())
    md = read_model_description(str(path))
    unzip = tmp_path_factory.mktemp("Gearbox_target")
    fmpy.extract(str(path), unzipdir=str(unzip))
    g = FmuInstance(unzip, md, "gearbox")
    g.initialize()
    since = len(g.log)
    buffer = create_string_buffer(data, size=len(data))
    out = fmi2FMUstate()
    st = raw_call(g.fmu, "fmi2DeSerializeFMUstate", g.component, buffer, len(data), byref(out))
    assert st == fmi2Error, f"a Clutch state deserialized into a Gearbox must be rejected: got {status_name(st)}"
    assert g.messages(status=fmi2Error, since=since), f"must log why:\n{format_log(g.log[since:])}"


@isolated()
def test_set_state_from_other_instance_pointer(make_clutch):
    """An FMU state obtained from instance A, set into instance B of the same model (FMI 2.0
    does not forbid this for the same FMU): either identical continuation or a clean error."""
    a = start(make_clutch, "A")
    t0 = a.t
    state = a.fmu.getFMUstate()
    expected = record(a)
    b = make_clutch("B", values=VALUES)
    since = len(b.log)
    st = raw_call(b.fmu, "fmi2SetFMUstate", b.component, state)
    if st == fmi2OK:
        b.t = t0
        assert_identical(expected, record(b), "state of A set into B")
    else:
        assert st == fmi2Error and b.messages(status=fmi2Error, since=since), (
            f"refusing another instance's state must be a logged fmi2Error, got {status_name(st)}"
        )


@isolated()
def test_null_state_arguments_do_not_crash(make_clutch):
    inst = make_clutch("null-state", values=VALUES)
    inst.step(H)
    since = len(inst.log)
    st = raw_call(inst.fmu, "fmi2SetFMUstate", inst.component, None)
    assert st == fmi2Error, f"fmi2SetFMUstate with a NULL state must be an error, got {status_name(st)}"
    assert inst.messages(status=fmi2Error, since=since), "fmi2SetFMUstate(NULL) must log why"
    size = c_size_t()
    st = raw_call(inst.fmu, "fmi2SerializedFMUstateSize", inst.component, None, byref(size))
    assert st == fmi2Error, f"fmi2SerializedFMUstateSize with a NULL state must be an error, got {status_name(st)}"
    # fmi2FreeFMUstate of a NULL state is a no-op (FMI 2.0: "If a null pointer is provided, the call is ignored.")
    inst.fmu.reset()
    inst.initialize(values=VALUES)
    null_state = fmi2FMUstate()
    st = raw_call(inst.fmu, "fmi2FreeFMUstate", inst.component, byref(null_state))
    assert st == fmi2OK, f"fmi2FreeFMUstate of a NULL state must be ignored (fmi2OK), got {status_name(st)}"
    inst.step(H)
