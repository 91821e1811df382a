"""Static checks of the packaged HybridVehicle FMU (beyond test_fmu_validate.py): the default vehicle
file data/vehicles/default-suv.json as the one source of truth of the parameter defaults (every
parameter there exists in the FMU with that start value, and every FMU parameter is there)."""

from __future__ import annotations

import json
import math

import numpy as np

from test_hybrid_support import (  # noqa: F401 (fixtures)
    HybridLoop,
    hybrid_fmu,
    hybrid_md,
    hybrid_unzipdir,
    make_hybrid,
)

DEFAULT_VEHICLE = "data/vehicles/default-suv.json"


def load_default_vehicle(project_root) -> dict:
    path = project_root / DEFAULT_VEHICLE
    assert path.is_file(), f"{path} is missing"
    with open(path) as f:
        data = json.load(f)
    assert isinstance(data.get("parameters"), dict), f"{path}: no 'parameters' object"
    return data["parameters"]


def start_as_python(v):
    """The start value of a ScalarVariable as bool / int / float."""
    if v.type == "Boolean":
        return str(v.start).lower() == "true"
    if v.type == "Integer":
        return int(v.start)
    return float(v.start)


def test_default_vehicle_parameters_exist_with_their_start_values(hybrid_md, project_root):
    params = load_default_vehicle(project_root)
    by_name = {v.name: v for v in hybrid_md.modelVariables}
    missing = sorted(n for n in params if n not in by_name)
    assert not missing, f"{DEFAULT_VEHICLE} names parameters the FMU does not have: {missing}"
    not_parameters = sorted(n for n in params if by_name[n].causality != "parameter")
    assert not not_parameters, f"{DEFAULT_VEHICLE} names FMU variables that are not parameters: {not_parameters}"
    mismatched = []
    for name, value in params.items():
        v = by_name[name]
        start = start_as_python(v)
        if v.type == "Boolean":
            ok = isinstance(value, bool) and value == start
        elif v.type == "Integer":
            ok = isinstance(value, int) and not isinstance(value, bool) and value == start
        else:
            # exact: both are the same decimal literal parsed as IEEE doubles
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) and float(value) == start
        if not ok:
            mismatched.append(f"{name}: JSON {value!r}, FMU start {v.start!r} ({v.type})")
    assert not mismatched, (
        f"{DEFAULT_VEHICLE} and the FMU start values differ (they must be one source of truth, "
        f"compared exactly):\n" + "\n".join(mismatched)
    )


def test_every_fmu_parameter_is_in_the_default_vehicle(hybrid_md, project_root):
    params = load_default_vehicle(project_root)
    fmu_params = [v.name for v in hybrid_md.modelVariables if v.causality == "parameter"]
    absent = [n for n in fmu_params if n not in params]
    assert not absent, f"FMU parameters missing from {DEFAULT_VEHICLE}: {absent}"
    assert len(params) == len(fmu_params), (
        f"{DEFAULT_VEHICLE} has {len(params)} parameters, the FMU {len(fmu_params)}"
    )


def test_parameters_in_range_and_documented(hybrid_md):
    """Every parameter start lies in its declared [min, max] and has a description."""
    bad = []
    for v in hybrid_md.modelVariables:
        if v.causality != "parameter":
            continue
        if not (v.description or "").strip():
            bad.append(f"{v.name}: no description")
        if v.type in ("Real", "Integer"):
            x = float(v.start)
            lo = -math.inf if v.min is None else float(v.min)
            hi = math.inf if v.max is None else float(v.max)
            if not lo <= x <= hi:
                bad.append(f"{v.name}: start {x} outside [{lo}, {hi}]")
    assert not bad, "\n".join(bad)


def test_setting_the_default_vehicle_changes_nothing(make_hybrid, project_root):
    """Setting every value of the JSON file explicitly gives bit-identical results to the
    built-in defaults over 2 s of ICE start with the transmission lock (so the file is usable as
    it is to parameterise the FMU)."""
    params = load_default_vehicle(project_root)
    runs = []
    for name, extra in [("builtin", {}), ("from-json", params)]:
        values = dict(extra)
        values.update(transmissionLock=True, iceOn=True)
        inst = make_hybrid(name, values=values, logging_on=False)
        loop = HybridLoop(inst)
        loop.run(2.0, 0.01, lambda lp: {"mgTorqueRequest": 0.0 if lp.last["iceRunning"] else -80.0})
        runs.append(loop.result())
    a, b = runs
    assert a["iceRunning"][-1], "the engine did not start in 2 s (scenario broken)"
    diff = [k for k in a if not np.array_equal(a[k], b[k])]
    assert not diff, f"outputs that differ when the defaults are set from {DEFAULT_VEHICLE}: {diff}"
