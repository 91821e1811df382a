"""``python -m shiftcal shiftmap``: shift quality over the whole operating map.

Simulates every case of :func:`shiftcal.cases.shift_map_cases` (4 shift types x 8 gear pairs x
5 loads x 3 speeds = 480 shifts) on the HybridVehicle and writes, in ``--out``:

* ``shiftmap.csv``: one row per shift: the case, the operating point, every ``lastShift*``
  output of the FMU (SI units as declared), the flare in rpm, the lock count, each target's
  pass/fail, ``pass`` and the shift cost of the calibration objective; and the derived limits
  of :mod:`shiftcal.bounds`: ``jerkBound`` (the smallest peak jerk of any shift within the
  duration target), ``jerkBoundMeasured`` (the same within the duration this shift took, which
  it can never beat), ``durationBound`` (the shortest shift within the part-load jerk target; 0
  at full load, where none is derived), ``jerkLimited`` / ``durationLimited`` (that target is
  out of reach for any calibration) and ``failure``: empty for a pass, else ``beyond limit``
  (every missed target is out of reach) or ``control shortfall``;
* ``shiftmap.png`` (duration) and ``shiftmap-jerk.png`` (peak jerk): heat maps, one panel per
  shift type (rows) and speed level (columns), gear pair against load; failed shifts marked ✗,
  shifts beyond the derived limit ⊘;
* ``summary.json``: counts (failures split into beyond the derived limit and control
  shortfall, the smallest margin of a measured shift over its bound) and the worst cases,
  which are also printed.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from .cases import LOADS, SPEED_LEVELS_RPM, ShiftCase, ShiftKind, pairs_of, shift_map_cases
from .objective import Targets, checks, duration_of, flare_rpm, shift_cost
from .model import ModelInfo
from . import bounds, parallel

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_FMU = ROOT / "target" / "fmu" / "HybridVehicle.fmu"
DEFAULT_VEHICLE = ROOT / "data" / "vehicles" / "default-suv.json"
CHUNK = 16


def load_parameters(path: Path) -> dict[str, Any]:
    """The ``parameters`` object of a vehicle or calibration file (drive-cycle format)."""
    data = json.loads(Path(path).read_text())
    if not isinstance(data.get("parameters"), dict):
        raise SystemExit(f"{path}: no \"parameters\" object (expected {{\"parameters\": {{name: value}}}})")
    return data["parameters"]


def simulate(cases: Sequence[ShiftCase], fmu: Path, parameters: dict[str, Any],
             tunables: dict[str, float] | None, workers: int, scheduler: str | None,
             progress: bool = True) -> list[dict]:
    """The metrics of every case, in order; on Dask unless ``workers == 0`` and no scheduler."""
    from tqdm import tqdm

    dicts = [c.as_dict() for c in cases]
    blob = parallel.FmuBlob.read(fmu)
    bar = tqdm(total=len(cases), unit="shift", disable=not progress, file=sys.stderr)
    if workers == 0 and not scheduler:
        out = []
        for i in range(0, len(dicts), CHUNK):
            out += parallel.run_cases(blob, parameters, dicts[i:i + CHUNK], tunables)
            bar.update(len(dicts[i:i + CHUNK]))
        bar.close()
        return out
    from distributed import as_completed

    client = parallel.connect(scheduler, workers)
    try:
        remote_blob = client.scatter(blob, broadcast=True)
        futures = {}
        for i in range(0, len(dicts), CHUNK):
            f = client.submit(parallel.run_cases, remote_blob, parameters, dicts[i:i + CHUNK],
                              tunables, pure=False)
            futures[f] = i
        results: dict[int, list[dict]] = {}
        for f in as_completed(futures):
            results[futures[f]] = f.result()
            bar.update(len(results[futures[f]]))
        bar.close()
        return [m for i in sorted(results) for m in results[i]]
    finally:
        parallel.close(client)


def bound_columns(case: ShiftCase, m: dict, driveline: bounds.Driveline, targets: Targets,
                  ok: dict) -> dict[str, Any]:
    """The derived-limit columns of one shift (module docstring)."""
    op = bounds.operating_point(m)
    b = bounds.bound_of(case, driveline, op, targets.max_duration, targets.max_jerk)
    measured = duration_of(m) if m["completed"] else math.inf
    jerk_limited = b.limited
    duration_limited = b.part_load and b.duration_bound > targets.max_duration
    missed = [k for k in ("duration_ok", "jerk_ok") if ok[k] is False]
    others = [k for k, v in ok.items() if v is False and k not in ("duration_ok", "jerk_ok", "pass")]
    limited = {"duration_ok": duration_limited, "jerk_ok": jerk_limited}
    if ok["pass"]:
        failure = ""
    elif missed and not others and all(limited[k] for k in missed):
        failure = "beyond limit"
    else:
        failure = "control shortfall"
    return {
        "jerkBound": b.jerk_bound,
        "jerkBoundMeasured": bounds.jerk_bound(case, driveline, op, measured) if math.isfinite(measured) else 0.0,
        "durationBound": b.duration_bound,
        "jerkLimited": int(jerk_limited), "durationLimited": int(duration_limited),
        "failure": failure,
    }


def rows_of(cases: Sequence[ShiftCase], results: Sequence[dict], metric_names: list[str],
            targets: Targets, driveline: bounds.Driveline) -> list[dict]:
    rows = []
    for c, m in zip(cases, results):
        row: dict[str, Any] = {
            "shiftType": c.kind.value, "fromGear": c.from_gear, "toGear": c.to_gear,
            "load": c.load, "speedLevel": c.speed,
            "engineRpmBefore": round(m["engineRpm"], 1),
            "vehicleSpeedKmh": round(m["vehicleSpeed"] * 3.6, 2),
        }
        row.update({n: m[n] for n in metric_names})
        row["lastShiftDuration"] = duration_of(m) if m["completed"] else math.inf
        row["flareRpm"] = flare_rpm(m)
        row["locks"] = m["locks"]
        ok = checks(c, m, targets)
        row.update({k: ("" if v is None else int(v)) for k, v in ok.items()})
        row["cost"] = shift_cost(m, targets)
        row.update(bound_columns(c, m, driveline, targets, ok))
        rows.append(row)
    return rows


def write_csv(rows: list[dict], path: Path) -> None:
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def heat_maps(rows: list[dict], value: str, label: str, limit: float, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    kinds, speeds = list(ShiftKind), list(SPEED_LEVELS_RPM)
    loads = sorted({r["load"] for r in rows})
    finite = [r[value] for r in rows if math.isfinite(r[value])]
    vmax = max(2.0 * limit, max(finite, default=limit))
    fig, axes = plt.subplots(len(kinds), len(speeds), figsize=(4.2 * len(speeds), 3.2 * len(kinds)),
                             squeeze=False, constrained_layout=True)
    index = {(r["shiftType"], r["speedLevel"], r["fromGear"], r["toGear"], r["load"]): r for r in rows}
    image = None
    for i, kind in enumerate(kinds):
        pairs = pairs_of(kind)
        for j, speed in enumerate(speeds):
            ax = axes[i][j]
            grid = np.full((len(pairs), len(loads)), np.nan)
            for a, (g0, g1) in enumerate(pairs):
                for b, load in enumerate(loads):
                    r = index.get((kind.value, speed, g0, g1, load))
                    if r is None:
                        continue
                    grid[a, b] = min(r[value], vmax)
                    text = "timeout" if not r["completed"] else f"{r[value]:.2g}"
                    mark = "" if r["pass"] else "\n⊘" if r["failure"] == "beyond limit" else "\n✗"
                    ax.text(b, a, text + mark, ha="center", va="center",
                            fontsize=6, color="white" if grid[a, b] > 0.6 * vmax else "black")
            image = ax.imshow(grid, cmap="viridis", vmin=0.0, vmax=vmax, aspect="auto")
            ax.set_xticks(range(len(loads)), [f"{x:g}" for x in loads])
            ax.set_yticks(range(len(pairs)), [f"{a}→{b}" for a, b in pairs])
            ax.set_title(f"{kind.value}, {speed} ({SPEED_LEVELS_RPM[speed]:.0f} rpm)", fontsize=9)
            if i == len(kinds) - 1:
                ax.set_xlabel("load (fraction of full engine torque)")
    fig.colorbar(image, ax=axes, shrink=0.6, label=f"{label} (target {limit:g}; ✗ fails a target, ⊘ beyond the derived limit)")
    fig.suptitle(f"Shift map: {label}")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summarize(rows: list[dict], worst: int = 10) -> dict:
    n = len(rows)
    fails = {k: sum(1 for r in rows if r[k] == 0) for k in
             ["completed", "duration_ok", "locks_once", "no_tie_up", "flare_ok", "jerk_ok"]}

    def short(r: dict) -> dict:
        keys = ["shiftType", "fromGear", "toGear", "load", "speedLevel", "lastShiftDuration",
                "lastShiftPeakJerk", "flareRpm", "locks", "lastShiftTieUp", "pass", "cost",
                "jerkBound", "durationBound", "failure"]
        return {k: r[k] for k in keys}

    def split(target: str, flag: str) -> dict:
        failed = [r for r in rows if r[target] == 0]
        beyond = [r for r in failed if r[flag]]
        return {"failed": len(failed), "beyond_limit": len(beyond),
                "control_shortfall": len(failed) - len(beyond),
                "examples_beyond_limit": [short(r) for r in beyond[:5]]}

    margins = [(r["lastShiftPeakJerk"] / r["jerkBoundMeasured"], r) for r in rows
               if r["completed"] and r["jerkBoundMeasured"] > 0.0]
    tightest = min(margins, key=lambda x: x[0]) if margins else None
    part_rows = [r for r in rows if r["jerk_ok"] != ""]

    by_cost = sorted(rows, key=lambda r: -r["cost"])[:worst]
    part = [r for r in rows if r["jerk_ok"] != ""]
    return {
        "shifts": n,
        "passed": sum(1 for r in rows if r["pass"]),
        "failures_by_target": fails,
        "worst_by_cost": [short(r) for r in by_cost],
        "longest": short(max(rows, key=lambda r: r["lastShiftDuration"])),
        "largest_part_load_jerk": short(max(part, key=lambda r: r["lastShiftPeakJerk"])) if part else None,
        "largest_flare": short(max(rows, key=lambda r: r["flareRpm"])),
        "derived_limits": {
            "jerk": split("jerk_ok", "jerkLimited"),
            "duration": split("duration_ok", "durationLimited"),
            "failures": {"beyond_limit": sum(1 for r in rows if r["failure"] == "beyond limit"),
                         "control_shortfall": sum(1 for r in rows if r["failure"] == "control shortfall")},
            "largest_jerk_bound": short(max(rows, key=lambda r: r["jerkBound"])),
            "longest_part_load_duration_bound":
                short(max(part_rows, key=lambda r: r["durationBound"])) if part_rows else None,
            "smallest_measured_over_bound":
                {"ratio": tightest[0], **short(tightest[1])} if tightest else None,
        },
    }


def print_summary(s: dict) -> None:
    print(f"\n{s['passed']} of {s['shifts']} shifts meet every target; failures by target: "
          + ", ".join(f"{k} {v}" for k, v in s["failures_by_target"].items()))
    print("worst cases (by shift cost):")
    print(f"  {'shift':<34} {'dur s':>6} {'jerk':>7} {'flare':>6} {'locks':>5} {'tie':>3} {'cost':>7}")
    for r in s["worst_by_cost"]:
        name = f"{r['shiftType']} {r['fromGear']}->{r['toGear']} {r['load']:g} {r['speedLevel']}"
        d = r["lastShiftDuration"]
        print(f"  {name:<34} {('timeout' if not math.isfinite(d) else f'{d:.3f}'):>6} "
              f"{r['lastShiftPeakJerk']:7.1f} {r['flareRpm']:6.0f} {r['locks']:5d} "
              f"{int(r['lastShiftTieUp']):3d} {r['cost']:7.2f}")
    lim = s["derived_limits"]
    for target in ("jerk", "duration"):
        x = lim[target]
        print(f"{target} target missed by {x['failed']}: {x['beyond_limit']} beyond the derived limit, "
              f"{x['control_shortfall']} control shortfall")
        for r in x["examples_beyond_limit"]:
            print(f"  beyond the limit: {r['shiftType']} {r['fromGear']}->{r['toGear']} load {r['load']:g} "
                  f"{r['speedLevel']}: bound {r['jerkBound']:.1f} m/s^3 within 1.0 s, "
                  f"{r['durationBound']:.3f} s within the jerk target")
    r = lim["largest_jerk_bound"]
    print(f"largest derived jerk bound (within the duration target): {r['shiftType']} {r['fromGear']}->"
          f"{r['toGear']} load {r['load']:g} {r['speedLevel']}: {r['jerkBound']:.2f} m/s^3 "
          f"(measured {r['lastShiftPeakJerk']:.1f} m/s^3 in {r['lastShiftDuration']:.3f} s)")
    r = lim["longest_part_load_duration_bound"]
    if r:
        print(f"longest derived duration bound (within the jerk target, part load): {r['shiftType']} "
              f"{r['fromGear']}->{r['toGear']} load {r['load']:g} {r['speedLevel']}: "
              f"{r['durationBound']:.3f} s (measured {r['lastShiftDuration']:.3f} s)")
    r = lim["smallest_measured_over_bound"]
    if r:
        print(f"closest measured shift to its bound: {r['shiftType']} {r['fromGear']}->{r['toGear']} "
              f"load {r['load']:g} {r['speedLevel']}: peak jerk {r['ratio']:.2f} x the bound at its duration")
    for key, what in [("longest", "longest shift"), ("largest_part_load_jerk", "largest part-load jerk"),
                      ("largest_flare", "largest flare")]:
        r = s[key]
        if r:
            print(f"{what}: {r['shiftType']} {r['fromGear']}->{r['toGear']} load {r['load']:g} "
                  f"{r['speedLevel']}: {r['lastShiftDuration']:.3f} s, {r['lastShiftPeakJerk']:.1f} m/s^3, "
                  f"{r['flareRpm']:.0f} rpm")


def add_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--fmu", type=Path, default=DEFAULT_FMU, help="the HybridVehicle FMU")
    p.add_argument("--vehicle", type=Path, default=DEFAULT_VEHICLE,
                   help="vehicle (or calibration) file, drive-cycle format: its \"parameters\" are the start values")
    p.add_argument("--workers", type=int, default=2,
                   help="LocalCluster worker processes (0: no Dask, in this process)")
    p.add_argument("--scheduler", help="address of a running Dask scheduler instead of a LocalCluster")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="shiftcal shiftmap", description=__doc__.split("\n\n")[0])
    add_common(p)
    p.add_argument("--out", type=Path, default=ROOT / "out" / "shiftmap")
    a = p.parse_args(argv)
    if not a.fmu.is_file():
        raise SystemExit(f"{a.fmu} not found: build the FMUs first (cargo xtask dist --host)")
    a.out.mkdir(parents=True, exist_ok=True)
    parameters = load_parameters(a.vehicle)
    cases = shift_map_cases()
    names = [v.name for v in ModelInfo(a.fmu).metric_outputs()]
    t0 = time.perf_counter()
    results = simulate(cases, a.fmu, parameters, None, a.workers, a.scheduler, not a.no_progress)
    wall = time.perf_counter() - t0
    targets = Targets()
    driveline = bounds.Driveline.from_parameters(bounds.parameters_of(ModelInfo(a.fmu), parameters))
    rows = rows_of(cases, results, names, targets, driveline)
    write_csv(rows, a.out / "shiftmap.csv")
    heat_maps(rows, "lastShiftDuration", "shift duration s", targets.max_duration, a.out / "shiftmap.png")
    heat_maps(rows, "lastShiftPeakJerk", "peak jerk m/s³", targets.max_jerk, a.out / "shiftmap-jerk.png")
    s = summarize(rows)
    s.update(wall_seconds=round(wall, 2), fmu=str(a.fmu), vehicle=str(a.vehicle), loads=list(LOADS))
    (a.out / "summary.json").write_text(json.dumps(s, indent=1) + "\n")
    print_summary(s)
    print(f"\n{len(rows)} shifts in {wall:.1f} s; wrote {a.out / 'shiftmap.csv'}, "
          f"{a.out / 'shiftmap.png'}, {a.out / 'shiftmap-jerk.png'}, {a.out / 'summary.json'}")
    return 0
