"""FMI 3.0 arrays: an indexed FMI 2.0 family `name[1]..name[n]` is one FMI 3.0 array `name`
whose value reference is that of `name[1]`. Setting the array through FMI 3.0 must act
exactly as setting the n scalars through FMI 2.0 (the same bits in a run), the elements come
back in row-major order, and a wrong nValues or an element's own FMI 2.0 value reference is
refused with a message."""

from __future__ import annotations

from ctypes import c_double, c_size_t, c_uint

import numpy as np
from fmpy.fmi1 import FMICallException
import pytest

from fmi3_support import Instance, bits

ERROR = 3
H = 0.01
# A stiffer valve than the default: full pressure already at 0.8 A, another dead band.
CURRENT = [0.0, 0.05, 0.2, 0.4, 0.6, 0.8]
PRESSURE = [0.0, 0.0, 300000.0, 800000.0, 1400000.0, 2000000.0]


def messages(inst: Instance) -> str:
    return "\n".join(r.message for r in inst.log)


def set_table(inst: Instance) -> None:
    """The valve table through FMI 3.0 (two arrays in one call, 12 values) or through FMI 2.0
    (12 scalars)."""
    if inst.version == 3:
        inst.fmu.setFloat64([inst.vr("valve.current"), inst.vr("valve.pressure")], CURRENT + PRESSURE)
    else:
        names = [f"valve.current[{k}]" for k in range(1, 7)] + [f"valve.pressure[{k}]" for k in range(1, 7)]
        inst.fmu.setReal([inst.vr(n) for n in names], CURRENT + PRESSURE)


def clutch_run(version: int) -> np.ndarray:
    inst = Instance("Clutch", version)
    if version == 3:
        inst.fmu.enterInitializationMode(startTime=0.0)
    else:
        inst.fmu.setupExperiment(startTime=0.0)
        inst.fmu.enterInitializationMode()
    set_table(inst)
    inst.set(inputTorque=150.0, loadTorque=40.0)
    inst.fmu.exitInitializationMode()
    names = inst.outputs()
    rows = [inst.get_many(names)]
    for k in range(200):
        inst.set(solenoidCurrent=min(0.8, 1.5 * k * H))
        inst.step(H)
        rows.append(inst.get_many(names))
    inst.free()
    return bits(rows)


def test_an_array_set_through_fmi3_gives_the_bits_of_its_scalars_set_through_fmi2():
    a, b = clutch_run(2), clutch_run(3)
    diff = np.argwhere(a != b)
    assert diff.size == 0, f"first difference at row/column {diff[0]}"
    # The table matters: with the default table the run differs.
    inst = Instance("Clutch", 2)
    inst.initialize(values={"inputTorque": 150.0, "loadTorque": 40.0})
    rows = [inst.get_many(inst.outputs())]
    for k in range(200):
        inst.set(solenoidCurrent=min(0.8, 1.5 * k * H))
        inst.step(H)
        rows.append(inst.get_many(inst.outputs()))
    inst.free()
    assert np.any(bits(rows) != a)


def test_array_elements_come_back_in_row_major_order_after_the_scalars_before_them():
    inst = Instance("Clutch", 3)
    inst.fmu.enterInitializationMode(startTime=0.0)
    set_table(inst)
    got = inst.fmu.getFloat64([inst.vr("inputTorque"), inst.vr("valve.current"), inst.vr("valve.pressure")], 13)
    assert bits(got[1:]).tolist() == bits(CURRENT + PRESSURE).tolist()
    # The start values come back as the model description lists them.
    fresh = Instance("Clutch", 3)
    fresh.fmu.enterInitializationMode(startTime=0.0)
    start = [float(x) for x in fresh.vars["valve.current"].start.split()]
    assert fresh.fmu.getFloat64([fresh.vr("valve.current")], 6) == start


def test_a_wrong_nvalues_or_an_elements_fmi2_reference_is_refused_with_a_message():
    inst = Instance("Clutch", 3)
    inst.fmu.enterInitializationMode(startTime=0.0)
    vr = inst.vr("valve.current")
    with pytest.raises(FMICallException):
        inst.fmu.setFloat64([vr], CURRENT[:5])
    assert "nValues = 5" in messages(inst) and "stand for 6 value(s)" in messages(inst)

    inst = Instance("Clutch", 3)
    inst.fmu.enterInitializationMode(startTime=0.0)
    with pytest.raises(FMICallException):
        inst.fmu.getFloat64([vr])  # fmpy's default nValues: one per value reference
    assert "nValues = 1" in messages(inst)

    # The FMI 2.0 value reference of element [2] does not exist in FMI 3.0.
    inst = Instance("Clutch", 3)
    inst.fmu.enterInitializationMode(startTime=0.0)
    out = (c_double * 1)()
    assert inst.fmu.dll.fmi3GetFloat64(inst.fmu.component, (c_uint * 1)(vr + 1), c_size_t(1), out, c_size_t(1)) == ERROR
    assert "element [2] of the array valve.current" in messages(inst)

    # An element outside its range is refused like a scalar parameter (nothing is set).
    inst = Instance("Clutch", 3)
    inst.fmu.enterInitializationMode(startTime=0.0)
    with pytest.raises(FMICallException):
        inst.fmu.setFloat64([vr], CURRENT[:5] + [2.5])
    assert "outside its allowed range" in messages(inst)


@pytest.mark.parametrize("model", ["Clutch", "Gearbox", "HybridVehicle", "HybridController", "DriveCycle"])
def test_every_declared_array_reads_back_its_start_values_and_nothing_else_is_an_array(model):
    """The library's array table agrees with the model description: every declared array
    reads back its n start values with nValues = n, and every scalar with nValues = 1."""
    inst = Instance(model, 3)
    inst.fmu.enterInitializationMode(startTime=0.0)
    for v in inst.md.modelVariables:
        if v.type != "Float64" or v.name == "time":
            continue
        n = v.dimensions[0].start if v.dimensions else 1
        got = inst.fmu.getFloat64([v.valueReference], n)
        if v.dimensions and v.start is not None:
            assert bits(got).tolist() == bits([float(x) for x in v.start.split()]).tolist(), v.name
    assert not [r for r in inst.log if r.status >= ERROR]
