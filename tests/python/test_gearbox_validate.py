"""The Gearbox FMU's interface with its units (the checks every FMU passes are in
test_fmu_validate.py)."""

from test_gearbox_support import ELEMENTS, gearbox_fmu, gearbox_md  # noqa: F401 (fixtures)


def test_interface_variables_and_units(gearbox_md):
    """The interface the tests (and the spec's section 4) rely on, with its physical units."""
    by_name = {v.name: v for v in gearbox_md.modelVariables}
    expected = {
        "inputSpeed": ("input", "rad/s"), "outputSpeed": ("input", "rad/s"),
        "gearDemand": ("input", None), "transmissionLock": ("input", None), "neutral": ("input", None),
        "inputTorque": ("output", "N.m"), "outputTorque": ("output", "N.m"),
        "gear": ("output", None), "shiftActive": ("output", None), "shiftPhase": ("output", None),
        "tieUp": ("output", None), "torqueReductionRequest": ("output", "N.m"),
        "lastShiftDuration": ("output", "s"), "lastShiftPeakJerk": ("output", "N.m/s"),
        "lastShiftEnergy": ("output", "J"), "lastShiftFlare": ("output", "rad/s"),
        "shiftCount": ("output", None), "internalInputSpeed": ("output", "rad/s"),
        "internalOutputSpeed": ("output", "rad/s"),
        **{f"energy.{n}": ("output", "J") for n in ["input", "output", "friction", "mesh", "drag", "compliance", "stored"]},
        **{f"{e}.solenoidCurrentCommand": ("input", "A") for e in ELEMENTS},
        **{f"{e}.solenoidCurrent": ("output", "A") for e in ELEMENTS},
        **{f"{e}.pressure": ("output", "Pa") for e in ELEMENTS},
        **{f"{e}.capacity": ("output", "N.m") for e in ELEMENTS},
        **{f"{e}.torque": ("output", "N.m") for e in ELEMENTS},
        **{f"{e}.slipSpeed": ("output", "rad/s") for e in ELEMENTS},
        **{f"{e}.state": ("output", None) for e in ELEMENTS},
        **{f"{e}.dragCoefficient": ("parameter", "N.m.s/rad") for e in ELEMENTS},
        "pgs1.meshEfficiency": ("parameter", "1"), "ravigneaux.meshEfficiency": ("parameter", "1"),
        "externalValveControl": ("parameter", None), "maxInternalStep": ("parameter", "s"),
        "shift.fillPulseTime": ("parameter", "s"),
    }
    problems = []
    for name, (causality, unit) in expected.items():
        v = by_name.get(name)
        if v is None:
            problems.append(f"{name}: missing")
            continue
        if v.causality != causality:
            problems.append(f"{name}: causality {v.causality}, expected {causality}")
        if unit is not None and v.unit != unit:
            problems.append(f"{name}: unit {v.unit}, expected {unit}")
    assert not problems, "interface variables:\n" + "\n".join(problems)
    de = gearbox_md.defaultExperiment
    assert de is not None and float(de.stepSize) == 1e-3, (
        f"DefaultExperiment stepSize must be the 1 ms the tests and the benchmark use: {de}"
    )
