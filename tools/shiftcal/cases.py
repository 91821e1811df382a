"""The cases of the shift map (issue 11, item 1) and of the calibration.

A case is one shift from a steady operating point of the HybridVehicle:

* **shift type** (:class:`ShiftKind`): power-on upshift, coast upshift, power-on downshift
  (kickdown), coast downshift;
* **gear pair**: every single-step pair 1-2 .. 5-6 and the skip shifts that swap one element,
  2-4, 3-5, 4-6 (up and down, so 6->4, 5->3, 4->2 as well);
* **load** ``0 .. 1``: power-on, the net engine torque as a fraction of the engine's full-load
  torque at that speed (at 0 the engine fires at zero net torque, see :mod:`shiftcal.rig`; the
  gearbox's torque reduction is taken off during the shift); coast, the engine in fuel cut and
  the motor-generator braking with ``load * T_full / z`` (``T_full`` the engine's full-load
  torque at that speed, ``z`` the input planetary set's ring over sun teeth, 2.39 on the
  default vehicle), within its torque and power limits. K0 is closed, so the set turns as one
  block and the gearbox input sees the MG's and the engine's drag torques added: at full coast
  load some 0.42 ``T_full`` plus the drag, not ``T_full`` (an MG of 240 N m and 42 kW could
  not brake with the engine's full-load torque at most of the map's speeds). At 0, fuel cut
  only: the input sees the engine's drag, a different operating point from power-on at 0;
* **speed level**: the engine speed in the *higher* gear of the pair (the lower engine speed),
  low 1200 rpm, medium 2000 rpm, high 3000 rpm, so that the other gear stays below the engine's
  speed limit for every pair (3000 rpm x the largest step 2->4, 1.85, is 5550 rpm).
"""

from __future__ import annotations

import enum
import itertools
from dataclasses import asdict, dataclass

SINGLE_STEP_UP = [(1, 2), (2, 3), (3, 4), (4, 5), (5, 6)]
#: Skip shifts that swap one element (Lepelletier: 2-4 releases B1 and applies C2 while C1
#: holds, 3-5 C1 -> C2 while C3 holds, 4-6 C1 -> B1 while C2 holds). The other skips swap two
#: elements and are not in the map.
SKIP_UP = [(2, 4), (3, 5), (4, 6)]
UP_PAIRS = SINGLE_STEP_UP + SKIP_UP
DOWN_PAIRS = [(b, a) for a, b in UP_PAIRS]

LOADS = (0.0, 0.25, 0.5, 0.75, 1.0)
SPEED_LEVELS_RPM = {"low": 1200.0, "medium": 2000.0, "high": 3000.0}

#: Loads at or below this count as "part load" for the jerk target (the issue: "at part load").
PART_LOAD_MAX = 0.75


class ShiftKind(str, enum.Enum):
    POWER_ON_UP = "power-on upshift"
    COAST_UP = "coast upshift"
    POWER_ON_DOWN = "power-on downshift"
    COAST_DOWN = "coast downshift"

    @property
    def upshift(self) -> bool:
        return self in (ShiftKind.POWER_ON_UP, ShiftKind.COAST_UP)

    @property
    def power_on(self) -> bool:
        return self in (ShiftKind.POWER_ON_UP, ShiftKind.POWER_ON_DOWN)

    @property
    def short(self) -> str:
        return {"power-on upshift": "on-up", "coast upshift": "coast-up",
                "power-on downshift": "on-down", "coast downshift": "coast-down"}[self.value]


@dataclass(frozen=True)
class ShiftCase:
    kind: ShiftKind
    from_gear: int
    to_gear: int
    load: float
    speed: str  # a key of SPEED_LEVELS_RPM

    def __post_init__(self) -> None:
        if self.kind.upshift != (self.to_gear > self.from_gear):
            raise ValueError(f"{self.kind.value} from {self.from_gear} to {self.to_gear}")
        if not 0.0 <= self.load <= 1.0:
            raise ValueError(f"load {self.load} outside 0 .. 1")
        if self.speed not in SPEED_LEVELS_RPM:
            raise ValueError(f"speed level {self.speed!r} not one of {list(SPEED_LEVELS_RPM)}")

    @property
    def higher_gear(self) -> int:
        return max(self.from_gear, self.to_gear)

    @property
    def engine_rpm_in_higher_gear(self) -> float:
        return SPEED_LEVELS_RPM[self.speed]

    @property
    def part_load(self) -> bool:
        return self.load <= PART_LOAD_MAX

    @property
    def key(self) -> str:
        return f"{self.kind.short} {self.from_gear}->{self.to_gear} load {self.load:g} {self.speed}"

    def as_dict(self) -> dict:
        d = asdict(self)
        d["kind"] = self.kind.value
        return d

    @staticmethod
    def from_dict(d: dict) -> "ShiftCase":
        return ShiftCase(ShiftKind(d["kind"]), int(d["from_gear"]), int(d["to_gear"]),
                         float(d["load"]), str(d["speed"]))


def pairs_of(kind: ShiftKind) -> list[tuple[int, int]]:
    return UP_PAIRS if kind.upshift else DOWN_PAIRS


def shift_map_cases(loads: tuple[float, ...] = LOADS,
                    speeds: tuple[str, ...] = tuple(SPEED_LEVELS_RPM)) -> list[ShiftCase]:
    """Every case of the map: 4 shift types x 8 gear pairs x loads x speeds."""
    return [ShiftCase(kind, a, b, load, speed)
            for kind in ShiftKind
            for (a, b) in pairs_of(kind)
            for load, speed in itertools.product(loads, speeds)]


#: The default operating points of the calibration: twelve, three of each shift type, over the
#: gear pairs, loads and speeds where the shift control is hardest (kickdowns at high load, the
#: one-element skips, light-load upshifts).
CALIBRATION_POINTS = [
    ShiftCase(ShiftKind.POWER_ON_UP, 1, 2, 0.5, "medium"),
    ShiftCase(ShiftKind.POWER_ON_UP, 2, 3, 1.0, "high"),
    ShiftCase(ShiftKind.POWER_ON_UP, 4, 5, 0.25, "low"),
    ShiftCase(ShiftKind.COAST_UP, 2, 3, 0.0, "medium"),
    ShiftCase(ShiftKind.COAST_UP, 3, 4, 0.25, "high"),
    ShiftCase(ShiftKind.COAST_UP, 3, 5, 0.0, "low"),
    ShiftCase(ShiftKind.POWER_ON_DOWN, 2, 1, 0.5, "low"),
    ShiftCase(ShiftKind.POWER_ON_DOWN, 3, 2, 0.75, "medium"),
    ShiftCase(ShiftKind.POWER_ON_DOWN, 6, 4, 1.0, "medium"),
    ShiftCase(ShiftKind.COAST_DOWN, 3, 2, 0.25, "low"),
    ShiftCase(ShiftKind.COAST_DOWN, 4, 3, 0.5, "medium"),
    ShiftCase(ShiftKind.COAST_DOWN, 5, 3, 0.0, "low"),
]


def load_cases(path: str) -> list[ShiftCase]:
    """``map``: every case of the map; else a JSON file holding a list of cases, each
    ``{"kind": "power-on downshift", "from_gear": 3, "to_gear": 2, "load": 0.5,
    "speed": "medium"}`` (kind: a :class:`ShiftKind` value; speed: low, medium or high)."""
    import json
    from pathlib import Path

    if path == "map":
        return shift_map_cases()
    data = json.loads(Path(path).read_text())
    if not isinstance(data, list) or not data:
        raise ValueError(f"{path}: expected a non-empty JSON list of cases")
    try:
        return [ShiftCase.from_dict(d) for d in data]
    except (KeyError, TypeError, ValueError) as e:
        raise ValueError(f"{path}: a case is not valid ({e}); {load_cases.__doc__}") from None
