"""Acceptance of the drive-cycle run (issue: reference controller, system package and the
drive-cycle run): the whole WLTC class 3b and NEDC with the default vehicle, closed loop, as
the main command runs them.

- WLTC followed within ±2 km/h / ±1 s wherever the vehicle is not at a physical limit: every
  interval outside the band must carry the reason 'power limit' (the default vehicle has none).
- Charge sustaining: end SOC within 5 percentage points of the start.
- Fuel within the published WLTP range of hybrid SUVs, 5.5 to 8.5 l/100 km.
- Energy balance over the cycle within 1 %.
- NEDC runs and is followed as well.
"""

from __future__ import annotations

import json

import pytest

from conftest import PROJECT_ROOT
from test_system_cycle import fmus, run_runner, runner  # noqa: F401  (fixtures)

CYCLES = PROJECT_ROOT / "data" / "cycles"


def run_cycle(runner, fmus, tmp_path, name: str) -> dict:
    proc = run_runner(runner, fmus, "--cycle", CYCLES / name, "--out", tmp_path, "--quiet")
    assert proc.returncode == 0, f"the {name} run failed:\n{proc.stderr[-3000:]}"
    return json.loads((tmp_path / "summary.json").read_text())


@pytest.mark.parametrize("cycle, fuel_range", [
    ("wltc-class3b.csv", (5.5, 8.5)),   # published WLTP range of hybrid SUVs
    ("nedc.csv", (4.0, 8.5)),           # NEDC: no published band asked for; sanity range
])
def test_full_cycle_acceptance(runner, fmus, tmp_path, cycle, fuel_range):  # noqa: F811
    s = run_cycle(runner, fmus, tmp_path, cycle)
    assert s["cycle"]["simulated_s"] == pytest.approx(s["cycle"]["duration_s"]), "the whole cycle ran"
    assert s["distance_km"] == pytest.approx(s["cycle"]["distance_km"], rel=0.01), (
        f"distance {s['distance_km']:.3f} km vs the trace's {s['cycle']['distance_km']:.3f} km (1 %)")
    outside = s["tracking"]["intervals_outside_band"]
    not_at_limit = [iv for iv in outside if iv["reason"] != "power limit"]
    assert not not_at_limit, f"{cycle}: outside ±2 km/h / ±1 s away from a physical limit: {not_at_limit}"
    soc = s["soc"]
    assert abs(soc["end"] - soc["start"]) <= 0.05, (
        f"{cycle}: SOC {soc['start']:.3f} -> {soc['end']:.3f}, more than 5 percentage points")
    lo, hi = fuel_range
    fuel = s["fuel"]["l_per_100km"]
    assert lo <= fuel <= hi, f"{cycle}: fuel {fuel:.2f} l/100 km outside [{lo}, {hi}]"
    balance = s["energy"]["balance_error_relative"]
    assert abs(balance) < 0.01, f"{cycle}: energy balance error {balance:.2e} of fuel + battery (1 %)"
