"""The SSP package target/fmu/HybridVehicleSystem.ssp (written by `cargo xtask dist`): its
layout, its SystemStructure.ssd against the SSP 1.0 schema fmpy ships, the components,
connectors and by-name connections, and a short simulation in fmpy (fmpy.ssp.simulate_ssp)
with the system input targetSpeed fed from Python.
"""

from __future__ import annotations

import zipfile

import numpy as np
import pytest
from lxml import etree

from fmpy import read_model_description
from fmpy.ssp.ssd import Component, read_ssd, validate_tree
from fmpy.ssp.simulation import simulate_ssp

from conftest import FMU_DIR, require_fmu

SSP = FMU_DIR / "HybridVehicleSystem.ssp"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
}
COMPONENTS = ("HybridController", "HybridVehicle")


@pytest.fixture(scope="module")
def ssp():
    if not SSP.is_file():
        pytest.fail(f"{SSP} does not exist: `cargo xtask dist` writes it", pytrace=False)
    return SSP


@pytest.fixture(scope="module")
def ssd(ssp):
    return read_ssd(str(ssp))  # validates against fmpy's SystemStructureDescription.xsd (SSP 1.0)


@pytest.fixture(scope="module")
def ssd_tree(ssp):
    with zipfile.ZipFile(ssp) as z:
        return etree.fromstring(z.read("SystemStructure.ssd"))


@pytest.fixture(scope="module")
def mds():
    return {name: read_model_description(str(require_fmu(name))) for name in COMPONENTS}


def expected_connections(mds) -> set[tuple]:
    """(startElement, startConnector, endElement, endConnector) made by name, as the runner does."""
    c = {v.name: v for v in mds["HybridController"].modelVariables}
    v = {x.name: x for x in mds["HybridVehicle"].modelVariables}
    out = {(None, "targetSpeed", "HybridController", "targetSpeed")}
    driven = set()
    for name, var in c.items():
        if var.causality == "output" and name in v and v[name].causality == "input":
            out.add(("HybridController", name, "HybridVehicle", name))
            driven.add(name)
        if var.causality == "input" and name != "targetSpeed":
            assert name in v and v[name].causality == "output", f"controller input {name} has no vehicle output"
            out.add(("HybridVehicle", name, "HybridController", name))
    for name, var in v.items():
        if var.causality == "input" and name not in driven:
            out.add((None, name, "HybridVehicle", name))  # free vehicle inputs: system inputs
    return out


def test_package_layout(ssp):
    with zipfile.ZipFile(ssp) as z:
        names = z.namelist()
        assert names[0] == "SystemStructure.ssd"
        assert set(names) == {
            "SystemStructure.ssd",
            "resources/HybridController.fmu",
            "resources/HybridVehicle.fmu",
        }
        for name in COMPONENTS:
            packaged = z.read(f"resources/{name}.fmu")
            assert packaged == require_fmu(name).read_bytes(), f"resources/{name}.fmu is not target/fmu/{name}.fmu"


def test_ssd_validates_against_the_ssp_1_0_schema(ssd_tree):
    assert ssd_tree.get("version") == "1.0"
    validate_tree(ssd_tree, "SystemStructureDescription.xsd")  # raises with the schema errors


def test_components(ssd):
    assert ssd.name == "HybridVehicleSystem"
    components = [e for e in ssd.system.elements if isinstance(e, Component)]
    assert [c.name for c in components] == list(COMPONENTS), "controller first, then vehicle"
    for c in components:
        assert c.type == "application/x-fmu-sharedlibrary"
        assert c.source == f"resources/{c.name}.fmu"


def test_connectors_mirror_the_model_descriptions(ssd_tree, mds):
    for name in COMPONENTS:
        comp = ssd_tree.find(f"ssd:System/ssd:Elements/ssd:Component[@name='{name}']", NS)
        assert comp is not None
        connectors = {c.get("name"): c for c in comp.findall("ssd:Connectors/ssd:Connector", NS)}
        variables = [v for v in mds[name].modelVariables if v.causality in ("input", "output", "parameter")]
        assert set(connectors) == {v.name for v in variables}
        for v in variables:
            c = connectors[v.name]
            assert c.get("kind") == v.causality, v.name
            type_elem = c[0]
            assert etree.QName(type_elem).localname == v.type, v.name
            if v.type == "Real" and v.unit:
                assert type_elem.get("unit") == v.unit, v.name
    units = {u.get("name") for u in ssd_tree.findall("ssd:Units/ssc:Unit", NS)}
    used = {e.get("unit") for e in ssd_tree.iter(f"{{{NS['ssc']}}}Real") if e.get("unit")}
    assert used <= units, f"units used but not defined: {used - units}"


def test_system_input_target_speed(ssd):
    inputs = {c.name: c.kind for c in ssd.system.connectors}
    assert inputs.get("targetSpeed") == "input"
    assert all(kind == "input" for kind in inputs.values())


def test_connections_by_name(ssd, mds):
    got = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    assert len(got) == len(ssd.system.connections), "duplicate connections"
    assert got == expected_connections(mds)
    # Every component input is driven exactly once (fmpy's get_connections relies on it).
    ends = [(c.endElement, c.endConnector) for c in ssd.system.connections]
    assert len(ends) == len(set(ends))
    for comp in ssd.system.elements:
        for conn in comp.connectors:
            if conn.kind == "input":
                assert (comp.name, conn.name) in ends, f"{comp.name}.{conn.name} not connected"


def test_short_simulation_in_fmpy(ssp):
    """20 s: accelerate to 30 km/h in 10 s, hold. The vehicle must follow."""
    def target(t: float) -> float:
        return min(t, 10.0) * 3.0 / 3.6

    result = simulate_ssp(str(ssp), stop_time=20.0, step_size=0.01, input={"targetSpeed": target})
    assert len(result) == pytest.approx(2000, abs=1)
    t_end = result["time"] + 0.01
    v = result["HybridVehicle.vehicleSpeed"] * 3.6
    assert np.all(np.isfinite(v))
    target_kmh = np.array([target(t) for t in t_end]) * 3.6
    late = t_end >= 12.0
    assert np.max(np.abs(v[late] - target_kmh[late])) < 2.0
    # Each row is recorded after fmpy applied the connections: the controller's input connector
    # holds the vehicle output of the same row.
    np.testing.assert_array_equal(result["HybridController.vehicleSpeed"], result["HybridVehicle.vehicleSpeed"])
    assert result["HybridController.targetSpeed"][-1] == pytest.approx(30.0 / 3.6)
    soc = result["HybridVehicle.soc"]
    assert 0.2 < soc.min() <= soc.max() < 0.9
