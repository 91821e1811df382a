"""The FMI 3.0 FMUs in fmpy: validation, terminals and icon, intermediate update, early
return at a clutch lock-up, FMU states (bit-exact round trip; a 2.0 state and another
model's state refused with a message) and bad input (the same answers as the FMI 2.0 FMUs:
fmi3Error and a message naming the problem)."""

from __future__ import annotations

import re
import zipfile
from ctypes import byref, c_bool, c_double, c_size_t, c_uint

import numpy as np
import pytest
from lxml import etree

import fmpy
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from fmi3_support import FMI3_DIR, Instance, bits, fmu_file

MODELS = ["Clutch", "Gearbox", "HybridVehicle", "HybridController", "DriveCycle"]
ERROR = 3


def messages(inst: Instance) -> str:
    return "\n".join(r.message for r in inst.log)


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_the_fmi3_fmu_with_no_problem(model):
    assert validate_fmu(str(fmu_file(model, 3))) == []


@pytest.mark.parametrize("model", MODELS)
def test_terminals_and_icons_follow_the_schema(model):
    schema_dir = fmpy.__path__[0] + "/schema/fmi3/"
    schema = etree.XMLSchema(etree.parse(schema_dir + "fmi3TerminalsAndIcons.xsd"))
    with zipfile.ZipFile(fmu_file(model, 3)) as z:
        doc = etree.fromstring(z.read("terminalsAndIcons/terminalsAndIcons.xml"))
        icon = z.read("terminalsAndIcons/icon.png")
        names = z.namelist()
    schema.assertValid(doc)
    assert icon[:8] == b"\x89PNG\r\n\x1a\n"
    for d in ["x86_64-linux"]:
        assert any(n.startswith(f"binaries/{d}/") for n in names)
    # Every terminal member is a variable of the model.
    md = fmpy.read_model_description(str(fmu_file(model, 3)))
    variables = {v.name for v in md.modelVariables}
    members = doc.findall(".//TerminalMemberVariable")
    assert members and all(m.get("variableName") in variables for m in members)


def test_shaft_terminals_pair_speed_and_torque():
    with zipfile.ZipFile(fmu_file("Gearbox", 3)) as z:
        doc = etree.fromstring(z.read("terminalsAndIcons/terminalsAndIcons.xml"))
    shafts = {t.get("name"): {m.get("memberName"): m.get("variableName") for m in t}
              for t in doc.findall(".//Terminal") if t.get("matchingRule") == "plug"}
    assert shafts == {
        "inputShaft": {"speed": "inputSpeed", "torque": "inputTorque"},
        "outputShaft": {"speed": "outputSpeed", "torque": "outputTorque"},
    }


INDEXED = re.compile(r"^(.+)\[(\d+)\]$")


def test_same_variables_units_and_defaults_as_fmi2():
    """Every FMI 2.0 scalar is in the FMI 3.0 description with the same value reference,
    causality, variability, unit, start and range, except the elements of an indexed family
    `name[1]..name[n]`: those are element k of the one-dimensional FMI 3.0 array `name`, whose
    value reference is that of `name[1]` and whose start lists the elements' starts."""
    for model in MODELS:
        md2 = fmpy.read_model_description(str(fmu_file(model, 2)))
        md3 = fmpy.read_model_description(str(fmu_file(model, 3)))
        v2 = {v.name: v for v in md2.modelVariables}
        v3 = {v.name: v for v in md3.modelVariables}
        assert v3["time"].causality == "independent"
        expected_names = {"time"}
        for v in md2.modelVariables:
            m = INDEXED.match(v.name)
            if v.name in v3:
                w, start = v3[v.name], v.start
                assert not w.dimensions, v.name
                expected_names.add(v.name)
            else:
                assert m, f"{model}: {v.name} is missing from the FMI 3.0 description"
                base, k = m.group(1), int(m.group(2))
                w = v3[base]
                assert [d.start for d in w.dimensions] == [
                    sum(1 for n in v2 if INDEXED.match(n) and INDEXED.match(n).group(1) == base)], v.name
                assert w.valueReference == v2[f"{base}[1]"].valueReference, v.name
                start = w.start.split()[k - 1] if w.start is not None else None
                expected_names.add(base)
                assert (w.causality, w.variability, w.unit, w.min, w.max) == (
                    v.causality, v.variability, v.unit, v.min, v.max), v.name
                assert start == v.start, v.name
                continue
            assert (w.valueReference, w.causality, w.variability, w.unit, start, w.min, w.max) == (
                v.valueReference, v.causality, v.variability, v.unit, v.start, v.min, v.max), v.name
        assert set(v3) == expected_names, model
        # FMI 3.0 value references are unique (the arrays' other elements have none).
        vrs = [w.valueReference for w in md3.modelVariables]
        assert len(vrs) == len(set(vrs)), model
    # The tables and the gear ratios are arrays (issue: "arrays for the valve tables").
    md3 = fmpy.read_model_description(str(fmu_file("HybridController", 3)))
    assert [d.start for d in {v.name: v for v in md3.modelVariables}["tcu.ratio"].dimensions] == [6]
    md3 = fmpy.read_model_description(str(fmu_file("Gearbox", 3)))
    names = {v.name: v for v in md3.modelVariables}
    for e in ["C1", "C2", "C3", "B1", "B2"]:
        for table in ["current", "pressure"]:
            assert [d.start for d in names[f"{e}.valve.{table}"].dimensions] == [6]


def test_intermediate_update_delivers_every_internal_step_in_order():
    """A master asking for intermediate update gets every 1 ms internal step of a 10 ms
    communication step, in order, and reads the outputs of that internal step: the same bits
    as an FMI 2.0 master stepping at 1 ms."""
    seen: list[tuple[float, float]] = []
    holder: dict = {}

    def callback(env, t, set_requested, get_allowed, finished, can_return_early, early_requested, early_time):
        assert get_allowed and finished and not set_requested
        seen.append((t, holder["inst"].get("slipSpeed")))

    inst = Instance("Clutch", 3, intermediate_update=callback)
    holder["inst"] = inst
    inst.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    inst.set(solenoidCurrent=1.0)
    for _ in range(50):
        inst.step(0.01)
    inst.free()
    times = np.array([t for t, _ in seen])
    assert len(times) == 500
    assert np.all(np.diff(times) > 0)
    assert np.allclose(times, 0.001 * np.arange(1, 501), rtol=0, atol=1e-12)

    ref = Instance("Clutch", 2)
    ref.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    ref.set(solenoidCurrent=1.0)
    slip = []
    for _ in range(500):
        ref.step(0.001)
        slip.append(ref.get("slipSpeed"))
    ref.free()
    assert np.array_equal(bits(slip), bits([s for _, s in seen]))


def lock_up_time_at_1ms() -> float:
    """When an FMI 2.0 master stepping at 1 ms first sees the clutch locked."""
    ref = Instance("Clutch", 2)
    ref.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    ref.set(solenoidCurrent=1.2)
    for k in range(1, 3001):
        ref.step(0.001)
        if ref.get("locked"):
            ref.free()
            return k * 0.001
    pytest.fail("the clutch never locked in 3 s")


def test_early_return_stops_at_the_lock_up_on_the_1ms_grid():
    t_lock = lock_up_time_at_1ms()
    inst = Instance("Clutch", 3, early_return=True, logging_on=True)
    inst.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    inst.set(solenoidCurrent=1.2)
    returns = []
    while inst.t < t_lock + 0.5:
        t0 = inst.t
        _, _, early, last = inst.step(0.1)
        assert early == (last < t0 + 0.1 - 1e-12)
        if early:
            returns.append((last, inst.get("locked")))
    inst.free()
    locks = [t for t, locked in returns if locked]
    assert locks, f"no early return at a lock-up; early returns: {returns}"
    assert locks[0] == pytest.approx(t_lock, abs=1e-12)
    # Every early return is on the 1 ms grid.
    assert all(abs(t * 1000 - round(t * 1000)) < 1e-6 for t, _ in returns)
    assert "clutch locked" in messages(inst)


def test_without_early_return_the_step_is_not_cut():
    inst = Instance("Clutch", 3)
    inst.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    inst.set(solenoidCurrent=1.2)
    for _ in range(30):
        _, _, early, _ = inst.step(0.1)
        assert not early
    inst.free()


def test_fmu_state_round_trip_is_bit_exact():
    inst = Instance("Gearbox", 3)
    inst.initialize(values={"inputSpeed": 150.0, "outputSpeed": 30.0, "gearDemand": 2})
    for _ in range(20):
        inst.step(0.01)
    blob = inst.fmu.serializeFMUState(inst.fmu.getFMUState())
    t_saved = inst.t
    names = inst.outputs()
    for _ in range(30):
        inst.step(0.01)
    after = bits(inst.get_many(names))
    state = inst.fmu.deserializeFMUState(blob)
    inst.fmu.setFMUState(state)
    inst.t = t_saved
    for _ in range(30):
        inst.step(0.01)
    assert np.array_equal(after, bits(inst.get_many(names)))
    inst.free()


def test_a_fmi2_state_is_refused_by_a_fmi3_instance_with_a_message():
    two = Instance("Clutch", 2)
    two.initialize()
    two.step(0.01)
    blob = two.fmu.serializeFMUstate(two.fmu.getFMUstate())
    three = Instance("Clutch", 3)
    three.initialize()
    with pytest.raises(FMICallException) as e:
        three.fmu.deserializeFMUState(blob)
    assert e.value.status == ERROR
    assert "FMI 2.0 state of Clutch" in messages(three)
    # And the other way round.
    blob3 = Instance("Clutch", 3)
    blob3.initialize()
    state3 = blob3.fmu.serializeFMUState(blob3.fmu.getFMUState())
    fresh = Instance("Clutch", 2)
    fresh.initialize()
    with pytest.raises(FMICallException):
        fresh.fmu.deSerializeFMUstate(state3)
    assert "FMI 3.0 state of Clutch" in "\n".join(r.message for r in fresh.log)


def test_another_models_state_is_refused():
    gearbox = Instance("Gearbox", 3)
    gearbox.initialize()
    blob = gearbox.fmu.serializeFMUState(gearbox.fmu.getFMUState())
    clutch = Instance("Clutch", 3)
    clutch.initialize()
    with pytest.raises(FMICallException):
        clutch.fmu.deserializeFMUState(blob)
    assert "belongs to" in messages(clutch)


def call(inst: Instance, name: str, *args) -> int:
    return getattr(inst.fmu.dll, name)(inst.fmu.component, *args)


def test_bad_input_is_an_error_with_a_message():
    inst = Instance("Clutch", 3)
    vr = inst.vr("inputTorque")
    # Out of order: a step before initialization.
    s = call(inst, "fmi3DoStep", c_double(0.0), c_double(0.01), c_bool(False), None, None, None, None)
    assert s == ERROR and "NULL" in messages(inst)

    inst = Instance("Clutch", 3)
    e = c_bool()
    lst = c_double()
    s = call(inst, "fmi3DoStep", c_double(0.0), c_double(0.01), c_bool(False), byref(e), byref(e), byref(e), byref(lst))
    assert s == ERROR and "illegal call sequence" in messages(inst)

    for values, expected in [
        ((c_uint * 1)(9999), "unknown value reference 9999"),
    ]:
        inst = Instance("Clutch", 3)
        inst.initialize()
        out = (c_double * 1)()
        assert call(inst, "fmi3GetFloat64", values, c_size_t(1), out, c_size_t(1)) == ERROR
        assert expected in messages(inst)

    inst = Instance("Clutch", 3)
    inst.initialize()
    nan = (c_double * 1)(float("nan"))
    assert call(inst, "fmi3SetFloat64", (c_uint * 1)(vr), c_size_t(1), nan, c_size_t(1)) == ERROR
    assert "not a finite number" in messages(inst)

    inst = Instance("Clutch", 3)
    inst.initialize()
    two = (c_double * 2)(1.0, 2.0)
    assert call(inst, "fmi3SetFloat64", (c_uint * 1)(vr), c_size_t(1), two, c_size_t(2)) == ERROR
    assert "nValues = 2" in messages(inst)

    inst = Instance("Clutch", 3)
    inst.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        inst.set(**{"maxInternalStep": -1.0})
    assert "outside its allowed range" in messages(inst)

    inst = Instance("Clutch", 3)
    inst.initialize()
    assert call(inst, "fmi3EnterEventMode") == ERROR
    assert "hasEventMode" in messages(inst)

    # A NULL instance is refused without a crash.
    assert inst.fmu.dll.fmi3GetFloat64(None, (c_uint * 1)(vr), c_size_t(1), out, c_size_t(1)) == ERROR


def test_instantiation_refuses_event_mode_and_the_fmi2_guid():
    inst = Instance("Clutch", 3, logging_on=True)
    inst.fmu.freeInstance()
    log: list[str] = []
    from fmpy.fmi3 import FMU3Slave
    md2 = fmpy.read_model_description(str(fmu_file("Clutch", 2)))
    unzipdir = fmpy.extract(str(fmu_file("Clutch", 3)))
    for guid, event_mode, expected in [
        (md2.guid, False, "FMI 2.0 GUID"),
        (inst.md.guid, True, "eventModeUsed"),
    ]:
        fmu = FMU3Slave(guid=guid, unzipDirectory=unzipdir, modelIdentifier="Clutch", instanceName="x")
        with pytest.raises(Exception, match="Failed to instantiate"):
            fmu.instantiate(eventModeUsed=event_mode,
                            logMessage=lambda env, status, cat, msg: log.append(msg.decode()))
        assert any(expected in m for m in log), log


def test_time_is_the_independent_variable():
    inst = Instance("Clutch", 3)
    inst.initialize(start=2.0)
    inst.t = 2.0
    inst.step(0.25)
    assert inst.fmu.getFloat64([0])[0] == 2.25
    inst.free()


def early_returns(inst: Instance, h: float, until: float, flag: str, inputs=lambda t: {}) -> list[tuple[float, bool]]:
    """(lastSuccessfulTime, value of `flag`) of every early return up to `until`."""
    out = []
    while inst.t < until:
        inst.set(**inputs(inst.t))
        _, _, early, last = inst.step(h)
        if early:
            out.append((last, bool(inst.get(flag))))
    return out


def test_early_return_at_shift_start_and_end():
    """A gearbox upshift: the step returns early when the shift starts and when it ends."""
    inst = Instance("Gearbox", 3, early_return=True)
    inst.initialize(values={"inputSpeed": 150.0, "outputSpeed": 150.0 / 4.7, "gearDemand": 1})
    returns = early_returns(inst, 0.1, 2.0, "shiftActive",
                            lambda t: {"gearDemand": 2 if t >= 0.5 else 1})
    inst.free()
    active = [a for _, a in returns]
    assert True in active and False in active[active.index(True):], returns
    assert all(abs(t * 1000 - round(t * 1000)) < 1e-6 for t, _ in returns)


def test_early_return_when_the_engine_fires():
    inst = Instance("HybridVehicle", 3, early_return=True)
    inst.initialize()
    returns = early_returns(inst, 0.5, 5.0, "iceRunning",
                            lambda t: {"iceOn": True, "mgTorqueRequest": 50.0, "k0SolenoidCurrent": 1.0})
    inst.free()
    assert any(running for _, running in returns), returns


def test_only_getters_inside_the_intermediate_update_callback():
    """Setting or freeing the instance from inside the callback is refused with a message;
    a set fails the step (fmi3Error), a free leaves the instance alive."""
    holder: dict = {}
    statuses: list[int] = []

    def callback(env, t, *rest):
        inst = holder["inst"]
        if holder["what"] == "free":
            inst.fmu.dll.fmi3FreeInstance(inst.fmu.component)
        else:
            vr = (c_uint * 1)(inst.vr("inputTorque"))
            statuses.append(inst.fmu.dll.fmi3SetFloat64(
                inst.fmu.component, vr, c_size_t(1), (c_double * 1)(1.0), c_size_t(1)))

    for what in ["free", "set"]:
        holder["what"] = what
        inst = Instance("Clutch", 3, intermediate_update=callback)
        holder["inst"] = inst
        inst.initialize()
        if what == "free":
            inst.step(0.01)  # the instance survives
            assert "not allowed inside the intermediateUpdate callback" in messages(inst)
            inst.free()
        else:
            with pytest.raises(FMICallException):
                inst.step(0.01)
            assert statuses == [ERROR]
            assert "only getters" in messages(inst)
