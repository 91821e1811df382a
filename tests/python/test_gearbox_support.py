"""Shared fixtures and the co-simulation loop of the Gearbox tests (test_gearbox_*.py).

This module holds no physics test of the FMU; its only tests check the closed forms it
provides against the report's ratio table, so that the other files can trust them.

* Fixtures `gearbox_fmu`, `gearbox_md`, `gearbox_unzipdir`, `make_gearbox` (like the Clutch
  ones in conftest.py; every instance made is freed at teardown). The test files import them
  by name (`from test_gearbox_support import gearbox_md, make_gearbox, ...`), which makes
  pytest see them as fixtures of that module.
* Closed-form ratios of spec section 4 for any tooth counts, the element table, the report's
  ratios.
* `Drivetrain`: the co-simulation loop used by the shift tests: an engine (inertia Je, torque
  Te(t), optionally minus the gearbox's torqueReductionRequest) on the input port and either a
  fixed output port speed or a vehicle (inertia Jv reflected to the gearbox output, road load
  a + b w + c w^2) on the output port. Both are integrated in the test with explicit Euler at
  the communication step from the torques the gearbox reports at the end of each step; their
  speeds are the port inputs of the next step. Every output is recorded at every point.

Sign conventions (modelDescription): inputTorque is the torque the gearbox applies to the
engine-side shaft (negative while the engine drives), outputTorque the torque it applies to
the output shaft (positive drives forward). So the engine obeys Je dwe/dt = Te + inputTorque
and the vehicle Jv dwv/dt = outputTorque - road load.
"""

from __future__ import annotations

import math
from ctypes import c_double, c_int, c_uint
from typing import Callable

import numpy as np
import pytest

from fmpy.fmi1 import FMICallException

from conftest import FmuInstance, instance_factory, model_fixtures, raw_call

# --------------------------------------------------------------------------------------------
# Fixtures


gearbox_fmu, gearbox_md, gearbox_unzipdir = model_fixtures("Gearbox", "gearbox")


@pytest.fixture
def make_gearbox(gearbox_unzipdir, gearbox_md):
    """Factory: make_gearbox(name='gearbox', logging_on=False, values=None, init=True,
    categories=None). Logging is off by default: with loggingOn every FMI call is logged
    (logCalls), which costs time in long loops. Every instance made is freed at teardown."""
    yield from instance_factory(gearbox_unzipdir, gearbox_md, "gearbox", logging_on=False)


# --------------------------------------------------------------------------------------------
# Gear train: closed forms (spec section 4)

ELEMENTS = ["C1", "C2", "C3", "B1", "B2"]

#: Engaged elements per gear (spec section 4 table); -1 is reverse.
GEAR_ELEMENTS = {
    1: {"C2", "B2"},
    2: {"C2", "B1"},
    3: {"C2", "C3"},
    4: {"C1", "C2"},
    5: {"C1", "C3"},
    6: {"C1", "B1"},
    -1: {"C3", "B2"},
}
LOCK_ELEMENTS = {"C1", "C2", "C3"}

#: The report's ratio table.
REPORT_RATIOS = {1: 3.53, 2: 2.14, 3: 1.48, 4: 1.16, 5: 0.87, 6: 0.68, -1: -3.09}

DEFAULT_TEETH = dict(pgs1_sun=29, pgs1_ring=61, small_sun=28, large_sun=32, ring=67)

GEARS = [1, 2, 3, 4, 5, 6, -1]


def closed_form_ratio(gear: int, pgs1_sun=29, pgs1_ring=61, small_sun=28, large_sun=32, ring=67) -> float:
    """Input speed / output speed of `gear` (spec section 4 closed forms)."""
    i0 = 1.0 + pgs1_sun / pgs1_ring
    R, Ss, Sl = float(ring), float(small_sun), float(large_sun)
    return {
        1: i0 * R / Ss,
        2: i0 * (1 + Sl / Ss) / (1 + Sl / R),
        3: i0,
        4: 1 / (1 - (Ss / R) * (1 - 1 / i0)),
        5: 1 / (1 + (Sl / R) * (1 - 1 / i0)),
        6: 1 / (1 + Sl / R),
        -1: -i0 * R / Sl,
    }[gear]


def gear_name(g: int) -> str:
    return "R" if g == -1 else ("N" if g == 0 else str(g))


LOSSLESS = {
    "pgs1.meshEfficiency": 1.0,
    "ravigneaux.meshEfficiency": 1.0,
    **{f"{e}.dragCoefficient": 0.0 for e in ELEMENTS},
}


def rel_err(actual, expected):
    return abs(actual - expected) / abs(expected)


# --------------------------------------------------------------------------------------------
# The co-simulation loop


H = 1e-3  # communication step = the default maxInternalStep

#: Defaults of the load case of the shift tests (the /tmp/gb/run.py loop of the brief):
#: engine 0.25 kg m2 at 150 N m, vehicle 150 kg m2 reflected to the gearbox output, road load
#: 0.02 w^2 N m (w in rad/s at the gearbox output).
JE, TE = 0.25, 150.0
JV = 150.0
ROAD_C = 0.02


class Drivetrain:
    """Engine + gearbox + vehicle (or fixed output speed), stepped at the communication step h.

    `engine_torque(t)`: engine torque over time (constant `Te` by default); with
    `use_reduction` the engine delivers Te - torqueReductionRequest (read at the previous
    communication point), as an engine controller would. `output_speed_fixed`: if not None,
    the output port is driven at this constant speed (a dynamometer) instead of the vehicle;
    `input_speed_fixed` likewise for the input port. `vehicle_torque`: a constant external torque
    on the vehicle (positive forward, e.g. a slope or a push), besides the road load (which is
    a + b w + c w|w| with the sign of w, zero at standstill).
    """

    def __init__(
        self,
        inst: FmuInstance,
        we0: float,
        wv0: float,
        Je: float = JE,
        Te: float = TE,
        Jv: float = JV,
        road: tuple[float, float, float] = (0.0, 0.0, ROAD_C),
        output_speed_fixed: float | None = None,
        input_speed_fixed: float | None = None,
        vehicle_torque: float = 0.0,
        engine_torque: Callable[[float], float] | None = None,
        use_reduction: bool = True,
        h: float = H,
    ):
        self.inst = inst
        self.fmu = inst.fmu
        self.comp = inst.component
        self.h = h
        self.Je, self.Jv = Je, Jv
        self.Te = Te
        self.engine_torque = engine_torque or (lambda t: self.Te)
        self.use_reduction = use_reduction
        self.road = road
        self.fixed = output_speed_fixed
        self.fixed_in = input_speed_fixed
        self.vehicle_torque = vehicle_torque
        self.we = we0 if input_speed_fixed is None else input_speed_fixed
        self.wv = wv0 if output_speed_fixed is None else output_speed_fixed
        self.k = 0
        vr = inst.vr
        md_vars = inst.vars
        self.real_names = [v.name for v in inst.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.int_names = [v.name for v in inst.md.modelVariables if v.causality == "output" and v.type == "Integer"]
        self.bool_names = [v.name for v in inst.md.modelVariables if v.causality == "output" and v.type == "Boolean"]
        assert all(md_vars[n].type == "Real" for n in self.real_names)
        self._rvr = (c_uint * len(self.real_names))(*[vr[n] for n in self.real_names])
        self._rval = (c_double * len(self.real_names))()
        self._ivr = (c_uint * len(self.int_names))(*[vr[n] for n in self.int_names])
        self._ival = (c_int * len(self.int_names))()
        self._bvr = (c_uint * len(self.bool_names))(*[vr[n] for n in self.bool_names])
        self._bval = (c_int * len(self.bool_names))()
        self._speed_vr = (c_uint * 2)(vr["inputSpeed"], vr["outputSpeed"])
        self._speed_val = (c_double * 2)()
        self._i_in_torque = self.real_names.index("inputTorque")
        self._i_out_torque = self.real_names.index("outputTorque")
        self._i_red = self.real_names.index("torqueReductionRequest")
        self.rec: dict[str, list] = {n: [] for n in ["time", "we", "wv", "Te_applied"] + self.real_names
                                     + self.int_names + self.bool_names}
        self.last: dict = {}
        self._read()
        self._record(self.engine_torque(0.0))

    # ---------------------------------------------------------------------------------------

    def t(self) -> float:
        return self.k * self.h

    def _read(self) -> None:
        f, c = self.fmu, self.comp
        for name, vrs, vals, n in [
            ("fmi2GetReal", self._rvr, self._rval, len(self.real_names)),
            ("fmi2GetInteger", self._ivr, self._ival, len(self.int_names)),
            ("fmi2GetBoolean", self._bvr, self._bval, len(self.bool_names)),
        ]:
            st = raw_call(f, name, c, vrs, n, vals)
            if st > 1:
                raise FMICallException(name, st)

    def _record(self, te_applied: float) -> None:
        rec = self.rec
        rec["time"].append(self.t())
        rec["we"].append(self.we)
        rec["wv"].append(self.wv)
        rec["Te_applied"].append(te_applied)
        last = {}
        for n, v in zip(self.real_names, self._rval):
            rec[n].append(v)
            last[n] = v
        for n, v in zip(self.int_names, self._ival):
            rec[n].append(v)
            last[n] = v
        for n, v in zip(self.bool_names, self._bval):
            rec[n].append(v != 0)
            last[n] = v != 0
        self.last = last

    def step(self, values: dict | None = None) -> None:
        """One communication step: set the port speeds (and `values`), doStep, read the
        outputs, integrate engine and vehicle with the torques at the end of the step."""
        t = self.t()
        if values:
            self.inst.set_values(values)
        self._speed_val[0] = self.we
        self._speed_val[1] = self.wv
        st = raw_call(self.fmu, "fmi2SetReal", self.comp, self._speed_vr, 2, self._speed_val)
        if st > 1:
            raise FMICallException("fmi2SetReal", st)
        red_before = self.last.get("torqueReductionRequest", 0.0) if self.use_reduction else 0.0
        st = raw_call(self.fmu, "fmi2DoStep", self.comp, t, self.h, 1)
        if st > 1:
            raise FMICallException("fmi2DoStep", st)
        self.k += 1
        self._read()
        t_in = self._rval[self._i_in_torque]
        t_out = self._rval[self._i_out_torque]
        te = self.engine_torque(t) - red_before
        if self.fixed_in is None:
            self.we += self.h * (te + t_in) / self.Je
        if self.fixed is None:
            a, b, c = self.road
            w = self.wv
            load = math.copysign(a, w) + b * w + c * w * abs(w) if w != 0 else 0.0
            self.wv += self.h * (t_out - load + self.vehicle_torque) / self.Jv
        self._record(te)

    def run(self, duration: float, schedule: dict[int, dict] | None = None,
            on_step: Callable[["Drivetrain"], None] | None = None) -> None:
        """`duration` seconds; `schedule` maps a communication step index (absolute, k) to
        input values set before that step."""
        n = int(round(duration / self.h))
        for _ in range(n):
            vals = schedule.get(self.k) if schedule else None
            if on_step is not None:
                on_step(self)
            self.step(vals)

    def result(self) -> dict[str, np.ndarray]:
        return {k: np.array(v) for k, v in self.rec.items()}


def start_drivetrain(make_gearbox, gear: int, we0: float, wv0: float | None = None,
                     values: dict | None = None, name: str = "gearbox", logging_on: bool = False,
                     categories: list[str] | None = None, **kw) -> Drivetrain:
    """A gearbox initialised in `gear` with the port speeds consistent with it (wv0 defaults to
    we0 / ratio), and the drivetrain around it."""
    if wv0 is None:
        wv0 = we0 / closed_form_ratio(gear)
    w_in = kw.get("input_speed_fixed") if kw.get("input_speed_fixed") is not None else we0
    w_out = kw.get("output_speed_fixed") if kw.get("output_speed_fixed") is not None else wv0
    vals = {"gearDemand": gear, "inputSpeed": w_in, "outputSpeed": w_out}
    vals.update(values or {})
    inst = make_gearbox(name, logging_on=logging_on, values=vals, categories=categories)
    return Drivetrain(inst, we0, wv0, **kw)


# --------------------------------------------------------------------------------------------
# Self-checks of the closed forms


@pytest.mark.parametrize("gear", GEARS, ids=gear_name)
def test_closed_forms_reproduce_report_table(gear):
    """Sun 29 / ring 61 with the Ravigneaux 28/32/67 reproduces every report ratio within
    0.5 % (spec section 4): the closed forms used as references here are the spec's."""
    r = closed_form_ratio(gear)
    assert rel_err(r, REPORT_RATIOS[gear]) < 5e-3, (
        f"gear {gear_name(gear)}: closed form {r:.5f} vs report {REPORT_RATIOS[gear]} (0.5 %)"
    )


def test_closed_forms_kinematics():
    """The closed forms satisfy the report's Ravigneaux kinematics with the gear's elements
    locked (independent derivation, 1e-12): for each gear solve the four member speeds from
    the element constraints and the two path equations."""
    i0 = 1 + 29 / 61
    zs, zl = 67 / 28, 67 / 32
    w_in = 1.0
    w_c1 = w_in / i0  # PGS1 carrier, sun on the housing
    # unknowns: w_R (ring = output), w_C (Ravigneaux carrier), w_Ss, w_Sl
    # path equations: (zs-1) wC - zs wR + wSs = 0 ; (zl+1) wC - zl wR - wSl = 0
    base = [[-zs, zs - 1, 1, 0], [-zl, zl + 1, 0, -1]]
    rows = {
        "C1": ([0, 1, 0, 0], w_in),
        "C2": ([0, 0, 1, 0], w_c1),
        "C3": ([0, 0, 0, 1], w_c1),
        "B1": ([0, 0, 0, 1], 0.0),
        "B2": ([0, 1, 0, 0], 0.0),
    }
    for gear, els in GEAR_ELEMENTS.items():
        A = [list(r) for r in base]
        b = [0.0, 0.0]
        for e in sorted(els):
            A.append(rows[e][0])
            b.append(rows[e][1])
        w = np.linalg.solve(np.array(A, dtype=float), np.array(b))
        ratio = w_in / w[0]
        assert rel_err(ratio, closed_form_ratio(gear)) < 1e-12, (
            f"gear {gear_name(gear)} ({'+'.join(sorted(els))}): kinematics give {ratio:.12f}, "
            f"closed form {closed_form_ratio(gear):.12f}"
        )
