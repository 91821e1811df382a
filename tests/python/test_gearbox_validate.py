"""Static checks of the packaged Gearbox FMU: fmpy's validation, and the completeness of the
model description (descriptions, units) that users of the FMU rely on."""

import zipfile

import fmpy
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from test_gearbox_support import ELEMENTS, gearbox_fmu, gearbox_md  # noqa: F401 (fixtures)

# Types for which no unit applies: Booleans, and Integers (gear numbers, states, counts, teeth).
UNITLESS_TYPES = {"Boolean", "Integer"}


def test_validate_fmu_reports_no_problem(gearbox_fmu):
    # fmpy 0.3.32's validate_fmu(filename) validates against the schema, checks the variable
    # names (structured convention) and the ModelStructure.
    problems = validate_fmu(str(gearbox_fmu))
    assert problems == [], "fmpy.validation.validate_fmu found problems:\n" + "\n".join(problems)


def test_read_model_description_with_all_checks(gearbox_fmu):
    # Same checks raised directly (validate_fmu turns unexpected exceptions into text).
    md = read_model_description(
        str(gearbox_fmu), validate=True, validate_variable_names=True, validate_model_structure=True
    )
    assert md.fmiVersion == "2.0", f"fmiVersion is {md.fmiVersion!r}, expected '2.0'"
    assert md.coSimulation is not None, "the FMU must offer Co-Simulation"
    assert md.coSimulation.modelIdentifier == "Gearbox"


def test_archive_layout(gearbox_fmu):
    with zipfile.ZipFile(gearbox_fmu) as zf:
        names = zf.namelist()
    assert "modelDescription.xml" in names, f"no modelDescription.xml at the archive root: {names}"
    assert "binaries/linux64/Gearbox.so" in names, f"no binaries/linux64/Gearbox.so in {names}"
    assert "linux64" in fmpy.supported_platforms(str(gearbox_fmu))


def test_packaged_description_matches_source(gearbox_fmu, project_root):
    packaged = read_model_description(str(gearbox_fmu))
    source = read_model_description(str(project_root / "modelDescription" / "Gearbox.xml"))
    assert packaged.guid == source.guid, f"GUID {packaged.guid} differs from the source {source.guid}"

    def rows(md):
        return [
            (v.name, v.valueReference, v.type, v.causality, v.variability, v.initial,
             v.unit, v.start, v.min, v.max)
            for v in md.modelVariables
        ]

    assert rows(packaged) == rows(source), "the packaged variables differ from modelDescription/Gearbox.xml"


def test_every_variable_has_a_description(gearbox_md):
    missing = [v.name for v in gearbox_md.modelVariables if not (v.description or "").strip()]
    assert not missing, f"variables without a description: {missing}"


def test_every_real_variable_has_a_declared_unit(gearbox_md):
    missing = [v.name for v in gearbox_md.modelVariables if v.type not in UNITLESS_TYPES and not v.unit]
    assert not missing, f"Real variables without a unit (only Booleans and Integers may go without): {missing}"
    declared = {u.name for u in gearbox_md.unitDefinitions}
    undeclared = sorted({v.unit for v in gearbox_md.modelVariables if v.unit and v.unit not in declared})
    assert not undeclared, f"units used but not declared in UnitDefinitions: {undeclared}"
    for v in gearbox_md.modelVariables:
        if v.displayUnit:
            unit = next(u for u in gearbox_md.unitDefinitions if u.name == v.unit)
            assert v.displayUnit in {d.name for d in unit.displayUnits}, (
                f"{v.name}: displayUnit {v.displayUnit} is not a DisplayUnit of {v.unit}"
            )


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
