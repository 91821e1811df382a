"""Targets, pass/fail and the calibration objective.

Targets (issue 11, item 1; defaults that a calibration may trade):

* the shift completes within ``max_duration`` = 1.0 s of the demand (``lastShiftDuration``);
* the oncoming gear locks once (the rig's ``locks``);
* no tie-up (``lastShiftTieUp``);
* flare at most ``max_flare_rpm`` = 200 rpm (``lastShiftFlare``, rad/s in the FMU);
* peak longitudinal jerk at most ``max_jerk`` = 10 m/s^3 (``lastShiftPeakJerk``) at part load
  (load <= cases.PART_LOAD_MAX; at full load the jerk is reported, not judged).

The objective of a calibration is the mean, over the operating points, of the shift cost

    cost = (d / d_max)^2 + (j / j_max)^2 + (f / f_max)^2
           + P * (tie-up) + P * (locks != 1) + P * (not completed)

with d the shift duration, j the peak jerk, f the flare (the targets above as scales, so each
term is 1 at its target) and the penalty ``P`` = 10 for every hard failure. A shift that does
not complete within the rig's timeout counts with d = the timeout. The squares make a shift at
twice a target cost four times one at the target, so the search spends its effort on the worst
points. The two-objective view keeps the mean duration and the mean peak jerk (or VDV) apart.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterable, Mapping

from .cases import ShiftCase
from .rig import RPM, SHIFT_TIMEOUT

PENALTY = 10.0


@dataclass(frozen=True)
class Targets:
    max_duration: float = 1.0  # s
    max_flare_rpm: float = 200.0  # rpm
    max_jerk: float = 10.0  # m/s^3, at part load


def duration_of(m: Mapping[str, Any]) -> float:
    d = float(m["lastShiftDuration"])
    return SHIFT_TIMEOUT if not m["completed"] or not math.isfinite(d) else d


def flare_rpm(m: Mapping[str, Any]) -> float:
    return float(m["lastShiftFlare"]) * RPM


def checks(case: ShiftCase, m: Mapping[str, Any], targets: Targets = Targets()) -> dict[str, bool | None]:
    """Each target met (True), missed (False) or not judged (None), and ``pass``."""
    c: dict[str, bool | None] = {
        "completed": bool(m["completed"]),
        "duration_ok": bool(m["completed"]) and duration_of(m) <= targets.max_duration,
        "locks_once": int(m["locks"]) == 1,
        "no_tie_up": not bool(m["lastShiftTieUp"]),
        "flare_ok": flare_rpm(m) <= targets.max_flare_rpm,
        "jerk_ok": (float(m["lastShiftPeakJerk"]) <= targets.max_jerk) if case.part_load else None,
    }
    c["pass"] = all(v is not False for v in c.values())
    return c


def shift_cost(m: Mapping[str, Any], targets: Targets = Targets()) -> float:
    """The cost of one shift (module docstring)."""
    cost = ((duration_of(m) / targets.max_duration) ** 2
            + (float(m["lastShiftPeakJerk"]) / targets.max_jerk) ** 2
            + (flare_rpm(m) / targets.max_flare_rpm) ** 2)
    cost += PENALTY * (bool(m["lastShiftTieUp"]) + (int(m["locks"]) != 1) + (not m["completed"]))
    return cost


def objective(results: Iterable[Mapping[str, Any]], targets: Targets = Targets()) -> float:
    """Mean shift cost over the operating points."""
    costs = [shift_cost(m, targets) for m in results]
    if not costs:
        raise ValueError("no shifts to judge")
    return sum(costs) / len(costs)


def two_objectives(results: Iterable[Mapping[str, Any]], comfort: str = "jerk") -> tuple[float, float]:
    """(mean shift duration s, mean peak jerk m/s^3 or mean VDV m/s^1.75), the Pareto view."""
    rs = list(results)
    key = {"jerk": "lastShiftPeakJerk", "vdv": "lastShiftVdv"}[comfort]
    return (sum(duration_of(m) for m in rs) / len(rs), sum(float(m[key]) for m in rs) / len(rs))


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the non-dominated points (both coordinates minimized), by the first one."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front
