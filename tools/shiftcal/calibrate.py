"""``python -m shiftcal calibrate``: a seeded calibration search of the shift control on Dask.

* **Search space** (:func:`search_space`): the HybridVehicle's tunable parameters that
  ``search.json`` selects by name (fill pulse, hold and detection pressure, torque-phase
  times, margins, end ramp, torque-reduction fraction, downshift slip fraction, and the
  closed-loop control's inertia-phase time, speed-controller gains and look-ahead, sync slip
  offset and pull torque), bounds from the modelDescription, narrowed by the file to the
  physically sensible band (the file's description says why).
* **Operating points**: :data:`shiftcal.cases.CALIBRATION_POINTS` (12, three per shift type),
  the first ``--points N`` of them, or a chosen set (``--cases FILE``, or ``--cases map``).
* **Objective**: :func:`shiftcal.objective.objective` (mean shift cost; its docstring defines
  it). ``--objectives 2`` searches the two-objective view instead (mean duration against mean
  peak jerk, or VDV with ``--comfort vdv``) with NSGA-II; the Pareto front of every evaluated
  calibration is plotted either way.
* **Optimizer**: optuna, TPE (multivariate) for one objective, NSGA-II for two, seeded. Trials
  are asked in batches, evaluated on Dask and told back in trial order, so a run with the same
  seed, batch size and FMU gives the same trials whatever the worker count or completion order.
  The start calibration (``--start``, default the vehicle file's values) is the first trial.
* **Outputs** in ``--out``: ``calibration.json`` (drive-cycle format: ``parameters`` are the
  vehicle file's with the calibrated values, so ``cargo xtask run --params`` takes it as it is;
  ``calibrated`` holds the searched values alone under HybridVehicle names and
  ``gearboxParameters`` the same under Gearbox names), ``before_after.md`` (the metrics table),
  ``trials.csv`` (every trial, ``paretoFront`` marking the non-dominated ones: with
  ``--objectives 2`` pick a trade-off there) and ``pareto.png``.
* ``--bench``: the benchmark of issue 11 (1,000 trials x 12 points = 12,000 shifts, in this
  process without Dask, then on a LocalCluster of 1 and of 2 workers): shifts per second per
  core and the speed-up from 1 to 2 workers, with the load average, in ``bench.json``.
"""

from __future__ import annotations

import argparse
import csv
import fnmatch
import json
import math
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from . import parallel
from .cases import CALIBRATION_POINTS, ShiftCase, load_cases
from .model import ModelInfo, to_gearbox_name
from .objective import Targets, checks, duration_of, flare_rpm, objective, pareto_front, shift_cost, two_objectives
from .shiftmap import ROOT, add_common, load_parameters

DEFAULT_SPACE = Path(__file__).resolve().parent / "search.json"
TRIALS_PER_TASK = 4


@dataclass(frozen=True)
class Dimension:
    name: str  # full HybridVehicle name
    low: float
    high: float
    start: float


def search_space(info: ModelInfo, config: Mapping[str, Any], start: Mapping[str, Any]) -> list[Dimension]:
    """The searched tunable parameters of ``info`` chosen by ``config`` (search.json)."""
    prefix = config.get("prefix", "gearbox.shift.")
    include = [p.lower() for p in config.get("include", ["*"])]
    exclude = [p.lower() for p in config.get("exclude", [])]
    bounds = config.get("bounds", {})
    tunables = {v.name: v for v in info.tunable_parameters()}
    for short in bounds:
        if prefix + short not in tunables:
            raise ValueError(f"search space: bounds for {prefix}{short}, which is not a tunable "
                             f"parameter of {info.model_name}")
    dims = []
    for name, v in tunables.items():
        if not name.startswith(prefix):
            continue
        short = name[len(prefix):].lower()
        if not any(fnmatch.fnmatchcase(short, p) for p in include):
            continue
        if any(fnmatch.fnmatchcase(short, p) for p in exclude):
            continue
        lo = v.min if v.min is not None else -math.inf
        hi = v.max if v.max is not None else math.inf
        if name[len(prefix):] in bounds:
            b_lo, b_hi = bounds[name[len(prefix):]]
            lo, hi = max(lo, float(b_lo)), min(hi, float(b_hi))
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            # A new parameter without a declared range: searched only once search.json bounds it.
            print(f"search space: {name} skipped: no finite bounds low < high ([{lo}, {hi}]); "
                  f"give them in the search configuration's \"bounds\"", file=sys.stderr)
            continue
        s = float(start.get(name, v.start))
        dims.append(Dimension(name, lo, hi, min(max(s, lo), hi)))
    if not dims:
        raise ValueError(f"search space: no tunable parameter of {info.model_name} matches")
    return dims


class Evaluator:
    """Evaluates calibrations (dicts name -> value) on the points, on Dask or in-process."""

    def __init__(self, fmu: Path, parameters: Mapping[str, Any], points: Sequence[ShiftCase],
                 workers: int, scheduler: str | None):
        self.points = list(points)
        self.parameters = dict(parameters)
        self.blob = parallel.FmuBlob.read(fmu)
        self.cases = [c.as_dict() for c in self.points]
        self.client = None if (workers == 0 and not scheduler) else parallel.connect(scheduler, workers)
        self.remote_blob = self.client.scatter(self.blob, broadcast=True) if self.client else self.blob

    def warm_up(self) -> None:
        """Loads the FMU and prepares the points on every worker (not timed in the search)."""
        if self.client is None:
            parallel.run_trials(self.blob, self.parameters, self.cases, [])
            return
        self.client.run(_warm, self.blob, self.parameters, self.cases)

    def __call__(self, trials: Sequence[Mapping[str, float]]) -> list[list[dict]]:
        if self.client is None:
            return parallel.run_trials(self.blob, self.parameters, self.cases, trials)
        futures = [self.client.submit(parallel.run_trials, self.remote_blob, self.parameters,
                                      self.cases, list(trials[i:i + TRIALS_PER_TASK]), pure=False)
                   for i in range(0, len(trials), TRIALS_PER_TASK)]
        return [r for f in futures for r in f.result()]

    def cpu_seconds(self) -> float:
        """CPU time used so far by the processes that simulate (the workers, or this one)."""
        if self.client is None:
            return _cpu_seconds()
        return sum(self.client.run(_cpu_seconds).values())

    def close(self) -> None:
        if self.client is not None:
            parallel.close(self.client)


def _cpu_seconds() -> float:
    t = os.times()
    return t.user + t.system


def _warm(blob: parallel.FmuBlob, parameters: Mapping[str, Any], cases: Sequence[dict]) -> None:
    rig = parallel._rig(blob, parameters)
    for c in cases:
        rig.prepare(ShiftCase.from_dict(c))


@dataclass
class SearchResult:
    dims: list[Dimension]
    trials: list[dict[str, float]]
    results: list[list[dict]]
    values: list[tuple[float, ...]]
    best: int
    wall: float


def search(evaluate: Callable[[Sequence[Mapping[str, float]]], list[list[dict]]],
           dims: list[Dimension], n_trials: int, seed: int, batch: int, objectives: int = 1,
           comfort: str = "jerk", targets: Targets = Targets(), progress: bool = True,
           method: str = "cmaes", sigma0: float = 0.03) -> SearchResult:
    """The seeded search (module docstring). Trial 0 is the start calibration.

    ``method`` (one objective): ``cmaes``, CMA-ES (the ``cmaes`` package, by optuna's authors)
    started at the start calibration with step ``sigma0`` in bounds scaled to 0 .. 1: a local
    search, for improving a calibration that is already near a good one (the default step, 3 %
    of each range, suits the tuned default calibration: from it, 200 trials over the 12 default
    points found nothing better at 15 % and 1.751 -> 1.529 at 3 %; a poor start wants a larger
    step); ``tpe``, optuna's
    multivariate TPE over the whole box. Two objectives always use optuna's NSGA-II."""
    from tqdm import tqdm

    trials: list[dict[str, float]] = []
    results: list[list[dict]] = []
    values: list[tuple[float, ...]] = []
    bar = tqdm(total=n_trials, unit="trial", disable=not progress, file=sys.stderr)
    t0 = time.perf_counter()
    best = math.inf

    def record(params: list[dict[str, float]], rs: list[list[dict]]) -> list[tuple[float, ...]]:
        nonlocal best
        out = []
        for p, r in zip(params, rs):
            v = (objective(r, targets), *two_objectives(r, comfort))
            trials.append(p)
            results.append(r)
            values.append(v)
            out.append(v)
            best = min(best, v[0])
        bar.update(len(params))
        bar.set_postfix(best=f"{best:.3g}")
        return out

    start = {d.name: d.start for d in dims}
    if objectives == 1 and method == "cmaes":
        import numpy as np
        from cmaes import CMA

        lo = np.array([d.low for d in dims])
        span = np.array([d.high - d.low for d in dims])
        x0 = (np.array([d.start for d in dims]) - lo) / span
        es = CMA(mean=x0, sigma=sigma0, bounds=np.array([[0.0, 1.0]] * len(dims)), seed=seed,
                 population_size=max(batch, 4))
        to_params = lambda x: {d.name: float(lo[k] + span[k] * x[k]) for k, d in enumerate(dims)}  # noqa: E731
        first = True
        while len(trials) < n_trials:
            # Exactly n_trials: a last, partial generation is evaluated but not told.
            n = min(es.population_size, n_trials - len(trials) - (1 if first else 0))
            xs = [es.ask() for _ in range(es.population_size)]
            params = ([start] if first else []) + [to_params(x) for x in xs[:n]]
            vs = record(params, evaluate(params))
            if n == es.population_size:
                es.tell([(x, v[0]) for x, v in zip(xs, vs[1:] if first else vs)])
            first = False
    else:
        import optuna

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        if objectives == 1:
            sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True, constant_liar=True,
                                                 n_startup_trials=min(2 * batch, max(10, n_trials // 10)))
            study = optuna.create_study(direction="minimize", sampler=sampler)
        else:
            sampler = optuna.samplers.NSGAIISampler(seed=seed, population_size=max(batch, 8))
            study = optuna.create_study(directions=["minimize", "minimize"], sampler=sampler)
        study.enqueue_trial(start)
        while len(trials) < n_trials:
            asked = [study.ask() for _ in range(min(batch, n_trials - len(trials)))]
            params = [{d.name: t.suggest_float(d.name, d.low, d.high) for d in dims} for t in asked]
            for t, v in zip(asked, record(params, evaluate(params))):
                study.tell(t, v[0] if objectives == 1 else list(v[1:]))
    bar.close()
    wall = time.perf_counter() - t0
    i_best = min(range(len(values)), key=lambda i: values[i][0])
    return SearchResult(dims, trials, results, values, i_best, wall)


# ----------------------------------------------------------------------------------------------
# outputs


def calibration_document(values: Mapping[str, float], base_file: Path, base: Mapping[str, Any],
                         info: ModelInfo, before: float, after: float) -> dict:
    """The calibration JSON (module docstring). Every value is checked against its range."""
    for n, x in values.items():
        info.check_parameter_value(n, x)
    base_doc = json.loads(Path(base_file).read_text())
    doc = {
        "description": "Shift calibration from `cargo xtask calibrate` (tools/shiftcal). "
                       "`parameters`: the base vehicle file's with the calibrated values (the "
                       "drive-cycle runner's --params format); `calibrated`: the searched "
                       "values alone (HybridVehicle names); `gearboxParameters`: the same for "
                       "the Gearbox FMU (gearbox.shift.X -> shift.X).",
        "base": str(base_file),
        "objective": {"start": before, "calibrated": after,
                      "definition": "mean shift cost, tools/shiftcal/objective.py"},
        "calibrated": dict(values),
        "gearboxParameters": {to_gearbox_name(n): x for n, x in values.items()},
        "parameters": {**base, **values},
    }
    if "controllerParameters" in base_doc:
        doc["controllerParameters"] = base_doc["controllerParameters"]
    return doc


def before_after_table(points: Sequence[ShiftCase], before: list[dict], after: list[dict],
                       targets: Targets) -> str:
    lines = ["| shift | duration s | peak jerk m/s³ | VDV m/s^1.75 | flare rpm | locks | tie-up | pass | cost |",
             "|---|---|---|---|---|---|---|---|---|"]

    def pair(f: Callable[[dict], Any], fmt: str) -> Callable[[dict, dict], str]:
        return lambda b, a: f"{format(f(b), fmt)} → {format(f(a), fmt)}"

    cols = [pair(duration_of, ".3f"), pair(lambda m: m["lastShiftPeakJerk"], ".1f"),
            pair(lambda m: m["lastShiftVdv"], ".3f"), pair(flare_rpm, ".0f"),
            pair(lambda m: m["locks"], "d"), pair(lambda m: int(bool(m["lastShiftTieUp"])), "d")]
    for c, b, a in zip(points, before, after):
        p = lambda m: "yes" if checks(c, m, targets)["pass"] else "no"  # noqa: E731
        lines.append(f"| {c.key} | " + " | ".join(col(b, a) for col in cols)
                     + f" | {p(b)} → {p(a)} | {shift_cost(b, targets):.2f} → {shift_cost(a, targets):.2f} |")
    lines.append(f"| **objective (mean cost)** | | | | | | | | **{objective(before, targets):.3f} → "
                 f"{objective(after, targets):.3f}** |")
    return "\n".join(lines) + "\n"


def pareto_plot(result: SearchResult, comfort: str, path: Path) -> list[int]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pts = [two_objectives(r, comfort) for r in result.results]
    front = pareto_front(pts)
    fig, ax = plt.subplots(figsize=(7, 5), constrained_layout=True)
    ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=8, c="0.7", label="evaluated calibrations")
    ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "o-", ms=4, color="C0",
            label="Pareto front")
    ax.plot(*pts[0], "s", color="C3", ms=9, label="start calibration")
    ax.plot(*pts[result.best], "*", color="C2", ms=14, label="best objective")
    # The front and its neighbourhood, not the far outliers of the first generations.
    top = max(pts[i][1] for i in front)
    ax.set_ylim(0.0, min(max(p[1] for p in pts), 3.0 * top) * 1.05)
    ax.set_xlabel("mean shift duration s")
    ax.set_ylabel("mean peak jerk m/s³" if comfort == "jerk" else "mean VDV m/s^1.75")
    ax.set_title(f"Shift time against {comfort}: {len(pts)} calibrations, {len(front)} on the front")
    ax.legend()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return front


def write_trials(result: SearchResult, path: Path, comfort: str, front: Sequence[int]) -> None:
    """Every trial: objective, the two-objective view, on the Pareto front (1/0), values."""
    on_front = set(front)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["trial", "objective", "meanDuration", f"mean_{comfort}", "paretoFront",
                    *[d.name for d in result.dims]])
        for i, (p, r) in enumerate(zip(result.trials, result.results)):
            w.writerow([i, f"{objective(r):.6g}", *[f"{x:.6g}" for x in two_objectives(r, comfort)],
                        int(i in on_front), *[f"{p[d.name]:.6g}" for d in result.dims]])


# ----------------------------------------------------------------------------------------------
# commands


def load_start(path: Path | None, base: Mapping[str, Any]) -> dict[str, Any]:
    """Start values: the vehicle file's, overridden by a start calibration's ``calibrated`` (or
    ``parameters``) object."""
    start = dict(base)
    if path is not None:
        doc = json.loads(Path(path).read_text())
        start.update(doc.get("calibrated", doc.get("parameters", {})))
    return start


def run_bench(args: argparse.Namespace, parameters: dict[str, Any], dims: list[Dimension]) -> int:
    points = CALIBRATION_POINTS[:12]
    n_trials = args.trials if args.trials_given else 1000
    load_before = os.getloadavg()
    report: dict[str, Any] = {"trials": n_trials, "points": len(points), "shifts": n_trials * len(points),
                              "batch": args.batch, "cpu_count": os.cpu_count(),
                              "loadavg_before": load_before, "runs": []}
    # 0: the same search in this process without Dask (the simulation's own speed). With
    # --repeat R the three configurations alternate R times and the fastest of each counts (the
    # machine may be shared: the others' load only ever slows a run down).
    for workers in [w for _ in range(args.repeat) for w in (0, 1, 2)]:
        t0 = time.perf_counter()
        ev = Evaluator(args.fmu, parameters, points, workers, None)  # never --scheduler: a LocalCluster
        ev.warm_up()
        setup = time.perf_counter() - t0
        try:
            cpu0, client0 = ev.cpu_seconds(), time.process_time()
            res = search(ev, dims, n_trials, args.seed, args.batch, progress=not args.no_progress,
                         method=args.method, sigma0=args.sigma)
            cpu, client_cpu = ev.cpu_seconds() - cpu0, time.process_time() - client0
        finally:
            ev.close()
        total = time.perf_counter() - t0
        shifts = n_trials * len(points)
        run = {"workers": workers, "setup_s": round(setup, 2), "search_s": round(res.wall, 2),
               "total_s": round(total, 2), "shifts_per_s": round(shifts / res.wall, 1),
               "shifts_per_s_per_core": round(shifts / res.wall / max(workers, 1), 1),
               # Independent of what else runs on the machine: shifts per CPU second of the
               # simulating processes, and the CPU time of this (the optimizer's) process.
               "simulating_cpu_s": round(cpu, 2), "shifts_per_cpu_s": round(shifts / cpu, 1),
               "optimizer_process_cpu_s": round(client_cpu, 2),
               "best_objective": values_best(res)}
        run["loadavg_1min"] = round(os.getloadavg()[0], 2)
        report["runs"].append(run)
        who = "in-process, no Dask" if workers == 0 else f"LocalCluster of {workers} worker(s)"
        print(f"{who}: {shifts} shifts, search {res.wall:.1f} s (+{setup:.1f} s cluster "
              f"start and warm-up), {run['shifts_per_s']} shifts/s, {run['shifts_per_s_per_core']} "
              f"shifts/s per core ({run['shifts_per_cpu_s']} per CPU second of the simulating "
              f"processes; optimizer process {client_cpu:.1f} s CPU), best objective "
              f"{run['best_objective']:.4g}")
    fastest = {w: min((r for r in report["runs"] if r["workers"] == w), key=lambda r: r["search_s"])
               for w in (0, 1, 2)}
    report["fastest"] = fastest
    r1, r2 = fastest[1], fastest[2]
    report["speedup_1_to_2"] = round(r1["search_s"] / r2["search_s"], 2)
    if args.repeat > 1:
        for w, r in fastest.items():
            print(f"fastest with {w} worker(s): search {r['search_s']} s, {r['shifts_per_s_per_core']} "
                  f"shifts/s per core")
    report["loadavg_after"] = os.getloadavg()
    print(f"speed-up 1 -> 2 workers: {report['speedup_1_to_2']}x; load average before "
          f"{load_before[0]:.2f}, after {report['loadavg_after'][0]:.2f} ({os.cpu_count()} cores)")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench.json").write_text(json.dumps(report, indent=1) + "\n")
    print(f"wrote {args.out / 'bench.json'}")
    return 0


def values_best(res: SearchResult) -> float:
    return res.values[res.best][0]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="shiftcal calibrate", description=__doc__.split("\n\n")[0])
    add_common(p)
    p.add_argument("--trials", type=int, help="calibrations to evaluate (default 200; --bench 1000)")
    p.add_argument("--points", type=int, default=len(CALIBRATION_POINTS),
                   help=f"use the first N of the {len(CALIBRATION_POINTS)} calibration points")
    p.add_argument("--cases", help="the operating points instead: a JSON list of cases, or `map` "
                                   "for all 480 (shiftcal.cases.load_cases)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--batch", type=int, default=32, help="trials asked per optimizer round")
    p.add_argument("--objectives", type=int, choices=(1, 2), default=1)
    p.add_argument("--method", choices=("cmaes", "tpe"), default="cmaes",
                   help="one-objective optimizer: CMA-ES from the start calibration, or TPE")
    p.add_argument("--sigma", type=float, default=0.03,
                   help="CMA-ES initial step, as a fraction of each parameter's bounds (0.03 "
                        "refines a tuned calibration; about 0.15 for a poor start)")
    p.add_argument("--comfort", choices=("jerk", "vdv"), default="jerk")
    p.add_argument("--space", type=Path, default=DEFAULT_SPACE, help="search configuration")
    p.add_argument("--start", type=Path, help="start calibration JSON (default: the vehicle file's values)")
    p.add_argument("--out", type=Path, default=ROOT / "out" / "calibrate")
    p.add_argument("--bench", action="store_true", help="the search benchmark (1 and 2 workers)")
    p.add_argument("--repeat", type=int, default=1, help="--bench: alternate the runs this often")
    a = p.parse_args(argv)
    a.trials_given = a.trials is not None
    a.trials = a.trials if a.trials is not None else 200
    if not a.fmu.is_file():
        raise SystemExit(f"{a.fmu} not found: build the FMUs first (cargo xtask dist --host)")
    if not 1 <= a.points <= len(CALIBRATION_POINTS) or a.trials < 1 or a.batch < 1:
        raise SystemExit("--points, --trials and --batch must be positive (points at most "
                         f"{len(CALIBRATION_POINTS)})")
    base = load_parameters(a.vehicle)
    info = ModelInfo(a.fmu)
    start = load_start(a.start, base)
    dims = search_space(info, json.loads(a.space.read_text()), start)
    # The rig's start values: the vehicle file with the start calibration.
    parameters = {**base, **{d.name: d.start for d in dims}}
    if a.bench:
        return run_bench(a, parameters, dims)

    try:
        points = load_cases(a.cases) if a.cases else CALIBRATION_POINTS[:a.points]
    except (OSError, ValueError) as e:
        raise SystemExit(f"--cases: {e}") from None
    print(f"searching {len(dims)} parameters over {len(points)} operating points, {a.trials} trials, "
          f"seed {a.seed}, " + (f"scheduler {a.scheduler}" if a.scheduler else f"LocalCluster of {a.workers}"))
    for d in dims:
        print(f"  {d.name:<40} [{d.low:g}, {d.high:g}]  start {d.start:g}")
    ev = Evaluator(a.fmu, parameters, points, a.workers, a.scheduler)
    try:
        res = search(ev, dims, a.trials, a.seed, a.batch, a.objectives, a.comfort,
                     progress=not a.no_progress, method=a.method, sigma0=a.sigma)
    finally:
        ev.close()
    targets = Targets()
    before, after = res.results[0], res.results[res.best]
    a.out.mkdir(parents=True, exist_ok=True)
    doc = calibration_document(res.trials[res.best], a.vehicle, base, info,
                               objective(before, targets), objective(after, targets))
    (a.out / "calibration.json").write_text(json.dumps(doc, indent=1) + "\n")
    table = before_after_table(points, before, after, targets)
    (a.out / "before_after.md").write_text(table)
    front = pareto_plot(res, a.comfort, a.out / "pareto.png")
    write_trials(res, a.out / "trials.csv", a.comfort, front)
    print()
    print(table)
    print("calibrated values:")
    for d in dims:
        print(f"  {d.name:<40} {d.start:10.4g} -> {res.trials[res.best][d.name]:10.4g}")
    print(f"\n{a.trials} trials ({a.trials * len(points)} shifts) in {res.wall:.1f} s; objective "
          f"{objective(before, targets):.4g} -> {objective(after, targets):.4g}; {len(front)} "
          f"calibrations on the Pareto front")
    print(f"wrote {a.out / 'calibration.json'}, {a.out / 'before_after.md'}, {a.out / 'trials.csv'}, "
          f"{a.out / 'pareto.png'}")
    return 0
