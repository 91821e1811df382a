"""Static checks of the packaged Clutch FMU: fmpy's validation, and the completeness of the
model description that users of the FMU rely on."""

import zipfile

import fmpy
from fmpy import read_model_description
from fmpy.validation import validate_fmu

# Types for which no unit applies: Booleans, and Integers that are counts.
UNITLESS_TYPES = {"Boolean", "Integer"}


def test_validate_fmu_reports_no_problem(clutch_fmu):
    # fmpy 0.3.32's validate_fmu(filename) has no options: it always validates against the
    # schema and checks variable names (validate_variable_names=True) and the ModelStructure
    # (validate_model_structure=True).
    problems = validate_fmu(str(clutch_fmu))
    assert problems == [], "fmpy.validation.validate_fmu found problems:\n" + "\n".join(problems)


def test_read_model_description_with_all_checks(clutch_fmu):
    # Same checks, called directly: validate_fmu returns the exception text of anything that
    # is not a ValidationError, which would hide e.g. a broken zip; this raises it instead.
    md = read_model_description(
        str(clutch_fmu), validate=True, validate_variable_names=True, validate_model_structure=True
    )
    assert md.fmiVersion == "2.0", f"fmiVersion is {md.fmiVersion!r}, expected '2.0'"
    assert md.coSimulation is not None, "the FMU must offer Co-Simulation"
    assert md.modelExchange is None, "the FMU is Co-Simulation only; it declares ModelExchange"
    assert md.coSimulation.modelIdentifier == "Clutch"


def test_archive_layout(clutch_fmu):
    with zipfile.ZipFile(clutch_fmu) as zf:
        names = zf.namelist()
    backslashes = [n for n in names if "\\" in n]
    assert not backslashes, f"paths with backslashes in the archive: {backslashes}"
    assert "modelDescription.xml" in names, f"no modelDescription.xml at the archive root: {names}"
    assert "binaries/linux64/Clutch.so" in names, (
        f"no binaries/linux64/Clutch.so (the binary this platform needs) in {names}"
    )
    assert "linux64" in fmpy.supported_platforms(str(clutch_fmu))


def test_packaged_description_matches_source(clutch_fmu, project_root):
    """The XML inside the FMU is the reviewed modelDescription/Clutch.xml (same variables,
    value references, types, units, starts and ranges)."""
    packaged = read_model_description(str(clutch_fmu))
    source = read_model_description(str(project_root / "modelDescription" / "Clutch.xml"))
    assert packaged.guid == source.guid, f"GUID {packaged.guid} differs from the source {source.guid}"

    def rows(md):
        return [
            (v.name, v.valueReference, v.type, v.causality, v.variability, v.initial,
             v.unit, v.start, v.min, v.max)
            for v in md.modelVariables
        ]

    assert rows(packaged) == rows(source), "the packaged variables differ from modelDescription/Clutch.xml"


def test_every_variable_has_description_and_unit(clutch_md):
    missing_description = [v.name for v in clutch_md.modelVariables if not (v.description or "").strip()]
    assert not missing_description, f"variables without a description: {missing_description}"
    missing_unit = [
        v.name for v in clutch_md.modelVariables if v.type not in UNITLESS_TYPES and not v.unit
    ]
    assert not missing_unit, (
        f"Real variables without a unit (only Booleans and Integer counts may go without): {missing_unit}"
    )
    declared = {u.name for u in clutch_md.unitDefinitions}
    undeclared = sorted({v.unit for v in clutch_md.modelVariables if v.unit and v.unit not in declared})
    assert not undeclared, f"units used but not in UnitDefinitions: {undeclared}"
    for v in clutch_md.modelVariables:
        if v.displayUnit:
            unit = next(u for u in clutch_md.unitDefinitions if u.name == v.unit)
            assert v.displayUnit in {d.name for d in unit.displayUnits}, (
                f"{v.name}: displayUnit {v.displayUnit} is not a DisplayUnit of {v.unit}"
            )


def test_default_experiment(clutch_md):
    de = clutch_md.defaultExperiment
    assert de is not None, "modelDescription has no DefaultExperiment"
    assert de.startTime is not None and de.stopTime is not None and de.stepSize is not None, (
        f"DefaultExperiment must give startTime, stopTime and stepSize: {de}"
    )
    assert float(de.stopTime) > float(de.startTime)
    assert 0 < float(de.stepSize) <= float(de.stopTime) - float(de.startTime)


def test_capability_flags(clutch_md):
    cs = clutch_md.coSimulation
    assert cs.canGetAndSetFMUstate is True, "canGetAndSetFMUstate must be true"
    assert cs.canSerializeFMUstate is True, "canSerializeFMUstate must be true"
    assert cs.canHandleVariableCommunicationStepSize is True, (
        "canHandleVariableCommunicationStepSize must be true (the tests use variable steps)"
    )
    assert cs.canBeInstantiatedOnlyOncePerProcess is False, (
        "the FMU must allow several instances per process"
    )


def test_log_categories_declared(clutch_md):
    names = [c.name for c in clutch_md.logCategories]
    for required in ["logEvents", "logStatusError"]:
        assert required in names, f"log category {required} not declared: {names}"
