"""Shared fixtures, the co-simulation loop and the closed forms of the HybridVehicle tests
(test_hybrid_*.py).

This module holds no test of the FMU; its only tests check the closed forms it provides
(coast-down, effective mass of the free Ravigneaux members) against independent numerical
solutions, so that the other files can trust them.

* Fixtures `hybrid_fmu`, `hybrid_md`, `hybrid_unzipdir`, `make_hybrid` (like the Clutch ones in
  conftest.py; every instance made is freed at teardown). The test files import them by name.
* `HybridLoop`: steps an instance at a given communication step, calls a controller before
  every step (it sees the outputs of the last communication point and returns inputs to set),
  and records every output (Real, Integer, Boolean) at every communication point.
* Closed forms: the input planetary set (z = ring/sun teeth), the coast-down of spec section 6,
  and the effective mass of the vehicle in neutral (wheels, final drive and the gearbox members
  that turn with the output, see `neutral_effective_mass`).

Physics of the FMU (modelDescription/HybridVehicle.xml, src/models/hybrid_vehicle/mod.rs): the
MG is on the sun, the DMF secondary (engine side) on the ring, the gearbox input on the carrier
of the input planetary set: w_carrier = (w_sun + z w_ring) / (1 + z). The wheel body carries
the wheels and the vehicle mass: J = wheelCount wheelInertia + mass r^2. Rolling resistance and
the friction brakes are friction elements on the wheel body (they stick at standstill).
"""

from __future__ import annotations

import math
from ctypes import c_double, c_int, c_uint
from typing import Callable

import numpy as np
import pytest

from fmpy.fmi1 import FMICallException

from conftest import FmuInstance, instance_factory, model_fixtures, new_instance, raw_call

GRAVITY = 9.80665  # the value of src/models/hybrid_vehicle/params.rs

#: Log categories enabled by default: everything but logCalls (which logs every FMI call and
#: slows long loops down).
CATEGORIES = ["logEvents", "logStatusWarning", "logStatusError", "logStatusFatal"]

#: MG torque that cranks the engine with the transmission locked (hv.py smoke script):
#: negative turns the sun backwards and the ring (engine) forwards.
CRANK_TORQUE = -80.0

GEARBOX_ELEMENTS = ["C1", "C2", "C3", "B1", "B2"]

#: Parameters that make the driveline lossless in neutral: no drag of the open shift
#: elements (which would drag the gearbox input and the engine side along and absorb energy),
#: ideal final drive and planetary meshes of the gearbox.
LOSSLESS_NEUTRAL = {
    **{f"gearbox.{e}.dragCoefficient": 0.0 for e in GEARBOX_ELEMENTS},
    "finalDrive.efficiency": 1.0,
    "gearbox.pgs1.meshEfficiency": 1.0,
    "gearbox.ravigneaux.meshEfficiency": 1.0,
}

# --------------------------------------------------------------------------------------------
# Fixtures


hybrid_fmu, hybrid_md, hybrid_unzipdir = model_fixtures("HybridVehicle", "hybrid")


def new_hybrid(unzipdir, md, name: str = "hybrid", values: dict | None = None, init: bool = True,
               logging_on: bool = True, categories: list[str] | None = None) -> FmuInstance:
    """An instance; with logging on only `categories` (default CATEGORIES) are logged. With
    init=True it is set up at t = 0 with `values` (parameters and start inputs) set before
    fmi2EnterInitializationMode."""
    cats = list(categories or CATEGORIES) if logging_on else None
    return new_instance(unzipdir, md, name, logging_on, values, init, cats)


@pytest.fixture
def make_hybrid(hybrid_unzipdir, hybrid_md):
    """Factory: make_hybrid(name='hybrid', values=None, init=True, logging_on=True,
    categories=None) -> FmuInstance (see new_hybrid). Every instance made is freed at
    teardown."""
    def new(unzipdir, md, name, logging_on, values, init, categories):
        return new_hybrid(unzipdir, md, name, values, init, logging_on, categories)

    yield from instance_factory(hybrid_unzipdir, hybrid_md, "hybrid", new=new)


# --------------------------------------------------------------------------------------------
# Parameters


def parameter_values(md, overrides: dict | None = None) -> dict:
    """name -> start value of every parameter (numbers; Booleans as bool), with `overrides`."""
    out = {}
    for v in md.modelVariables:
        if v.causality != "parameter":
            continue
        if v.type == "Boolean":
            out[v.name] = str(v.start).lower() == "true"
        elif v.type == "Integer":
            out[v.name] = int(v.start)
        else:
            out[v.name] = float(v.start)
    out.update(overrides or {})
    return out


def input_pgs_ratio(p: dict) -> float:
    """z = ring teeth / sun teeth of the input planetary set (67/28 by default)."""
    return p["inputPgs.ringTeeth"] / p["inputPgs.sunTeeth"]


def ravigneaux_free_inertia(p: dict) -> float:
    """Inertia the free Ravigneaux members add at its ring (the gearbox output) in neutral.

    With all five elements open the Ravigneaux carrier C, small sun Ss and large sun Sl form a
    mechanism of one degree of freedom besides the ring R (the report's path equations):
    w_Ss = (1 - a) w_C + a w_R, w_Sl = (1 + b) w_C - b w_R, a = R/Ss, b = R/Sl. Nothing acts on
    that free coordinate (lossless neutral), so its momentum p_f = M_ff w_C + M_fr w_R is
    conserved and the ring sees the Schur complement M_rr - M_fr^2 / M_ff of the inertia matrix
    of {J_C, J_Ss, J_Sl} (a constant p_f only adds a decoupled, constant kinetic energy
    p_f^2 / (2 M_ff)). The PGS1 carrier and the gearbox input are not connected to the
    Ravigneaux in neutral and do not turn with the output."""
    a = p["gearbox.ravigneaux.ringTeeth"] / p["gearbox.ravigneaux.smallSunTeeth"]
    b = p["gearbox.ravigneaux.ringTeeth"] / p["gearbox.ravigneaux.largeSunTeeth"]
    jc, jss, jsl = (p["gearbox.ravigneauxCarrierInertia"], p["gearbox.smallSunInertia"],
                    p["gearbox.largeSunInertia"])
    m_ff = jc + jss * (1 - a) ** 2 + jsl * (1 + b) ** 2
    m_fr = jss * (1 - a) * a - jsl * (1 + b) * b
    m_rr = jss * a ** 2 + jsl * b ** 2
    return m_rr - m_fr ** 2 / m_ff


def neutral_effective_mass(p: dict) -> dict:
    """Effective mass of the vehicle in neutral and its parts [kg]:

    m_eff = mass + (wheelCount wheelInertia + (finalDrive.inertia + J_rav) finalDrive.ratio^2) / r^2

    finalDrive.inertia is the gearbox output shaft (the Ravigneaux ring), final drive pinion and
    propeller shaft; J_rav is `ravigneaux_free_inertia`. Not included: the gearbox input side
    (input planetary set, PGS1, engine, MG), which stands still in neutral without drag."""
    r = p["vehicle.wheelRadius"]
    i_fd = p["finalDrive.ratio"]
    parts = {
        "mass": p["vehicle.mass"],
        "wheels": p["vehicle.wheelCount"] * p["vehicle.wheelInertia"] / r ** 2,
        "finalDrive": p["finalDrive.inertia"] * i_fd ** 2 / r ** 2,
        "ravigneaux": ravigneaux_free_inertia(p) * i_fd ** 2 / r ** 2,
    }
    parts["total"] = sum(parts.values())
    return parts


def road_load_constants(p: dict, grade: float = 0.0) -> tuple[float, float]:
    """(F0, c): rolling resistance force m g Cr cos(grade) [N] and aerodynamic constant
    1/2 rho CdA [N s2/m2]."""
    f0 = p["vehicle.mass"] * GRAVITY * p["vehicle.rollingResistance"] * math.cos(grade)
    c = 0.5 * p["vehicle.airDensity"] * p["vehicle.dragArea"]
    return f0, c


def coast_down_closed_form(m_eff: float, f0: float, c: float, v0: float) -> tuple[float, float]:
    """Spec section 6: m_eff dv/dt = -(F0 + c v^2) from v0 to rest. Returns (stop time,
    distance): (m_eff / sqrt(F0 c)) atan(v0 sqrt(c/F0)), (m_eff / (2c)) ln(1 + c v0^2 / F0)."""
    t_stop = m_eff / math.sqrt(f0 * c) * math.atan(v0 * math.sqrt(c / f0))
    distance = m_eff / (2 * c) * math.log(1 + c * v0 ** 2 / f0)
    return t_stop, distance


# --------------------------------------------------------------------------------------------
# The co-simulation loop


class HybridLoop:
    """Steps `inst` from its current time. Before every step `control(loop)` (if given) returns
    the inputs to set (a dict by name, may be empty); `loop.last` holds the outputs of the last
    communication point and `loop.t` its time. Every output is recorded at every point."""

    def __init__(self, inst: FmuInstance):
        self.inst = inst
        self.fmu = inst.fmu
        self.comp = inst.component
        self.t = inst.t
        md_vars = inst.md.modelVariables
        self.names = {
            kind: [v.name for v in md_vars if v.causality == "output" and v.type == kind]
            for kind in ("Real", "Integer", "Boolean")
        }
        self._buffers = []
        for kind, getter, ctype in (("Real", "fmi2GetReal", c_double),
                                    ("Integer", "fmi2GetInteger", c_int),
                                    ("Boolean", "fmi2GetBoolean", c_int)):
            names = self.names[kind]
            vrs = (c_uint * len(names))(*[inst.vr[n] for n in names])
            self._buffers.append((kind, getter, names, vrs, (ctype * len(names))()))
        self.rec: dict[str, list] = {"time": []}
        for names in self.names.values():
            for n in names:
                self.rec[n] = []
        self.inputs_rec: dict[str, list] = {}
        self.last: dict = {}
        self._read()

    def _read(self) -> None:
        last = {}
        for kind, getter, names, vrs, vals in self._buffers:
            st = raw_call(self.fmu, getter, self.comp, vrs, len(names), vals)
            if st > 1:
                raise FMICallException(getter, st)
            values = list(vals)
            if kind == "Boolean":
                values = [v != 0 for v in values]
            last.update(zip(names, values))
        self.last = last
        self.rec["time"].append(self.t)
        for n, v in last.items():
            self.rec[n].append(v)

    def step(self, h: float, values: dict | None = None) -> None:
        if values:
            self.inst.set_values(values)
        st = raw_call(self.fmu, "fmi2DoStep", self.comp, self.t, h, 1)
        if st > 1:
            raise FMICallException("fmi2DoStep", st)
        self.t += h
        self.inst.t = self.t
        self._read()

    def run(self, duration: float, h: float,
            control: Callable[["HybridLoop"], dict | None] | None = None) -> None:
        for _ in range(int(round(duration / h))):
            self.step(h, control(self) if control is not None else None)

    def run_until(self, condition: Callable[["HybridLoop"], bool], h: float, t_max: float,
                  control: Callable[["HybridLoop"], dict | None] | None = None) -> bool:
        """Steps until condition(loop) holds after a step (True) or t_max is passed (False)."""
        while self.t < t_max - 1e-12:
            self.step(h, control(self) if control is not None else None)
            if condition(self):
                return True
        return False

    def result(self, since: float = -math.inf) -> dict[str, np.ndarray]:
        """The records (at t >= since) as arrays."""
        t = np.array(self.rec["time"])
        sel = t >= since - 1e-12
        return {k: np.array(v)[sel] for k, v in self.rec.items()}


def crank_control(loop: HybridLoop) -> dict:
    """ICE start by the MG: crank until the engine runs, then no MG torque."""
    return {"mgTorqueRequest": 0.0 if loop.last["iceRunning"] else CRANK_TORQUE}


def start_engine_locked(inst: FmuInstance, duration: float = 3.0, h: float = 1e-3) -> HybridLoop:
    """`inst` initialised with transmissionLock and iceOn true: cranks with the MG and lets the
    idle control settle for `duration` seconds (the hv.py smoke script). Returns the loop."""
    loop = HybridLoop(inst)
    loop.run(duration, h, crank_control)
    return loop


# --------------------------------------------------------------------------------------------
# Self-checks of the closed forms


@pytest.mark.parametrize("v0", [5.0, 100 / 3.6, 50.0])
def test_coast_down_closed_form_matches_integration(v0):
    """The closed form of spec section 6 against an RK4 integration of m dv/dt = -(F0 + c v^2)
    (1e-6): the reference of test_hybrid_coastdown.py is right."""
    m, f0, c = 2180.0, 210.8, 0.588
    t_ref, x_ref = coast_down_closed_form(m, f0, c, v0)
    f = lambda v: -(f0 + c * v * v) / m  # noqa: E731
    h, t, v, x = 1e-3, 0.0, v0, 0.0
    while True:
        k1 = f(v)
        k2 = f(v + 0.5 * h * k1)
        k3 = f(v + 0.5 * h * k2)
        k4 = f(v + h * k3)
        dv = h * (k1 + 2 * k2 + 2 * k3 + k4) / 6
        if v + dv <= 0.0:
            # last partial step: near rest v falls at the constant rate f(v) ~ -F0/m
            dt = -v / f(v)
            t += dt
            x += 0.5 * v * dt
            break
        x += h * (v + 0.5 * dv)  # trapezoidal rule for the distance
        v += dv
        t += h
    assert abs(t / t_ref - 1) < 1e-6, f"stop time: integration {t:.6f} s, closed form {t_ref:.6f} s"
    assert abs(x / x_ref - 1) < 1e-5, f"distance: integration {x:.4f} m, closed form {x_ref:.4f} m"


def test_ravigneaux_free_inertia_is_the_schur_complement():
    """ravigneaux_free_inertia against a direct numerical minimisation: with the ring at 1 rad/s,
    the momentum-free speed of the free coordinate minimises the kinetic energy, and twice that
    minimum is the effective inertia (1e-9)."""
    p = {
        "gearbox.ravigneaux.ringTeeth": 67, "gearbox.ravigneaux.smallSunTeeth": 28,
        "gearbox.ravigneaux.largeSunTeeth": 32, "gearbox.ravigneauxCarrierInertia": 0.02,
        "gearbox.smallSunInertia": 0.005, "gearbox.largeSunInertia": 0.008,
    }
    a, b = 67 / 28, 67 / 32

    def energy2(w_c, w_r=1.0):
        w_ss = (1 - a) * w_c + a * w_r
        w_sl = (1 + b) * w_c - b * w_r
        return 0.02 * w_c ** 2 + 0.005 * w_ss ** 2 + 0.008 * w_sl ** 2

    grid = np.linspace(-2, 2, 400001)
    e = energy2(grid)
    k = int(np.argmin(e))
    # refine with the parabola through the three points around the minimum
    y0, y1, y2 = e[k - 1], e[k], e[k + 1]
    dx = grid[1] - grid[0]
    w_min = grid[k] + 0.5 * dx * (y0 - y2) / (y0 - 2 * y1 + y2)
    j_eff = energy2(w_min)
    assert abs(ravigneaux_free_inertia(p) / j_eff - 1) < 1e-9, (
        f"Schur complement {ravigneaux_free_inertia(p):.10f} vs minimum energy {j_eff:.10f} kg m2"
    )
