"""The evaluation suite (examples/suite, `cargo xtask run --suite`) and its traces.

* The traces in data/cycles against the published figures of each cycle (duration, distance,
  maximum speed; WLTC per phase).
* A quick smoke run (every cycle cut to 200 s) and one full run of the suite binary (built here
  in release; cargo makes it incremental): the table's structure, the WLTC phases adding up to
  the whole cycle, the FTP-75 soak with the engine off, the FTP-75 weighting and the EPA
  combination recomputed from the bag figures, the cold-start handling (thermal model or not).
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import PROJECT_ROOT, require_fmu

CYCLES = PROJECT_ROOT / "data" / "cycles"
KM_PER_MI = 1.609344


def trace(name: str) -> tuple[np.ndarray, np.ndarray]:
    with (CYCLES / name).open() as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["time_s", "speed_kmh"], rows[0]
    data = np.array(rows[1:], dtype=float)
    return data[:, 0], data[:, 1]


def distance_km(t: np.ndarray, v: np.ndarray, a: float = 0.0, b: float = math.inf) -> float:
    m = (t >= a) & (t <= b)
    return float(np.trapezoid(v[m], t[m]) / 3600.0)


# (file, duration s, distance km, tolerance km, max speed km/h, tolerance km/h): the published
# figures. UDDS: 1369 s, 7.45 mi, 56.7 mph; HWFET: 765 s, 10.26 mi, 59.9 mph (US EPA
# dynamometer schedules; 10.26 mi is 16.51 km); WLTC class 3b: 1800 s, 23.266 km,
# 131.3 km/h (GTR 15 Annex 1); NEDC: 1180 s (the last sample at 1179 s), 11.007 km per
# R83's segment table (4 × 1.013 km ECE + 6.955 km EUDC), 120 km/h.
PUBLISHED = [
    ("udds.csv", 1369, 7.45 * KM_PER_MI, 0.005 * KM_PER_MI, 56.7 * KM_PER_MI, 0.05 * KM_PER_MI),
    ("hwfet.csv", 765, 10.26 * KM_PER_MI, 0.005 * KM_PER_MI, 59.9 * KM_PER_MI, 0.05 * KM_PER_MI),
    ("wltc-class3b.csv", 1800, 23.266, 0.0005, 131.3, 0.05),
    ("nedc.csv", 1179, 11.007, 0.01, 120.0, 1e-9),
]


@pytest.mark.parametrize("file,duration,km,km_tol,vmax,vmax_tol", PUBLISHED)
def test_trace_matches_the_published_figures(file, duration, km, km_tol, vmax, vmax_tol):
    t, v = trace(file)
    assert t[0] == 0 and t[-1] == duration, (t[0], t[-1])
    assert np.all(np.diff(t) == 1.0), "1 Hz"
    assert v[0] == 0 and v[-1] == 0
    assert abs(distance_km(t, v) - km) <= km_tol, (distance_km(t, v), km)
    assert abs(v.max() - vmax) <= vmax_tol, (v.max(), vmax)


def test_wltc_phases_match_gtr15():
    """GTR 15 Annex 1, class 3b: low 3.095 km (56.5 km/h), medium 4.756 km (76.6), high
    7.162 km (97.4), extra high 8.254 km (131.3)."""
    t, v = trace("wltc-class3b.csv")
    bounds = [0, 589, 1022, 1477, 1800]
    published = [(3.095, 56.5), (4.756, 76.6), (7.162, 97.4), (8.254, 131.3)]
    for (a, b), (km, vmax) in zip(zip(bounds, bounds[1:]), published):
        assert abs(distance_km(t, v, a, b) - km) < 0.0005, (a, b, distance_km(t, v, a, b))
        m = (t >= a) & (t <= b)
        assert abs(v[m].max() - vmax) < 0.05, (a, b, v[m].max())


def test_ftp75_is_udds_soak_and_the_first_505_s_again():
    """40 CFR 86.135: UDDS, 10 minutes key-off, the first 505 s again; 1874 s driven,
    11.04 mi (bag 1 3.59 mi, bag 2 3.86 mi)."""
    t, v = trace("ftp75.csv")
    tu, vu = trace("udds.csv")
    assert t[-1] == 1369 + 600 + 505
    assert np.array_equal(v[:1370], vu)
    assert np.all(v[1370:1970] == 0.0)
    assert np.array_equal(v[1969:], vu[:506])
    driven = distance_km(t, v)
    assert abs(driven - 11.04 * KM_PER_MI) < 0.01 * KM_PER_MI, driven
    assert abs(distance_km(tu, vu, 0, 505) - 3.59 * KM_PER_MI) < 0.01 * KM_PER_MI
    assert abs(distance_km(tu, vu, 505, 1369) - 3.86 * KM_PER_MI) < 0.01 * KM_PER_MI


def test_every_trace_is_cited():
    readme = (CYCLES / "README.md").read_text()
    for f in sorted(CYCLES.glob("*.csv")):
        assert f"| {f.name} |" in readme, f"{f.name} has no row in data/cycles/README.md"
    for source in ["GTR No. 15", "R83", "40 CFR Part 86", "40 CFR Part 600", "FASTSim 3.1.0"]:
        assert source in readme, source


# ---------------------------------------------------------------------------------------------
# The suite binary


def target_dir() -> Path:
    d = os.environ.get("CARGO_TARGET_DIR")
    return PROJECT_ROOT / d if d else PROJECT_ROOT / "target"


@pytest.fixture(scope="session")
def suite_binary() -> Path:
    cargo = os.environ.get("CARGO") or shutil.which("cargo")
    if cargo is None:
        pytest.fail("cargo not found: it builds examples/suite", pytrace=False)
    build = subprocess.run(
        [cargo, "build", "--release", "-p", "powertrain-fmu", "--example", "suite"],
        cwd=PROJECT_ROOT, capture_output=True, text=True,
    )
    if build.returncode != 0:
        pytest.fail(f"building the suite example failed:\n{build.stderr[-4000:]}", pytrace=False)
    binary = target_dir() / "release" / "examples" / "suite"
    assert binary.is_file()
    return binary


def run_suite(binary: Path, out: Path, *extra: str) -> dict:
    vehicle, controller = require_fmu("HybridVehicle"), require_fmu("HybridController")
    proc = subprocess.run(
        [str(binary), "--vehicle", str(vehicle), "--controller", str(controller), "--out", str(out), *extra],
        cwd=PROJECT_ROOT, capture_output=True, text=True, timeout=900,
    )
    assert proc.returncode == 0, proc.stderr[-4000:] + proc.stdout[-4000:]
    assert "[" in proc.stdout and "/" in proc.stdout, "progress lines"
    for name in ["summary.md", "summary.json"]:
        assert (out / name).is_file(), name
    for cycle in ["wltc", "nedc", "ftp75", "hwfet"]:
        assert (out / cycle / "run.csv").is_file() and (out / cycle / "summary.json").is_file(), cycle
    return json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="session")
def full_suite(suite_binary, tmp_path_factory) -> tuple[dict, Path]:
    out = tmp_path_factory.mktemp("suite")
    return run_suite(suite_binary, out), out


def thermal_model_declared() -> bool:
    md = read_model_description(str(require_fmu("HybridVehicle")))
    names = {v.name: v for v in md.modelVariables}
    return all(n in names and names[n].causality == "parameter"
               for n in ["engine.initialCoolantTemperature", "ambient.temperature"])


def test_quick_smoke_run(suite_binary, tmp_path):
    s = run_suite(suite_binary, tmp_path, "--quick")
    assert s["quick"] is True
    assert [c["cycle"] for c in s["cycles"]] == ["wltc", "nedc", "ftp75", "hwfet"]
    for c in s["cycles"]:
        assert c["simulated_s"] == pytest.approx(200.0)
        assert c["whole"]["distance_km"] > 0.5 and c["whole"]["l_per_100km"] > 0
    assert s["epa"] is None, "FTP-75 cut to 200 s has no bag 3"
    assert len(s["performance"]) == 2 and {p["boost"] for p in s["performance"]} == {True, False}
    md = (tmp_path / "summary.md").read_text()
    assert "| WLTC class 3b | whole cycle |" in md and "## Performance" in md


def test_wltc_phases_add_up_to_the_whole_cycle(full_suite):
    s, _ = full_suite
    wltc = next(c for c in s["cycles"] if c["cycle"] == "wltc")
    phases, whole = wltc["phases"], wltc["whole"]
    assert [p["phase"] for p in phases] == ["low", "medium", "high", "extra high"]
    for key in ["distance_km", "fuel_l", "battery_delta_E_Wh", "fuel_energy_Wh"]:
        total = sum(p[key] for p in phases)
        assert total == pytest.approx(whole[key], rel=1e-9, abs=1e-9), key
    d = [p["distance_km"] for p in phases]
    for key in ["measured_l_per_100km", "l_per_100km", "l_per_100km_at_zero_balance"]:
        weighted = sum(p[key] * di for p, di in zip(phases, d)) / sum(d)
        assert weighted == pytest.approx(whole[key], rel=1e-9), key
    # The vehicle follows the trace: each phase within 0.5 % of GTR 15's distance.
    for p, km in zip(phases, [3.095, 4.756, 7.162, 8.254]):
        assert p["distance_km"] == pytest.approx(km, rel=0.005), p["phase"]


def test_charge_correction_follows_the_rules(full_suite):
    s, _ = full_suite
    for c in s["cycles"]:
        w = c["whole"]
        assert w["criterion"] == pytest.approx(abs(w["battery_delta_E_Wh"]) / w["fuel_energy_Wh"], rel=1e-9)
        assert c["coefficient_runs_span_both_signs"], c["cycle"]
        k = c["correction_coefficient_l_per_100km_per_Wh_per_km"]
        # K is the least-squares slope of l/100 km over Wh/km of the three runs.
        x = np.array([r["ec_dc_Wh_per_km"] for r in c["coefficient_runs"]])
        y = np.array([r["l_per_100km"] for r in c["coefficient_runs"]])
        assert k == pytest.approx(np.polyfit(x, y, 1)[0], rel=1e-6)
        assert k > 0, "charging the battery costs fuel"
        zero = w["measured_l_per_100km"] - k * w["ec_dc_Wh_per_km"]
        assert w["l_per_100km_at_zero_balance"] == pytest.approx(zero, rel=1e-12)
        if c["charge_balance_rule"].startswith("GTR 15"):
            expect = w["criterion"] > 0.005 and w["battery_delta_E_Wh"] < 0
        else:
            expect = w["criterion"] > 0.01
        assert w["corrected"] == expect, c["cycle"]
        assert w["l_per_100km"] == pytest.approx(zero if expect else w["measured_l_per_100km"], rel=1e-12)


def test_epa_weighting_recomputed_from_the_bags(full_suite):
    s, _ = full_suite
    ftp = next(c for c in s["cycles"] if c["cycle"] == "ftp75")
    hw = next(c for c in s["cycles"] if c["cycle"] == "hwfet")
    b1, b2, b3 = ftp["phases"]
    y = [p["l_per_100km"] * p["distance_km"] / 100 for p in (b1, b2, b3)]
    d = [p["distance_km"] for p in (b1, b2, b3)]
    city = 100 * (0.43 * (y[0] + y[1]) / (d[0] + d[1]) + 0.57 * (y[2] + y[1]) / (d[2] + d[1]))
    assert s["epa"]["city_ftp75_weighted_l_per_100km"] == pytest.approx(city, rel=1e-12)
    assert s["epa"]["highway_hwfet_l_per_100km"] == pytest.approx(hw["whole"]["l_per_100km"], rel=1e-12)
    mpg = lambda l100: 235.214583 / l100  # noqa: E731
    combined_mpg = 1 / (0.55 / mpg(city) + 0.45 / mpg(hw["whole"]["l_per_100km"]))
    assert mpg(s["epa"]["combined_55_45_l_per_100km"]) == pytest.approx(combined_mpg, rel=1e-12)


def read_run(path: Path) -> dict[str, np.ndarray]:
    with path.open() as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(header)}


def test_ftp75_soak_keeps_the_engine_off_and_burns_no_fuel(full_suite):
    _, out = full_suite
    run = read_run(out / "ftp75" / "run.csv")
    t = run["time"]
    soak = (t > 1369.5) & (t < 1968.5)
    assert np.all(run["iceRunning"][soak] == 0)
    assert np.all(np.abs(run["vehicleSpeed"][soak]) < 0.01)
    fuel = run["fuelMass"][soak]
    assert fuel.max() - fuel.min() == 0.0
    # The runner switches the auxiliary load off for the soak (battery.auxiliaryPower is
    # tunable) and back on after it: no auxiliary energy is drawn with the key off, the battery
    # keeps its charge (the MG at rest with no torque draws nothing), and bag 3 draws it again.
    aux = run["energy.auxiliary"]
    assert aux[soak].max() - aux[soak].min() == 0.0
    bag3 = t > 1975.0
    assert aux[bag3][-1] > aux[bag3][0]
    s, _ = full_suite
    ftp = next(c for c in s["cycles"] if c["cycle"] == "ftp75")
    assert abs(ftp["key_off_battery_delta_E_Wh"]) < 0.5, ftp["key_off_battery_delta_E_Wh"]


def test_cold_start_uses_the_thermal_model_when_the_fmu_has_one(full_suite):
    s, out = full_suite
    wltc = next(c for c in s["cycles"] if c["cycle"] == "wltc")
    hw = next(c for c in s["cycles"] if c["cycle"] == "hwfet")
    assert hw["start"].startswith("hot")
    if thermal_model_declared():
        assert s["thermal_model"] is True
        assert wltc["start"] == "cold 23 °C"
        assert wltc["whole"]["coolant_temperature_at_start_K"] == pytest.approx(296.15, abs=0.01)
        assert wltc["hot_start_l_per_100km"] is not None
        ftp = next(c for c in s["cycles"] if c["cycle"] == "ftp75")
        bag2, bag3 = ftp["phases"][1], ftp["phases"][2]
        run = read_run(out / "ftp75" / "run.csv")
        end_of_bag2 = run["engine.coolantTemperature"][np.searchsorted(run["time"], 1369.0)]
        # The soak cools the engine by the model: bag 3 starts between ambient and bag 2's end.
        assert 298.15 < bag3["coolant_temperature_at_start_K"] < end_of_bag2
        assert bag2["coolant_temperature_at_start_K"] > 298.15
    else:
        assert s["thermal_model"] is False
        for c in s["cycles"]:
            if c["cycle"] != "hwfet":
                assert c["start"].startswith("HOT") and "no thermal model" in c["start"], c["start"]
                assert c["hot_start_l_per_100km"] is None
        assert "NO — the vehicle FMU declares no engine.initialCoolantTemperature" in (out / "summary.md").read_text()


def test_performance_boost_helps(full_suite):
    s, _ = full_suite
    on = next(p for p in s["performance"] if p["boost"])
    off = next(p for p in s["performance"] if not p["boost"])
    for p in (on, off):
        assert p["t_0_100_kmh_s"] is not None and p["t_80_120_kmh_kickdown_s"] is not None
        assert p["kickdown_speed_kmh"] == pytest.approx(80.0, abs=2.0)
        assert 0 < p["start_grade_rad"] <= 0.5
        assert p["top_speed_held_last_10s_kmh"] <= p["top_speed_kmh"] + 1e-9
    assert on["t_0_100_kmh_s"] < off["t_0_100_kmh_s"]
    assert on["t_80_120_kmh_kickdown_s"] < off["t_80_120_kmh_kickdown_s"]
    assert on["start_grade_rad"] >= off["start_grade_rad"]
